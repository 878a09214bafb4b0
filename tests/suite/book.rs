//! The documentation (#41 item 6): README short, with the two commands first; the book's
//! summary names chapters that exist; every relative link of README and of the book leads
//! to a file that exists, and to a heading that exists when it names one; and README's
//! student example, run as printed, is right at every step.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The relative links of a Markdown text: (target, anchor).
fn links(text: &str) -> Vec<(String, Option<String>)> {
    use pulldown_cmark::{Event, Parser, Tag};
    Parser::new(text)
        .filter_map(|e| match e {
            Event::Start(Tag::Link { dest_url, .. } | Tag::Image { dest_url, .. }) => {
                Some(dest_url.to_string())
            }
            _ => None,
        })
        .filter(|url| !url.contains("://") && !url.starts_with("mailto:"))
        .map(|url| match url.split_once('#') {
            Some((file, anchor)) => (file.to_owned(), Some(anchor.to_owned())),
            None => (url, None),
        })
        .collect()
}

/// The anchors of a Markdown file's headings, as GitHub and mdBook make them.
fn anchors(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.starts_with('#'))
        .map(|l| {
            l.trim_start_matches('#')
                .trim()
                .to_lowercase()
                .chars()
                .filter_map(|c| match c {
                    ' ' => Some('-'),
                    c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
                    _ => None,
                })
                .collect()
        })
        .collect()
}

fn check_links(file: &Path) -> usize {
    let text = std::fs::read_to_string(file).unwrap();
    let dir = file.parent().unwrap();
    let mut n = 0;
    for (target, anchor) in links(&text) {
        let path = if target.is_empty() {
            file.to_path_buf()
        } else {
            dir.join(&target)
        };
        assert!(
            path.exists(),
            "{}: a link to {target}, which does not exist",
            file.display()
        );
        if let Some(anchor) = anchor
            && path.extension().is_some_and(|e| e == "md")
        {
            let there = anchors(&std::fs::read_to_string(&path).unwrap());
            assert!(
                there.contains(&anchor),
                "{}: #{anchor} is no heading of {target}",
                file.display()
            );
        }
        n += 1;
    }
    n
}

#[test]
fn readme_is_short_and_starts_with_the_two_commands() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    assert!(
        readme.lines().count() <= 250,
        "{} lines",
        readme.lines().count()
    );
    let block: Vec<&str> = readme
        .split("```sh\n")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap()
        .lines()
        .collect();
    assert!(
        block[0].starts_with("cargo run --release -- solve "),
        "{block:?}"
    );
    assert!(
        block[1].starts_with("cargo nextest run && cargo test --doc"),
        "{block:?}"
    );
}

#[test]
fn every_chapter_of_the_summary_exists_and_every_link_leads_somewhere() {
    let docs = root().join("docs");
    let summary = std::fs::read_to_string(docs.join("SUMMARY.md")).unwrap();
    let chapters = links(&summary);
    assert!(chapters.len() >= 12, "{chapters:?}");
    for (chapter, _) in &chapters {
        assert!(docs.join(chapter).exists(), "SUMMARY.md names {chapter}");
    }
    // Every Markdown file of docs/ is in the book.
    for entry in std::fs::read_dir(&docs).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if name.ends_with(".md") && name != "SUMMARY.md" {
            assert!(
                chapters.iter().any(|(c, _)| *c == name),
                "docs/{name} is in no chapter of SUMMARY.md"
            );
        }
    }
    let mut n = check_links(&root().join("README.md"));
    for (chapter, _) in &chapters {
        n += check_links(&docs.join(chapter));
    }
    assert!(n > 40, "{n} links checked");
}

#[test]
fn readmes_student_example_is_right_as_printed() {
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let answers = readme
        .split("```toml\n# eleve.toml\n")
        .nth(1)
        .unwrap()
        .split("```")
        .next()
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("eleve.toml");
    std::fs::write(&file, answers).unwrap();
    let situation_a = root().join("examples/situation-a.toml");
    let o = crate::common::raysteps_command()
        .args([
            "check",
            situation_a.to_str().unwrap(),
            file.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let said = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{said}");
    assert_eq!(said.matches(": juste").count(), 4, "{said}");
}
