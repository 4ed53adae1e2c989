//! The Policies panel's controls: Fig. 3's parameters (Sec. 4.1) as
//! sliders whose ranges keep NaN and infinities out. A combination the core
//! refuses (an empty range, a = 0 for the shape grid) is shown by the panel
//! with [`crate::experiment::fig3::Fig3Params::validate`]'s reason.

use crate::experiment::fig3::{Fig3Axes, Fig3Params, GridAxis};
use serde::{Deserialize, Serialize};
use std::ops::RangeInclusive;

/// The panel's settings: which grid is shown and the parameters of each.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PoliciesSettings {
    /// The grid shown: the paper's (c, alpha) or (eccentricity, axis angle).
    pub view: Fig3Axes,
    /// The parameters of the paper's Fig. 3 grid.
    pub coefficient_rotation: Fig3Params,
    /// The parameters of the shape grid.
    pub eccentricity_rotation: Fig3Params,
}

impl Default for PoliciesSettings {
    fn default() -> Self {
        Self {
            view: Fig3Axes::CoefficientRotation,
            coefficient_rotation: Fig3Params::default(),
            eccentricity_rotation: Fig3Params::eccentricity_rotation(),
        }
    }
}

impl PoliciesSettings {
    /// The parameters of the grid shown.
    pub fn current(&self) -> &Fig3Params {
        match self.view {
            Fig3Axes::CoefficientRotation => &self.coefficient_rotation,
            Fig3Axes::EccentricityRotation => &self.eccentricity_rotation,
        }
    }

    fn current_mut(&mut self) -> &mut Fig3Params {
        match self.view {
            Fig3Axes::CoefficientRotation => &mut self.coefficient_rotation,
            Fig3Axes::EccentricityRotation => &mut self.eccentricity_rotation,
        }
    }

    /// Why these settings cannot be shown: a grid the core refuses, or a
    /// resolution outside the sliders' 2..=401 (a URL may give any number).
    pub fn problem(&self) -> Option<String> {
        [&self.coefficient_rotation, &self.eccentricity_rotation]
            .into_iter()
            .find_map(|params| {
                if let Err(e) = params.validate() {
                    return Some(e.to_string());
                }
                [params.x.steps, params.y.steps]
                    .into_iter()
                    .find(|steps| !(2..=MAX_STEPS).contains(steps))
                    .map(|steps| {
                        format!("a grid takes 2 to {MAX_STEPS} steps per axis, got {steps}")
                    })
            })
    }

    /// Makes each grid's `axes` field match the grid it is stored as (a
    /// stored file may say otherwise).
    pub fn normalise(&mut self) {
        self.coefficient_rotation.axes = Fig3Axes::CoefficientRotation;
        self.eccentricity_rotation.axes = Fig3Axes::EccentricityRotation;
    }
}

/// A slider over `range` whose value stays finite: a NaN or an infinity typed
/// into its field leaves the value as it was. Returns whether it changed.
fn value_slider_ui(
    ui: &mut egui::Ui,
    value: &mut f64,
    range: RangeInclusive<f64>,
    text: &str,
) -> bool {
    let mut shown = *value;
    let changed = ui
        .add(
            egui::Slider::new(&mut shown, range)
                .text(text)
                .max_decimals(3),
        )
        .changed();
    if changed && shown.is_finite() {
        *value = shown;
        return true;
    }
    false
}

/// A slider in degrees over a value kept in radians; writes back only when
/// moved, so the radian value does not drift by rounding.
fn degrees_slider_ui(ui: &mut egui::Ui, radians: &mut f64, text: &str) -> bool {
    let mut degrees = radians.to_degrees();
    if value_slider_ui(ui, &mut degrees, -90.0..=90.0, text) {
        *radians = degrees.to_radians();
        return true;
    }
    false
}

/// The finest grid the panel computes, in steps per axis.
pub const MAX_STEPS: usize = 401;

fn steps_slider_ui(ui: &mut egui::Ui, axis: &mut GridAxis, text: &str) {
    let mut steps = axis.steps.clamp(2, MAX_STEPS);
    if ui
        .add(egui::Slider::new(&mut steps, 2..=MAX_STEPS).text(text))
        .changed()
    {
        axis.steps = steps;
    }
}

/// Draws the controls and edits `settings`.
pub fn controls_ui(ui: &mut egui::Ui, settings: &mut PoliciesSettings) {
    ui.heading("Fig. 3 grid");
    ui.radio_value(
        &mut settings.view,
        Fig3Axes::CoefficientRotation,
        "c and α (the paper's Fig. 3)",
    );
    ui.radio_value(
        &mut settings.view,
        Fig3Axes::EccentricityRotation,
        "eccentricity and axis angle",
    );
    let view = settings.view;
    let params = settings.current_mut();

    ui.separator();
    ui.strong("Q(u) = a u1² + b u1 u2 + c u2² + d u1 + e u2 + f");
    match view {
        Fig3Axes::CoefficientRotation => {
            ui.weak("b = (a - c) tan 2α (Sec. 4.1)");
            value_slider_ui(ui, &mut params.a, -20.0..=20.0, "a");
        }
        Fig3Axes::EccentricityRotation => {
            ui.weak("largest curvature |a|; a, b, c follow from the shape");
            value_slider_ui(ui, &mut params.a, -20.0..=20.0, "a (curvature |a|)");
        }
    }
    value_slider_ui(ui, &mut params.d, -50.0..=50.0, "d");
    value_slider_ui(ui, &mut params.e, -50.0..=50.0, "e");
    value_slider_ui(ui, &mut params.f, -50.0..=50.0, "f");

    // Teacher mode keeps the quadratic's coefficients only.
    super::teacher::advanced_ui(ui, |ui| {
        ui.separator();
        match view {
            Fig3Axes::CoefficientRotation => {
                ui.strong("c range");
                value_slider_ui(ui, &mut params.x.min, -30.0..=30.0, "c min");
                value_slider_ui(ui, &mut params.x.max, -30.0..=30.0, "c max");
                ui.strong("α range (deg)");
                degrees_slider_ui(ui, &mut params.y.min, "α min");
                degrees_slider_ui(ui, &mut params.y.max, "α max");
            }
            Fig3Axes::EccentricityRotation => {
                ui.strong("eccentricity range");
                value_slider_ui(ui, &mut params.x.min, 0.0..=0.999, "ecc. min");
                value_slider_ui(ui, &mut params.x.max, 0.0..=0.999, "ecc. max");
                ui.strong("major axis angle range (deg)");
                degrees_slider_ui(ui, &mut params.y.min, "angle min");
                degrees_slider_ui(ui, &mut params.y.max, "angle max");
            }
        }
        ui.strong("grid resolution");
        steps_slider_ui(ui, &mut params.x, "columns");
        steps_slider_ui(ui, &mut params.y, "rows");

        ui.separator();
        ui.strong("input box U = [-B, B]²");
        let mut bound = params.upper[0];
        if value_slider_ui(ui, &mut bound, 0.1..=20.0, "B") {
            params.lower = [-bound, -bound];
            params.upper = [bound, bound];
        }
    });
    super::teacher::hidden_note_ui(ui);

    ui.separator();
    if ui
        .button("Reset to SPEC's values")
        .on_hover_text("a = -5, d = 10, e = 5, f = 0, [-3, 3]² (SPEC section 4)")
        .clicked()
    {
        *params = match view {
            Fig3Axes::CoefficientRotation => Fig3Params::default(),
            Fig3Axes::EccentricityRotation => Fig3Params::eccentricity_rotation(),
        };
    }
}
