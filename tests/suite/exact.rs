//! The exact number type: exact decisions, canonical forms, denesting, parsing, printing,
//! decimals and f64. Expected values are identities worked by hand (each noted), or come
//! from the independent fixed-point evaluator in `common::fixed`.

use crate::common;

use std::cmp::Ordering;

use common::fixed::{self, Fixed};
use raysteps::exact::{ArithError, Exact};

fn x(text: &str) -> Exact {
    Exact::parse(text).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}

// ---------------------------------------------------------------- exact decisions

#[test]
fn nested_identities_are_exactly_zero() {
    // (√2 + √3)² = 5 + 2√6; (1 + √2)² = 3 + 2√2; (10 − √99)(10 + √99) = 100 − 99.
    for text in [
        "sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6))",
        "1 + sqrt(2) - sqrt(3 + 2*sqrt(2))",
        "(10 - sqrt(99))*(10 + sqrt(99)) - 1",
        // √(2 − √2)·√(2 + √2) = √(4 − 2) = √2.
        "sqrt(2 - sqrt(2))*sqrt(2 + sqrt(2)) - sqrt(2)",
        // √(10 − 2√5)·√(10 + 2√5) = √80 = 4√5.
        "sqrt(10 - 2*sqrt(5))*sqrt(10 + 2*sqrt(5)) - 4*sqrt(5)",
        // √(2 − √2) = (√2 − 1)·√(2 + √2): square both sides, (3 − 2√2)(2 + √2) = 2 − √2.
        "sqrt(2 - sqrt(2)) - (sqrt(2) - 1)*sqrt(2 + sqrt(2))",
    ] {
        let v = x(text);
        assert!(v.is_zero(), "{text} gave {v}");
        assert_eq!(v.sign(), Ordering::Equal);
        assert_eq!(v.to_plain(), "0");
    }
}

#[test]
fn near_cancellations_have_their_exact_sign() {
    // 10 − √99 = 1/(10 + √99) ≈ 0.0501256 > 1/20.
    assert_eq!(x("10 - sqrt(99) - 1/20").sign(), Ordering::Greater);
    // √(n² + 1) − n − 1/(2n) ≈ −1/(8n³) < 0, here about −1.25e-28.
    assert_eq!(
        x("sqrt(1000000000^2 + 1) - 1000000000 - 1/2000000000").sign(),
        Ordering::Less
    );
    // The first 25 digits of √2 fall short of it by about 4.8e-26.
    assert_eq!(
        x("sqrt(2) - 1.414213562373095048801688").sign(),
        Ordering::Greater
    );
    // Fibonacci ratios straddle the golden ratio: F₃₁/F₃₀ > φ > F₃₂/F₃₁.
    let phi = x("(1 + sqrt(5))/2");
    assert_eq!(x("1346269/832040").cmp(&phi), Ordering::Greater);
    assert_eq!(x("2178309/1346269").cmp(&phi), Ordering::Less);
    // √2 + √3 vs √(5 + 2√6) − 1e-30, and a nested cancellation one part in 10³⁰ off.
    assert_eq!(
        x("sqrt(2) + sqrt(3) - sqrt(5 + 2*sqrt(6)) + 1e-30").sign(),
        Ordering::Greater
    );
    assert_eq!(
        x("sqrt(2 + sqrt(2)) - sqrt(2 + sqrt(2) + 1e-30)").sign(),
        Ordering::Less
    );
}

#[test]
fn comparisons_are_exact_and_total() {
    let mut values: Vec<Exact> = [
        "sqrt(2)",
        "7/5",
        "99/70",
        "sqrt(2 + sqrt(2))/2",
        "-sqrt(3)",
        "0",
        "1.4142",
    ]
    .into_iter()
    .map(x)
    .collect();
    values.sort();
    let printed: Vec<String> = values.iter().map(Exact::to_plain).collect();
    // −1.732, 0, 0.924, 1.4, 1.4142, 1.41421356…, 1.4142857…
    assert_eq!(
        printed,
        [
            "-sqrt(3)",
            "0",
            "sqrt(2 + sqrt(2))/2",
            "7/5",
            "7071/5000",
            "sqrt(2)",
            "99/70"
        ]
    );
}

// ---------------------------------------------------------------- canonical forms

#[test]
fn square_factors_leave_the_radical() {
    assert_eq!(x("sqrt(8)").to_plain(), "2*sqrt(2)");
    assert_eq!(x("sqrt(72)").to_plain(), "6*sqrt(2)");
    assert_eq!(x("sqrt(12/49)").to_plain(), "2*sqrt(3)/7");
    assert_eq!(x("sqrt(1000000)").to_plain(), "1000");
}

