//! The Policies and Scaling panels driven through egui_kittest: a slider
//! change recomputes Fig. 3 and Table 2, a hovered cell shows its gain
//! ratios (checked against the core), a click pins the Fig. 2 view, invalid
//! parameters show the core's reason, and Fig. 4 is measured frame by frame.
//!
//! Run with `cargo test --features ui-tests --test ui_policies`.
#![cfg(feature = "gui")]

use cafvi_lab::app::{panels, LabApp, StartUp};
use cafvi_lab::experiment::fig3::{self, evaluate, Fig3Params};
use cafvi_lab::experiment::fig4;
use cafvi_lab::experiment::table2::table2;
use cafvi_lab::policy::PolicyKind;
use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;

/// The heading above the panel's Table 2.
const TABLE2_HEADING: &str = "Table 2 for these parameters, beside the paper's";

fn harness(hash: &str) -> Harness<'static, LabApp> {
    let start = StartUp {
        url_hash: Some(hash.to_owned()),
        ..StartUp::default()
    };
    let mut harness = Harness::builder()
        .with_size([1280.0, 900.0])
        .with_pixels_per_point(1.0)
        .wgpu()
        .build_eframe(move |_cc| LabApp::from_start(panels(), start));
    harness.run();
    harness
}

/// Every accessible label, in the order the widgets were drawn.
fn labels(harness: &Harness<'_, LabApp>) -> Vec<String> {
    harness
        .root()
        .children_recursive()
        .filter_map(|node| {
            let node = node.accesskit_node();
            // AccessKit keeps a label widget's text in its value.
            if node.role() == Role::Label {
                node.value()
            } else {
                node.label()
            }
        })
        .collect()
}

/// Runs frames until no grid is being computed (at most `frames`).
fn until_grid_done(harness: &mut Harness<'_, LabApp>, frames: usize) {
    for _ in 0..frames {
        harness.step();
        if harness
            .query_by_label_contains("Computing the grid")
            .is_none()
        {
            harness.run();
            return;
        }
    }
    panic!("the grid was not done after {frames} frames");
}

/// The "ours" numbers of Table 2 as shown, three rows of four.
fn table2_shown(harness: &Harness<'_, LabApp>) -> Vec<String> {
    let all = labels(harness);
    let start = all
        .iter()
        .position(|l| l == TABLE2_HEADING)
        .expect("Table 2 is shown");
    let mut ours = Vec::new();
    let mut rest = all[start..].iter();
    while let Some(label) = rest.next() {
        if label == "ours" {
            ours.extend(rest.by_ref().take(4).cloned());
        }
        if ours.len() == 12 {
            break;
        }
    }
    ours
}

/// Table 2 from the core for `params`, formatted as the panel does.
fn table2_expected(params: &Fig3Params) -> Vec<String> {
    let grid = fig3::compute(params, |_| ()).unwrap();
    table2(&grid)
        .unwrap()
        .iter()
        .flat_map(|r| [r.min_dq, r.max_dq, r.min_du, r.max_du])
        .map(|v| format!("{v:.2}"))
        .collect()
}

/// A smaller grid than the paper's, so that a debug build computes it fast.
fn small_grid(harness: &mut Harness<'_, LabApp>) -> Fig3Params {
    harness
        .get_by_role_and_label(Role::Slider, "columns")
        .set_value_accesskit(41.0);
    harness
        .get_by_role_and_label(Role::Slider, "rows")
        .set_value_accesskit(37.0);
    // The new grid takes frames of work within the frame budget: step, not run.
    harness.step();
    until_grid_done(harness, 2000);
    let mut params = Fig3Params::default();
    params.x.steps = 41;
    params.y.steps = 37;
    params
}

#[test]
fn the_policies_panel_reacts_to_a_slider_change() {
    let mut harness = harness("#policies");
    assert_eq!(
        harness.state().active_panel().map(|p| p.id),
        Some("policies")
    );
    until_grid_done(&mut harness, 5000);
    // The paper's grid: Manhattan's smallest gain is SPEC's 5.00.
    let before = table2_shown(&harness);
    assert_eq!(before, table2_expected(&Fig3Params::default()));
    assert_eq!(before[0], "5.00");

    let mut params = small_grid(&mut harness);
    assert_eq!(table2_shown(&harness), table2_expected(&params));

    harness
        .get_by_role_and_label(Role::Slider, "d")
        .set_value_accesskit(2.0);
    harness.step();
    until_grid_done(&mut harness, 2000);
    params.d = 2.0;
    let after = table2_shown(&harness);
    assert_eq!(after, table2_expected(&params));
    assert_ne!(after, before);
    harness.get_by_label_contains("41 × 37 grid");
}

