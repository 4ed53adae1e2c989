//! Beyond the paper: the robustness experiment. Seeded runs repeat
//! exactly; the undisturbed cells of the three sweeps agree with each other
//! and with Table 3's trial (the deterministic path); noise changes the
//! noisy cells; bad settings and flags are refused (CLI exit 2, one line).
//! The rendezvous task (`--task rendezvous`) runs the same sweeps: its
//! undisturbed cells are its deterministic plan, gusts change the flight.

use cafvi_lab::experiment::cargo::{self, CargoExperimentParams};
use cafvi_lab::experiment::robustness::{self, RobustnessParams, Sweep, UnitRun};
use cafvi_lab::policy::PolicyKind;
use std::process::Command;

fn small() -> RobustnessParams {
    let mut base = CargoExperimentParams::default();
    base.learn.n_s = 150;
    base.learn.max_iterations = 30;
    base.rollout.max_duration_s = 30.0;
    RobustnessParams {
        base,
        policies: vec![PolicyKind::ConvexSum, PolicyKind::Manhattan],
        trials: 2,
        seed: 4,
        noise_levels: vec![0.0, 1e-3],
        gusts_m_s2: vec![0.0, 0.2],
        cable_lengths_m: vec![0.62, 0.9],
        ..RobustnessParams::default()
    }
}

#[test]
fn seeded_runs_repeat_and_undisturbed_cells_are_the_deterministic_trial() {
    let p = small();
    let a = robustness::run(&p).unwrap();
    assert_eq!(a, robustness::run(&p).unwrap());
    assert_eq!(a.cells.len(), 2 * (2 + 2 + 2));
    for kind in p.policies.clone() {
        let noise0 = a.cell(Sweep::Noise, 0, kind).unwrap();
        let gust0 = a.cell(Sweep::Gust, 0, kind).unwrap();
        let cable0 = a.cell(Sweep::Cable, 0, kind).unwrap();
        let strip = |c: &robustness::RobustnessCell| {
            let mut c = c.clone();
            c.level = 0.0;
            c.sweep = Sweep::Noise;
            format!("{c:?}")
        };
        assert_eq!(strip(noise0), strip(gust0), "{kind}");
        assert_eq!(strip(noise0), strip(cable0), "{kind}");
        assert_ne!(
            format!("{:?}", noise0.max_eta_deg),
            format!("{:?}", a.cell(Sweep::Noise, 1, kind).unwrap().max_eta_deg),
            "{kind}: noise changes the swing"
        );
    }
    // The undisturbed cell of one trial is Table 3's trial bit for bit.
    let unit = p.units()[0];
    let record = UnitRun::new(&p, unit).unwrap().run().unwrap();
    let trial = cargo::trial(&p.base, unit.policy, unit.seed, &|| 0.0).unwrap();
    assert_eq!(record.theta, trial.learning.theta);
    let noise0 = record
        .cells
        .iter()
        .find(|c| c.sweep == Sweep::Noise && c.level == 0)
        .unwrap();
    assert_eq!(noise0.metrics, trial.metrics);
}

#[test]
fn the_rendezvous_sweeps_run_and_their_undisturbed_cells_are_the_deterministic_plan() {
    use cafvi_lab::experiment::rendezvous::{self, RendezvousExperimentParams};
    use cafvi_lab::experiment::robustness::RobustnessTask;
    let mut r = RendezvousExperimentParams::default();
    r.learn.n_s = 150;
    r.learn.max_iterations = 30;
    r.rollout.max_duration_s = 20.0;
    let p = RobustnessParams {
        task: RobustnessTask::Rendezvous,
        rendezvous: r.clone(),
        policies: vec![PolicyKind::ConvexSum],
        trials: 1,
        seed: 1,
        noise_levels: vec![0.0],
        gusts_m_s2: vec![0.0, 0.5],
        cable_lengths_m: vec![0.62, 1.0],
        ..RobustnessParams::default()
    };
    let a = robustness::run(&p).unwrap();
    // (Debug text: a cell where no trial met has NaN times.)
    assert_eq!(
        format!("{a:?}"),
        format!("{:?}", robustness::run(&p).unwrap())
    );
    assert_eq!(a.cells.len(), 1 + 2 + 2);
    let kind = PolicyKind::ConvexSum;
    let unit = p.units()[0];
    let record = UnitRun::new(&p, unit).unwrap().run().unwrap();
    let learned = rendezvous::learn(&r, kind, unit.seed, &|| 0.0)
        .unwrap()
        .outcome;
    assert_eq!(record.theta, learned.theta);
    assert!(record.viable, "theta {:?}", record.theta);
    let plan = rendezvous::plan(&r, kind, &learned.theta, unit.seed).unwrap();
    let metrics = |sweep: Sweep, level: usize| {
        record
            .cells
            .iter()
            .find(|c| c.sweep == sweep && c.level == level)
            .and_then(|c| c.metrics.clone())
            .unwrap()
    };
    let calm = metrics(Sweep::Noise, 0);
    assert_eq!(calm.steps + 1, plan.rows.len());
    assert_eq!(calm.completed, plan.completed());
    assert_eq!(calm, metrics(Sweep::Gust, 0));
    assert_eq!(calm, metrics(Sweep::Cable, 0));
    assert_ne!(calm, metrics(Sweep::Gust, 1), "gusts change the flight");
    assert_ne!(
        calm,
        metrics(Sweep::Cable, 1),
        "the cable changes the flight"
    );
}