#[test]
fn denominators_are_rationalised() {
    assert_eq!(x("1/sqrt(2)").to_plain(), "sqrt(2)/2");
    assert_eq!(x("sqrt(1/2)").to_plain(), "sqrt(2)/2");
    // (1 + √2)(√2 − 1) = 1.
    assert_eq!(x("1/(1 + sqrt(2))").to_plain(), "-1 + sqrt(2)");
    // 1/(1 + √2 + √3) = (2 + √2 − √6)/4, multiplying by the conjugates in turn.
    assert_eq!(
        x("1/(1 + sqrt(2) + sqrt(3))").to_plain(),
        "1/2 + sqrt(2)/4 - sqrt(6)/4"
    );
}

#[test]
fn like_terms_are_collected_and_products_of_roots_merged() {
    assert_eq!(x("sqrt(2) + sqrt(8) + sqrt(18)").to_plain(), "6*sqrt(2)");
    assert_eq!(x("sqrt(2)*sqrt(5)").to_plain(), "sqrt(10)");
    assert_eq!(x("sqrt(6)*sqrt(15)").to_plain(), "3*sqrt(10)");
    assert_eq!(x("sqrt(3) - sqrt(3)").to_plain(), "0");
}

#[test]
fn denesting_finds_the_simpler_form() {
    // Each by squaring the right-hand side.
    assert_eq!(x("sqrt(3 + 2*sqrt(2))").to_plain(), "1 + sqrt(2)");
    assert_eq!(x("sqrt(5 + 2*sqrt(6))").to_plain(), "sqrt(2) + sqrt(3)");
    assert_eq!(x("sqrt(7 + 4*sqrt(3))").to_plain(), "2 + sqrt(3)");
    assert_eq!(x("sqrt(12 + 2*sqrt(35))").to_plain(), "sqrt(5) + sqrt(7)");
    assert_eq!(x("sqrt(3 - 2*sqrt(2))").to_plain(), "-1 + sqrt(2)");
    // (√2/2 + √6/2)² = 1/2 + 3/2 + √12/2 = 2 + √3: the root needs √2, absent from 2 + √3.
    assert_eq!(x("sqrt(2 + sqrt(3))").to_plain(), "sqrt(2)/2 + sqrt(6)/2");
    // (√2 + √10)²/4 = (12 + 4√5)/4 = 3 + √5.
    assert_eq!(x("sqrt(3 + sqrt(5))").to_plain(), "sqrt(2)/2 + sqrt(10)/2");
}

#[test]
fn radicals_without_a_simpler_form_stay_nested() {
    assert_eq!(x("sqrt(2 + sqrt(2))").to_plain(), "sqrt(2 + sqrt(2))");
    assert_eq!(
        x("sqrt(2617 + 16*sqrt(19))").to_plain(),
        "sqrt(2617 + 16*sqrt(19))"
    );
    // A rational factor leaves the radicand: √((2 + √2)/4) = √(2 + √2)/2.
    assert_eq!(x("sqrt((2 + sqrt(2))/4)").to_plain(), "sqrt(2 + sqrt(2))/2");
    assert_eq!(x("sqrt(8 + 4*sqrt(2))").to_plain(), "2*sqrt(2 + sqrt(2))");
}

#[test]
fn equal_values_print_the_same_text() {
    let forms = [
        "1/sqrt(2)",
        "sqrt(2)/2",
        "sqrt(1/2)",
        "sqrt(8)/4",
        "2/sqrt(8)",
        "sqrt(2)^3/4",
        "0.5*sqrt(2)",
    ];
    for text in forms {
        assert_eq!(x(text).to_plain(), "sqrt(2)/2", "{text}");
    }
    // (√2 + √3)² written two ways.
    assert_eq!(
        x("(sqrt(2) + sqrt(3))^2").to_plain(),
        x("5 + 2*sqrt(6)").to_plain()
    );
    // A nested value reached through another generator and back.
    let direct = x("sqrt(2 - sqrt(2))");
    let detour = x("sqrt(2 - sqrt(2)) + sqrt(2 + sqrt(2)) - sqrt(2 + sqrt(2))");
    assert_eq!(direct.to_plain(), detour.to_plain());
}

