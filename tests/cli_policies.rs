//! The `cafvi` command line contract (SPEC section 7) for the policy
//! experiments: shapes of the output, and exit status 2 with one line on
//! bad input.

use std::path::PathBuf;
use std::process::{Command, Output};

fn cafvi(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cafvi"))
        .args(args)
        .output()
        .expect("cafvi runs")
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cafvi-test-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn quadratic(json: &str) -> Output {
    let dir = temp_dir("quadratic");
    let path = dir.join(format!("in-{}.json", json.len()));
    std::fs::write(&path, json).unwrap();
    cafvi(&["quadratic", "--input", path.to_str().unwrap()])
}

/// Exit status 2 and a single line on stderr.
fn assert_refused(out: &Output) {
    assert_eq!(
        out.status.code(),
        Some(2),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(stderr.trim().lines().count(), 1, "one line, got: {stderr}");
    assert!(out.stdout.is_empty());
}

#[test]
fn quadratic_reports_every_policy_and_the_optimum() {
    let out = quadratic(
        r#"{"problems":[{"hessian":[[-2,0.5],[0.5,-1]],"gradient":[1,-1.5],"constant":0,"lower":[-3,-3],"upper":[3,3]}]}"#,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = &v["results"][0];
    assert_eq!(r["concave"], true);
    let u = r["optimum"]["u"].as_array().unwrap();
    assert_eq!(u.len(), 2);
    for key in ["manhattan", "convex_sum", "axial_sum", "hoot", "discrete"] {
        let ratio = r["policies"][key]["gain_ratio"].as_f64().unwrap();
        assert!(ratio > 0.0 && ratio <= 1.0 + 1e-9, "{key}: {ratio}");
    }
}

#[test]
fn a_q_that_is_not_concave_has_no_optimum_but_policies_still_pick() {
    let out = quadratic(
        r#"{"problems":[{"hessian":[[2,0],[0,-1]],"gradient":[1,1],"constant":0,"lower":[-1,-1],"upper":[1,1]}]}"#,
    );
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let r = &v["results"][0];
    assert_eq!(r["concave"], false);
    assert!(r["optimum"].is_null());
    assert!(r["policies"]["manhattan"]["u"].is_array());
    assert!(r["policies"]["manhattan"]["gain_ratio"].is_null());
}

#[test]
fn bad_quadratic_input_is_refused_with_one_line() {
    for bad in [
        "not json",
        r#"{"problems":[{"hessian":[[NaN]],"gradient":[1],"lower":[-1],"upper":[1]}]}"#,
        r#"{"problems":[{"hessian":[[-1]],"gradient":[1],"lower":[1],"upper":[-1]}]}"#,
        r#"{"problems":[{"hessian":[[-1,0]],"gradient":[1],"lower":[-1],"upper":[1]}]}"#,
        r#"{"problems":[{"hessian":[],"gradient":[],"lower":[],"upper":[]}]}"#,
        r#"{"problems":[{"hessian":[[-1]],"gradient":[1e999],"lower":[-1],"upper":[1]}]}"#,
        r#"{"problems":[{"hessian":[[-1]],"gradient":[1],"lower":[-1,-1],"upper":[1,1]}]}"#,
        r#"{"problems":[{"hessian":[[-1]],"gradient":[1],"lower":[-1],"upper":[1],"extra":1}]}"#,
    ] {
        assert_refused(&quadratic(bad));
    }
    assert_refused(&cafvi(&["quadratic", "--input", "/nonexistent/file.json"]));
}

#[test]
fn bad_arguments_are_refused_with_one_line() {
    assert_refused(&cafvi(&["no-such-command"]));
    assert_refused(&cafvi(&["table2", "--c-steps", "1"]));
    assert_refused(&cafvi(&["table2", "--a", "nan"]));
    assert_refused(&cafvi(&["table2", "--bound", "-1"]));
    assert_refused(&cafvi(&["fig4", "--max-dim", "0"]));
    assert_refused(&cafvi(&["fig4", "--max-dim", "lots"]));
}

#[test]
fn table2_json_has_the_contract_shape() {
    let out = cafvi(&["table2", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    let names: Vec<&str> = rows.iter().map(|r| r["policy"].as_str().unwrap()).collect();
    assert_eq!(names, ["manhattan", "axial-sum", "convex-sum"]);
    for key in ["min_dq", "max_dq", "min_du", "max_du"] {
        assert!(rows[0][key].is_f64());
    }
    assert!((rows[0]["min_dq"].as_f64().unwrap() - 5.0).abs() < 0.005);
}

#[test]
fn fig3_writes_csv_json_and_heat_maps() {
    let dir = temp_dir("fig3");
    let out = cafvi(&[
        "fig3",
        "--out",
        dir.to_str().unwrap(),
        "--c-steps",
        "21",
        "--alpha-steps",
        "19",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("fig3.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("alpha_rad,c,eccentricity,manhattan,axial_sum,convex_sum")
    );
    assert_eq!(lines.count(), 21 * 19);
    // Hyperbolic cells (c > 0 here, since a < 0) are empty.
    assert!(csv.lines().any(|l| l.ends_with(",,,,")));
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("fig3.json")).unwrap()).unwrap();
    assert_eq!(meta["params"]["a"], -5.0);
    for png in [
        "eccentricity.png",
        "manhattan.png",
        "axial_sum.png",
        "convex_sum.png",
    ] {
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{png}");
    }
}

#[test]
fn fig4_measures_axial_policies_up_to_the_largest_dimension() {
    let out = cafvi(&["fig4", "--max-dim", "8", "--max-samples", "2000", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["rows"].as_array().unwrap();
    let dims = |p: &str| -> Vec<u64> {
        rows.iter()
            .filter(|r| r["policy"] == p)
            .map(|r| r["d_u"].as_u64().unwrap())
            .collect()
    };
    assert_eq!(dims("convex-sum"), [1, 2, 4, 8]);
    assert_eq!(dims("discrete"), [1, 2], "13^3 > 2000 samples");
    for r in rows {
        assert!(r["decision_time_s"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn a_closed_stdout_ends_cafvi_quietly_without_a_panic() {
    // `cafvi table2 | head -1`: the reader goes away before cafvi writes.
    let mut child = Command::new(env!("CARGO_BIN_EXE_cafvi"))
        .args(["table2"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("cafvi runs");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("cafvi ends");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(out.status.code(), Some(0), "{stderr}");
}
