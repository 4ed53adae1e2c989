//! The Rendezvous panel driven through egui_kittest: Convex Sum learns and
//! plans live, playback advances, HOOT and Discrete plan on request,
//! process noise set while playing replans from the playback time; so do
//! gusts, an actuator lag and another cable length, and the swing they
//! cause shows (the max swing, the meeting marker); changing N re-learns,
//! and N = 0 is refused with the core's reason.
//!
//! Run with `cargo test --features ui-tests --test ui_rendezvous`.
#![cfg(feature = "gui")]

use cafvi_lab::app::LabApp;
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use std::time::{Duration, Instant};

mod support;
use support::ui::{has_label_starting, label_starting, labels, number_after};

fn open() -> Harness<'static, LabApp> {
    let mut harness = support::ui::lab_at("rendezvous", [1400.0, 950.0]);
    harness.step();
    harness
}

/// Steps frames until a label starts with `prefix`, or panics after `limit`.
fn step_until(harness: &mut Harness<'_, LabApp>, prefix: &str, limit: Duration) {
    let start = Instant::now();
    while !has_label_starting(harness, prefix) {
        assert!(
            start.elapsed() < limit,
            "no label {prefix:?} after {limit:?}: {:?}",
            labels(harness)
        );
        harness.step();
    }
}

fn playback_time(harness: &Harness<'_, LabApp>) -> f64 {
    number_after(harness, "t = ", " ")
}

/// Convex Sum's largest swing and its swing at the end, in degrees, from
/// its result line ("max swing 9.2 deg, 0.3 deg at the end").
fn convex_sum_swing_deg(harness: &Harness<'_, LabApp>) -> (f64, f64) {
    let line = label_starting(harness, "Convex Sum:");
    let read = |after: &str, before: &str| -> f64 {
        line.split(after)
            .nth(1)
            .and_then(|rest| rest.split(before).next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("no {after:?} in {line:?}"))
    };
    (
        read("max swing ", " deg"),
        read(" deg, ", " deg at the end"),
    )
}

/// Steps until Convex Sum is planned (met or not), or panics after `limit`.
fn until_convex_sum_planned(harness: &mut Harness<'_, LabApp>, limit: Duration) {
    let start = Instant::now();
    harness.step();
    while has_label_starting(harness, "Convex Sum: planning") {
        assert!(start.elapsed() < limit, "still replanning");
        harness.step();
    }
    assert!(
        has_label_starting(harness, "Convex Sum: met after")
            || has_label_starting(harness, "Convex Sum: did not meet"),
        "{:?}",
        labels(harness)
    );
}

/// Clicks the slider labelled `label` (its middle) and checks that Convex
/// Sum replans from the playback time on.
fn click_slider_replans(harness: &mut Harness<'_, LabApp>, label: &str) {
    let before = playback_time(harness);
    harness.get_by_role_and_label(Role::Slider, label).click();
    harness.step();
    assert!(
        has_label_starting(harness, "Convex Sum: planning"),
        "{label}: {:?}",
        labels(harness)
    );
    until_convex_sum_planned(harness, Duration::from_secs(120));
    assert!(playback_time(harness) >= before, "{label} rewound playback");
}

/// Moves the slider labelled `label` by `steps` arrow presses (negative: left).
fn nudge_slider(harness: &mut Harness<'_, LabApp>, label: &str, steps: i32) {
    harness
        .get_all_by_label(label)
        .next()
        .expect("the slider")
        .focus();
    harness.step();
    let key = if steps > 0 {
        egui::Key::ArrowRight
    } else {
        egui::Key::ArrowLeft
    };
    for _ in 0..steps.abs() {
        harness.key_press(key);
        harness.step();
    }
}