#[test]
fn minus_zero_never_appears() {
    let z = -x("0");
    assert_eq!(z.to_plain(), "0");
    assert_eq!(z.to_latex(), "0");
    assert_eq!(z.to_decimal(4).to_string(), "0");
    assert_eq!(x("-(sqrt(2) - sqrt(2))").to_decimal(4).to_string(), "0");
}

// ---------------------------------------------------------------- arithmetic

#[test]
fn division_by_zero_and_negative_roots_are_errors() {
    assert_eq!(
        x("sqrt(2)").checked_div(&x("sqrt(8) - 2*sqrt(2)")),
        Err(ArithError::DivisionByZero)
    );
    assert_eq!(x("1 - sqrt(2)").sqrt(), Err(ArithError::NegativeSqrt));
    assert_eq!(x("0").recip(), Err(ArithError::DivisionByZero));
}

#[test]
fn powers_with_negative_exponents() {
    assert_eq!(x("sqrt(2)^-2").to_plain(), "1/2");
    assert_eq!(x("(1 + sqrt(2))^5"), x("41 + 29*sqrt(2)"));
    assert_eq!(x("(1 + sqrt(2))^-1"), x("sqrt(2) - 1"));
}

#[test]
fn huge_integers_never_overflow() {
    // 2^200 + 1 and its square, against the integer arithmetic of the reference.
    let big = x("2^200 + 1");
    let square = &big * &big;
    assert_eq!(square, x("2^400 + 2^201 + 1"));
    assert_eq!(square.sqrt().unwrap(), big);
}

// ---------------------------------------------------------------- parsing

#[test]
fn decimals_are_read_exactly() {
    assert_eq!(x("0.1"), Exact::ratio(1, 10));
    assert_eq!(x("1e-7"), Exact::ratio(1, 10_000_000));
    assert_eq!(x("2.5E3"), Exact::from(2500));
    assert_eq!(x(".25"), Exact::ratio(1, 4));
    assert_eq!(x("-0.125"), Exact::ratio(-1, 8));
    assert_eq!(x("1/3"), Exact::ratio(1, 3));
}

#[test]
fn small_expressions_are_read() {
    assert_eq!(x("3*sqrt(3)").to_plain(), "3*sqrt(3)");
    assert_eq!(x("-(1+sqrt(5))/4").to_plain(), "-1/4 - sqrt(5)/4");
    assert_eq!(x("2 - sqrt(3)").to_plain(), "2 - sqrt(3)");
    assert_eq!(x(" -3 - 17*sqrt(2)/2 ").to_plain(), "-3 - 17*sqrt(2)/2");
    assert_eq!(x("2^-3"), Exact::ratio(1, 8));
    assert_eq!(x("--2"), Exact::from(2));
}

#[test]
fn parse_errors_say_where() {
    let cases = [
        ("", 1, "found nothing"),
        ("2 +", 4, "found the end"),
        ("1 2", 3, "unexpected '2'"),
        ("(1 + 2", 7, "expected ')'"),
        ("foo(2)", 1, "unknown name 'foo'"),
        ("sqrt 2", 6, "expected '(' after sqrt"),
        ("sqrt(1 - 2)", 6, "square root of a negative"),
        ("1/(2 - 2)", 3, "division by zero"),
        ("2 * # 3", 5, "found '#'"),
        ("1e", 3, "exponent"),
        ("2^x", 3, "integer exponent"),
    ];
    for (text, column, fragment) in cases {
        let e = Exact::parse(text).expect_err(text);
        assert_eq!(e.column, column, "{text:?}: {e}");
        assert!(e.message.contains(fragment), "{text:?}: {e}");
    }
}

#[test]
fn hostile_input_is_refused_quickly() {
    let deep = format!("{}1{}", "(".repeat(500), ")".repeat(500));
    assert!(
        Exact::parse(&deep)
            .unwrap_err()
            .message
            .contains("nested deeper")
    );
    assert!(
        Exact::parse("1e999999999")
            .unwrap_err()
            .message
            .contains("exponent")
    );
    assert!(
        Exact::parse(&"9".repeat(20_000))
            .unwrap_err()
            .message
            .contains("digits")
    );
}

