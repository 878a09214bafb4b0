//! Running pdflatex on a LaTeX document in a fresh private folder, shell escape off, and
//! reading back the PDF; the first error line of the log when it fails.

use std::path::Path;

use crate::document::ReportError;

/// The figure's name next to the LaTeX file that pdflatex compiles.
pub const FIGURE: &str = "figure.png";

/// The PDF of `tex`, with `files` (name, bytes) written beside it first.
pub fn pdf(tex: &str, files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, ReportError> {
    let dir = tempfile::Builder::new()
        .prefix("raysteps-")
        .tempdir()
        .map_err(|e| ReportError::Internal(format!("a folder for pdflatex: {e}")))?;
    let io = |e: std::io::Error| ReportError::Internal(format!("{}: {e}", dir.path().display()));
    for (name, bytes) in files {
        std::fs::write(dir.path().join(name), bytes).map_err(io)?;
    }
    std::fs::write(dir.path().join("correction.tex"), tex).map_err(io)?;
    run(dir.path())
}

fn run(dir: &Path) -> Result<Vec<u8>, ReportError> {
    let output = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "-no-shell-escape",
            "correction.tex",
        ])
        .current_dir(dir)
        .output();
    let output = match output {
        Ok(o) => o,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(ReportError::Internal(
                "pdflatex is not installed; install TeX Live (Debian/Ubuntu: apt-get install texlive-latex-base \
                 texlive-latex-recommended texlive-lang-french), or write LaTeX with --format tex"
                    .into(),
            ));
        }
        Err(e) => {
            return Err(ReportError::Internal(format!(
                "pdflatex could not run: {e}"
            )));
        }
    };
    if !output.status.success() {
        let log = String::from_utf8_lossy(&output.stdout);
        let first_error = log
            .lines()
            .find(|l| l.starts_with('!'))
            .unwrap_or("see the LaTeX log");
        return Err(ReportError::Internal(format!(
            "pdflatex failed: {first_error}"
        )));
    }
    std::fs::read(dir.join("correction.pdf"))
        .map_err(|e| ReportError::Internal(format!("pdflatex wrote no PDF: {e}")))
}
