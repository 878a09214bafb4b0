//! A corpus of bad inputs: every one exits with status 2 and one sentence that names the
//! file (and the place, where there is one), never a panic or a backtrace, and writes no
//! output file. The files are in tests/hardening/ and tests/cli/; the ones too large to
//! keep in the repository are made here.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn raysteps(args: &[&str]) -> Output {
    crate::common::raysteps_command()
        .args(args)
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap()
}

/// `raysteps` with its messages in English (`common::english`).
fn raysteps_en(args: &[&str]) -> Output {
    raysteps(&crate::common::english(args))
}

fn fixture(dir: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(dir)
        .join(name)
}

/// The exit status of a refusal that says `err`: 3 for a limit of exact arithmetic (the
/// message says a number is too large for it), 2 for any other bad input.
fn refusal_status(err: &str) -> Option<i32> {
    // A limit (exact arithmetic's, a file's size, a scene's objects, lights or nesting, a
    // model's size) is 3; any other refusal 2.
    let limit = [
        "too large for exact arithmetic",
        "larger than 1024 KiB",
        "a scene holds at most",
        "nested more than",
        "the most raysteps reads",
        "the most raysteps works",
        "place more than",
    ];
    Some(if limit.iter().any(|l| err.contains(l)) {
        3
    } else {
        2
    })
}

/// Solves `file` into a fresh folder and checks the refusal: status 2 (3 for a limit),
/// one line naming the file and `expected`, nothing written.
fn refused(file: &Path, expected: &str) {
    let out = tempfile::tempdir().unwrap();
    let o = raysteps_en(&[
        "solve",
        file.to_str().unwrap(),
        "-o",
        out.path().to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    let name = file.file_name().unwrap().to_string_lossy();
    assert_eq!(o.status.code(), refusal_status(&err), "{name}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{name}: more than one line: {err}"
    );
    assert!(
        err.starts_with("raysteps: ") && err.contains(&*name),
        "{name}: {err}"
    );
    assert!(
        err.contains(expected),
        "{name}: expected {expected:?} in {err}"
    );
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{name}: {err}"
    );
    let written: Vec<_> = std::fs::read_dir(out.path()).unwrap().collect();
    assert!(written.is_empty(), "{name}: wrote {written:?}");
}

#[test]
fn wrong_types_empty_arrays_and_unknown_names() {
    let cases = [
        ("string-scale.toml", "string-scale.toml:3:"),
        (
            "bool-origin.toml",
            "bool-origin.toml:4:10: invalid type: boolean",
        ),
        (
            "empty-array.toml",
            "empty-array.toml:4:10: the ray's origin needs 3 numbers [x, y, z], found 0",
        ),
        (
            "inf.toml",
            "inf.toml:4:17: the ray's origin must be a finite number, not inf",
        ),
        ("word-angle.toml", "word-angle.toml:3:"),
        (
            "number-shape.toml",
            "number-shape.toml:2:9: invalid type: integer",
        ),
        (
            "no-ray.toml",
            "missing [ray]; give a [ray] with origin and direction, or a [camera]",
        ),
        ("unknown-table.toml", "unknown key `extra`"),
        (
            "empty.toml",
            "missing [object]; give an [object] with its shape, or [[objects]] for a scene",
        ),
        (
            "both-forms.toml",
            "give either `transform` or scale/rotate/translate, not both",
        ),
        ("unknown-step.toml", "unknown value `spin`"),
        (
            "unknown-lang.toml",
            "unknown language \"de\"; use \"fr\" or \"en\"",
        ),
    ];
    for (file, expected) in cases {
        refused(&fixture("hardening", file), expected);
    }
}

#[test]
fn the_cli_corpus_writes_nothing_either() {
    for file in [
        "unknown-key.toml",
        "zero-scale.toml",
        "zero-direction.toml",
        "bad-expression.toml",
        "singular-shear.toml",
        "truncated.toml",
        "nan.toml",
    ] {
        refused(&fixture("cli", file), "");
    }
}

#[test]
fn huge_numbers_deep_nesting_huge_files_and_bad_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, bytes: &[u8]| {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    // A 20,000-digit integer, past the 10,000-digit limit.
    let long = "7".repeat(20_000);
    let p = write("digits.toml", format!("[object]\nshape = \"sphere\"\ntranslate = [\"{long}\", 0, 0]\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n").as_bytes());
    refused(&p, "digits.toml:3:");
    // 10,000 digits are read, but their squares are past the exact budget, and the number
    // past f64's range: f64 is not advised.
    let ten_k = "7".repeat(10_000);
    let p = write("ten-k.toml", format!("[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{ten_k}\", 0, 0]\ndirection = [-1, \"1/{ten_k}\", 0]\n").as_bytes());
    refused(
        &p,
        "is beyond the range of f64; write the problem with smaller numbers",
    );
    // 500 nested parentheses.
    let nested = format!("{}1{}", "(".repeat(500), ")".repeat(500));
    let p = write("nested.toml", format!("[object]\nshape = \"sphere\"\nscale = \"{nested}\"\n[ray]\norigin = [0, 0, 5]\ndirection = [0, 0, -1]\n").as_bytes());
    refused(&p, "nested deeper than 64 levels");
    // A 100 MB file.
    let mut big = b"# padding\n".to_vec();
    big.resize(100 << 20, b' ');
    let p = write("huge.toml", &big);
    refused(&p, "larger than 1024 KiB");
    // Bytes that are not UTF-8.
    let p = write(
        "latin1.toml",
        b"title = \"\xe9t\xe9\"\n[object]\nshape = \"sphere\"\n",
    );
    refused(&p, "is not UTF-8");
}

#[test]
fn existing_files_are_kept_without_force() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    assert!(
        raysteps_en(&["solve", "--no-figure", "-o", d])
            .status
            .success()
    );
    let doc = dir.path().join("situation-a.md");
    std::fs::write(&doc, "my edits").unwrap();
    let o = raysteps_en(&["solve", "--no-figure", "-o", d]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("already exists; use --force"));
    assert_eq!(std::fs::read_to_string(&doc).unwrap(), "my edits");
    assert!(
        raysteps_en(&["solve", "--no-figure", "-o", d, "--force"])
            .status
            .success()
    );
    assert_ne!(std::fs::read_to_string(&doc).unwrap(), "my edits");
    // A document and its figure: when one of them exists, neither is written.
    std::fs::write(dir.path().join("situation-a.png"), "old figure").unwrap();
    std::fs::remove_file(&doc).unwrap();
    assert_eq!(raysteps_en(&["solve", "-o", d]).status.code(), Some(2));
    assert!(
        !doc.exists(),
        "the document was written although its figure could not be"
    );
    // Exported templates a teacher edited are kept too.
    assert!(raysteps_en(&["templates", "export", d]).status.success());
    assert_eq!(
        raysteps_en(&["templates", "export", d]).status.code(),
        Some(2)
    );
}

