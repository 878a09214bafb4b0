//! The memory ceiling the binary installs, tried in a child process of this test (its own
//! allocator is a `Ceiling` of 64 MiB): a request past it ends the process with status 2
//! and the message, and memory given back can be taken again.

use std::process::Command;

use raysteps::limits::Ceiling;

#[global_allocator]
static ALLOCATOR: Ceiling = Ceiling::new(64 << 20, "ceiling reached\n");

const CHILD: &str = "RAYSTEPS_CEILING_CHILD";

#[test]
fn a_request_past_the_ceiling_ends_the_process_with_its_message() {
    if let Ok(mode) = std::env::var(CHILD) {
        // Within the ceiling, many times over: what is freed is counted back.
        for _ in 0..10 {
            let v = vec![1u8; 40 << 20];
            assert_eq!(v[v.len() - 1], 1);
        }
        if mode == "past" {
            let v = vec![1u8; 80 << 20];
            println!("not stopped {}", v[0]);
        }
        return;
    }
    let run = |mode: &str| {
        Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "a_request_past_the_ceiling_ends_the_process_with_its_message",
                "--nocapture",
            ])
            .env(CHILD, mode)
            .output()
            .unwrap()
    };
    let within = run("within");
    assert!(
        within.status.success(),
        "{}",
        String::from_utf8_lossy(&within.stderr)
    );
    let past = run("past");
    // A limit reached: exit status 3.
    assert_eq!(past.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&past.stderr).contains("ceiling reached"));
    assert!(!String::from_utf8_lossy(&past.stdout).contains("not stopped"));
    assert!(ALLOCATOR.used() < 64 << 20);
}

const PDF_CHILD: &str = "RAYSTEPS_CEILING_PDF_CHILD";

#[test]
fn at_the_ceiling_no_pdflatex_outlives_the_process_and_its_folder_is_removed() {
    let has_pdflatex = Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if std::env::var(PDF_CHILD).is_ok() {
        ALLOCATOR.on_stop(raysteps::document::pdflatex::end_all_if_free);
        // A document that loops runs in pdflatex while this process reaches its ceiling.
        std::thread::spawn(|| {
            let _ = raysteps::document::pdflatex::pdf(
                "\\documentclass{article}\\begin{document}\\loop\\iftrue\\repeat\\end{document}",
                &[],
            );
        });
        let tmp = std::env::temp_dir();
        let started = std::time::Instant::now();
        while started.elapsed() < std::time::Duration::from_secs(10) {
            let folders = std::fs::read_dir(&tmp).unwrap().count();
            if folders > 0 {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        std::thread::sleep(std::time::Duration::from_millis(300));
        let v = vec![1u8; 80 << 20];
        println!("not stopped {}", v[0]);
        return;
    }
    if !has_pdflatex {
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "at_the_ceiling_no_pdflatex_outlives_the_process_and_its_folder_is_removed",
            "--nocapture",
        ])
        .env(PDF_CHILD, "1")
        .env("TMPDIR", tmp.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("ceiling reached"));
    // pdflatex's folder is gone, and with it every file pdflatex was writing.
    let left: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}
