//! The Paper panel: what the paper is, what CAFVI does, and where each part
//! of the paper lives in this lab.

use serde::{Deserialize, Serialize};

use super::paper_map::{Code, Kind, MapRow, PAPER_MAP};
use super::{Nav, Panel};

/// The paper's title.
pub const TITLE: &str =
    "Continuous Action Reinforcement Learning for Control-Affine Systems with Unknown Dynamics";
/// The paper's authors, in the paper's order.
pub const AUTHORS: &str =
    "Aleksandra Faust, Peter Ruymgaart, Molly Salman, Rafael Fierro, Lydia Tapia";
/// Where the paper appeared.
pub const VENUE: &str = "IEEE/CAA Journal of Automatica Sinica, vol. 1, no. 3, 2014";

/// The widest a cell of the map may be, in points; longer text wraps.
const MAP_CELL_WIDTH: f32 = 330.0;

/// The panel's sections, in order, for the "Go to" buttons.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Section {
    Paper,
    Method,
    Map,
}

impl Section {
    const ALL: [Self; 3] = [Self::Paper, Self::Method, Self::Map];

    fn heading(self) -> &'static str {
        match self {
            Self::Paper => "The paper",
            Self::Method => "What CAFVI does",
            Self::Map => "The paper in code",
        }
    }
}

/// Which kinds of row the map shows; kept between starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct PaperSettings {
    /// Show equations, propositions and the algorithm.
    pub show_method: bool,
    /// Show the baseline policies.
    pub show_baselines: bool,
    /// Show tables and figures.
    pub show_results: bool,
}

impl Default for PaperSettings {
    fn default() -> Self {
        Self {
            show_method: true,
            show_baselines: true,
            show_results: true,
        }
    }
}

impl PaperSettings {
    fn shows(&self, kind: Kind) -> bool {
        match kind {
            Kind::Method => self.show_method,
            Kind::Baseline => self.show_baselines,
            Kind::Result => self.show_results,
        }
    }
}

/// The Paper panel.
#[derive(Debug, Default)]
pub struct PaperPanel {
    settings: PaperSettings,
    /// A section to scroll to in the next `content_ui`.
    scroll_to: Option<Section>,
}

/// The method in seven steps: a title, what it says, and its formula.
const METHOD: [(&str, &str, &str); 7] = [
    (
        "The system (eq. 1)",
        "The next state is affine in the input: a drift f plus g times u. Neither f nor g is \
         known; a simulator (the generative model) answers where one step from a state with an \
         input leads. The input lies in a box U around 0.",
        "x' = f(x) + g(x) u",
    ),
    (
        "The value function (eq. 6-7)",
        "Features are squared task constraints, and the state value is their weighted sum. \
         With every θ_i negative, V is the negative of a Lyapunov function: its maximum, 0, is \
         at the goal.",
        "F_i(x) = (a_i^T x)^2,   V(x) = θ^T F(x) = x^T Λ x",
    ),
    (
        "Why quadratic (Prop. 3.1)",
        "The action value is the value of where the input leads. For any control-affine system \
         it is a quadratic in u, and when Λ is negative definite it has exactly one maximum: \
         picking the input becomes a small concave problem.",
        "Q(x, u) = V(f(x) + g(x) u)",
    ),
    (
        "One axis at a time (eq. 12)",
        "Along each input axis Q is a parabola. Three samples fix it (Lagrange interpolation); \
         its vertex, clamped to the axis bounds, is the axis maximum. Any three distinct \
         samples give the same answer: the policy is consistent.",
        "û_i = min(max(û_i*, l_i), u_i)",
    ),
    (
        "Combining the axes (eq. 13-15)",
        "Manhattan maximises along the axes in turn, each from the point found so far. Convex \
         Sum averages the independent axis maxima with weights λ_i = 1/d_u. Axial Sum takes \
         whichever of Convex Sum and the plain sum has the higher Q. A decision costs at most \
         3 d_u + 1 samples (Manhattan; Convex Sum 2 d_u + 2), where a grid of 13 points per \
         axis costs 13^d_u.",
        "Convex Sum: u = Σ_i λ_i û_i e_i",
    ),
    (
        "Learning (Algorithm 1)",
        "Start from θ = 0. In each iteration, for every sampled state, choose the input with \
         the policy, take one step in the simulator and form the target v; then fit θ to the \
         targets by least squares. Stop when θ no longer changes, or after a set number of \
         iterations.",
        "v = ρ(x) + γ θ^T F(x')",
    ),
    (
        "Viability (Theorem 3.2)",
        "A learned θ is trusted only if all its components are negative: then every step of \
         an admissible policy raises V and the system progresses to the goal. Otherwise the \
         run is not viable, and the lab says so wherever that θ is used.",
        "viable  if and only if  θ_i < 0 for every i",
    ),
];

impl PaperPanel {
    /// The map's rows that the current filter shows.
    fn shown_rows(&self) -> impl Iterator<Item = &'static MapRow> + '_ {
        PAPER_MAP.iter().filter(|row| self.settings.shows(row.kind))
    }

    /// A section heading, scrolled to when its "Go to" button was clicked.
    fn section_heading_ui(&mut self, ui: &mut egui::Ui, section: Section) {
        let response = ui.heading(section.heading());
        if self.scroll_to == Some(section) {
            response.scroll_to_me(Some(egui::Align::TOP));
            self.scroll_to = None;
        }
    }

