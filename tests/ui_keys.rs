//! The lab's keys and help overlay through egui_kittest: Space, `.` and R
//! drive the Learner's run, 1-9 select panels, F1 and `?` open the help
//! overlay (Esc and its Close button shut it), the mouse reaches the same,
//! teacher mode (`teacher=1`) hides advanced controls, and "Reset to paper
//! defaults" restores the panel's settings.
//!
//! Run with `cargo test --features ui-tests --test ui_keys`.

use cafvi_lab::app::LabApp;
use egui::accesskit::Role;
use egui::Key;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

const HELP_TITLE: &str = "Help: keys and links";

mod support;

fn open(hash: &str) -> Harness<'static, LabApp> {
    let mut harness = support::ui::lab_at(hash, [1280.0, 800.0]);
    harness.run_steps(2);
    harness
}

fn press(harness: &mut Harness<'_, LabApp>, key: Key) {
    harness.key_press(key);
    harness.run_steps(2);
}

/// The iteration count shown ("Iteration 12 / 300").
fn iteration(harness: &Harness<'_, LabApp>) -> usize {
    support::ui::number_after(harness, "Iteration ", " / ") as usize
}

fn help_shown(harness: &Harness<'_, LabApp>) -> bool {
    harness.query_by_label(HELP_TITLE).is_some()
}

#[test]
fn space_dot_and_r_drive_the_learners_run() {
    // A small run, so that stepping is quick.
    let mut harness = open("#learner?learn.n_s=40&learn.max_iterations=500");
    assert_eq!(iteration(&harness), 0);
    press(&mut harness, Key::Period);
    assert_eq!(iteration(&harness), 1);
    press(&mut harness, Key::Period);
    assert_eq!(iteration(&harness), 2);
    press(&mut harness, Key::Space);
    harness.get_by_label("Pause");
    harness.run_steps(3);
    press(&mut harness, Key::Space);
    harness.get_by_label("Run");
    let after_run = iteration(&harness);
    assert!(after_run > 2, "Space ran no iterations: {after_run}");
    // Paused: nothing changes without a key.
    harness.run_steps(3);
    assert_eq!(iteration(&harness), after_run);
    press(&mut harness, Key::R);
    assert_eq!(iteration(&harness), 0);
}

#[test]
fn keys_in_a_number_field_are_typed_not_obeyed() {
    let mut harness = open("#learner?learn.n_s=40");
    // Focus the seed field (a DragValue turns into a text field on click).
    harness.get_by_label("seed").click();
    harness.run_steps(2);
    press(&mut harness, Key::Period);
    press(&mut harness, Key::Num3);
    assert_eq!(iteration(&harness), 0, "'.' in a field stepped the run");
    assert_eq!(
        harness.state().active_panel().map(|p| p.id),
        Some("learner")
    );
}

#[test]
fn digits_select_panels() {
    let mut harness = open("#paper");
    let infos = harness.state().panel_infos().to_vec();
    let keys = [Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5];
    for (index, key) in keys.into_iter().enumerate().rev() {
        press(&mut harness, key);
        assert_eq!(harness.state().active_panel(), Some(infos[index]));
    }
    // A digit past the last panel changes nothing.
    press(&mut harness, Key::Num9);
    assert_eq!(harness.state().active_panel(), Some(infos[0]));
}

#[test]
fn f1_and_question_mark_open_the_help_and_esc_closes_it() {
    let mut harness = open("#paper");
    assert!(!help_shown(&harness));
    press(&mut harness, Key::F1);
    assert!(help_shown(&harness));
    for (key, _) in cafvi_lab::app::KEY_HELP {
        harness.get_by_label(key);
    }
    press(&mut harness, Key::Escape);
    assert!(!help_shown(&harness));
    press(&mut harness, Key::Questionmark);
    assert!(help_shown(&harness));
    press(&mut harness, Key::F1);
    assert!(!help_shown(&harness));
}

#[test]
fn the_mouse_reaches_the_help_and_the_runs_buttons() {
    let mut harness = open("#learner?learn.n_s=40");
    harness.get_by_label("Help (F1)").click();
    harness.run_steps(2);
    assert!(help_shown(&harness));
    harness.get_by_label("Step (.)").click();
    harness.run_steps(2);
    assert_eq!(iteration(&harness), 1);
    harness.get_by_label("Reset run (R)").click();
    harness.run_steps(2);
    assert_eq!(iteration(&harness), 0);
    // The window's close button.
    harness
        .get_by(|node| {
            node.role() == Role::Button && node.label().as_deref() == Some("Close window")
        })
        .click();
    harness.run_steps(2);
    assert!(!help_shown(&harness));
}

#[test]
fn teacher_mode_hides_advanced_controls() {
    let harness = open("#learner");
    harness.get_by_label("Beyond the paper");
    harness.get_by_label("Load model");
    let harness = open("#learner?teacher=1");
    assert!(harness.state().teacher());
    assert!(harness.query_by_label("Beyond the paper").is_none());
    assert!(harness.query_by_label("Load model").is_none());
    harness.get_by_label_contains("Teacher mode: advanced controls hidden");
    // The main parameters stay.
    harness.get_by_label("seed");
    let harness = open("#cargo?teacher=1");
    assert!(harness.query_by_label("HOOT").is_none());
    assert!(harness.query_all_by_label("Convex Sum").next().is_some());
}

#[test]
fn reset_to_paper_defaults_restores_the_settings() {
    let mut harness = open("#cargo?seed=7&speed=2");
    assert_eq!(harness.state().url_hash(), "#cargo?seed=7&speed=2.0");
    harness.get_by_label("Reset to paper defaults").click();
    harness.run_steps(2);
    assert_eq!(harness.state().url_hash(), "#cargo?");
}

#[test]
fn copy_link_copies_the_view_and_says_so() {
    let mut harness = open("#learner?seed=7&teacher=1");
    harness.get_by_label("Copy link").click();
    harness.step();
    let copied: Vec<String> = harness
        .output()
        .platform_output
        .commands
        .iter()
        .filter_map(|command| match command {
            egui::OutputCommand::CopyText(text) => Some(text.clone()),
            _ => None,
        })
        .collect();
    // Natively the link is the hash (the native lab's first argument).
    assert_eq!(copied, ["#learner?seed=7&teacher=1"]);
    harness.run_steps(2);
    harness.get_by_label("Link copied");
}
