//! The Learner and Cargo delivery panels driven through egui_kittest: Step,
//! Run, Pause and Reset change the iteration count shown as they should;
//! bad parameters are refused with the core's reason; the viability verdict
//! is shown; the Cargo delivery panel plans, plays and pauses, and labels a
//! plan made with a non-viable theta.
//!
//! Run with `cargo test --features ui-tests --test ui_learner`.
#![cfg(feature = "gui")]

use cafvi_lab::app::learned_theta::{shared_with, LearnedTheta, SharedTheta};
use cafvi_lab::app::{panels, CargoPanel, LabApp, Panel, StartUp};
use cafvi_lab::learn::LearnStatus;
use cafvi_lab::policy::PolicyKind;
use cafvi_lab::task::cargo::CargoTaskParams;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

mod support;
use support::ui::{lab, label_starting, labels, number_after, until_planned};

fn harness_with(panels: Vec<Box<dyn Panel>>, start: StartUp) -> Harness<'static, LabApp> {
    let mut harness = lab(panels, start, [1280.0, 900.0]);
    harness.step();
    harness
}

fn open(hash: &str) -> Harness<'static, LabApp> {
    let mut harness = support::ui::lab_at(hash, [1280.0, 900.0]);
    harness.step();
    harness
}

/// The iteration count shown ("Iteration 12 / 300").
fn iteration(harness: &Harness<'_, LabApp>) -> usize {
    number_after(harness, "Iteration ", " / ") as usize
}

/// The playback time shown ("t = 1.23 s of 9.61 s").
fn playback_time(harness: &Harness<'_, LabApp>) -> f64 {
    number_after(harness, "t = ", " ")
}

fn click(harness: &mut Harness<'_, LabApp>, label: &str) {
    harness.get_by_label(label).click();
    harness.step();
}

/// Clicks Step and runs frames until its iteration is done (an iteration
/// may span frames: the learner works within a per-frame budget); then a
/// few frames more, which must not add another.
fn step_iteration(harness: &mut Harness<'_, LabApp>) {
    let before = iteration(harness);
    click(harness, "Step");
    for _ in 0..400 {
        if iteration(harness) > before {
            steps(harness, 3);
            assert_eq!(
                iteration(harness),
                before + 1,
                "one click on Step is one iteration"
            );
            return;
        }
        harness.step();
    }
    panic!("Step did not finish an iteration in 400 frames");
}

fn steps(harness: &mut Harness<'_, LabApp>, n: usize) {
    for _ in 0..n {
        harness.step();
    }
}

#[test]
fn step_adds_one_iteration_and_reset_returns_to_zero() {
    let mut h = open("learner");
    assert_eq!(iteration(&h), 0);
    assert!(labels(&h).iter().any(|l| l == "NOT VIABLE (yet): θ = 0"));
    step_iteration(&mut h);
    assert_eq!(iteration(&h), 1);
    step_iteration(&mut h);
    assert_eq!(iteration(&h), 2);
    let verdict = labels(&h).into_iter().find(|l| {
        l.starts_with("VIABLE") || l.starts_with("NOT VIABLE") || l.starts_with("DIVERGED")
    });
    assert!(verdict.is_some(), "a verdict is shown after learning");
    click(&mut h, "Reset");
    h.step();
    assert_eq!(iteration(&h), 0, "Reset goes back to theta = 0");
}

#[test]
fn run_increases_the_count_and_pause_stops_it() {
    let mut h = open("learner");
    click(&mut h, "Run");
    for _ in 0..400 {
        if iteration(&h) >= 2 {
            break;
        }
        h.step();
    }
    let running = iteration(&h);
    assert!(running >= 2, "Run did {running} iterations in 400 frames");
    click(&mut h, "Pause");
    let paused = iteration(&h);
    steps(&mut h, 5);
    assert_eq!(iteration(&h), paused, "nothing is learned while paused");
    assert!(paused >= running);
    // Step works again once paused.
    step_iteration(&mut h);
    assert_eq!(iteration(&h), paused + 1);
}

