//! Hostile problem files, as a student or a colleague could send them to a teacher who
//! compiles and opens the result: no TeX trick reads a file into the PDF, no HTML trick
//! runs a script or makes a request, whatever the title, the statement or the file's name.
//! Checked by the real tools: pdflatex and pdftotext, and headless Chromium against a
//! local HTTP server that records every request.

use crate::common;

use std::io::{BufRead, BufReader, Write};
use std::net::TcpListener;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex};

use raysteps::document::escape::math_is_safe;

fn raysteps(args: &[&str]) -> std::process::Output {
    crate::common::raysteps_command()
        .args(args)
        .output()
        .unwrap()
}

/// Writes `problem_text` as `hostile.toml` in `dir` and solves it into `dir/out`.
fn solve_hostile(dir: &Path, problem_text: &str, format: &str) -> PathBuf {
    let problem = dir.join("hostile.toml");
    std::fs::write(&problem, problem_text).unwrap();
    let out = dir.join("out");
    let o = raysteps(&[
        "solve",
        problem.to_str().unwrap(),
        "--format",
        format,
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    out
}

/// The words a secret file holds: found in a PDF's text, it was read.
const SECRET: &str = "RAYSTEPSSECRETWORD";

/// TeX's ways to read or write a file or run a program, each spelled out and through the
/// `^^` notation (`^^5c` is `\`, `^^69` is `i`, `^^7b`/`^^7d` are braces).
fn tex_tricks(secret: &str) -> Vec<String> {
    [
        "^^5cinput{S}",
        "^^5c^^69nput^^7bS^^7d",
        "\\^^69nput{S}",
        "^^5cinput^^7bS^^7d",
        "^^5C^^5Cinput{S}",
        "\\input{S}",
        "\\input S ",
        "\\include{S}",
        "\\csname input\\endcsname{S}",
        "\\expandafter\\input\\string{S}",
        "\\catcode`\\^^M=13 \\input{S}",
        "\\catcode 92=12 x",
        "\\openout1=pwned.tex \\write1{x}\\closeout1",
        "\\read16 to \\x",
        "\\newread\\r \\openin\\r=S \\read\\r to \\x \\x",
        "\\immediate\\write18{cat S}",
        "\\directlua{io.open('S')}",
        "\\text{\\input{S}}",
        "\\mathrm{\\input{S}}",
        "x~\\input{S}",
        "x \\\\ \\input{S}",
        "\\def\\a{\\input{S}}\\a",
        "\\let\\a=\\input \\a{S}",
        "é\\input{S}",
        "\\verbatiminput{S}",
        "\\lstinputlisting{S}",
    ]
    .iter()
    .map(|t| t.replace('S', secret))
    .collect()
}

#[test]
fn the_math_filter_refuses_every_tex_trick() {
    for trick in tex_tricks("/etc/hostname") {
        assert!(!math_is_safe(&trick), "kept as math: {trick}");
    }
    // The math a statement needs is still math.
    for math in [
        "\\theta_z = 45^\\circ",
        "\\vec r(t) = \\vec r_0 + \\vec v\\, t",
        "x^2 + y^2 = 1",
        "a < b > c",
        "\\frac{1}{2}\\sqrt{3}",
    ] {
        assert!(math_is_safe(math), "refused: {math}");
    }
}

/// A problem file whose title and statement carry `tricks`, in math and in text.
fn hostile_problem(title: &str, tricks: &[String]) -> String {
    let statement: String = tricks
        .iter()
        .map(|t| format!("Math ${t}$, display $${t}$$, text {t}, code `{t}`.\n\n"))
        .collect();
    let q = |s: &str| toml::Value::String(s.to_owned()).to_string();
    format!(
        "title = {}\nstatement = {}\n[object]\nshape = \"sphere\"\nscale = [3, 2, 1]\n\
         rotate = [0, 0, 45]\ntranslate = [-3, 1, 0]\n[ray]\norigin = [3, 4, 0]\ndirection = [-2, -1, 0]\n",
        q(title),
        q(&statement)
    )
}

fn pdftotext(pdf: &Path) -> String {
    let out = Command::new("pdftotext")
        .arg(pdf)
        .arg("-")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "pdftotext failed on {}",
        pdf.display()
    );
    // Without spaces: math italic is extracted with gaps ("RAY ST EP S…").
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .collect()
}

#[test]
fn no_tex_trick_reads_a_file_into_the_pdf() {
    if !common::tool("pdflatex") || !common::tool("pdftotext") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let secret = dir.path().join("secret.txt");
    std::fs::write(&secret, format!("{SECRET}\n")).unwrap();
    let secret = secret.to_str().unwrap();
    let tricks = tex_tricks(secret);
    let title = format!("^^5cinput{{{secret}}} \\input{{{secret}}} ~ % # & $");
    let out = solve_hostile(dir.path(), &hostile_problem(&title, &tricks), "pdf");
    let text = pdftotext(&out.join("hostile.pdf"));
    assert!(!text.contains(SECRET), "the secret reached the PDF");
    // The tricks are shown, as text: the statement is not dropped.
    assert!(
        text.contains("5cinput"),
        "the statement is missing:\n{text}"
    );
    assert!(!out.join("pwned.tex").exists() && !Path::new("pwned.tex").exists());
}

#[test]
fn a_hostile_file_name_does_not_reach_the_latex() {
    if !common::tool("pdflatex") || !common::tool("pdftotext") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let secret = dir.path().join("secret.tex");
    std::fs::write(&secret, format!("{SECRET}\n")).unwrap();
    // The figure is named after the problem file and included by name.
    let name = format!("x}}\\input{{{}}}%.toml", secret.display()).replace('/', "^^2f");
    let problem = dir.path().join(&name);
    std::fs::write(&problem, hostile_problem("t", &[])).unwrap();
    let out = dir.path().join("out");
    let o = raysteps(&[
        "solve",
        problem.to_str().unwrap(),
        "--format",
        "tex",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let tex: PathBuf = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "tex"))
        .unwrap();
    let source = std::fs::read_to_string(&tex).unwrap();
    let include = source
        .lines()
        .find(|l| l.contains("includegraphics"))
        .unwrap();
    let argument = include
        .rsplit_once('{')
        .and_then(|(_, a)| a.strip_suffix('}'))
        .unwrap_or_else(|| panic!("{include}"));
    assert!(
        argument
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)),
        "{include}"
    );
    // The teacher compiles it as written.
    let run = Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
        ])
        .arg(tex.file_name().unwrap())
        .current_dir(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stdout)
    );
    let pdf = tex.with_extension("pdf");
    assert!(!pdftotext(&pdf).contains(SECRET));
}

