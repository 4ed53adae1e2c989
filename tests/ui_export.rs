//! Exports through egui_kittest: the CSV, JSON and PNG buttons of the
//! Learner, Scaling and Policies panels write their files (natively into
//! `$CAFVI_EXPORT_DIR`), with the table's rows and a picture of the plot's
//! size, and the top bar says where they went.
//!
//! Run with `cargo test --features ui-tests --test ui_export`.

use cafvi_lab::app::LabApp;
use cafvi_lab::table::Table;
use egui::Key;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use std::path::PathBuf;
use std::sync::OnceLock;

/// One export directory for the whole test binary (the variable is
/// process-wide); each test writes files of its own names.
fn export_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("cafvi-export-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // Set before any harness runs (every test calls this first).
        std::env::set_var("CAFVI_EXPORT_DIR", &dir);
        dir
    })
}

mod support;

fn open(hash: &str) -> Harness<'static, LabApp> {
    export_dir();
    let mut harness = support::ui::lab_at(hash, [1280.0, 900.0]);
    harness.run_steps(2);
    harness
}

fn read(name: &str) -> String {
    let path = export_dir().join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Clicks the `index`-th button with this label (the panels' export rows
/// share "CSV", "JSON" and "PNG").
fn click_nth(harness: &mut Harness<'_, LabApp>, label: &str, index: usize) {
    harness
        .get_all_by_label(label)
        .nth(index)
        .unwrap_or_else(|| panic!("no {label} button number {index}"))
        .click();
    harness.run_steps(3);
}

#[test]
fn the_learning_curve_exports_as_csv_json_and_png() {
    let mut harness = open("#learner?learn.n_s=40");
    for _ in 0..3 {
        harness.key_press(Key::Period);
        harness.run_steps(2);
    }
    click_nth(&mut harness, "CSV", 0);
    let csv = read("cafvi-learning-curve.csv");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "iteration,mean_v_s,fit_residual_rms");
    assert_eq!(lines.len(), 4, "{csv}");
    assert!(lines[3].starts_with("3,"), "{csv}");
    harness.get_by_label_contains("Saved ");

    click_nth(&mut harness, "JSON", 1);
    let theta: Table = serde_json::from_str(&read("cafvi-theta.json")).unwrap();
    assert_eq!(theta.columns.len(), 5, "{:?}", theta.columns);
    assert_eq!(theta.rows.len(), 4, "theta_0 and three iterations");

    click_nth(&mut harness, "PNG", 0);
    let png = std::fs::read(export_dir().join("cafvi-learning-curve.png")).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(png));
    let reader = decoder.read_info().unwrap();
    let (w, h) = (reader.info().width, reader.info().height);
    assert!(w > 400 && h > 100, "the plot's picture is {w} x {h}");
}

#[test]
fn the_fig3_grid_exports_one_row_per_cell() {
    let mut harness =
        open("#policies?coefficient_rotation.x.steps=11&coefficient_rotation.y.steps=9");
    for _ in 0..50 {
        if harness.query_all_by_label("CSV").next().is_some() {
            break;
        }
        harness.run_steps(2);
    }
    click_nth(&mut harness, "CSV", 0);
    let csv = read("cafvi-fig3-grid.csv");
    assert!(csv.starts_with("alpha_rad,c,eccentricity,manhattan,axial_sum,convex_sum\n"));
    assert_eq!(csv.lines().count(), 1 + 11 * 9);
    click_nth(&mut harness, "CSV", 1);
    let table2 = read("cafvi-table2.csv");
    assert_eq!(table2.lines().count(), 4, "{table2}");
}

/// A dropped file, as egui's integrations hand it over.
#[derive(Debug)]
struct Dropped {
    path: PathBuf,
}

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.path
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.path).map_err(|e| e.to_string())
    }
}

fn drop_file(harness: &mut Harness<'_, LabApp>, name: &str, bytes: &[u8]) {
    let path = export_dir().join(name);
    std::fs::write(&path, bytes).unwrap();
    harness
        .input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped { path }));
    harness.run_steps(3);
}

#[test]
fn a_saved_settings_file_dropped_back_restores_them_and_bad_files_are_refused() {
    let mut harness = open("#cargo?seed=5&speed=3.0&policies=convex-sum");
    harness.get_by_label("Help (F1)").click();
    harness.run_steps(2);
    harness.get_by_label("Save settings (JSON)").click();
    harness.run_steps(2);
    let saved = read("cafvi-cargo-settings.json");
    harness.get_by_label("Reset to paper defaults").click();
    harness.run_steps(2);
    assert_eq!(harness.state().url_hash(), "#cargo?");
    // From another panel: the file names its panel.
    harness.key_press(Key::Num1);
    harness.run_steps(2);
    drop_file(&mut harness, "settings-back.json", saved.as_bytes());
    assert_eq!(
        harness.state().url_hash(),
        "#cargo?policies=convex-sum&seed=5&speed=3.0"
    );
    harness.get_by_label_contains("Imported settings-back.json");

    // A settings object alone is for the panel shown; bad fields are noted.
    drop_file(&mut harness, "partial.json", br#"{"seed": 8, "speed": 99}"#);
    assert_eq!(harness.state().url_hash(), "#cargo?seed=8");
    harness.get_by_label_contains("speed=99 ignored");

    drop_file(&mut harness, "broken.json", b"{ not json");
    harness.get_by_label_contains("broken.json not imported: not JSON");
    let big = vec![b' '; cafvi_lab::app::import::MAX_IMPORT_BYTES + 10];
    drop_file(&mut harness, "big.json", &big);
    harness.get_by_label_contains("big.json not imported");
    harness.get_by_label_contains("more than the 1000000 bytes");
}

#[test]
fn a_dropped_theta_is_planned_with_in_the_cargo_panel() {
    let mut harness = open("#paper");
    let theta = br#"{"task": "cargo", "policy": "convex-sum", "seed": 4,
                     "theta": [-6.0, -0.1, -16.0, -0.05], "iterations": 9}"#;
    drop_file(&mut harness, "theta.json", theta);
    assert_eq!(harness.state().active_panel().map(|p| p.id), Some("cargo"));
    harness.get_by_label_contains("Planning with the imported θ");
    assert!(harness.state().url_hash().contains("source=learner-panel"));
    drop_file(&mut harness, "short.json", br#"{"theta": [-1, -2]}"#);
    harness.get_by_label_contains("theta has 2 components");
    drop_file(&mut harness, "nan.json", br#"{"theta": [-1, -2, "x", -4]}"#);
    harness.get_by_label_contains("not a list of finite numbers");
}