#[test]
fn a_discrete_iteration_spans_frames_and_shows_its_progress() {
    // One Discrete iteration is 1000 states x 13^3 samples: far more than a
    // frame's budget, so Run shows the iteration's progress, frame by frame.
    let stored =
        r#"{"version": 1, "panel": "learner", "panels": {"learner": {"policy": "discrete"}}}"#;
    let start = StartUp {
        stored_state: Some(stored.into()),
        url_hash: Some("learner".into()),
    };
    let mut h = harness_with(panels(), start);
    click(&mut h, "Run");
    let progress = |h: &Harness<'_, LabApp>| -> f64 {
        let label = label_starting(h, "running (next iteration ");
        label["running (next iteration ".len()..]
            .split('%')
            .next()
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("unreadable progress {label:?}"))
    };
    h.step();
    let first = progress(&h);
    h.step();
    let second = progress(&h);
    assert_eq!(
        iteration(&h),
        0,
        "two frames do not finish a Discrete iteration"
    );
    assert!(second > first && first > 0.0, "{first}% then {second}%");
    click(&mut h, "Pause");
    steps(&mut h, 2);
    assert!(labels(&h).iter().any(|l| l == "paused"));
}

#[test]
fn bad_parameters_are_refused_with_the_reason() {
    let cases = [
        (r#"{"learn": {"gamma": 1.0}}"#, "gamma must be in [0, 1)"),
        (r#"{"learn": {"n_s": 0}}"#, "n_s must be in"),
        (r#"{"learn": {"n_s": 2000000}}"#, "states this panel holds"),
        (
            r#"{"learn": {"max_iterations": 0}}"#,
            "max_iterations must be in",
        ),
        (r#"{"task": {"model": {"dt_s": -0.02}}}"#, "dt_s must be in"),
        (
            r#"{"task": {"reward": {"swing": -1.0}}}"#,
            "reward weight swing",
        ),
        (
            r#"{"task": {"sampling": {"swing_rad": 2.0}}}"#,
            "sampling swing_rad",
        ),
        (
            r#"{"task": {"model": {"cable_length_m": 1e9}}}"#,
            "cable_length_m must be in",
        ),
    ];
    for (settings, reason) in cases {
        let stored =
            format!(r#"{{"version": 1, "panel": "learner", "panels": {{"learner": {settings}}}}}"#);
        let start = StartUp {
            stored_state: Some(stored),
            url_hash: Some("learner".into()),
        };
        let mut h = harness_with(panels(), start);
        h.step();
        let refusal = labels(&h).into_iter().find(|l| l.starts_with("Refused: "));
        let refusal = refusal.unwrap_or_else(|| panic!("{settings} was not refused"));
        assert!(
            refusal.contains(reason),
            "{settings}: {refusal:?} lacks {reason:?}"
        );
        assert!(
            h.query_by_label_contains("Iteration ").is_none(),
            "no learner for {settings}"
        );
    }
}

/// A theta a large fixed state set learned (SPEC section 3: a 9.64 s
/// trajectory from (-2, -2, 1) with Convex Sum), or with the velocity
/// weight's sign flipped (not viable).
fn given(viable: bool) -> SharedTheta {
    let theta_v = if viable { -0.218 } else { 0.218 };
    shared_with(Some(LearnedTheta {
        theta: vec![-16.41, theta_v, -49.5, -0.131],
        policy: PolicyKind::ConvexSum,
        seed: 1,
        iteration: 300,
        status: LearnStatus::MaxIterations,
        viable,
        task: CargoTaskParams::default(),
    }))
}

fn cargo_with(shared: SharedTheta) -> Harness<'static, LabApp> {
    let start = StartUp {
        url_hash: Some("cargo".into()),
        ..StartUp::default()
    };
    let mut h = harness_with(vec![Box::new(CargoPanel::new(shared))], start);
    click(&mut h, "the Learner panel's θ");
    h
}

#[test]
fn the_cargo_panel_plays_pauses_and_scrubs_back() {
    let mut h = cargo_with(given(true));
    until_planned(&mut h, 400);
    let shown = labels(&h);
    assert!(
        shown.iter().any(|l| l == "yes"),
        "a plan reached the goal set: {shown:?}"
    );
    assert!(!shown.iter().any(|l| l.contains("NON-VIABLE")));
    click(&mut h, "Rewind");
    if h.query_by_label("Pause").is_some() {
        click(&mut h, "Pause");
        click(&mut h, "Rewind");
    }
    assert_eq!(playback_time(&h), 0.0);
    click(&mut h, "Play");
    steps(&mut h, 5);
    let playing = playback_time(&h);
    assert!(playing > 0.0, "time advances while playing");
    click(&mut h, "Pause");
    let paused = playback_time(&h);
    steps(&mut h, 5);
    assert_eq!(playback_time(&h), paused, "time stands while paused");
    assert!(paused >= playing);
}

#[test]
fn a_plan_with_a_non_viable_theta_is_labelled() {
    let mut h = cargo_with(given(false));
    until_planned(&mut h, 400);
    let shown = labels(&h);
    assert!(
        shown
            .iter()
            .any(|l| l.contains("planned with a NON-VIABLE controller")),
        "{shown:?}"
    );
    assert!(shown.iter().any(|l| l.starts_with("NOT viable")));
}

#[test]
fn a_bad_start_is_refused() {
    let stored =
        r#"{"version": 1, "panel": "cargo", "panels": {"cargo": {"start_m": [1e9, 0.0, 0.0]}}}"#;
    let start = StartUp {
        stored_state: Some(stored.into()),
        url_hash: Some("cargo".into()),
    };
    let mut h = harness_with(panels(), start);
    h.step();
    let refusal = labels(&h).into_iter().find(|l| l.starts_with("Refused: "));
    assert!(
        refusal
            .as_deref()
            .is_some_and(|r| r.contains("start position")),
        "{refusal:?}"
    );
}

#[test]
fn divergence_is_shown_and_never_planned_with() {
    // A divergence ratio just above 1 flags the second iteration's growth of
    // |theta| as runaway (the core's rule, made to trip early).
    let stored = r#"{"version": 1, "panel": "learner", "panels": {"learner": {"learn": {"divergence_ratio": 1.0001}}}}"#;
    let start = StartUp {
        stored_state: Some(stored.into()),
        url_hash: Some("learner".into()),
    };
    let mut h = harness_with(panels(), start);
    h.step();
    click(&mut h, "Run");
    steps(&mut h, 6);
    let shown = labels(&h);
    assert!(
        shown.iter().any(|l| l == "DIVERGED — not viable"),
        "{shown:?}"
    );
    assert!(shown.iter().any(|l| l.contains("must not be planned with")));
    assert!(h
        .query_by_label("Plan with this θ in Cargo delivery »")
        .is_none());
    assert!(
        h.query_by_label("Run").is_some(),
        "Run is shown (disabled) once stopped"
    );

    // The Cargo delivery panel refuses a diverged theta handed to it.
    let shared = given(true);
    if let Some(learned) = shared.borrow_mut().learned.as_mut() {
        learned.status = LearnStatus::Diverged("runaway growth".into());
        learned.viable = false;
    }
    let mut h = cargo_with(shared);
    until_planned(&mut h, 400);
    let shown = labels(&h);
    assert!(
        shown.iter().any(|l| l.contains("diverged: not planned")),
        "{shown:?}"
    );
}

#[test]
fn the_learners_theta_is_planned_with_in_the_cargo_panel() {
    let mut h = open("learner");
    for _ in 0..3 {
        step_iteration(&mut h);
    }
    assert_eq!(iteration(&h), 3);
    click(&mut h, "Plan with this θ in Cargo delivery »");
    h.step();
    until_planned(&mut h, 400);
    let shown = labels(&h);
    assert!(
        shown
            .iter()
            .any(|l| l.starts_with("θ from the Learner panel (Convex Sum, seed 1, iteration 3")),
        "the Cargo panel plans with the Learner's theta: {shown:?}"
    );
    assert!(shown.iter().any(|l| l.ends_with("(Learner panel's)")));
}

#[test]
fn the_cargo_panel_learns_its_own_theta_then_plans() {
    // Convex Sum alone, learning here with the lab's defaults (seed 1).
    let stored =
        r#"{"version": 1, "panel": "cargo", "panels": {"cargo": {"policies": ["convex-sum"]}}}"#;
    let start = StartUp {
        stored_state: Some(stored.into()),
        url_hash: Some("cargo".into()),
    };
    let mut h = harness_with(panels(), start);
    h.step();
    assert!(
        labels(&h)
            .iter()
            .any(|l| l.starts_with("Learning θ with Convex Sum (seed 1)")),
        "learning is under way"
    );
    for _ in 0..3000 {
        h.step();
        let busy = labels(&h)
            .iter()
            .any(|l| l.starts_with("Planning") || l.starts_with("Learning θ"));
        if !busy {
            break;
        }
    }
    let mut shown = labels(&h);
    shown.dedup();
    let row: Vec<&String> = shown
        .iter()
        .skip_while(|l| *l != "learning (s)")
        .skip(1)
        .take(3)
        .collect();
    assert_eq!(
        row.first().map(|s| s.as_str()),
        Some("Convex Sum"),
        "{shown:?}"
    );
    assert_eq!(row.get(1).map(|s| s.as_str()), Some("viable"), "{shown:?}");
    assert_eq!(row.get(2).map(|s| s.as_str()), Some("yes"), "{shown:?}");
    let t_first = row_after(&shown, "Convex Sum", 3);

    // A new start replans with the theta already learned (no new learning).
    h.get_by_role_and_label(Role::SpinButton, "x")
        .set_value_accesskit(-1.0);
    h.step();
    let shown = labels(&h);
    assert!(
        shown
            .iter()
            .any(|l| l == "Planning: starting" || l.starts_with("Planning with")),
        "{shown:?}"
    );
    assert!(
        !shown.iter().any(|l| l.starts_with("Learning θ")),
        "theta is kept: {shown:?}"
    );
    until_planned(&mut h, 400);
    let mut shown = labels(&h);
    shown.dedup();
    assert!(
        shown.iter().any(|l| l.starts_with("2.45 m from the goal")),
        "{shown:?}"
    );
    let t_second = row_after(&shown, "Convex Sum", 3);
    assert_ne!(t_first, t_second, "a new start gives a new trajectory");
}

/// The `k`-th cell after the metrics table's `policy` cell.
fn row_after(shown: &[String], policy: &str, k: usize) -> String {
    let start = shown
        .iter()
        .position(|l| l == "learning (s)")
        .expect("the table is shown");
    let at = shown[start..]
        .iter()
        .position(|l| l == policy)
        .expect("the policy's row")
        + start;
    shown[at + k].clone()
}

#[test]
fn shift_dragging_in_the_view_moves_the_start() {
    let mut h = cargo_with(given(true));
    until_planned(&mut h, 400);
    assert!(labels(&h)
        .iter()
        .any(|l| l.starts_with("3.00 m from the goal")));
    // The 3-D view lies just above the metrics table.
    let header = h.get_by_label("planning (ms)").rect();
    let from = egui::pos2(header.center().x, header.top() - 120.0);
    let to = from + egui::vec2(120.0, 60.0);
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::SHIFT));
    h.event(egui::Event::PointerMoved(from));
    h.event(egui::Event::PointerButton {
        pos: from,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::SHIFT,
    });
    h.step();
    for k in 1..=6 {
        h.event(egui::Event::PointerMoved(
            from + (to - from) * (k as f32 / 6.0),
        ));
        h.step();
    }
    h.event(egui::Event::PointerButton {
        pos: to,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::SHIFT,
    });
    h.step();
    h.event(egui::Event::ModifiersChanged(egui::Modifiers::NONE));
    h.step();
    let shown = labels(&h);
    let distance = shown
        .iter()
        .find(|l| l.contains(" m from the goal"))
        .expect("the start's distance is shown");
    assert!(
        !distance.starts_with("3.00 m"),
        "the start moved: {distance}"
    );
    assert!(
        shown.iter().any(|l| l.starts_with("Planning")) || shown.iter().any(|l| l == "yes"),
        "the moved start is planned from: {shown:?}"
    );
}