/// A tower of exponents reads from the right, as in mathematics; a number past the
/// reader's bounds is "too large", a text that is not a number is not (#44 item 11).
#[test]
fn towers_read_from_the_right_and_too_large_is_told_from_unreadable() {
    assert_eq!(x("2^3^2"), Exact::from(512));
    assert_eq!(x("2^-1^5"), Exact::ratio(1, 2));
    assert_eq!(x("(2^3)^2"), Exact::from(64));
    let primes = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59,
    ];
    let roots = primes.map(|p| format!("sqrt({p})")).join(" + ");
    for text in [
        "10^10^10",
        "2^2^2^2^2^2",
        "1e999999999",
        "1e-999999999",
        "10^100000",
        roots.as_str(),
        &"9".repeat(20_000),
    ] {
        let e = Exact::parse(text).expect_err(text);
        assert!(e.too_large, "{text}: {e}");
    }
    for text in ["abc", "2^", "2^x", "1e", "3 -", "sqrt(-1)", "1/0"] {
        let e = Exact::parse(text).expect_err(text);
        assert!(!e.too_large, "{text}: {e}");
    }
}

/// A rational's nearest f64 is correctly rounded, on the short path (numerator and
/// denominator within 2^53, one division) and past it: no f64 neighbour of the result is
/// nearer the exact value (checked in exact arithmetic).
#[test]
fn a_rationals_f64_is_its_nearest() {
    let mut rng = raysteps::rng::SplitMix64::new(20261225);
    let nearest = |q: &Exact| {
        let r = q.to_f64();
        let gap = |f: f64| (q.clone() - Exact::from_f64(f).unwrap()).abs();
        let here = gap(r);
        for f in [r.next_up(), r.next_down()] {
            assert!(
                gap(f).cmp_exact(&here) != std::cmp::Ordering::Less,
                "{q:?}: {r} is not the nearest"
            );
        }
    };
    for k in 0..4000 {
        // Within 2^53, near it, past it, and decimals as obj files write them.
        let bound = [1i64 << 20, 1 << 53, i64::MAX][k % 3];
        let n = (rng.next_u64() as i64) % bound;
        let d = ((rng.next_u64() as i64) % bound).abs().max(1);
        nearest(&Exact::ratio(n, d));
        nearest(&Exact::parse(&format!("{}.{:06}", n % 1000, d % 1_000_000)).unwrap());
    }
}

// ---------------------------------------------------------------- printing

#[test]
fn latex_and_unicode_forms() {
    let t = x("3 - 2*sqrt(10)/5");
    assert_eq!(t.to_plain(), "3 - 2*sqrt(10)/5");
    assert_eq!(t.to_latex(), "3 - \\frac{2\\sqrt{10}}{5}");
    assert_eq!(t.to_unicode(), "3 − 2√10/5");
    let c = x("sqrt(2 + sqrt(2))/2");
    assert_eq!(c.to_plain(), "sqrt(2 + sqrt(2))/2");
    assert_eq!(c.to_latex(), "\\frac{\\sqrt{2 + \\sqrt{2}}}{2}");
    assert_eq!(c.to_unicode(), "√(2 + √2)/2");
    assert_eq!(x("-7/2").to_latex(), "-\\frac{7}{2}");
    assert_eq!(x("-sqrt(2)").to_unicode(), "−√2");
}

#[test]
fn plain_text_reads_back_as_the_same_value() {
    for text in [
        "3 - 2*sqrt(10)/5",
        "sqrt(2 + sqrt(2))/2",
        "(1 + sqrt(3))*sqrt(5 + sqrt(5)) - sqrt(7)/3",
        "sqrt(1 + sqrt(2 + sqrt(3 + sqrt(5))))",
        "1/(sqrt(2) + sqrt(3) + sqrt(5) + sqrt(7))",
    ] {
        let v = x(text);
        let back = x(&v.to_plain());
        assert_eq!(back, v, "{text}");
        assert_eq!(back.to_plain(), v.to_plain());
    }
}

/// Inputs whose printed form and decimals are checked against the reference evaluator.
const REFERENCE_CASES: &[&str] = &[
    "sqrt(2)",
    "3 - 2*sqrt(10)/5",
    "sqrt(2617 + 16*sqrt(19))",
    "1/(1 + sqrt(2) + sqrt(3))",
    "(sqrt(2) + sqrt(3) + sqrt(5))^3/(1 - sqrt(7))",
    "sqrt(1 + sqrt(2 + sqrt(3 + sqrt(5))))",
    "sqrt(3 + sqrt(5))",
    "sqrt(2 + sqrt(3))*sqrt(7 - sqrt(2))/(3 - sqrt(6))",
    "10 - sqrt(99) - 1/20",
    "-123456789/1000 + sqrt(1/3)",
];

