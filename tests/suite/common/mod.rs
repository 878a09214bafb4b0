//! Test helpers shared by the integration tests.

pub mod fixed;
pub mod lit;
pub mod threads;

/// Whether an external tool (pdflatex, chromium, …) runs here. In CI (`CI` set, where
/// `.ci/run` installs them) a missing tool fails the test; elsewhere it is skipped with a
/// note.
#[allow(dead_code)]
/// The binary, its messages in English whatever the machine's locale (the tests read
/// them; `messages.rs`'s tests run it in French on purpose).
pub fn raysteps_command() -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_raysteps"));
    command.env("LC_ALL", "C.UTF-8");
    command
}

/// A scene's answers checked, as `raysteps check` checks what a file holds.
pub fn check_scene(
    scene: &raysteps::problem::Scene,
    answers: &str,
    file: &str,
    judging: raysteps::class::check::Judging,
    lang: raysteps::problem::Lang,
) -> Result<raysteps::class::check::Report, raysteps::problem::ProblemError> {
    let input = raysteps::problem::Input::Scene(Box::new(scene.clone()));
    raysteps::class::check::check_input(&input, answers, file, judging, lang)
}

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

/// The page at `page` as headless Chromium leaves it after loading it and running its
/// scripts for up to 3 s of virtual time (`--dump-dom`), with a profile in `profile`.
#[allow(dead_code)]
pub fn chromium_dom(page: &std::path::Path, profile: &std::path::Path) -> String {
    let out = std::process::Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--virtual-time-budget=3000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The built-in examples and every test problem (tests/cli, tests/hardening) that reads
/// as a problem, by name.
#[allow(dead_code, reason = "each test binary uses its own part of common")]
pub fn test_problems() -> Vec<(String, raysteps::problem::Input)> {
    use raysteps::problem::{EXAMPLES, Input};
    let mut out: Vec<(String, Input)> = EXAMPLES
        .iter()
        .map(|(name, text)| ((*name).to_owned(), Input::from_toml(text, name).unwrap()))
        .collect();
    for dir in ["tests/cli", "tests/hardening"] {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
        let mut files: Vec<_> = std::fs::read_dir(root)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        for path in files {
            let text = std::fs::read_to_string(&path).unwrap();
            if let Ok(p) = Input::from_toml(&text, "test.toml") {
                out.push((path.display().to_string(), p));
            }
        }
    }
    out
}

/// Whether the page driver (playwright-core under tests/page, Chromium and node) is here;
/// in CI it must be.
#[allow(dead_code)]
pub fn page_driver() -> bool {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/page/node_modules/playwright-core")
        .exists();
    if !here {
        assert!(
            std::env::var_os("CI").is_none(),
            "tests/page needs `npm ci` in CI (.ci/run runs it)"
        );
        eprintln!("skipped: run `npm ci --prefix tests/page` to drive the page");
    }
    here && tool("chromium") && tool("node")
}

/// Whether node and Cucumber's Gherkin parser (under tests/page) are here; in CI they must
/// be.
#[allow(dead_code)]
pub fn gherkin_parser() -> bool {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/page/node_modules/@cucumber/gherkin")
        .exists()
        && tool("node");
    if !here {
        assert!(
            std::env::var_os("CI").is_none(),
            "tests/page needs `npm ci` in CI (.ci/run runs it)"
        );
        eprintln!("skipped: run `npm ci --prefix tests/page` to parse the Gherkin");
    }
    here
}

/// Runs the page script `tests/page/<script>` with `request` on its standard input and
/// returns the JSON it prints.
#[allow(dead_code)]
pub fn page_script(script: &str, request: &serde_json::Value) -> serde_json::Value {
    use std::io::Write as _;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut child = std::process::Command::new("node")
        .arg(root.join("tests/page").join(script))
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::inherit())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(request.to_string().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "{script} failed");
    serde_json::from_slice(&out.stdout).unwrap()
}

/// `args` asking for English messages: a command that writes a document speaks the
/// document's language, French unless asked, so a test that reads the messages in English
/// asks for it (`--lang en` after the command, unless the arguments choose a language).
#[allow(dead_code)]
pub fn english<'a>(args: &[&'a str]) -> Vec<&'a str> {
    const DOCUMENTS: [&str; 6] = [
        "solve", "render", "compare", "check", "exercise", "variants",
    ];
    let mut out = args.to_vec();
    if args.contains(&"--lang") {
        return out;
    }
    // The command is the first argument that is no global option (-q, --time-limit N).
    let mut k = 0;
    while k < args.len() && args[k].starts_with('-') {
        k += if args[k] == "--time-limit" { 2 } else { 1 };
    }
    if k < args.len() && DOCUMENTS.contains(&args[k]) {
        out.insert(k + 1, "en");
        out.insert(k + 1, "--lang");
    }
    out
}