#[test]
fn learns_plans_plays_relearns_and_refuses_zero_vehicles() {
    let mut harness = open();
    assert!(has_label_starting(&harness, "Learning with Convex Sum"));
    step_until(&mut harness, "Learned in", Duration::from_secs(240));
    step_until(
        &mut harness,
        "Convex Sum: met after",
        Duration::from_secs(120),
    );
    // Playback advances while playing.
    let t0 = playback_time(&harness);
    for _ in 0..5 {
        harness.step();
    }
    assert!(playback_time(&harness) > t0, "playback did not advance");
    // RENDEZVOUS_PNG=path: play on to the meeting and save a screenshot.
    if let Ok(path) = std::env::var("RENDEZVOUS_PNG") {
        while playback_time(&harness) < 7.9 {
            harness.step();
        }
        let image = harness.render().expect("a rendered frame");
        image.save(&path).expect("the screenshot is written");
    }
    // The baselines plan on request, with Convex Sum's theta.
    assert!(
        !has_label_starting(&harness, "HOOT:"),
        "{:?}",
        labels(&harness)
    );
    harness.get_by_label("Also plan HOOT and Discrete").click();
    harness.step();
    harness.step();
    assert!(
        has_label_starting(&harness, "HOOT: planning"),
        "{:?}",
        labels(&harness)
    );
    step_until(
        &mut harness,
        "Convex Sum: met after",
        Duration::from_secs(60),
    );
    if let Ok(path) = std::env::var("RENDEZVOUS_PNG") {
        for _ in 0..40 {
            harness.step();
        }
        let image = harness.render().expect("a rendered frame");
        image
            .save(path.replace(".png", "_grids.png"))
            .expect("the screenshot is written");
    }
    // Beyond the paper: process noise set while playing replans every plan
    // from the playback time (what was flown is kept, playback goes on).
    click_slider_replans(&mut harness, "process noise sd");
    // Gusts, a lag and a longer cable (beyond the paper), Convex Sum alone:
    // the noiseless plan, then from mid-flight each disturbance replans.
    harness.get_by_label("Also plan HOOT and Discrete").click();
    harness.step();
    harness.get_by_label("No disturbances").click();
    until_convex_sum_planned(&mut harness, Duration::from_secs(120));
    assert!(
        has_label_starting(&harness, "Convex Sum: met after"),
        "{:?}",
        labels(&harness)
    );
    assert!(!has_label_starting(&harness, "HOOT:"));
    let calm_deg = convex_sum_swing_deg(&harness);
    harness.get_by_role_and_label(Role::Slider, "t (s)").click();
    harness.step();
    let mid_s = playback_time(&harness);
    assert!(mid_s > 1.0, "t = {mid_s}");
    click_slider_replans(&mut harness, "gust sd (m/s^2)");
    let gusty_deg = convex_sum_swing_deg(&harness);
    // The flight so far holds the largest swing (the start's acceleration);
    // the gusts keep the loads swinging where the calm plan had damped them.
    assert!(
        gusty_deg.0 >= calm_deg.0 && gusty_deg.1 > calm_deg.1,
        "1 m/s^2 gusts on the loads: swing (max, end) {gusty_deg:?} deg, calm {calm_deg:?} deg"
    );
    click_slider_replans(&mut harness, "plant cable (m), learned 0.62");
    harness.get_by_label("actuator lag").click();
    harness.step();
    assert!(
        has_label_starting(&harness, "Convex Sum: planning"),
        "{:?}",
        labels(&harness)
    );
    until_convex_sum_planned(&mut harness, Duration::from_secs(120));
    if let Ok(path) = std::env::var("RENDEZVOUS_PNG") {
        for _ in 0..40 {
            harness.step();
        }
        let image = harness.render().expect("a rendered frame");
        image
            .save(path.replace(".png", "_disturbed.png"))
            .expect("the screenshot is written");
    }
    harness.get_by_label("No disturbances").click();
    harness.get_by_label("Also plan HOOT and Discrete").click();
    harness.step();
    // N = 2 re-learns: d_u = 8, the grids are skipped.
    nudge_slider(&mut harness, "aerial vehicles N", 1);
    assert!(
        has_label_starting(&harness, "d_x = 26, d_u = 8"),
        "{:?}",
        labels(&harness)
    );
    assert!(has_label_starting(&harness, "Learning with Convex Sum"));
    step_until(&mut harness, "Learned in", Duration::from_secs(240));
    assert!(
        has_label_starting(&harness, "Skipped: Discrete takes"),
        "{:?}",
        labels(&harness)
    );
    assert!(has_label_starting(&harness, "Skipped: HOOT takes"));
    if let Ok(path) = std::env::var("RENDEZVOUS_PNG") {
        step_until(
            &mut harness,
            "Convex Sum: met after",
            Duration::from_secs(120),
        );
        for _ in 0..600 {
            harness.step();
        }
        let image = harness.render().expect("a rendered frame");
        image
            .save(path.replace(".png", "_n2.png"))
            .expect("the screenshot is written");
    }
    // N = 0 is refused with the core's reason, no panic.
    nudge_slider(&mut harness, "aerial vehicles N", -2);
    assert!(
        has_label_starting(
            &harness,
            "Refused: a rendezvous needs at least one aerial vehicle"
        ),
        "{:?}",
        labels(&harness)
    );
}
