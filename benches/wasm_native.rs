//! The core timings of `experiment::timing`, natively: the baseline the
//! browser's run of the same cases (`#bench`) is held against.
//!
//! `cargo bench --no-default-features --bench wasm_native` prints a table
//! and writes `target/bench/native.json`, which `node tests/browser/bench.mjs`
//! reads to print the wasm/native ratios.

use cafvi_lab::experiment::timing::{run_all, TimingPlan};
use std::time::Instant;

fn main() {
    let origin = Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    let timings = match run_all(TimingPlan::default(), &now, &mut |name| {
        eprintln!("timing {name}")
    }) {
        Ok(timings) => timings,
        Err(e) => {
            eprintln!("wasm_native: {e}");
            std::process::exit(1);
        }
    };
    for t in &timings {
        println!(
            "{:<36} {:>14.1} ns median, {:>14.1} ns fastest batch",
            t.name, t.median_ns, t.fastest_ns
        );
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench");
    let json = serde_json::json!({ "runner": "native", "timings": timings });
    let written = std::fs::create_dir_all(&dir)
        .and_then(|()| std::fs::write(dir.join("native.json"), json.to_string()));
    match written {
        Ok(()) => println!("wrote {}", dir.join("native.json").display()),
        Err(e) => eprintln!("wasm_native: could not write target/bench/native.json: {e}"),
    }
}
