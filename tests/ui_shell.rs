//! The lab's shell driven through egui_kittest, rendered with wgpu (Mesa's
//! lavapipe where there is no GPU): it starts, every tab is found by its
//! label and shows its panel, the dark/light switch works, start-up problems
//! are shown as notes, and the Paper panel matches its snapshot.
//!
//! Update the snapshot after an intended change of the Paper panel with
//! `UPDATE_SNAPSHOTS=1 cargo test --features ui-tests --test ui_shell`, look at
//! `tests/snapshots/paper_panel.png`, and commit it.

use cafvi_lab::app::{panels, LabApp, Nav, Panel, StartUp, ThemeChoice};
use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

/// A second panel, so that switching tabs is seen to change something.
struct ProbePanel;

impl Panel for ProbePanel {
    fn name(&self) -> &'static str {
        "Probe"
    }

    fn id(&self) -> &'static str {
        "probe"
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.label("probe controls");
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        ui.label("probe content");
    }
}

fn harness(panels: Vec<Box<dyn Panel>>, start: StartUp) -> Harness<'static, LabApp> {
    harness_sized(panels, start, [1100.0, 760.0])
}

fn harness_sized(
    panels: Vec<Box<dyn Panel>>,
    start: StartUp,
    size: [f32; 2],
) -> Harness<'static, LabApp> {
    let mut harness = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .wgpu()
        .build_eframe(move |_cc| LabApp::from_start(panels, start));
    harness.run();
    harness
}

/// Clicks the top bar's tab with this label: a selectable button, unlike
/// a panel's own buttons, which may share a tab's label.
fn click_tab(harness: &Harness<'_, LabApp>, name: &str) {
    harness
        .get_by(|node| {
            node.role() == Role::Button
                && node.label().as_deref() == Some(name)
                && node.toggled().is_some()
        })
        .click();
}

fn with_probe() -> Vec<Box<dyn Panel>> {
    let mut all = panels();
    all.push(Box::new(ProbePanel));
    all
}

fn hash(hash: &str) -> StartUp {
    StartUp {
        url_hash: Some(hash.to_owned()),
        ..StartUp::default()
    }
}

#[test]
fn the_lab_starts_on_the_paper_panel() {
    let harness = harness(panels(), StartUp::default());
    assert_eq!(harness.state().active_panel().map(|p| p.id), Some("paper"));
    assert!(harness.state().notes().is_empty());
    harness.get_by_label_contains("Continuous Action Reinforcement Learning");
    harness.get_by_role_and_label(Role::Label, "The paper in code");
    // Every row of the map is built now (the rendezvous was the last).
    assert_eq!(
        harness.query_all_by_label("planned, not built yet").count(),
        0
    );
    // The map links each row to its panel where the lab has it, and says
    // "(coming)" where it has not.
    let registered: Vec<&str> = harness
        .state()
        .panel_infos()
        .iter()
        .map(|p| p.name)
        .collect();
    for name in [
        "Policies",
        "Scaling",
        "Learner",
        "Cargo delivery",
        "Rendezvous",
    ] {
        let links = harness
            .query_all_by_role_and_label(Role::Link, name)
            .count();
        let coming = harness
            .query_all_by_label(&format!("{name} (coming)"))
            .count();
        if registered.contains(&name) {
            assert!(
                links > 0 && coming == 0,
                "{name}: {links} links, {coming} coming"
            );
        } else {
            assert!(
                links == 0 && coming > 0,
                "{name}: {links} links, {coming} coming"
            );
        }
    }
}

#[test]
fn every_tab_is_found_by_its_label_and_shows_its_panel() {
    let mut harness = harness(with_probe(), hash("#probe"));
    assert_eq!(harness.state().active_panel().map(|p| p.id), Some("probe"));
    harness.get_by_label("probe content");

    let infos = harness.state().panel_infos().to_vec();
    assert!(infos.len() >= 2);
    for info in infos.iter().chain(infos.iter().rev()) {
        click_tab(&harness, info.name);
        // Steps, not `run`: a panel may keep repainting while it works.
        harness.run_steps(4);
        assert_eq!(harness.state().active_panel(), Some(*info));
        let probe_shown = harness.query_by_label("probe content").is_some();
        assert_eq!(
            probe_shown,
            info.id == "probe",
            "after clicking {}",
            info.name
        );
    }
    // The Paper panel is drawn only when its tab is selected.
    click_tab(&harness, "Paper");
    harness.run_steps(4);
    harness.get_by_role_and_label(Role::Label, "What CAFVI does");
}

#[test]
fn the_theme_switch_changes_the_colours() {
    let mut harness = harness(panels(), StartUp::default());
    assert_eq!(harness.ctx.theme(), egui::Theme::Dark);
    harness.get_by_label("Light").click();
    harness.run();
    assert_eq!(harness.state().theme(), ThemeChoice::Light);
    assert_eq!(harness.ctx.theme(), egui::Theme::Light);
    harness.get_by_label("Dark").click();
    harness.run();
    assert_eq!(harness.ctx.theme(), egui::Theme::Dark);
}

#[test]
fn start_up_problems_are_shown_as_notes_and_can_be_dismissed() {
    let start = StartUp {
        stored_state: Some("{ not json".to_owned()),
        url_hash: Some("#nonsense".to_owned()),
    };
    let mut harness = harness(panels(), start);
    assert_eq!(harness.state().active_panel().map(|p| p.id), Some("paper"));
    harness.get_by_label_contains("could not be read");
    harness.get_by_label_contains("no panel \"#nonsense\"");
    for _ in 0..2 {
        harness.get_all_by_label("Dismiss").next().unwrap().click();
        harness.run();
    }
    assert!(harness.state().notes().is_empty());
    assert!(harness.query_by_label("Dismiss").is_none());
}

#[test]
fn the_map_filter_hides_rows() {
    let mut harness = harness(panels(), StartUp::default());
    harness.get_by_label("Fig. 4");
    harness.get_by_label_contains("Results (").click();
    harness.run();
    assert!(harness.query_by_label("Fig. 4").is_none());
    harness.get_by_label("Eq. (12)");
}

/// The Paper panel alone, tall enough to show the whole map. Alone, so that
/// the picture does not change each time another panel lands (its tab, and
/// its rows of the map turning from "(coming)" into links); those are
/// checked by `the_lab_starts_on_the_paper_panel`.
#[test]
fn paper_panel_snapshot() {
    let paper_only: Vec<Box<dyn Panel>> = panels()
        .into_iter()
        .filter(|panel| panel.id() == "paper")
        .collect();
    let mut harness = harness_sized(paper_only, StartUp::default(), [1100.0, 1500.0]);
    harness.snapshot("paper_panel");
}