/// Runs raysteps with `stdin` and returns its output and how long it took.
fn timed(args: &[&str]) -> (Output, std::time::Duration) {
    let start = std::time::Instant::now();
    let o = raysteps_en(args);
    (o, start.elapsed())
}

fn one_line_error(o: &Output, expected: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), refusal_status(&err), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains(expected), "expected {expected:?} in {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn devices_and_fifos_are_read_with_the_same_cap_and_a_deadline() {
    let (o, took) = timed(&["solve", "/dev/zero"]);
    one_line_error(&o, "/dev/zero: the problem file is larger than 1024 KiB");
    assert!(took.as_secs() < 5, "{took:?}");
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(made.success());
    let (o, took) = timed(&["solve", fifo.to_str().unwrap()]);
    one_line_error(&o, "gave no end of file within 3 s; give a regular file");
    assert!(took.as_secs() < 8, "{took:?}");
}

/// A problem whose ray origin holds `n` square roots of primes, split over two coordinates.
fn many_roots(n: usize) -> String {
    let primes: Vec<u64> = (2u64..)
        .filter(|k| (2..*k).take_while(|d| d * d <= *k).all(|d| k % d != 0))
        .take(n)
        .collect();
    let sum = |ps: &[u64]| {
        ps.iter()
            .map(|p| format!("sqrt({p})"))
            .collect::<Vec<_>>()
            .join("+")
    };
    format!(
        "[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{}\", \"{}\", 0]\ndirection = [-1, -1, 0]\n",
        sum(&primes[..n / 2]),
        sum(&primes[n / 2..])
    )
}

