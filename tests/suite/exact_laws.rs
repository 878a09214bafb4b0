//! Field laws and exact decisions on random exact numbers (proptest), checked against the
//! independent fixed-point evaluator where a value is needed.

use crate::common;

use std::cmp::Ordering;

use common::fixed;
use proptest::prelude::*;
use raysteps::exact::Exact;

/// A random number as text: small rationals, square roots of them, and one level of
/// nesting, combined by + − ×.
fn number_text() -> impl Strategy<Value = String> {
    let rational = (-40i64..40, 1i64..12).prop_map(|(n, d)| format!("({n}/{d})"));
    let root = (1i64..60, 1i64..8).prop_map(|(n, d)| format!("sqrt({n}/{d})"));
    let nested = (1i64..20, 1i64..6, -3i64..4).prop_map(|(a, p, b)| {
        // a + b√p > 0 whenever a > 3·√6 ≥ |b|√p; keep a ≥ 8.
        format!("sqrt({} + ({b})*sqrt({p}))", a + 7)
    });
    let leaf = prop_oneof![rational, root, nested];
    leaf.prop_recursive(2, 6, 2, |inner| {
        (
            inner.clone(),
            prop_oneof![Just("+"), Just("-"), Just("*")],
            inner,
        )
            .prop_map(|(a, op, b)| format!("({a} {op} {b})"))
    })
}

fn value(text: &str) -> Exact {
    Exact::parse(text).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn subtraction_cancels(a in number_text()) {
        let x = value(&a);
        prop_assert!((&x - &x).is_zero());
        prop_assert_eq!(&x + &(-&x), Exact::zero());
    }

    #[test]
    fn division_undoes_multiplication(a in number_text(), b in number_text()) {
        let (x, y) = (value(&a), value(&b));
        prop_assume!(!y.is_zero());
        prop_assert_eq!(&(&x * &y) / &y, x);
    }

    #[test]
    fn square_of_a_sum(a in number_text(), b in number_text()) {
        let (x, y) = (value(&a), value(&b));
        let two = Exact::from(2);
        let lhs = (&x + &y).pow(2).unwrap();
        let rhs = x.pow(2).unwrap() + &two * &x * &y + y.pow(2).unwrap();
        prop_assert_eq!(lhs, rhs);
    }

    #[test]
    fn root_squared_is_the_number(a in number_text()) {
        let x = value(&a).abs();
        let r = x.sqrt().unwrap();
        prop_assert!(r.sign() != Ordering::Less);
        prop_assert_eq!(&r * &r, x);
    }

    #[test]
    fn sign_and_value_agree_with_the_reference(a in number_text()) {
        let x = value(&a);
        let reference = fixed::eval(&a);
        let expected = match reference.signum() { 1 => Ordering::Greater, -1 => Ordering::Less, _ => Ordering::Equal };
        // The reference is exact to 1e-150: a value larger than 1e-100 has its sign, and
        // an exact zero is a reference within its rounding of zero (8/9 in fixed point is
        // not 8/9, so (8/9)·(−6) + 16/3 is a few 1e-150 there).
        if x.is_zero() {
            prop_assert!(reference.approx().abs() < 1e-100, "{} = 0, the reference {}", a, reference.approx());
        } else if reference.approx().abs() > 1e-100 {
            prop_assert_eq!(x.sign(), expected, "{} = {}", a, x);
        }
        prop_assert!(fixed::eval(&x.to_plain()).close_to(&reference, 60), "{} printed {}", a, x);
    }

    #[test]
    fn printing_round_trips(a in number_text()) {
        let x = value(&a);
        let again = value(&x.to_plain());
        prop_assert_eq!(again.to_plain(), x.to_plain());
        prop_assert_eq!(again, x);
    }

    #[test]
    fn order_is_consistent_with_subtraction(a in number_text(), b in number_text()) {
        let (x, y) = (value(&a), value(&b));
        prop_assert_eq!(x.cmp(&y), (&x - &y).sign());
        prop_assert_eq!(x.cmp(&y), y.cmp(&x).reverse());
    }
}
