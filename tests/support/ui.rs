//! What the egui_kittest tests share: the lab in a harness, and what it
//! shows read back through AccessKit.

use cafvi_lab::app::{panels, LabApp, Panel, StartUp};
use egui_kittest::kittest::NodeT;
use egui_kittest::Harness;

/// The lab with `panels`, started as `start`, in a `size` window at one
/// pixel per point, rendered with wgpu; no frame run yet.
pub fn lab(
    panels: Vec<Box<dyn Panel>>,
    start: StartUp,
    size: [f32; 2],
) -> Harness<'static, LabApp> {
    Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .wgpu()
        .build_eframe(move |_cc| LabApp::from_start(panels, start))
}

/// The registered panels started on the URL hash `hash`; no frame run yet.
pub fn lab_at(hash: &str, size: [f32; 2]) -> Harness<'static, LabApp> {
    let start = StartUp {
        url_hash: Some(hash.to_owned()),
        ..StartUp::default()
    };
    lab(panels(), start, size)
}

/// A start on `panel` with `settings` (JSON) stored for it.
pub fn stored(panel: &str, settings: &str) -> StartUp {
    StartUp {
        stored_state: Some(format!(
            r#"{{"version": 1, "panel": "{panel}", "panels": {{"{panel}": {settings}}}}}"#
        )),
        url_hash: Some(panel.into()),
    }
}

/// Every accessible label or text (a plain label's text is its value), in
/// the order drawn.
pub fn labels(harness: &Harness<'_, LabApp>) -> Vec<String> {
    harness
        .root()
        .children_recursive()
        .filter_map(|node| {
            let node = node.accesskit_node();
            node.label().or_else(|| node.value()).map(|l| l.to_string())
        })
        .collect()
}

/// The first label starting with `prefix`.
pub fn label_starting(harness: &Harness<'_, LabApp>, prefix: &str) -> String {
    labels(harness)
        .into_iter()
        .find(|l| l.starts_with(prefix))
        .unwrap_or_else(|| panic!("no label starts with {prefix:?}"))
}

/// Whether a label starts with `prefix`.
pub fn has_label_starting(harness: &Harness<'_, LabApp>, prefix: &str) -> bool {
    labels(harness).iter().any(|l| l.starts_with(prefix))
}

/// The number in the label that starts with `prefix`, up to `end`
/// (`"Iteration 12 / 300"` with `"Iteration "` and `" / "` is 12).
pub fn number_after(harness: &Harness<'_, LabApp>, prefix: &str, end: &str) -> f64 {
    let label = label_starting(harness, prefix);
    label[prefix.len()..]
        .split(end)
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("unreadable number in {label:?}"))
}

/// Runs frames until nothing is being learned or planned (at most
/// `max_frames`).
pub fn until_planned(harness: &mut Harness<'_, LabApp>, max_frames: usize) {
    for _ in 0..max_frames {
        harness.step();
        let busy = labels(harness)
            .iter()
            .any(|l| l.starts_with("Planning") || l.starts_with("Learning θ"));
        if !busy {
            return;
        }
    }
    panic!("still planning after {max_frames} frames");
}
