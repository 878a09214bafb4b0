//! The interval twin's enclosures at the ends of the float range: overflow, underflow and
//! NaN widen the interval instead of giving a false certainty.

use raysteps::exact::Exact;
use raysteps::geometry::scalar::Scalar;
use raysteps::interval::Interval;

fn contains(i: &Interval<f64>, x: &Exact) -> bool {
    // Compared exactly: an end that is infinite is beyond every exact number.
    let below =
        !i.lo.is_finite() && i.lo < 0.0 || i.lo.is_finite() && Exact::from_f64(i.lo).unwrap() <= *x;
    let above =
        !i.hi.is_finite() && i.hi > 0.0 || i.hi.is_finite() && *x <= Exact::from_f64(i.hi).unwrap();
    below && above
}

#[test]
fn an_overflowing_product_keeps_a_finite_lower_end() {
    let big = Interval::<f64>::from_exact(&Exact::parse("10^300").unwrap());
    let square = big * big;
    assert!(
        contains(&square, &Exact::parse("10^600").unwrap()),
        "{square:?}"
    );
    assert_eq!(square.lo, f64::MAX);
}

#[test]
fn an_input_beyond_f64_is_enclosed() {
    let huge = Exact::parse("10^400").unwrap();
    let i = Interval::<f64>::from_exact(&huge);
    assert!(contains(&i, &huge), "{i:?}");
    let tiny = Exact::parse("10^-400").unwrap();
    let i = Interval::<f64>::from_exact(&tiny);
    assert!(contains(&i, &tiny) && i.contains_zero(), "{i:?}");
}

#[test]
fn infinity_minus_infinity_is_every_number() {
    let big = Interval::<f64>::from_exact(&Exact::parse("10^300").unwrap());
    let d = big * big - big * big;
    assert!(d.contains_zero() && d.lo == f64::NEG_INFINITY && d.hi == f64::INFINITY);
}

#[test]
fn scaling_into_the_subnormals_is_widened() {
    // 3·2^-1074 (the subnormal with bits 3) halved is 1.5·2^-1074: not a float, so the
    // result must straddle it.
    let x = Interval::<f64>::from_exact(&Exact::parse("3*2^-1074").unwrap());
    assert_eq!((x.lo, x.hi), (f64::from_bits(3), f64::from_bits(3)));
    let half = x.mul_pow2(-1);
    assert!(
        contains(&half, &Exact::parse("3*2^-1075").unwrap()),
        "{half:?}"
    );
    // Away from the ends scaling stays exact: no widening.
    let y = Interval::<f64>::from_exact(&Exact::parse("3").unwrap()).mul_pow2(-10);
    assert_eq!((y.lo, y.hi), (3.0 / 1024.0, 3.0 / 1024.0));
}
