//! The "Reproduce the paper" panel, driven through egui_kittest: Table 2
//! and Table 3 (two trials) run over frames with a progress bar that rises,
//! and then show ours beside the paper's, each of ours marked within or
//! outside the paper's spread, with REPRODUCTION.md's reason under a table
//! whose cells differ.
//!
//! Run with `cargo test --features ui-tests --test ui_reproduce`.
//! `REPRODUCE_SCREENSHOTS=DIR` also writes a 1280x800 screenshot there.
#![cfg(feature = "gui")]

use cafvi_lab::app::{button_label, panels, result_heading, LabApp, StartUp};
use cafvi_lab::experiment::paper_numbers::{Experiment, PAPER_TABLE2, PAPER_TABLE3};
use cafvi_lab::policy::PolicyKind;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;

mod support;
use support::ui::{has_label_starting, labels, stored};

fn harness(start: StartUp) -> Harness<'static, LabApp> {
    let mut harness = support::ui::lab(panels(), start, [1280.0, 800.0]);
    harness.step();
    harness
}

/// The progress bar's share, in %, while a run is under way.
fn progress_percent(h: &Harness<'_, LabApp>) -> Option<f64> {
    labels(h).iter().find_map(|l| {
        let (number, rest) = l.split_once(" %  ")?;
        (!rest.is_empty()).then(|| number.parse().ok())?
    })
}

/// Presses `experiment`'s button and steps frames until its result is
/// shown; returns the progress seen per frame.
fn run(h: &mut Harness<'_, LabApp>, experiment: Experiment, max_frames: usize) -> Vec<f64> {
    h.get_by_label(&button_label(experiment)).click();
    let heading = result_heading(experiment);
    let mut seen = Vec::new();
    for _ in 0..max_frames {
        h.step();
        if let Some(p) = progress_percent(h) {
            seen.push(p);
        }
        if has_label_starting(h, &heading) {
            return seen;
        }
    }
    panic!("{experiment:?} not done after {max_frames} frames; seen {seen:?}");
}

fn screenshot(h: &mut Harness<'_, LabApp>, name: &str) {
    if let Ok(dir) = std::env::var("REPRODUCE_SCREENSHOTS") {
        let image = h.render().expect("a wgpu render");
        image
            .save(std::path::Path::new(&dir).join(format!("{name}.png")))
            .expect("the screenshot is written");
    }
}

/// The progress rose over frames and the run spanned several.
fn assert_progress_rose(seen: &[f64]) {
    assert!(seen.len() >= 3, "the run spans frames: {seen:?}");
    assert!(
        seen.windows(2).all(|w| w[0] <= w[1]),
        "never falls: {seen:?}"
    );
    assert!(seen.last() > seen.first(), "rises: {seen:?}");
}

#[test]
fn table2_runs_over_frames_and_marks_each_cell() {
    let mut h = harness(StartUp {
        url_hash: Some("reproduce".into()),
        ..StartUp::default()
    });
    let seen = run(&mut h, Experiment::Table2, 5000);
    assert_progress_rose(&seen);
    let shown = labels(&h);
    // Manhattan's min dQ is the paper's 5.00; max dQ is far below 168.74
    // (REPRODUCTION.md, Table 2).
    assert!(shown.iter().any(|l| l == "5.00  [within]"), "{shown:?}");
    assert!(shown.iter().any(|l| l == "24.83  [outside]"), "{shown:?}");
    let paper_max = format!("{:.2}", PAPER_TABLE2[0].max_dq);
    assert!(shown.contains(&paper_max), "{shown:?}");
    assert!(
        shown
            .iter()
            .any(|l| l.starts_with("7 of 12 judged cells within")),
        "{shown:?}"
    );
    // The reason, from REPRODUCTION.md.
    assert!(
        shown.iter().any(|l| l.starts_with("What does not: max dQ")),
        "{shown:?}"
    );
    screenshot(&mut h, "reproduce_table2");

    // On a phone held upright the controls fold above the content.
    let mut phone = support::ui::lab(
        panels(),
        StartUp {
            url_hash: Some("reproduce".into()),
            ..StartUp::default()
        },
        [390.0, 844.0],
    );
    phone.step();
    phone.get_by_label("Show controls").click();
    phone.step();
    run(&mut phone, Experiment::Table2, 5000);
    phone.get_by_label("Hide controls").click();
    phone.run_steps(3);
    screenshot(&mut phone, "reproduce_table2_phone");
}

