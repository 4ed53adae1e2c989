//! The Policies panel: the paper's Fig. 3 live (Sec. 4.1). Four heat maps
//! over the grid of quadratics (the level sets' eccentricity and the gain
//! ratio of Manhattan, eq. 13, Axial Sum, eq. 15, and Convex Sum, eq. 14),
//! recomputed a few rows per frame as the sliders move; a second grid over
//! the ellipse's eccentricity and axis angle; a Fig. 2 view of the hovered
//! or clicked quadratic; and Table 2 beside the paper's.

use super::export::{png_button_ui, table_buttons_ui};
use super::fig2_view::Fig2Data;
use super::fig3_job::Fig3Job;
use super::frame_stats::work_budget;
use super::heatmap::{colour_bar_ui, grid_image, HeatMap};
use super::policies_controls::{self, PoliciesSettings};
use super::table2_view::table2_ui;
use super::{Nav, Panel};
use crate::experiment::fig3::{Fig3, Fig3Axes, Fig3Cell, FIG3_POLICIES};
use crate::experiment::table2::{table2, Table2Row};
use crate::policy::InputBox;
use crate::table::{number, Table};
use egui::{TextureHandle, TextureOptions, Vec2};
use web_time::Duration;

/// The titles of the four maps, as in the paper's Fig. 3 (a)-(d).
const TITLES: [&str; 4] = [
    "(a) eccentricity",
    "(b) Manhattan gain ratio",
    "(c) Axial Sum gain ratio",
    "(d) Convex Sum gain ratio",
];

/// The accessible name of map `k`'s picture (tests find the maps by it).
pub fn map_name(k: usize) -> String {
    format!("heat map {}", TITLES[k])
}

/// The tooltip's line for policy `k`'s gain ratio.
pub fn gain_ratio_line(k: usize, cell: &Fig3Cell) -> String {
    let label = FIG3_POLICIES[k].label();
    match cell.outcomes[k].gain_ratio {
        Some(g) => format!("{label} gain ratio {g:.3}"),
        None => format!("{label} gain ratio undefined (u* = 0)"),
    }
}

/// How the grid's axes read for a person: the cell's position in words.
fn where_label(axes: Fig3Axes, x: f64, y_rad: f64) -> String {
    match axes {
        Fig3Axes::CoefficientRotation => format!("c = {x:.2}, α = {:.1}°", y_rad.to_degrees()),
        Fig3Axes::EccentricityRotation => {
            format!("eccentricity {x:.3}, major axis {:.1}°", y_rad.to_degrees())
        }
    }
}

/// A complete grid on screen, with what is derived from it.
struct Shown {
    grid: Fig3,
    bounds: InputBox,
    table2: Option<[Table2Row; 3]>,
    elliptic: usize,
    textures: Option<[TextureHandle; 4]>,
}

impl Shown {
    fn new(grid: Fig3) -> Option<Self> {
        let bounds = grid.params.validate().ok()?;
        Some(Self {
            table2: table2(&grid),
            elliptic: grid.cells.iter().flatten().count(),
            grid,
            bounds,
            textures: None,
        })
    }

    fn textures(&mut self, ctx: &egui::Context) -> &[TextureHandle; 4] {
        let grid = &self.grid;
        self.textures.get_or_insert_with(|| {
            let (nx, ny) = (grid.params.x.steps, grid.params.y.steps);
            std::array::from_fn(|k| {
                let image = grid_image(nx, ny, |ix, iy| {
                    let cell = grid.cell(ix, iy)?;
                    if k == 0 {
                        Some(cell.eccentricity)
                    } else {
                        cell.outcomes[k - 1].gain_ratio
                    }
                });
                ctx.load_texture(format!("fig3 map {k}"), image, TextureOptions::NEAREST)
            })
        })
    }

    /// The Fig. 2 view's caption: the grid values, and the eccentricity
    /// where it is not one of them.
    fn fig2_label(&self, at: [usize; 2], cell: &Fig3Cell) -> String {
        match self.grid.params.axes {
            Fig3Axes::CoefficientRotation => {
                format!(
                    "{}, eccentricity {:.3}",
                    self.where_label(at),
                    cell.eccentricity
                )
            }
            Fig3Axes::EccentricityRotation => self.where_label(at),
        }
    }

