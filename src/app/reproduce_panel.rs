//! The "Reproduce the paper" panel: one button per table and figure of the
//! paper. Each runs the experiment in the lab with the core's code (the
//! same as `cafvi`, [`super::reproduce_job`]), within the frame budget and
//! with a progress bar, and then shows ours beside the paper's number cell
//! by cell, each cell marked "within" or "outside" the paper's spread
//! ([`crate::experiment::paper_numbers::SPREAD_RULE`]). Where cells differ,
//! the reason is REPRODUCTION.md's own
//! ([`crate::experiment::paper_numbers::why_ours_differ`]).

use super::export::table_buttons_ui;
use super::fields::refusal_ui;
use super::frame_stats::work_budget;
use super::palette::{policy_checkboxes_ui, policy_label_ui};
use super::reproduce_job::{ReproduceJob, RunRequest};
use super::{Nav, Panel, RunCommand};
use crate::experiment::compare::Comparison;
use crate::experiment::paper_numbers::{why_ours_differ, Experiment, Verdict, SPREAD_RULE};
use crate::policy::PolicyKind;
use egui::{Color32, RichText};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The most trials per policy the slider offers (the paper's count).
pub const MAX_TRIALS: usize = 100;

/// The heading above a result; tests find a result by it.
pub fn result_heading(experiment: Experiment) -> String {
    format!("{}: ours beside the paper's", experiment.label())
}

/// The button that runs `experiment`.
pub fn button_label(experiment: Experiment) -> String {
    format!("Run {}", experiment.label())
}

/// The panel's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ReproduceSettings {
    /// Trials per policy for Table 3 and Fig. 5 (the paper: 100).
    pub trials: usize,
    /// The policies of Table 3, Fig. 5, Table 4 and the rendezvous.
    pub policies: Vec<PolicyKind>,
}

impl Default for ReproduceSettings {
    fn default() -> Self {
        Self {
            trials: 10,
            policies: PolicyKind::AXIAL.to_vec(),
        }
    }
}

/// The "Reproduce the paper" panel.
#[derive(Default)]
pub struct ReproducePanel {
    settings: ReproduceSettings,
    job: Option<ReproduceJob>,
    /// The last progress shown (the share done and what is under way).
    progress: (f32, String),
    results: BTreeMap<Experiment, (Comparison, f64)>,
    error: Option<String>,
}

impl ReproducePanel {
    /// Drops the run under way (the button Cancel, the key R).
    fn cancel(&mut self) {
        self.job = None;
        self.progress = (0.0, "cancelled".to_owned());
    }

    fn start(&mut self, experiment: Experiment) {
        let request = RunRequest {
            experiment,
            policies: self.settings.policies.clone(),
            trials: self.settings.trials,
        };
        match ReproduceJob::new(&request) {
            Ok(job) => {
                self.progress = job.progress();
                self.job = Some(job);
                self.error = None;
            }
            Err(reason) => {
                self.job = None;
                self.error = Some(format!("{}: {reason}", experiment.label()));
            }
        }
    }
}

