//! Bad input is refused with a reason, in the core and in the CLI (exit
//! status 2, one line, no panic).

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams, FlightParams, StartRule};
use cafvi_lab::learn::LearnParams;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::task::cargo::CargoTask;
use cafvi_lab::task::rollout::{Rollout, RolloutParams};

fn refused(p: &CargoExperimentParams, needle: &str) {
    let err = p.validate().expect_err(needle);
    assert!(
        err.0.contains(needle),
        "'{}' does not mention '{needle}'",
        err.0
    );
}

#[test]
fn learning_parameters_are_checked() {
    let base = CargoExperimentParams::default();
    let with = |f: &dyn Fn(&mut LearnParams)| {
        let mut p = base.clone();
        f(&mut p.learn);
        p
    };
    refused(&with(&|l| l.gamma = f64::NAN), "gamma");
    refused(&with(&|l| l.gamma = 1.0), "gamma");
    refused(&with(&|l| l.gamma = -0.1), "gamma");
    refused(&with(&|l| l.n_s = 0), "n_s");
    refused(&with(&|l| l.n_s = 3), "underdetermined");
    refused(&with(&|l| l.n_s = usize::MAX), "n_s");
    refused(&with(&|l| l.max_iterations = 0), "max_iterations");
    refused(&with(&|l| l.eps_relative = f64::INFINITY), "eps_relative");
    refused(&with(&|l| l.near_goal_fraction = 2.0), "near_goal_fraction");
}

#[test]
fn model_task_and_planner_parameters_are_checked() {
    let mut p = CargoExperimentParams::default();
    p.task.model.dt_s = -0.02;
    refused(&p, "dt_s");
    let mut p = CargoExperimentParams::default();
    p.task.model.cable_length_m = 1e9;
    refused(&p, "cable_length_m");
    let mut p = CargoExperimentParams::default();
    p.task.model.input_bound_m_s2 = 0.0;
    refused(&p, "input_bound_m_s2");
    let mut p = CargoExperimentParams::default();
    p.task.reward.swing = f64::NAN;
    refused(&p, "swing");
    let mut p = CargoExperimentParams::default();
    p.task.sampling = cafvi_lab::task::cargo::SamplingBox {
        position_m: 0.0,
        velocity_m_s: 0.0,
        swing_rad: 0.0,
        swing_rate_rad_s: 0.0,
    };
    assert!(p.task().is_err(), "an empty sampling box");
    let mut p = CargoExperimentParams::default();
    p.task.sampling.swing_rad = 2.0;
    refused(&p, "pi/2");
    let mut p = CargoExperimentParams::default();
    p.rollout.max_duration_s = -1.0;
    refused(&p, "max_duration_s");
    let p = CargoExperimentParams {
        start: StartRule::Fixed([f64::NAN, 0.0, 0.0]),
        ..Default::default()
    };
    refused(&p, "start");
    assert!(FlightParams {
        actuator_lag_s: 0.0,
        ..Default::default()
    }
    .validate()
    .is_err());
    assert!(FlightParams {
        gust_m_s2: -1.0,
        ..Default::default()
    }
    .validate()
    .is_err());
}

#[test]
fn planner_refuses_a_bad_theta_or_start() {
    let p = CargoExperimentParams::default();
    let task = p.task().unwrap();
    let policy = p.policy(PolicyKind::ConvexSum);
    let start = CargoTask::state_at_rest([1.0, 1.0, 1.0]);
    let rollout = |theta: Vec<f64>, start: Vec<f64>| {
        Rollout::new(
            task.clone(),
            policy.clone(),
            theta,
            start,
            RolloutParams::default(),
            0,
        )
        .err()
    };
    assert!(rollout(vec![-1.0; 3], start.clone())
        .unwrap()
        .0
        .contains("theta"));
    assert!(rollout(vec![-1.0, f64::NAN, -1.0, -1.0], start.clone())
        .unwrap()
        .0
        .contains("non-finite"));
    assert!(rollout(vec![-1.0; 4], vec![0.0; 9])
        .unwrap()
        .0
        .contains("start"));
    assert!(rollout(vec![-1.0; 4], start).is_none());
    assert!(cargo::learn(
        &CargoExperimentParams {
            learn: LearnParams {
                gamma: 2.0,
                ..Default::default()
            },
            ..Default::default()
        },
        PolicyKind::ConvexSum,
        0
    )
    .is_err());
}

mod support;
use support::cafvi;

#[test]
fn cli_refuses_bad_arguments_with_status_two_and_one_line() {
    let cases: &[&[&str]] = &[
        &["learn", "--gamma", "1.0"],
        &["learn", "--gamma", "nan"],
        &["learn", "--n-s", "0"],
        &["learn", "--dt", "-0.02"],
        &["plan", "--dt", "1e-9", "--theta=-1,-1,-1,-1"],
        &["learn", "--policy", "greedy"],
        &["learn", "--task", "rendezvous", "--vehicles", "0"],
        &["learn", "--vehicles", "2"],
        &["learn", "--weights", "1,2,3"],
        &["learn", "--box", "0,0,0,0"],
        &["plan", "--theta", "-1,-1"],
        &["plan", "--theta", "-1,-1,nan,-1"],
        &["plan", "--start", "1,2"],
        &["table3", "--trials", "0"],
        &["fig5", "--trials", "0"],
        &["table3", "--seed", "18446744073709551615", "--trials", "2"],
        &["table4", "--lag", "-1"],
        &["learn", "--params", "/nonexistent/params.json"],
    ];
    for args in cases {
        let (status, _, stderr) = cafvi(args);
        assert_eq!(status, 2, "{args:?}: stderr {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

#[test]
fn cli_plan_writes_the_contract_csv_and_json() {
    let dir = std::env::temp_dir().join(format!("cafvi-plan-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("plan.csv");
    let (status, stdout, stderr) = cafvi(&[
        "plan",
        "--theta",
        "-23.3,-0.6,-150,-1.9",
        "--start=-2,-2,1",
        "--max-duration",
        "2",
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
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t,x,y,z,vx,vy,vz,psi,phi,psi_dot,phi_dot,ux,uy,uz"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 101, "2 s at 50 Hz plus the start row");
    assert!(
        rows.last().unwrap().ends_with(",,,"),
        "the last row has no input"
    );
    std::fs::remove_dir_all(&dir).ok();
}