    fn where_label(&self, [ix, iy]: [usize; 2]) -> String {
        let p = &self.grid.params;
        where_label(p.axes, p.x.value(ix), p.y.value(iy))
    }
}

/// The Policies panel.
#[derive(Default)]
pub struct PoliciesPanel {
    settings: PoliciesSettings,
    job: Option<Fig3Job>,
    shown: Option<Shown>,
    /// Why the current parameters cannot be computed.
    error: Option<String>,
    /// The clicked cell; the Fig. 2 view shows it when no cell is hovered.
    pinned: Option<[usize; 2]>,
    /// The cell hovered last frame.
    hovered: Option<[usize; 2]>,
    /// The Fig. 2 view and the cell it is for.
    fig2: Option<([usize; 2], Fig2Data)>,
}

impl PoliciesPanel {
    /// Starts a grid when the parameters differ from those on screen or in
    /// progress; notes the reason when they are invalid.
    fn follow_settings(&mut self) {
        let params = self.settings.current();
        let target = self
            .job
            .as_ref()
            .map(Fig3Job::params)
            .or(self.shown.as_ref().map(|s| &s.grid.params));
        if target == Some(params) {
            return;
        }
        match Fig3Job::new(params) {
            Ok(job) => {
                self.job = Some(job);
                self.error = None;
            }
            Err(e) => {
                self.job = None;
                self.error = Some(e.to_string());
            }
        }
    }

    /// The cell the Fig. 2 view shows: hovered, else clicked, else one with
    /// a visibly imperfect Manhattan choice (a quarter across, two thirds up).
    fn fig2_cell(&self) -> Option<[usize; 2]> {
        let shown = self.shown.as_ref()?;
        let (nx, ny) = (shown.grid.params.x.steps, shown.grid.params.y.steps);
        let inside = |c: &[usize; 2]| c[0] < nx && c[1] < ny;
        self.hovered
            .filter(inside)
            .or(self.pinned.filter(inside))
            .or(Some([nx / 4, ny * 2 / 3]))
    }

