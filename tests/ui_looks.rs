//! Every panel at a desktop size (1280 x 800) and at a phone held upright
//! (390 x 844), rendered with wgpu and written to `target/looks/` for a
//! person to look at. On the phone the controls fold above the content
//! ("Show controls"); on the desktop they are a resizable side panel.
//!
//! Run with `cargo test --features ui-tests --test ui_looks`, then open
//! `target/looks/*.png`.

use cafvi_lab::app::{panels, LabApp, StartUp};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

const SIZES: [(&str, [f32; 2]); 2] = [("desktop", [1280.0, 800.0]), ("phone", [390.0, 844.0])];

fn open(hash: &str, size: [f32; 2]) -> Harness<'static, LabApp> {
    let start = StartUp {
        url_hash: Some(hash.to_owned()),
        ..StartUp::default()
    };
    let mut harness = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(1.0)
        .wgpu()
        .build_eframe(move |_cc| LabApp::from_start(panels(), start));
    // Let each panel's first work (grids, measurements, learning) show.
    harness.run_steps(40);
    harness
}

#[test]
fn every_panel_at_desktop_and_phone_size() {
    let out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/looks");
    std::fs::create_dir_all(&out).unwrap();
    let ids: Vec<&str> = panels().iter().map(|p| p.id()).collect();
    for id in ids {
        for (name, size) in SIZES {
            let mut harness = open(&format!("#{id}?"), size);
            let phone = name == "phone";
            assert_eq!(
                harness.query_by_label("Show controls").is_some(),
                phone,
                "{id} at {name}: the controls' toggle"
            );
            assert_eq!(
                harness.query_by_label("Resize panel").is_some(),
                !phone,
                "{id} at {name}: the side panel"
            );
            let image = harness.render().unwrap();
            assert_eq!(
                (image.width(), image.height()),
                (size[0] as u32, size[1] as u32)
            );
            image.save(out.join(format!("{id}-{name}.png"))).unwrap();
            if phone {
                harness.get_by_label("Show controls").click();
                harness.run_steps(3);
                harness.get_by_label("Hide controls");
                let image = harness.render().unwrap();
                image
                    .save(out.join(format!("{id}-{name}-controls.png")))
                    .unwrap();
            }
        }
    }
}

#[test]
fn a_long_note_wraps_on_a_phone_and_can_be_dismissed() {
    let mut harness = open("#learner?learn.gamma=2", [390.0, 844.0]);
    let note = harness.get_by_label_contains("learn.gamma=2 ignored");
    let rect = note.rect();
    assert!(
        rect.max.x <= 390.0,
        "the note runs off the screen: {rect:?}"
    );
    harness.get_by_label("Dismiss").click();
    harness.run_steps(2);
    assert!(harness
        .query_by_label_contains("learn.gamma=2 ignored")
        .is_none());
}
