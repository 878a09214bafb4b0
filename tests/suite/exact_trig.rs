//! Exact cosine and sine in degrees, against f64 and the Pythagorean identity.

use raysteps::exact::Exact;

fn cos_sin(degrees: &str) -> (Exact, Exact) {
    Exact::cos_sin_deg(&Exact::parse(degrees).unwrap()).unwrap()
}

#[test]
fn every_multiple_of_one_and_a_half_degrees_is_exact() {
    for k in -240i64..=480 {
        let degrees = Exact::ratio(3 * k, 2);
        let (c, s) = Exact::cos_sin_deg(&degrees).unwrap();
        // f64's own reduction of a large angle costs an ulp of the angle; reduce it exactly.
        let radians = (1.5 * k as f64).rem_euclid(360.0).to_radians();
        assert!((c.to_f64() - radians.cos()).abs() < 1e-15, "cos {degrees}°");
        assert!((s.to_f64() - radians.sin()).abs() < 1e-15, "sin {degrees}°");
        assert_eq!(&c * &c + &s * &s, Exact::one(), "cos² + sin² at {degrees}°");
    }
}

#[test]
fn familiar_angles_in_their_familiar_form() {
    let cases = [
        ("0", "1", "0"),
        ("30", "sqrt(3)/2", "1/2"),
        ("45", "sqrt(2)/2", "sqrt(2)/2"),
        ("60", "1/2", "sqrt(3)/2"),
        ("90", "0", "1"),
        ("120", "-1/2", "sqrt(3)/2"),
        ("180", "-1", "0"),
        ("270", "0", "-1"),
        ("-45", "sqrt(2)/2", "-sqrt(2)/2"),
        ("15", "sqrt(2)/4 + sqrt(6)/4", "-sqrt(2)/4 + sqrt(6)/4"),
        ("22.5", "sqrt(2 + sqrt(2))/2", "sqrt(2 - sqrt(2))/2"),
        ("67.5", "sqrt(2 - sqrt(2))/2", "sqrt(2 + sqrt(2))/2"),
        ("36", "1/4 + sqrt(5)/4", "sqrt(10 - 2*sqrt(5))/4"),
        ("18", "sqrt(10 + 2*sqrt(5))/4", "-1/4 + sqrt(5)/4"),
        ("405", "sqrt(2)/2", "sqrt(2)/2"),
    ];
    for (degrees, cos, sin) in cases {
        let (c, s) = cos_sin(degrees);
        assert_eq!(
            (c.to_plain().as_str(), s.to_plain().as_str()),
            (cos, sin),
            "{degrees}°"
        );
    }
}

#[test]
fn other_angles_have_no_exact_form() {
    // 37°, 22.4° (= 56/900 of a turn: 9 = 3² in its denominator), 1° (3² too) and the
    // irrational angles have no cosine in square roots at all.
    for degrees in ["37", "22.4", "1", "sqrt(2)"] {
        let err = Exact::cos_sin_deg(&Exact::parse(degrees).unwrap()).unwrap_err();
        assert!(
            err.to_string().contains("no exact cosine"),
            "{degrees}: {err}"
        );
        assert!(!err.constructible, "{degrees}");
    }
    // 360°/17 has one (Gauss's heptadecagon), and so has 1.5°/2⁷: not ones raysteps builds,
    // and the sentence says so rather than that none exists.
    for degrees in ["360/17", "3/256"] {
        let err = Exact::cos_sin_deg(&Exact::parse(degrees).unwrap()).unwrap_err();
        assert!(err.constructible, "{degrees}");
        assert!(
            err.to_string().contains("not one raysteps builds"),
            "{degrees}: {err}"
        );
    }
}

#[test]
fn halves_of_multiples_of_one_and_a_half_degrees_are_exact() {
    // cos 11.25° = √(2 + √(2 + √2))/2 by halving 45° twice (by hand).
    let (c, _) = cos_sin("11.25");
    let nested = Exact::parse("sqrt(2 + sqrt(2 + sqrt(2)))/2").unwrap();
    assert_eq!(c, nested);
    // Every k·1.5°/2ᵐ for m up to 3 over a turn and a half, against f64 and cos² + sin² = 1.
    for m in 1..=3u32 {
        let step = 1.5 / f64::from(1u32 << m);
        for k in (-40i64..=400).step_by(7) {
            let degrees = Exact::ratio(3 * k, 2 * (1 << m));
            let (c, s) = Exact::cos_sin_deg(&degrees).unwrap();
            let radians = (step * k as f64).rem_euclid(360.0).to_radians();
            assert!((c.to_f64() - radians.cos()).abs() < 1e-14, "cos {degrees}°");
            assert!((s.to_f64() - radians.sin()).abs() < 1e-14, "sin {degrees}°");
            assert_eq!(&c * &c + &s * &s, Exact::one(), "cos² + sin² at {degrees}°");
        }
    }
    // 0.75°, 37.5° and 1.5°/2⁶ are exact too.
    for degrees in ["0.75", "37.5", "3/128"] {
        let (c, s) = cos_sin(degrees);
        let radians = Exact::parse(degrees).unwrap().to_f64().to_radians();
        assert!((c.to_f64() - radians.cos()).abs() < 1e-14, "{degrees}");
        assert!((s.to_f64() - radians.sin()).abs() < 1e-14, "{degrees}");
    }
}
