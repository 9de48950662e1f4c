//! A command in a detached tmux session, as a user at a terminal runs it: keys typed with
//! `send-keys`, the screen read with `capture-pane`. Used by the console and study tests.

use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// A detached tmux session running one command (removed when dropped).
pub struct Tmux {
    name: String,
}

impl Tmux {
    pub fn start(cmd: &str) -> Option<Tmux> {
        if Command::new("tmux").arg("-V").output().is_err() {
            assert!(
                std::env::var("CI").is_err(),
                "tmux is needed for the terminal tests (.ci/run installs it)"
            );
            eprintln!("terminal test skipped: tmux is not installed");
            return None;
        }
        static N: AtomicUsize = AtomicUsize::new(0);
        let name = format!(
            "ibm650-test-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::SeqCst)
        );
        let ok = Command::new("tmux")
            .args(["new-session", "-d", "-s", &name, "-x", "100", "-y", "50"])
            .arg(cmd)
            .env("TERM", "xterm")
            .status()
            .unwrap()
            .success();
        assert!(ok, "tmux new-session");
        Some(Tmux { name })
    }

    pub fn screen(&self) -> String {
        let o = Command::new("tmux")
            .args(["capture-pane", "-p", "-t", &self.name])
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        let lines: Vec<&str> = text.lines().map(str::trim_end).collect();
        let mut s = lines.join("\n");
        while s.ends_with('\n') {
            s.pop();
        }
        s
    }

    /// Wait (up to a generous bound; nothing is timed) until `done` holds for the screen.
    pub fn wait(&self, done: impl Fn(&str) -> bool) -> String {
        let until = Instant::now() + Duration::from_secs(60);
        loop {
            let s = self.screen();
            if done(&s) || Instant::now() > until {
                return s;
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    pub fn keys(&self, keys: &[&str]) {
        let ok = Command::new("tmux")
            .args(["send-keys", "-t", &self.name])
            .args(keys)
            .status()
            .unwrap()
            .success();
        assert!(ok, "tmux send-keys");
    }

    /// Clear the screen, type `cmd`, and return the screen once the console prompts again.
    pub fn command(&self, cmd: &str) -> String {
        self.keys(&["C-l"]);
        self.wait(|s| s.trim() == "650>");
        self.keys(&[cmd, "Enter"]);
        let echo = format!("650> {cmd}");
        self.wait(|s| s.contains(&echo) && s.trim_end().ends_with("650>"))
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        // the console may have quit already and the tmux server with it: output is not checked
        let _ = Command::new("tmux")
            .args(["kill-session", "-t", &self.name])
            .output();
    }
}