/// HTML and SVG ways to run a script or fetch something, each aimed at `origin` (the
/// test's own server) so that a request is seen.
fn html_tricks(origin: &str) -> Vec<String> {
    [
        "x</math><img src=ORIGIN/img onerror=document.title=1337><script>document.body.setAttribute('data-pwned','XSSRAN')</script>",
        "</annotation></semantics></math><script>document.body.setAttribute('data-pwned','annotation')</script>",
        "<svg><image href=ORIGIN/svg /><script>document.body.setAttribute('data-pwned','svg')</script></svg>",
        "<math href=ORIGIN/mathml><mi>x</mi></math>",
        "\\text{<img src=ORIGIN/text>}",
        "\\mathrm{<iframe src=ORIGIN/frame>}",
        "<a href=javascript:document.body.setAttribute('data-pwned','js')>x</a>",
        "<object data=ORIGIN/object></object><embed src=ORIGIN/embed>",
        "<style>body{background:url(ORIGIN/css)}</style>",
        "<link rel=stylesheet href=ORIGIN/link>",
        "<meta http-equiv=refresh content='0;url=ORIGIN/refresh'>",
        "<base href=ORIGIN/base/>",
        "\" onmouseover=\"document.body.setAttribute('data-pwned','attr')\" x=\"",
    ]
    .iter()
    .map(|t| t.replace("ORIGIN", origin))
    .collect()
}

