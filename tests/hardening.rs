//! A corpus of bad inputs: every one exits with status 2 and one sentence that names the
//! file (and the place, where there is one), never a panic or a backtrace, and writes no
//! output file. The files are in tests/hardening/ and tests/cli/; the ones too large to
//! keep in the repository are made here.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn raysteps(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_raysteps"))
        .args(args)
        .env("RUST_BACKTRACE", "1")
        .output()
        .unwrap()
}

fn fixture(dir: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join(dir)
        .join(name)
}

/// Solves `file` into a fresh folder and checks the refusal: status 2, one line naming the
/// file and `expected`, nothing written.
fn refused(file: &Path, expected: &str) {
    let out = tempfile::tempdir().unwrap();
    let o = raysteps(&[
        "solve",
        file.to_str().unwrap(),
        "-o",
        out.path().to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    let name = file.file_name().unwrap().to_string_lossy();
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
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
        ("no-ray.toml", "missing field `ray`"),
        ("unknown-table.toml", "unknown field `extra`"),
        ("empty.toml", "missing field `object`"),
        (
            "both-forms.toml",
            "give either `transform` or scale/rotate/translate, not both",
        ),
        ("unknown-step.toml", "unknown variant `spin`"),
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
        "ray-in-plane.toml",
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
    // 10,000 digits are read, but their squares are past the exact budget.
    let ten_k = "7".repeat(10_000);
    let p = write("ten-k.toml", format!("[object]\nshape = \"sphere\"\n[ray]\norigin = [\"{ten_k}\", 0, 0]\ndirection = [-1, \"1/{ten_k}\", 0]\n").as_bytes());
    refused(&p, "use --precision f64");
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
        raysteps(&["solve", "--no-figure", "-o", d])
            .status
            .success()
    );
    let doc = dir.path().join("situation-a.md");
    std::fs::write(&doc, "my edits").unwrap();
    let o = raysteps(&["solve", "--no-figure", "-o", d]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("already exists; use --force"));
    assert_eq!(std::fs::read_to_string(&doc).unwrap(), "my edits");
    assert!(
        raysteps(&["solve", "--no-figure", "-o", d, "--force"])
            .status
            .success()
    );
    assert_ne!(std::fs::read_to_string(&doc).unwrap(), "my edits");
    // A document and its figure: when one of them exists, neither is written.
    std::fs::write(dir.path().join("situation-a.png"), "old figure").unwrap();
    std::fs::remove_file(&doc).unwrap();
    assert_eq!(raysteps(&["solve", "-o", d]).status.code(), Some(2));
    assert!(
        !doc.exists(),
        "the document was written although its figure could not be"
    );
    // Exported templates a teacher edited are kept too.
    assert!(raysteps(&["templates", "export", d]).status.success());
    assert_eq!(raysteps(&["templates", "export", d]).status.code(), Some(2));
}