    fn status_ui(&self, ui: &mut egui::Ui) {
        if let Some(error) = &self.error {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!("Parameters not usable: {error}"),
            );
            if self.shown.is_some() {
                ui.weak("Showing the last grid that could be computed.");
            }
        }
        if let Some(job) = &self.job {
            let (done, all) = job.progress();
            let note = if self.shown.is_some() {
                " (the previous grid is shown until then)"
            } else {
                ""
            };
            ui.label(format!("Computing the grid: {done} of {all} rows{note}"));
        }
        if let Some(shown) = &self.shown {
            let p = &shown.grid.params;
            ui.weak(format!(
                "{} × {} grid, {} elliptic cells; white: not an elliptic paraboloid (no maximum). \
                 Hover a cell for its numbers, click to pin it below.",
                p.x.steps, p.y.steps, shown.elliptic
            ));
        }
    }

    /// The maps and the colour bar; updates the hovered and pinned cells.
    fn maps_ui(&mut self, ui: &mut egui::Ui) {
        let marked = self.fig2_cell();
        let Some(shown) = self.shown.as_mut() else {
            return;
        };
        let textures = shown.textures(ui.ctx()).clone();
        let shown = &*shown;
        let p = &shown.grid.params;
        let (x_label, y_label) = match p.axes {
            Fig3Axes::CoefficientRotation => ("c", "α (deg)"),
            Fig3Axes::EccentricityRotation => ("eccentricity", "major axis (deg)"),
        };
        let bar_width = 80.0;
        // Two maps a row, or one where two would be under 200 points wide
        // (a phone held upright).
        let per_row = if (ui.available_width() - bar_width) / 2.0 - 8.0 >= 200.0 {
            2
        } else {
            1
        };
        let width = ((ui.available_width() - bar_width) / per_row as f32 - 8.0).max(160.0);
        let size = Vec2::new(width, (width * 0.42).clamp(140.0, 200.0));
        let mut hovered = None;
        let mut clicked = None;
        for row in 0..4 / per_row {
            ui.horizontal(|ui| {
                for k in (per_row * row)..(per_row * (row + 1)) {
                    let map = HeatMap {
                        title: TITLES[k],
                        texture: &textures[k],
                        cells: [p.x.steps, p.y.steps],
                        x_range: [p.x.min, p.x.max],
                        y_range: [p.y.min.to_degrees(), p.y.max.to_degrees()],
                        x_label,
                        y_label,
                        y_degrees: true,
                        marked,
                        accessible_name: map_name(k),
                    };
                    let out = map.ui(ui, size);
                    if let Some(at) = out.hovered {
                        hovered = Some(at);
                        let cell = shown.grid.cell(at[0], at[1]);
                        out.response.on_hover_ui_at_pointer(|ui| {
                            tooltip_ui(ui, &shown.where_label(at), cell)
                        });
                    }
                    clicked = clicked.or(out.clicked);
                }
                if row == 0 {
                    colour_bar_ui(ui, size.y, "ratio / ecc.");
                }
            });
        }
        self.hovered = hovered;
        if clicked.is_some() {
            self.pinned = clicked;
        }
    }

    /// Export buttons: the grid and Table 2 as CSV or JSON, the maps as PNG.
    fn export_ui(&self, ui: &mut egui::Ui, maps: egui::Rect) {
        let Some(shown) = &self.shown else {
            return;
        };
        ui.horizontal_wrapped(|ui| {
            ui.weak("Export: the grid");
            table_buttons_ui(ui, "fig3-grid", || shown.grid.table());
            ui.weak("the maps");
            png_button_ui(ui, "fig3-maps", maps);
            if let Some(rows) = &shown.table2 {
                ui.weak("Table 2");
                table_buttons_ui(ui, "table2", || table2_table(rows));
            }
        });
    }

    /// The Fig. 2 view of the hovered or pinned cell, its numbers and Table 2.
    fn details_ui(&mut self, ui: &mut egui::Ui) {
        let at = self.fig2_cell();
        let Some(shown) = &self.shown else {
            return;
        };
        let cell = at.and_then(|[ix, iy]| shown.grid.cell(ix, iy).map(|c| ([ix, iy], c)));
        match cell {
            Some((at, cell)) => {
                if self
                    .fig2
                    .as_ref()
                    .is_none_or(|(was, data)| *was != at || data.cell != *cell)
                {
                    self.fig2 = Some((
                        at,
                        Fig2Data::new(cell, &shown.bounds, shown.fig2_label(at, cell)),
                    ));
                }
            }
            None => self.fig2 = None,
        }
        let source = if self.hovered.is_some() {
            "hovered"
        } else if self.pinned.is_some() {
            "clicked"
        } else {
            "example"
        };
        // Beside each other, or stacked on a narrow screen.
        let layout = if ui.available_width() >= 700.0 {
            egui::Layout::left_to_right(egui::Align::Min)
        } else {
            egui::Layout::top_down(egui::Align::Min)
        };
        ui.with_layout(layout, |ui| {
            ui.vertical(|ui| {
                ui.strong(format!("Fig. 2: the {source} cell's Q over the input box"));
                match &self.fig2 {
                    Some((_, data)) => {
                        data.plot_ui(ui, Vec2::new(330.0_f32.min(ui.available_width()), 300.0))
                    }
                    None => {
                        ui.label("This cell is not an elliptic paraboloid: Q has no maximum.");
                    }
                }
            });
            ui.vertical(|ui| {
                if let Some((_, data)) = &self.fig2 {
                    data.numbers_ui(ui);
                    ui.weak(
                        "In the plot: grey, level sets of Q; dashed, the level of Q(0) (gain 0); \
                         frame, the box U; diamond, u*; filled squares, each policy's choice h; \
                         rings, the samples of Q it took.",
                    );
                    ui.add_space(10.0);
                }
                table2_ui(ui, shown.table2.as_ref());
            });
        });
    }
}