#[test]
fn printed_forms_agree_with_the_reference_to_60_digits() {
    for text in REFERENCE_CASES {
        let expected = fixed::eval(text);
        let printed = x(text).to_plain();
        let got = fixed::eval(&printed);
        assert!(
            got.close_to(&expected, 60),
            "{text} printed as {printed}: {} vs {}",
            got.approx(),
            expected.approx()
        );
    }
}

#[test]
fn decimals_agree_with_the_reference_to_35_digits() {
    for text in REFERENCE_CASES {
        let expected = fixed::eval(text);
        let decimal = x(text).to_decimal(35);
        assert_eq!(decimal.digits.len(), 35);
        let got = fixed::eval(&decimal.format(true, '.'));
        // 35 correct significant digits: within half a unit of the 35th.
        assert!(got.close_to(&expected, 34), "{text}: {decimal}");
    }
}

#[test]
fn to_f64_is_correctly_rounded() {
    // IEEE sqrt is correctly rounded, so it is an independent oracle for √n.
    for n in [2u32, 3, 5, 6, 7, 10, 99, 12345, 1 << 20, 4_294_967_291] {
        let exact = Exact::from(i64::from(n)).sqrt().unwrap();
        assert_eq!(exact.to_f64(), f64::from(n).sqrt(), "√{n}");
    }
    // Elsewhere: the reference value lies within half an ulp of the f64.
    for text in REFERENCE_CASES {
        let f = x(text).to_f64();
        let reference = fixed::eval(text);
        let err = Fixed(&Fixed::from_f64(f).0 - &reference.0);
        let half_ulp = Fixed::from_f64((f.abs().next_up() - f.abs()) / 2.0);
        assert!(err.0.magnitude() <= half_ulp.0.magnitude(), "{text}: {f}");
    }
}

#[test]
fn decimal_rounding_is_half_away_from_zero_and_carries() {
    let d = |t: &str, n: usize| x(t).to_decimal(n).format(true, '.');
    assert_eq!(d("0.125", 2), "0.13");
    assert_eq!(d("-2.5", 1), "-3");
    assert_eq!(d("9.995", 3), "10.0");
    assert_eq!(d("999999", 2), "1000000");
    assert_eq!(d("2/3", 4), "0.6667");
    assert_eq!(d("1/7", 5), "0.14286");
    assert_eq!(x("1/4").to_decimal(6).to_string(), "0.25");
    assert_eq!(x("2.1213").to_decimal(5).format(false, ','), "2,1213");
}

#[test]
fn decimals_beyond_the_f64_range() {
    let d = |t: &str, n: usize| x(t).to_decimal(n).format(true, '.');
    assert_eq!(d("1e-400", 4), "1.000e-400");
    // √2 = 1.41421356…, √3 = 1.7320508…, by the reference evaluator's first digits.
    assert_eq!(d("sqrt(2)*1e-400", 4), "1.414e-400");
    assert_eq!(d("sqrt(3)*10^400", 5), "1.7321e400");
    assert_eq!(d("1/(sqrt(2)*10^400)", 3), "7.07e-401");
    assert_eq!(x("1e-400").to_f64(), 0.0);
    assert_eq!(x("10^400").to_f64(), f64::INFINITY);
}

#[test]
fn positional_and_scientific_notation() {
    let d = |t: &str| x(t).to_decimal(4).to_string();
    assert_eq!(d("1234.5678"), "1235");
    assert_eq!(d("0.00012345"), "0.0001235");
    assert_eq!(d("0.0000012345"), "1.235e-6");
    assert_eq!(d("123456789012345678"), "1.235e17");
    assert_eq!(d("-sqrt(2)"), "-1.414");
}

#[test]
fn factoring_is_bounded() {
    // 2⁸⁹ − 1 and 2¹⁰⁷ − 1 are Mersenne primes: their product has no small factor and
    // cannot be split in bounded time, so its root is refused (the fuzzers' timeout found
    // the unbounded version).
    let semiprime = "(2^89 - 1)*(2^107 - 1)";
    let e = Exact::parse(&format!("sqrt({semiprime})")).unwrap_err();
    assert!(e.message.contains("too large for exact arithmetic"), "{e}");
    // Its square needs no splitting; a prime that large is recognised as one.
    assert_eq!(x(&format!("sqrt(({semiprime})^2)")), x(semiprime));
    assert_eq!(x("sqrt(2^89 - 1)^2"), x("2^89 - 1"));
    assert_eq!(
        x("sqrt(12*(2^107 - 1))").to_plain(),
        x("2*sqrt(3*(2^107 - 1))").to_plain()
    );
}