#[test]
fn a_field_past_sixteen_roots_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    for n in [20, 30] {
        let file = dir.path().join(format!("roots-{n}.toml"));
        std::fs::write(&file, many_roots(n)).unwrap();
        let (o, took) = timed(&["solve", file.to_str().unwrap(), "--precision", "exact"]);
        one_line_error(
            &o,
            "more than 16 square roots is too large for exact arithmetic; use --precision f64",
        );
        assert!(took.as_secs() < 3, "{n} roots took {took:?}");
        // The advice holds: in f64 the same file is solved.
        let o = raysteps_en(&["solve", file.to_str().unwrap(), "--precision", "f64"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        // And `auto`, the default, falls back to f64 itself, with a note (#29).
        let o = raysteps_en(&["solve", file.to_str().unwrap(), "--lang", "en"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let t = raysteps::document::strings(raysteps::problem::Lang::En, None).unwrap();
        let text = String::from_utf8_lossy(&o.stdout);
        // The note, with what ran out in place of WHAT.
        let note = &t["precision_note_limits"];
        let (before, after) = note.split_once("WHAT").unwrap();
        assert!(text.contains(before) && text.contains(after), "{text}");
    }
    // One number with 20 roots cannot be read exactly at all: exact says where it is, and
    // auto reads it in floating point (#39 item 4).
    let sum: Vec<String> = [
        2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71,
    ]
    .iter()
    .map(|p| format!("sqrt({p})"))
    .collect();
    let file = dir.path().join("one.toml");
    std::fs::write(
        &file,
        format!("[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{}\", 0, 0]\ndirection = [-1, 0, 0]\n", sum.join("+")),
    )
    .unwrap();
    let (o, took) = timed(&["solve", file.to_str().unwrap(), "--precision", "exact"]);
    one_line_error(
        &o,
        "one.toml:4:12: the ray's origin: a field of more than 16 square roots",
    );
    assert!(took.as_secs() < 3, "{took:?}");
    let o = raysteps_en(&["solve", file.to_str().unwrap(), "--lang", "en"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("the ray's origin: a field of more than 16 square roots"));
    // What the f64 values are worth: the interval twin's enclosure of t, its ends rounded
    // outwards. The ray from x = Σ√p along −x enters the unit sphere at x = 1:
    // t = Σ√p − 1 = 103.46301273730002396… (the twenty roots summed to 40 digits by
    // Python's decimal module).
    let bound = text
        .split("t_{\\text{int}} \\in \\left[")
        .nth(1)
        .and_then(|rest| rest.split("\\right]").next())
        .unwrap_or_else(|| panic!("no bound in {text}"));
    let (lo, hi) = bound.split_once(",\\; ").unwrap();
    let (lo, hi): (f64, f64) = (lo.parse().unwrap(), hi.parse().unwrap());
    let t = 103.463_012_737_300_02_f64;
    assert!(lo <= t && t <= hi && hi - lo < 1e-9, "[{lo}, {hi}]");
}

#[test]
fn control_characters_are_shown_escaped_never_sent() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("ctl.toml");
    std::fs::write(
        &file,
        "title = \"T\\u001b]0;pwned\\u0007 \\u0000x\"\nstatement = \"a\\u001b[31mb\"\n[object]\nshape = \"sph\\u001b[2Jere\"\n\
         [ray]\norigin = [3, 4, 0]\ndirection = [-2, -1, 0]\n",
    )
    .unwrap();
    let o = raysteps_en(&["solve", file.to_str().unwrap()]);
    one_line_error(&o, "unknown shape \"sph\\u{1b}[2Jere\"");
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace("sph\\u001b[2Jere", "sphere");
    std::fs::write(&file, text).unwrap();
    for format in ["md", "html", "tex", "json"] {
        let o = raysteps_en(&["solve", file.to_str().unwrap(), "--format", format]);
        assert!(o.status.success(), "{format}");
        let out = &o.stdout;
        for byte in [0x1bu8, 0x07, 0x00] {
            assert!(!out.contains(&byte), "{format}: raw control byte {byte:#x}");
        }
    }
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let script = format!(
        "{} accuracy --format json | head -c 10",
        env!("CARGO_BIN_EXE_raysteps")
    );
    let o = Command::new("bash")
        .args([
            "-c",
            &format!("{script}; echo \"status=${{PIPESTATUS[0]}}\""),
        ])
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("status=0") || out.contains("status=141"),
        "{out}"
    );
    assert!(!String::from_utf8_lossy(&o.stderr).contains("panicked"));
}

#[test]
fn bad_option_values_and_empty_answers_are_refused() {
    for value in ["nan", "inf", "0", "-1e-3", "2"] {
        let o = raysteps(&[
            "variants",
            "x.toml",
            "-o",
            "q",
            &format!("--tolerance={value}"),
        ]);
        assert_eq!(o.status.code(), Some(2), "--tolerance {value}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("is not a relative tolerance"));
    }
    let o = raysteps(&["accuracy", "--plot", "p.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--suite"));
    let dir = tempfile::tempdir().unwrap();
    let answers = dir.path().join("answers.toml");
    std::fs::write(&answers, "# nothing yet\n").unwrap();
    let problem = fixture("cli", "sphere.toml");
    let o = raysteps(&[
        "check",
        problem.to_str().unwrap(),
        answers.to_str().unwrap(),
        "--lang",
        "en",
    ]);
    one_line_error(&o, "the answers file gives no step");
    // In the problem's language (French by default), the same sentence in French.
    let o = raysteps(&[
        "check",
        problem.to_str().unwrap(),
        answers.to_str().unwrap(),
    ]);
    one_line_error(&o, "le fichier de réponses ne donne aucune étape");
}

#[test]
fn an_integer_past_i64_and_an_irrational_angle_are_numbers_like_any() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("big.toml");
    std::fs::write(
        &file,
        "[object]\nshape = \"sphere\"\nscale = 100000000000000000000\n[ray]\norigin = [300000000000000000000, 1, 0]\ndirection = [-1, 0, 0]\n",
    )
    .unwrap();
    let o = raysteps(&["solve", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // An angle of √2 degrees has no exact cosine: auto mode works in f64 and says so.
    let file = dir.path().join("angle.toml");
    std::fs::write(
        &file,
        "[object]\nshape = \"sphere\"\nrotate = [0, 0, \"sqrt(2)\"]\n[ray]\norigin = [3, 4, 0]\ndirection = [-2, -1, 0]\n",
    )
    .unwrap();
    let o = raysteps(&["solve", file.to_str().unwrap(), "--format", "json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("\"precision\": \"f64\""));
}