#[test]
fn out_of_range_stored_settings_are_refused_with_a_note() {
    let h = harness(stored("reproduce", r#"{"trials": 0, "policies": ["hoo"]}"#));
    assert!(
        labels(&h)
            .iter()
            .any(|l| l.contains("trials must be in 1..=100")),
        "{:?}",
        labels(&h)
    );
}

#[test]
fn table3_with_two_trials_runs_over_frames_and_marks_each_cell() {
    let settings = r#"{"trials": 2, "policies": ["convex-sum"]}"#;
    let mut h = harness(stored("reproduce", settings));
    let seen = run(&mut h, Experiment::Table3, 200_000);
    assert_progress_rose(&seen);
    let mut shown = labels(&h);
    // A plain label is read twice (its label and its value).
    shown.dedup();
    let convex = PAPER_TABLE3
        .iter()
        .find(|r| r.policy == PolicyKind::ConvexSum)
        .unwrap();
    assert!(shown.contains(&convex.t_s.text(2)), "{shown:?}");
    assert!(shown.contains(&convex.max_eta_deg.text(2)), "{shown:?}");
    let marked = shown
        .iter()
        .filter(|l| l.ends_with("  [within]") || l.ends_with("  [outside]"))
        .count();
    // Six columns for the one policy, each judged.
    assert_eq!(marked, 6, "{shown:?}");
    assert!(
        shown.iter().any(|l| l.contains("judged cells within")),
        "{shown:?}"
    );
    screenshot(&mut h, "reproduce_table3");
}

#[test]
fn every_other_button_runs_and_judges_its_cells() {
    let settings = r#"{"trials": 1, "policies": ["convex-sum"]}"#;
    let mut h = harness(stored("reproduce", settings));
    for experiment in [
        Experiment::Fig3,
        Experiment::Fig4,
        Experiment::Fig5,
        Experiment::Table4,
        Experiment::Rendezvous,
    ] {
        run(&mut h, experiment, 200_000);
        let shown = labels(&h);
        let summary = shown
            .iter()
            .find(|l| l.contains("judged cells within"))
            .unwrap_or_else(|| panic!("{experiment:?}: no summary in {shown:?}"));
        assert!(!summary.starts_with("0 of 0"), "{experiment:?}: {summary}");
    }
    let mut shown = labels(&h);
    shown.dedup();
    // Fig. 3: every gain ratio positive and at most 1.
    assert!(
        shown
            .iter()
            .filter(|l| l.starts_with("0.") && l.ends_with("[within]"))
            .count()
            >= 3,
        "{shown:?}"
    );
    // Table 4, open loop, Convex Sum learned with seed 0: REPRODUCTION.md's
    // `cafvi table4 --seed 0` row (7.86 deg against the flights' 12.36;
    // 0.00300 J against 0.0031).
    assert!(shown.iter().any(|l| l == "7.86  [outside]"), "{shown:?}");
    assert!(shown.iter().any(|l| l == "0.0030  [within]"), "{shown:?}");
    // The rendezvous: Convex Sum meets in REPRODUCTION.md's 7.90 s.
    assert!(shown.iter().any(|l| l == "7.90  [within]"), "{shown:?}");
    assert!(
        shown
            .iter()
            .any(|l| l.starts_with("met in ") && l.ends_with("[within]")),
        "{shown:?}"
    );
    if std::env::var("REPRODUCE_PRINT").is_ok() {
        eprintln!("{shown:?}");
    }
    screenshot(&mut h, "reproduce_all");
}

#[test]
fn a_run_can_be_cancelled() {
    let settings = r#"{"trials": 5, "policies": ["manhattan"]}"#;
    let mut h = harness(stored("reproduce", settings));
    h.get_by_label(&button_label(Experiment::Table3)).click();
    for _ in 0..5 {
        h.step();
    }
    assert!(progress_percent(&h).is_some(), "a run under way");
    let table2 = button_label(Experiment::Table2);
    assert!(
        h.get_by_label(&table2).accesskit_node().is_disabled(),
        "one run at a time"
    );
    h.get_by_label("Cancel").click();
    h.step();
    h.step();
    assert!(has_label_starting(&h, "Last run: cancelled"));
    assert!(progress_percent(&h).is_none());
    assert!(!has_label_starting(&h, &result_heading(Experiment::Table3)));
    // R cancels too.
    h.get_by_label(&button_label(Experiment::Fig5)).click();
    h.step();
    assert!(progress_percent(&h).is_some(), "a run under way");
    h.key_press(egui::Key::R);
    h.step();
    h.step();
    assert!(progress_percent(&h).is_none());
    assert!(!has_label_starting(&h, &result_heading(Experiment::Fig5)));
}
