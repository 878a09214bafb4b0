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
    assert_eq!(past.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&past.stderr).contains("ceiling reached"));
    assert!(!String::from_utf8_lossy(&past.stdout).contains("not stopped"));
    assert!(ALLOCATOR.used() < 64 << 20);
}