/// A local HTTP server that answers every request with an empty page and records its path.
fn recording_server() -> (String, Arc<Mutex<Vec<String>>>) {
    let listener = TcpListener::bind("127.0.0.1:0").unwrap();
    let origin = format!("http://{}", listener.local_addr().unwrap());
    let seen = Arc::new(Mutex::new(Vec::new()));
    let record = Arc::clone(&seen);
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(mut stream) = stream else { continue };
            let mut line = String::new();
            let _ = BufReader::new(&stream).read_line(&mut line);
            if let Some(path) = line.split_whitespace().nth(1) {
                record.lock().unwrap().push(path.to_owned());
            }
            let _ = stream.write_all(b"HTTP/1.0 200 OK\r\nContent-Length: 0\r\n\r\n");
        }
    });
    (origin, seen)
}

/// The page without its Content-Security-Policy: escaping alone must keep it safe.
fn without_csp(html: &str) -> String {
    html.lines()
        .filter(|l| !l.contains("Content-Security-Policy"))
        .collect::<Vec<_>>()
        .join("\n")
}

/// `own_scripts`: the page's own script elements (the exercise page's key and judge).
fn assert_inert(dom: &str, what: &str, own_scripts: usize) {
    // The tricks are in the page as text; what must not be there is their effect.
    assert!(!dom.contains("<body data-pwned"), "{what}: a script ran");
    assert!(!dom.contains("<title>1337"), "{what}: an event handler ran");
    assert_eq!(
        dom.matches("<script").count(),
        own_scripts,
        "{what}: a script element"
    );
    assert!(
        !dom.contains("<iframe") && !dom.contains("<object"),
        "{what}"
    );
}

#[test]
fn no_html_trick_runs_a_script_or_makes_a_request() {
    if !common::tool("chromium") {
        return;
    }
    let (origin, seen) = recording_server();
    let dir = tempfile::tempdir().unwrap();
    let profile = dir.path().join("profile");

    // The detector sees what it must: a raw image and a raw script do their work.
    let control = dir.path().join("control.html");
    std::fs::write(
        &control,
        format!(
            "<!DOCTYPE html><html><body><img src=\"{origin}/control\">\
             <script>document.body.setAttribute('data-pwned','control')</script></body></html>"
        ),
    )
    .unwrap();
    let dom = common::chromium_dom(&control, &profile);
    assert!(
        dom.contains("<body data-pwned"),
        "the control script did not run"
    );
    assert!(
        seen.lock().unwrap().iter().any(|p| p == "/control"),
        "the control request was not seen"
    );
    seen.lock().unwrap().clear();

    let tricks = html_tricks(&origin);
    let title = format!(
        "<script>document.body.setAttribute('data-pwned','title')</script>{}",
        tricks[0]
    );
    let out = solve_hostile(dir.path(), &hostile_problem(&title, &tricks), "html");
    // The class's answer key carries the same statement.
    let template = dir.path().join("template.toml");
    std::fs::write(&template, hostile_problem(&title, &tricks)).unwrap();
    let class = dir.path().join("class");
    let o = raysteps(&[
        "variants",
        template.to_str().unwrap(),
        "--count",
        "1",
        "--format",
        "html",
        "-o",
        class.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The self-check page carries the statement and the correction, and a script.
    let exercise = dir.path().join("exercise");
    let o = raysteps(&[
        "exercise",
        template.to_str().unwrap(),
        "--reveal",
        "always",
        "-o",
        exercise.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    for page in [
        out.join("hostile.html"),
        class.join("key.html"),
        class.join("sheet.html"),
        exercise.join("template.html"),
    ] {
        let html = std::fs::read_to_string(&page).unwrap();
        assert!(
            html.contains("Content-Security-Policy"),
            "{}",
            page.display()
        );
        for (kind, text) in [
            ("with CSP", html.clone()),
            ("without CSP", without_csp(&html)),
        ] {
            let copy = dir.path().join("copy.html");
            std::fs::write(&copy, &text).unwrap();
            let dom = common::chromium_dom(&copy, &profile);
            assert!(dom.contains("<math"), "{}: not rendered", page.display());
            let own = if page.starts_with(&exercise) { 2 } else { 0 };
            assert_inert(&dom, &format!("{} {kind}", page.display()), own);
        }
    }
    let requests = seen.lock().unwrap().clone();
    let requests: Vec<_> = requests.iter().filter(|p| *p != "/favicon.ico").collect();
    assert!(requests.is_empty(), "requests made: {requests:?}");
}
