//! Table 2 of the paper (min and max of the gain dQ and of the distance du
//! from the optimum, per axial policy) for the grid on screen, beside the
//! paper's values ([`PAPER_TABLE2`]).

use super::palette::policy_label_ui;
use crate::experiment::table2::{Table2Row, PAPER_TABLE2};

/// The heading above the table; tests find the table by it.
pub const HEADING: &str = "Table 2 for these parameters, beside the paper's";

/// Draws Table 2: for each policy a row "ours" (from `ours`, `None` when
/// no cell of the grid is elliptic) and a row "paper".
pub fn table2_ui(ui: &mut egui::Ui, ours: Option<&[Table2Row; 3]>) {
    ui.strong(HEADING);
    egui::Grid::new("table2")
        .striped(true)
        .spacing([14.0, 3.0])
        .show(ui, |ui| {
            for head in ["policy", "", "min dQ", "max dQ", "min du", "max du"] {
                ui.strong(head);
            }
            ui.end_row();
            for (k, paper) in PAPER_TABLE2.iter().enumerate() {
                policy_label_ui(ui, paper.policy);
                ui.label("ours");
                match ours {
                    Some(rows) => {
                        let r = rows[k];
                        for v in [r.min_dq, r.max_dq, r.min_du, r.max_du] {
                            ui.label(format!("{v:.2}"));
                        }
                    }
                    None => {
                        ui.label("no elliptic cell");
                    }
                }
                ui.end_row();
                ui.label("");
                ui.weak("paper");
                for v in [paper.min_dq, paper.max_dq, paper.min_du, paper.max_du] {
                    ui.weak(format!("{v:.2}"));
                }
                ui.end_row();
            }
        });
    ui.weak("Over the elliptic cells of the grid shown; dQ = Q(h) - Q(0), du = |h - u*|.");
}