impl Panel for ReproducePanel {
    fn name(&self) -> &'static str {
        "Reproduce"
    }

    fn id(&self) -> &'static str {
        "reproduce"
    }

    fn logic(&mut self, ctx: &egui::Context) {
        let Some(job) = &mut self.job else { return };
        match job.work(work_budget(ctx)) {
            Ok(Some(comparison)) => {
                let took = job.compute_s;
                self.results.insert(job.experiment(), (comparison, took));
                self.progress = (1.0, format!("{} done", job.experiment().label()));
                self.job = None;
            }
            Ok(None) => {
                self.progress = job.progress();
                ctx.request_repaint_after(std::time::Duration::from_millis(1));
            }
            Err(reason) => {
                self.error = Some(format!("{}: {reason}", job.experiment().label()));
                self.job = None;
            }
        }
    }

    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        ui.heading("Reproduce the paper");
        ui.label("Each button runs one table or figure here, with the same code as the cafvi command line, and compares ours with the paper's.");
        ui.separator();
        let s = &mut self.settings;
        ui.strong("Table 3 and Fig. 5");
        ui.add(egui::Slider::new(&mut s.trials, 1..=MAX_TRIALS).text("trials per policy"));
        ui.small(
            "The paper ran 100. Trial i learns with seed i and starts from its own point 3 m away.",
        );
        ui.strong("Policies (Tables 3, 4, Fig. 5, rendezvous)");
        policy_checkboxes_ui(ui, PolicyKind::PAPER, &mut s.policies);
        ui.small("Discrete and HOOT learn about 100 times slower than the axial policies: a minute or more per trial natively, longer in the browser. The rendezvous here runs the axial policies (a Discrete decision there takes 13^5 samples).");
        ui.separator();
        let running = self.job.is_some();
        for experiment in Experiment::ALL {
            let button = egui::Button::new(button_label(experiment));
            if ui
                .add_enabled(!running, button)
                .on_hover_text(format!("as {}", experiment.command()))
                .clicked()
            {
                self.start(experiment);
            }
        }
        if running && ui.button("Cancel").clicked() {
            self.cancel();
        }
    }

    fn content_ui(&mut self, ui: &mut egui::Ui, _nav: &mut Nav<'_>) {
        if let Some(reason) = &self.error {
            refusal_ui(ui, reason);
        }
        if let Some(job) = &self.job {
            ui.label(format!("Running {}", job.experiment().label()));
            let (share, what) = &self.progress;
            ui.add(egui::ProgressBar::new(*share).text(format!("{:.0} %  {what}", 100.0 * share)));
        } else if !self.progress.1.is_empty() {
            ui.weak(format!("Last run: {}", self.progress.1));
        }
        ui.weak(SPREAD_RULE);
        if self.results.is_empty() && self.job.is_none() {
            ui.label("Press a button on the left to run a table or figure.");
        }
        egui::ScrollArea::vertical()
            .auto_shrink([false, false])
            .show(ui, |ui| {
                for (experiment, (comparison, took_s)) in &self.results {
                    comparison_ui(ui, *experiment, comparison, *took_s);
                    ui.separator();
                }
            });
    }

    fn save_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(&self.settings).ok()
    }

    fn load_settings(&mut self, settings: serde_json::Value) -> Result<(), String> {
        let earlier = std::mem::replace(
            &mut self.settings,
            serde_json::from_value(settings).map_err(|e| e.to_string())?,
        );
        if let Some(problem) = self.settings_problem() {
            self.settings = earlier;
            return Err(problem);
        }
        Ok(())
    }

    fn default_settings(&self) -> Option<serde_json::Value> {
        serde_json::to_value(ReproduceSettings::default()).ok()
    }

    fn settings_problem(&self) -> Option<String> {
        let s = &self.settings;
        if !(1..=MAX_TRIALS).contains(&s.trials) {
            return Some(format!("trials must be in 1..={MAX_TRIALS}"));
        }
        s.policies
            .iter()
            .find(|k| !PolicyKind::PAPER.contains(k))
            .map(|k| format!("{} is not one of the paper's five policies", k.label()))
    }

    fn run_command(&mut self, command: RunCommand) -> bool {
        // R cancels the run under way; a run is not paused or stepped.
        let running = self.job.is_some();
        if running && command == RunCommand::Reset {
            self.cancel();
        }
        running && command == RunCommand::Reset
    }
}

/// The colour of a verdict's mark.
fn verdict_color(ui: &egui::Ui, verdict: Verdict) -> Color32 {
    let dark = ui.visuals().dark_mode;
    match (verdict, dark) {
        (Verdict::Within, true) => Color32::from_rgb(110, 200, 120),
        (Verdict::Within, false) => Color32::from_rgb(20, 120, 40),
        (Verdict::Outside, true) => Color32::from_rgb(240, 150, 70),
        (Verdict::Outside, false) => Color32::from_rgb(180, 70, 0),
        _ => ui.visuals().weak_text_color(),
    }
}

