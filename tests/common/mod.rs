//! Test helpers shared by the integration tests.

pub mod fixed;

/// Whether an external tool (pdflatex, chromium, …) runs here. In CI (`CI` set, where
/// `.ci/run` installs them) a missing tool fails the test; elsewhere it is skipped with a
/// note.
#[allow(dead_code)]
pub fn tool(name: &str) -> bool {
    let found = std::process::Command::new(name)
        .arg("--version")
        .output()
        .is_ok();
    if !found {
        assert!(
            std::env::var_os("CI").is_none(),
            "{name} is required in CI (.ci/run installs it)"
        );
        eprintln!("skipped: {name} is not installed");
    }
    found
}