    fn paper_ui(&mut self, ui: &mut egui::Ui) {
        self.section_heading_ui(ui, Section::Paper);
        ui.label(egui::RichText::new(TITLE).strong().size(18.0));
        ui.label(AUTHORS);
        ui.label(egui::RichText::new(VENUE).italics());
        ui.add_space(4.0);
        ui.label(
            "The paper learns controllers for constraint-balancing tasks (reach a goal fast \
             while keeping, say, a suspended load from swinging) on systems whose dynamics are \
             unknown. This lab re-implements it: each table and figure is produced by a command \
             or a panel here, and where the paper leaves a constant out, the lab states its \
             own choice.",
        );
    }

    fn method_ui(&mut self, ui: &mut egui::Ui) {
        self.section_heading_ui(ui, Section::Method);
        ui.label(
            "CAFVI, continuous action fitted value iteration, learns a value function from \
             samples and picks continuous inputs from it with a few samples per decision.",
        );
        for (number, (title, text, formula)) in METHOD.iter().enumerate() {
            ui.add_space(6.0);
            ui.label(egui::RichText::new(format!("{}. {title}", number + 1)).strong());
            ui.label(*text);
            ui.label(egui::RichText::new(*formula).monospace());
        }
    }

    fn map_ui(&mut self, ui: &mut egui::Ui, nav: &mut Nav<'_>) {
        self.section_heading_ui(ui, Section::Map);
        ui.label(
            "Each equation, table and figure, with the module that implements it and the panel \
             that shows it. A panel marked (coming) is not in the lab yet.",
        );
        ui.add_space(4.0);
        if self.shown_rows().next().is_none() {
            ui.weak("No rows: tick a kind under \"The map shows\".");
            return;
        }
        // Cells wrap at MAP_CELL_WIDTH, so a long "what" grows the row, not
        // the table; a window narrower than the table scrolls it sideways.
        egui::ScrollArea::horizontal()
            .id_salt("paper_map_scroll")
            .show(ui, |ui| {
                egui::Grid::new("paper_map")
                    .num_columns(4)
                    .striped(true)
                    .spacing([16.0, 6.0])
                    .max_col_width(MAP_CELL_WIDTH)
                    .show(ui, |ui| {
                        for header in ["In the paper", "What it is", "Code", "Panel"] {
                            ui.label(egui::RichText::new(header).strong());
                        }
                        ui.end_row();
                        for row in self.shown_rows() {
                            ui.label(row.paper);
                            ui.add(egui::Label::new(row.what).wrap());
                            code_ui(ui, row.code);
                            match row.panel {
                                Some(name) => nav.link_ui(ui, name),
                                None => {
                                    ui.weak("none yet");
                                }
                            }
                            ui.end_row();
                        }
                    });
            });
    }
}

/// A map row's code cell: the file, with its main item below it, or
/// "planned".
fn code_ui(ui: &mut egui::Ui, code: Code) {
    match code {
        Code::Module { path, item } => {
            ui.vertical(|ui| {
                ui.add(egui::Label::new(egui::RichText::new(path).monospace()).extend());
                if let Some(item) = item {
                    let item = egui::RichText::new(item).monospace().weak();
                    ui.add(egui::Label::new(item).extend());
                }
            });
        }
        Code::Planned => {
            ui.label(
                egui::RichText::new("planned, not built yet")
                    .italics()
                    .weak(),
            );
        }
    }
}

impl Panel for PaperPanel {
    fn name(&self) -> &'static str {
        "Paper"
    }

    fn id(&self) -> &'static str {
        "paper"
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.strong("Go to");
        for section in Section::ALL {
            if ui.button(section.heading()).clicked() {
                self.scroll_to = Some(section);
            }
        }
        ui.separator();
        ui.strong("The map shows");
        let count = |kind| PAPER_MAP.iter().filter(|row| row.kind == kind).count();
        let settings = &mut self.settings;
        ui.checkbox(
            &mut settings.show_method,
            format!("Method ({})", count(Kind::Method)),
        );
        ui.checkbox(
            &mut settings.show_baselines,
            format!("Baselines ({})", count(Kind::Baseline)),
        );
        ui.checkbox(
            &mut settings.show_results,
            format!("Results ({})", count(Kind::Result)),
        );
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, nav: &mut Nav<'_>) {
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| {
                // At most 820 points wide, and no wider than the screen (a phone).
                ui.set_max_width(ui.available_width().min(820.0));
                self.paper_ui(ui);
                ui.add_space(12.0);
                self.method_ui(ui);
                ui.add_space(12.0);
                self.map_ui(ui, nav);
            });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        self.settings = serde_json::from_value(settings).map_err(|err| err.to_string())?;
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(PaperSettings::default()).ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_round_trip_and_bad_settings_are_refused() {
        let mut panel = PaperPanel::default();
        panel.settings.show_results = false;
        let saved = panel.save_settings().unwrap();
        let mut restored = PaperPanel::default();
        restored.load_settings(saved).unwrap();
        assert_eq!(restored.settings, panel.settings);

        let err = restored
            .load_settings(serde_json::json!({"show_method": "yes"}))
            .unwrap_err();
        assert!(err.contains("invalid type"), "{err}");
    }

    #[test]
    fn the_filter_hides_the_unticked_kinds() {
        let mut panel = PaperPanel::default();
        assert_eq!(panel.shown_rows().count(), PAPER_MAP.len());
        panel.settings.show_method = false;
        panel.settings.show_baselines = false;
        assert!(panel.shown_rows().all(|row| row.kind == Kind::Result));
        assert!(panel.shown_rows().count() > 0);
        panel.settings.show_results = false;
        assert_eq!(panel.shown_rows().count(), 0);
    }
}