/// A REPRODUCTION.md passage up to this long is shown whole; a longer one
/// by the first sentence of each item, the whole behind a click.
const WHOLE_PASSAGE_CHARS: usize = 700;

/// The first sentence of each item of a REPRODUCTION.md passage.
fn short_note(passage: &str) -> String {
    passage
        .lines()
        .map(|line| match line.find(". ") {
            Some(end) => &line[..=end],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// One result: the table, ours over the paper's, each of ours marked; then
/// why ours differ where a cell is outside.
fn comparison_ui(ui: &mut egui::Ui, experiment: Experiment, comparison: &Comparison, took_s: f64) {
    ui.heading(result_heading(experiment));
    let within = comparison.count(Verdict::Within);
    let outside = comparison.count(Verdict::Outside);
    ui.label(format!(
        "{within} of {} judged cells within the paper's spread, {outside} outside (computed in {took_s:.1} s; as {})",
        within + outside,
        experiment.command()
    ));
    ui.horizontal(|ui| {
        let name = format!("reproduce-{}", experiment.label());
        table_buttons_ui(ui, &name, || comparison.table());
    });
    let why = why_ours_differ(experiment);
    let short = why.as_deref().map(|why| {
        if why.len() <= WHOLE_PASSAGE_CHARS {
            why.to_owned()
        } else {
            short_note(why)
        }
    });
    // Table 3's seven columns are wider than a phone: the table scrolls
    // sideways, the text around it wraps.
    egui::ScrollArea::horizontal()
        .id_salt(("reproduce table", experiment.label()))
        .show(ui, |ui| {
            table_ui(ui, experiment, comparison, short.as_deref())
        });
    if outside > 0 {
        if let (Some(short), Some(why)) = (short, why) {
            ui.label(RichText::new("Why ours differ (REPRODUCTION.md):").strong());
            let whole = short == why;
            ui.label(short);
            if !whole {
                egui::CollapsingHeader::new("the whole passage")
                    .id_salt(("why", experiment.label()))
                    .show(ui, |ui| {
                        ui.label(why);
                    });
            }
        }
    }
}

/// The table of one result: per row ours (marked, with `why` on hovering
/// a cell outside the spread) over the paper's.
fn table_ui(ui: &mut egui::Ui, experiment: Experiment, comparison: &Comparison, why: Option<&str>) {
    let Some(first) = comparison.rows.first() else {
        ui.label("no rows");
        return;
    };
    egui::Grid::new(("reproduce", experiment.label()))
        .striped(true)
        .spacing([16.0, 3.0])
        .show(ui, |ui| {
            ui.strong("policy");
            ui.label("");
            for cell in &first.cells {
                ui.strong(cell.column);
            }
            ui.end_row();
            for row in &comparison.rows {
                match row.policy {
                    Some(kind) => {
                        policy_label_ui(ui, kind);
                    }
                    None => {
                        ui.label(&row.label);
                    }
                }
                ui.label("ours");
                for cell in &row.cells {
                    let color = verdict_color(ui, cell.verdict);
                    let mark = cell.verdict.mark();
                    let shown = if mark.is_empty() {
                        cell.ours.clone()
                    } else {
                        format!("{}  [{mark}]", cell.ours)
                    };
                    let response = ui.label(RichText::new(shown).color(color));
                    if let (Verdict::Outside, Some(why)) = (cell.verdict, why) {
                        response.on_hover_text(why);
                    }
                }
                ui.end_row();
                ui.label("");
                ui.weak("paper");
                for cell in &row.cells {
                    ui.weak(&cell.paper);
                }
                ui.end_row();
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_short_note_keeps_the_first_sentence_of_each_item() {
        let passage =
            "What does not: max dQ is small. More here.\n* Times are longer. Because.\n* One";
        assert_eq!(
            short_note(passage),
            "What does not: max dQ is small.\n* Times are longer.\n* One"
        );
    }
}
