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
    for degrees in ["37", "22.4", "1", "0.75", "sqrt(2)"] {
        let err = Exact::cos_sin_deg(&Exact::parse(degrees).unwrap()).unwrap_err();
        assert!(
            err.to_string().contains("no exact cosine"),
            "{degrees}: {err}"
        );
    }
}
