//! `cafvi rendezvous`, `learn --task rendezvous` and `plan --task
//! rendezvous` (SPEC section 7): the contract's JSON and CSV columns, and
//! bad input refused with status 2 and one line.

mod support;
use support::cafvi;

#[test]
fn bad_rendezvous_input_is_refused_with_status_two_and_one_line() {
    let cases: &[&[&str]] = &[
        &["rendezvous", "--vehicles", "0"],
        &["rendezvous", "--robots", "0"],
        &["rendezvous", "--vehicles", "0", "--robots", "0"],
        &["rendezvous", "--vehicles", "100000"],
        &["rendezvous", "--vehicles", "-1"],
        &["rendezvous", "--robot-accel", "nan"],
        &["rendezvous", "--robot-accel", "0"],
        &["rendezvous", "--robot-accel", "1e9"],
        &["rendezvous", "--robots", "2", "--robot-accels", "1,2,3"],
        &["rendezvous", "--weights", "1,2,3,4,5,6"],
        &["rendezvous", "--start", "1,2,3"],
        &["rendezvous", "--preset", "b"],
        &["rendezvous", "--policies", "greedy"],
        &["rendezvous", "--spread", "inf"],
        &["plan", "--task", "rendezvous", "--theta", "-1,-1"],
        &[
            "plan",
            "--task",
            "rendezvous",
            "--vehicles",
            "2",
            "--policy",
            "discrete",
            "--theta=-1,-1,-1,-1,-1",
        ],
        &["learn", "--task", "rendezvous", "--gamma", "1"],
        &["learn", "--task", "cargo", "--robots", "3"],
    ];
    for args in cases {
        let (status, _, stderr) = cafvi(args);
        assert_eq!(status, 2, "{args:?}: stderr {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

#[test]
fn plan_writes_specs_rendezvous_columns_and_json() {
    let dir = std::env::temp_dir().join(format!("cafvi-rdv-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("rdv.csv");
    let theta = "--theta=-19.9,-0.5,-49.3,-0.65,-0.83";
    let (status, stdout, stderr) = cafvi(&[
        "plan",
        "--task",
        "rendezvous",
        theta,
        "--csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(status, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for key in [
        "task",
        "policy",
        "completed",
        "t_s",
        "planning_time_s",
        "final_p_cm",
        "final_eta_deg",
        "max_eta_deg",
    ] {
        assert!(v.get(key).is_some(), "plan JSON lacks {key}: {v}");
    }
    assert_eq!(v["task"], "rendezvous");
    assert_eq!(v["completed"], true, "{v}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "t,x,y,z,vx,vy,vz,psi,phi,psi_dot,phi_dot,xg,yg,zg,vxg,vyg,vzg,ux,uy,uz,uxg,uyg"
    );
    let last = text.lines().last().unwrap();
    assert!(last.ends_with(",,,,,"), "the last row has no input: {last}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rendezvous_json_has_specs_shape_and_skips_large_grids() {
    let (status, stdout, stderr) = cafvi(&[
        "rendezvous",
        "--vehicles",
        "2",
        "--robots",
        "1",
        "--seed",
        "0",
        "--json",
        "--n-s",
        "300",
        "--max-iterations",
        "60",
        "--policies",
        "convex-sum,discrete",
    ]);
    assert_eq!(status, 0, "{stderr}");
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(v["d_u"], 8);
    let methods = v["methods"].as_array().unwrap();
    assert_eq!(methods.len(), 2);
    for m in methods {
        for key in ["policy", "completed", "t_s", "comp_time_s", "meeting_point"] {
            assert!(m.get(key).is_some(), "{key} missing: {m}");
        }
    }
    let discrete = methods.iter().find(|m| m["policy"] == "discrete").unwrap();
    assert!(discrete["skipped"].as_str().unwrap().contains("d_u = 8"));
    assert_eq!(discrete["completed"], false);
}