/// Table 2 (ours, over the grid shown) as a table.
fn table2_table(rows: &[Table2Row; 3]) -> Table {
    let mut table = Table::new(&["policy", "min_dq", "max_dq", "min_du", "max_du"]);
    for row in rows {
        table.push(vec![
            row.policy.label().into(),
            number(row.min_dq),
            number(row.max_dq),
            number(row.min_du),
            number(row.max_du),
        ]);
    }
    table
}

/// The tooltip of a hovered cell: where it is, its eccentricity and the
/// three gain ratios.
fn tooltip_ui(ui: &mut egui::Ui, where_label: &str, cell: Option<&Fig3Cell>) {
    ui.label(where_label);
    match cell {
        Some(cell) => {
            ui.label(format!("eccentricity {:.3}", cell.eccentricity));
            for (k, kind) in FIG3_POLICIES.into_iter().enumerate() {
                ui.colored_label(super::palette::policy_color(kind), gain_ratio_line(k, cell));
            }
            ui.weak("Click to pin it in the Fig. 2 view.");
        }
        None => {
            ui.label("not an elliptic paraboloid: no maximum");
        }
    }
}

impl Panel for PoliciesPanel {
    fn name(&self) -> &'static str {
        "Policies"
    }

    fn id(&self) -> &'static str {
        "policies"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        self.follow_settings();
        let Some(job) = self.job.as_mut() else {
            return;
        };
        if job.step(work_budget(ctx)) {
            if let Some(grid) = self.job.take().and_then(Fig3Job::finish) {
                self.shown = Shown::new(grid);
            }
        } else {
            // A delayed repaint, not an immediate one: the work goes on
            // frame after frame, and a test harness still sees the UI settle.
            ctx.request_repaint_after(Duration::from_millis(1));
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        policies_controls::controls_ui(ui, &mut self.settings);
        if let Some(error) = &self.error {
            ui.colored_label(ui.visuals().error_fg_color, error);
        }
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| {
                ui.heading("Fig. 3: how close each axial policy comes to the optimum");
                self.status_ui(ui);
                let maps = ui.scope(|ui| self.maps_ui(ui)).response.rect;
                self.export_ui(ui, maps);
                ui.separator();
                self.details_ui(ui);
            });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        let mut settings: PoliciesSettings =
            serde_json::from_value(settings).map_err(|e| e.to_string())?;
        settings.normalise();
        self.settings = settings;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(PoliciesSettings::default()).ok()
    }

    fn settings_problem(&self) -> Option<String> {
        self.settings.problem()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_round_trip_and_bad_ones_are_refused() {
        let mut panel = PoliciesPanel::default();
        panel.settings.view = Fig3Axes::EccentricityRotation;
        panel.settings.eccentricity_rotation.d = 3.0;
        let saved = panel.save_settings().unwrap();
        let mut other = PoliciesPanel::default();
        other.load_settings(saved).unwrap();
        assert_eq!(other.settings, panel.settings);
        assert!(other
            .load_settings(serde_json::json!({ "view": "sideways" }))
            .is_err());
        assert_eq!(other.settings, panel.settings);
    }

    #[test]
    fn stored_grids_get_their_own_axes() {
        let mut panel = PoliciesPanel::default();
        let stored =
            serde_json::json!({ "coefficient_rotation": { "axes": "eccentricity_rotation" } });
        panel.load_settings(stored).unwrap();
        assert_eq!(
            panel.settings.coefficient_rotation.axes,
            Fig3Axes::CoefficientRotation
        );
    }

    #[test]
    fn invalid_parameters_keep_the_last_grid_and_say_why() {
        let mut panel = PoliciesPanel::default();
        panel.settings.coefficient_rotation.x.steps = 11;
        panel.settings.coefficient_rotation.y.steps = 9;
        let ctx = egui::Context::default();
        while panel.shown.is_none() {
            panel.logic(&ctx);
        }
        panel.settings.coefficient_rotation.a = f64::NAN;
        panel.logic(&ctx);
        assert!(
            panel
                .error
                .as_deref()
                .is_some_and(|e| e.contains("a must be finite")),
            "{:?}",
            panel.error
        );
        assert!(panel.job.is_none());
        assert_eq!(panel.shown.as_ref().unwrap().grid.params.x.steps, 11);
    }
}
