//! Beyond the paper, driven through egui_kittest: the Robustness panel runs
//! its experiment over frames and draws its curves; the Cargo delivery
//! panel's disturbance sliders replan while the animation plays (the
//! metrics and the success verdict respond); bad disturbance settings are
//! refused with a visible reason.
//!
//! Run with `cargo test --features ui-tests --test ui_robustness`.
//! `ROBUSTNESS_SCREENSHOTS=DIR` also writes screenshots of both panels there.
#![cfg(feature = "gui")]

use cafvi_lab::app::learned_theta::{shared_with, LearnedTheta, SharedTheta};
use cafvi_lab::app::{panels, CargoPanel, LabApp, Panel, StartUp};
use cafvi_lab::learn::LearnStatus;
use cafvi_lab::task::cargo::CargoTaskParams;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

mod support;
use support::ui::{labels, stored, until_planned};

fn harness_with(panels: Vec<Box<dyn Panel>>, start: StartUp) -> Harness<'static, LabApp> {
    let mut harness = support::ui::lab(panels, start, [1280.0, 900.0]);
    harness.step();
    harness
}

fn screenshot(harness: &mut Harness<'_, LabApp>, name: &str) {
    if let Ok(dir) = std::env::var("ROBUSTNESS_SCREENSHOTS") {
        let image = harness.render().expect("a wgpu render");
        image
            .save(std::path::Path::new(&dir).join(format!("{name}.png")))
            .expect("the screenshot is written");
    }
}

#[test]
fn the_robustness_panel_runs_over_frames_and_draws_its_curves() {
    let settings = r#"{"policies": ["manhattan", "convex-sum"], "trials": 1, "n_s": 60, "max_iterations": 15}"#;
    let mut h = harness_with(panels(), stored("robustness", settings));
    let mut frames = 0;
    while !labels(&h).iter().any(|l| l.starts_with("done: ")) {
        h.step();
        frames += 1;
        assert!(frames < 5000, "not done after {frames} frames");
        if frames == 3 {
            let shown = labels(&h);
            assert!(
                shown.iter().any(|l| l.starts_with("running: unit ")),
                "the work spans frames: {shown:?}"
            );
        }
    }
    assert!(frames > 3, "the experiment took {frames} frames");
    let shown = labels(&h);
    for title in [
        "success (%) against process noise sd",
        "success (%) against gust sd m/s^2",
        "success (%) against plant cable m",
    ] {
        assert!(shown.iter().any(|l| l == title), "{title}: {shown:?}");
    }
    h.get_by_label("max swing (deg)").click();
    h.step();
    h.step();
    assert!(labels(&h)
        .iter()
        .any(|l| l == "max swing (deg) against gust sd m/s^2"));
    screenshot(&mut h, "robustness_panel");
}

#[test]
fn bad_robustness_settings_are_refused_visibly() {
    for (settings, needle) in [
        (
            r#"{"axis_samples": 2}"#,
            "axis samples k must be in [3, 64]",
        ),
        (r#"{"trials": 0}"#, "trials must be in"),
        (r#"{"policies": []}"#, "at least one policy"),
    ] {
        let mut h = harness_with(panels(), stored("robustness", settings));
        h.step();
        let shown = labels(&h);
        assert!(
            shown
                .iter()
                .any(|l| l.starts_with("Refused: ") && l.contains(needle)),
            "{settings}: {shown:?}"
        );
    }
}

fn given() -> SharedTheta {
    shared_with(Some(LearnedTheta {
        theta: vec![-23.2863, -0.4518, -47.2946, -0.5775],
        policy: cafvi_lab::policy::PolicyKind::ConvexSum,
        seed: 0,
        iteration: 300,
        status: LearnStatus::MaxIterations,
        viable: true,
        task: CargoTaskParams::default(),
    }))
}

/// The metrics table's cells (completed, times, distances, swings).
fn verdicts(h: &Harness<'_, LabApp>) -> Vec<String> {
    labels(h)
        .into_iter()
        .filter(|l| l == "yes" || l.starts_with("no ("))
        .collect()
}

fn all_reach(v: Vec<String>) -> bool {
    !v.is_empty() && v.iter().all(|l| l == "yes")
}

#[test]
fn the_cargo_sliders_replan_while_the_animation_plays() {
    let start = StartUp {
        url_hash: Some("cargo".into()),
        ..StartUp::default()
    };
    let mut h = harness_with(vec![Box::new(CargoPanel::new(given()))], start);
    h.get_by_label("the Learner panel's θ").click();
    h.step();
    until_planned(&mut h, 2000);
    assert!(
        all_reach(verdicts(&h)),
        "noiseless plans reach the goal: {:?}",
        verdicts(&h)
    );
    let before = labels(&h);
    // Back to the start and play a little, then set strong gusts.
    h.get_by_label("Rewind").click();
    h.step();
    if h.query_by_label("Play").is_some() {
        h.get_by_label("Play").click();
    }
    for _ in 0..10 {
        h.step();
    }
    h.get_by_role_and_label(Role::Slider, "gusts sd (m/s²)")
        .set_value_accesskit(2.0);
    h.step();
    let shown = labels(&h);
    assert!(
        shown.iter().any(|l| l.starts_with("Planning")),
        "the gusts replan: {shown:?}"
    );
    assert!(
        h.query_by_label("Pause").is_some(),
        "the animation keeps playing"
    );
    until_planned(&mut h, 2000);
    let after = labels(&h);
    assert_ne!(before, after, "the metrics respond");
    assert!(
        verdicts(&h).iter().any(|v| v.starts_with("no (")),
        "strong gusts keep a plan out of the small goal set: {:?}",
        verdicts(&h)
    );
    assert!(after
        .iter()
        .any(|l| l.starts_with("beyond the paper: flown under the disturbances")));
    screenshot(&mut h, "cargo_disturbed");
    // Back to no disturbances from the start: the paper's plans again.
    h.get_by_label("Rewind").click();
    h.step();
    h.get_by_label("No disturbances").click();
    h.step();
    until_planned(&mut h, 2000);
    assert!(all_reach(verdicts(&h)), "{:?}", verdicts(&h));
    // The end of the plans, where the success markers are drawn.
    h.get_by_role_and_label(Role::Slider, "time")
        .set_value_accesskit(1e3);
    h.step();
    h.step();
    screenshot(&mut h, "cargo_end");
}

#[test]
fn bad_disturbances_are_refused_visibly() {
    for (settings, needle) in [
        (
            r#"{"disturbance": {"process_noise": -0.1}}"#,
            "standard deviation must be in [0, 1000]",
        ),
        (
            r#"{"disturbance": {"lag_on": true, "lag_s": 0.0}}"#,
            "actuator lag must be in",
        ),
        (
            r#"{"disturbance": {"lag_on": true, "lag_s": 1e9}}"#,
            "actuator lag must be in",
        ),
        (
            r#"{"disturbance": {"axis_samples": 2}}"#,
            "axis samples k must be in [3, 64]",
        ),
        (
            r#"{"disturbance": {"cable_length_m": -1.0}}"#,
            "cable_length_m",
        ),
    ] {
        let mut h = harness_with(
            vec![Box::new(CargoPanel::new(given()))],
            stored("cargo", settings),
        );
        h.step();
        let shown = labels(&h);
        assert!(
            shown.iter().any(|l| l.starts_with("Refused: disturbances not applied: ")
                && l.contains(needle)),
            "{settings}: {shown:?}"
        );
    }
}