#[test]
fn the_policies_panel_reacts_to_a_hovered_cell() {
    let mut harness = harness("#policies");
    until_grid_done(&mut harness, 5000);
    let params = small_grid(&mut harness);
    let (ix, iy) = (10, 24); // c = -4, alpha = 27.5 deg
    let bounds = params.validate().unwrap();
    let cell = evaluate(
        &params.quadratic(params.x.value(ix), params.y.value(iy)),
        &bounds,
    )
    .expect("an elliptic cell");

    let map = harness
        .get_by_label("heat map (b) Manhattan gain ratio")
        .rect();
    let (nx, ny) = (params.x.steps as f32, params.y.steps as f32);
    let at = egui::pos2(
        map.left() + (ix as f32 + 0.5) / nx * map.width(),
        map.bottom() - (iy as f32 + 0.5) / ny * map.height(),
    );
    assert!(harness
        .query_by_label_contains("Manhattan gain ratio 0")
        .is_none());
    harness.hover_at(at);
    harness.run_steps(4); // past egui's tooltip delay
    harness.get_by_label(&format!(
        "c = {:.2}, α = {:.1}°",
        params.x.value(ix),
        params.y.value(iy).to_degrees()
    ));
    harness.get_by_label(&format!("eccentricity {:.3}", cell.eccentricity));
    for (k, name) in ["Manhattan", "Axial Sum", "Convex Sum"].iter().enumerate() {
        let g = cell.outcomes[k].gain_ratio.expect("u* is not 0");
        harness.get_by_label(&format!("{name} gain ratio {g:.3}"));
    }
    harness.get_by_label("Fig. 2: the hovered cell's Q over the input box");

    // A click pins the cell: the Fig. 2 view keeps it once the pointer leaves.
    for pressed in [true, false] {
        harness.event(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    harness.run();
    harness.remove_cursor();
    harness.run();
    harness.get_by_label("Fig. 2: the clicked cell's Q over the input box");
    let o = cell.optimum;
    harness.get_by_label_contains(&format!("u* = ({:.3}, {:.3})", o[0], o[1]));
}

#[test]
fn invalid_parameters_show_the_core_reason() {
    let mut harness = harness("#policies");
    until_grid_done(&mut harness, 5000);
    harness
        .get_by_role_and_label(Role::Slider, "c min")
        .set_value_accesskit(10.0);
    harness.run();
    assert!(
        harness
            .query_all_by_label_contains("x axis: need finite min < max")
            .count()
            >= 1
    );
    harness.get_by_label("Showing the last grid that could be computed.");
    // Table 2 of the last grid stays.
    assert_eq!(table2_shown(&harness)[0], "5.00");
}

#[test]
fn the_scaling_panel_shows_measurements_after_some_frames() {
    let mut harness = harness("#scaling");
    assert_eq!(
        harness.state().active_panel().map(|p| p.id),
        Some("scaling")
    );
    let progress = |harness: &Harness<'_, LabApp>| -> (usize, usize) {
        let label = labels(harness)
            .into_iter()
            .find(|l| l.starts_with("Measured "))
            .expect("progress shown");
        let numbers: Vec<usize> = label.split(' ').filter_map(|w| w.parse().ok()).collect();
        (numbers[0], numbers[1])
    };
    let (_, planned) = progress(&harness);
    // The CLI's plan: d_u up to 64 for the axial policies, 10^6 samples for the grids.
    let expected: usize = PolicyKind::PAPER
        .iter()
        .map(|&k| fig4::dimensions(k, 64, 1_000_000).len())
        .sum();
    assert_eq!(planned, expected);
    for _ in 0..400 {
        harness.step();
        if progress(&harness).0 >= 3 {
            break;
        }
    }
    let (done, _) = progress(&harness);
    assert!(done >= 3, "only {done} points measured");
    // Discrete at d_u = 1 is measured first: 13 samples, and a time.
    let all = labels(&harness);
    let row = (0..all.len() - 1)
        .find(|&i| all[i] == "Discrete" && all[i + 1] == "1")
        .expect("Discrete's first row");
    assert_eq!(all[row + 1], "1");
    assert_eq!(all[row + 2], "13");
    assert!(
        ["ns", "µs", "ms"]
            .iter()
            .any(|unit| all[row + 3].ends_with(unit)),
        "time shown as {:?}",
        all[row + 3]
    );
}