#[test]
fn bad_settings_are_refused() {
    let bad = |f: &dyn Fn(&mut RobustnessParams)| {
        let mut p = small();
        f(&mut p);
        p.validate().is_err() && robustness::run(&p).is_err()
    };
    assert!(bad(&|p| p.noise_levels = vec![-1e-3]));
    assert!(bad(&|p| p.noise_levels = vec![f64::NAN]));
    assert!(bad(&|p| p.observation_std = -1.0));
    assert!(bad(&|p| p.gusts_m_s2 = vec![f64::INFINITY]));
    assert!(bad(&|p| p.cable_lengths_m = vec![0.0]));
    assert!(bad(&|p| p.axis_samples_noisy = 2));
    assert!(bad(&|p| p.disturbance.actuator_lag_s = Some(0.0)));
    assert!(bad(&|p| p.disturbance.actuator_lag_s = Some(1e6)));
    assert!(bad(&|p| p.trials = 0));
    assert!(bad(&|p| p.policies.clear()));
    assert!(bad(&|p| p.noise_levels = vec![0.0; 65]));
}

#[test]
fn cli_refuses_bad_robustness_flags_with_status_two_and_one_line() {
    let cases: &[&[&str]] = &[
        &["--noise-levels", "-0.001"],
        &["--noise-levels", "nan"],
        &["--observation-noise", "-1"],
        &["--gusts", "0,inf"],
        &["--cable-lengths", "0"],
        &["--axis-samples", "2"],
        &["--lag-s", "0"],
        &["--lag-s", "-0.05"],
        &["--lag-s", "1e9"],
        &["--trials", "0"],
        &["--policies", "greedy"],
        &["--task", "rendezvous", "--gusts", "-1"],
        &["--task", "rendezvous", "--gusts", "nan"],
        &["--task", "rendezvous", "--gusts", "1e9"],
        &["--task", "rendezvous", "--lag-s", "0"],
        &["--task", "rendezvous", "--lag-s", "1e9"],
        &["--task", "rendezvous", "--cable-lengths", "0"],
        &["--task", "rendezvous", "--cable-lengths", "-0.5"],
        &["--task", "rendezvous", "--vehicles", "0"],
        &["--task", "rendezvous", "--plan-non-viable"],
        &["--task", "mars"],
        &["--vehicles", "2"],
        &["--seed", "18446744073709551615", "--trials", "2"],
        &["--task", "rendezvous", "--cable-lengths", "1e308"],
    ];
    for args in cases {
        let out = Command::new(env!("CARGO_BIN_EXE_cafvi"))
            .arg("robustness")
            .args(*args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(stderr.len() < 200, "{args:?}: a short message: {stderr}");
    }
}

/// `cafvi robustness` on one small trial of Convex Sum with `flags` and
/// `--json`: it must succeed; its stderr and its JSON.
fn small_cli_run(flags: &[&str]) -> (String, serde_json::Value) {
    let out = Command::new(env!("CARGO_BIN_EXE_cafvi"))
        .args(["robustness", "--trials=1", "--policies=convex-sum"])
        .args(flags)
        .args([
            "--cable-lengths=0.8",
            "--lag-s=0.05",
            "--n-s=100",
            "--max-iterations=20",
            "--max-duration=20",
            "--json",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let json = serde_json::from_slice(&out.stdout).unwrap();
    (stderr, json)
}

#[test]
fn cli_prints_json_cells() {
    let (stderr, v) = small_cli_run(&["--noise-levels=0,0.001", "--gusts=0.1"]);
    assert!(stderr.starts_with("robustness: "), "{stderr}");
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 4);
    for key in [
        "sweep",
        "level",
        "policy",
        "success_percent",
        "t_s",
        "max_eta_deg",
        "final_p_cm",
    ] {
        assert!(cells[0].get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["disturbance"]["actuator_lag_s"], 0.05);
}

#[test]
fn cli_runs_the_rendezvous_task() {
    let (stderr, v) = small_cli_run(&["--task=rendezvous", "--noise-levels=0", "--gusts=0.2"]);
    assert!(stderr.starts_with("robustness: rendezvous, "), "{stderr}");
    assert_eq!(v["task"], "rendezvous");
    assert_eq!(v["cells"].as_array().unwrap().len(), 3);
}
