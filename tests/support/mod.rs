//! What the integration tests share; each test binary uses a part of it.
#![allow(dead_code)]

#[cfg(feature = "ui-tests")]
pub mod ui;

use std::process::Command;

/// Runs the `cafvi` binary and returns (status, stdout, stderr).
pub fn cafvi(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cafvi"))
        .args(args)
        .output()
        .expect("the cafvi binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
