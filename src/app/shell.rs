//! [`LabApp`]: the eframe app around the panels: top bar, tabs, dark/light
//! switch, notes, persistence, keys, the help overlay and the URL hash
//! (`#cargo?seed=3`: the panel shown and its settings; see
//! [`super::url_state`]).

use super::frame_stats::{set_work_budget, FrameStats, FrameTime};
use super::import::{parse_import, settings_file, Imported, Imports, ReadFile, MAX_IMPORT_BYTES};
use super::keys::{pressed, KeyAction, KEY_HELP};
use super::notes::Notes;
use super::panel::RunCommand;
use super::route::{route_from_hash, Route};
use super::state::{decode_state, encode_state, AppState, STORAGE_KEY};
use super::theme::theme_switch_ui;
use super::url_state::{join_hash, split_hash};
use super::{panels, teacher, Nav, Panel, PanelInfo, ThemeChoice};
use web_time::Instant;

/// The shell's own URL parameter: `teacher=1` turns teacher mode on.
pub const TEACHER_KEY: &str = "teacher";

/// How long "Link copied" shows, in s.
const COPIED_SHOWN_S: f64 = 4.0;

/// The window width (points) under which the controls stack above the
/// content instead of beside it (a phone held upright).
pub const NARROW_WIDTH: f32 = 700.0;

/// What the lab finds when it starts.
#[derive(Clone, Debug, Default)]
pub struct StartUp {
    /// The state stored by an earlier start, as stored (JSON), if any.
    pub stored_state: Option<String>,
    /// The URL hash (`#paper`, `#cargo?seed=3`): on the web the page's,
    /// natively the first command-line argument.
    pub url_hash: Option<String>,
}

/// The lab: the registered panels and the shell around them.
pub struct LabApp {
    panels: Vec<Box<dyn Panel>>,
    infos: Vec<PanelInfo>,
    /// Index of the panel shown, into `panels`.
    active: usize,
    theme: ThemeChoice,
    /// The theme last handed to egui; `None` before the first frame.
    applied_theme: Option<ThemeChoice>,
    notes: Notes,
    /// Whether "cafvi-lab started" has been logged.
    started: bool,
    /// Whether to save at the next frame: the stored state was unreadable
    /// and has been reset, so the damaged copy is overwritten at once.
    save_now: bool,
    /// Teacher mode: the panels hide their advanced controls.
    teacher: bool,
    /// Whether the help overlay shows.
    help_open: bool,
    /// When (egui time, s) the link was last copied, and what was copied.
    copied: Option<(f64, String)>,
    /// Whether the controls show, on a narrow window (they stack above the
    /// content there).
    narrow_controls_open: bool,
    /// Files dropped onto the lab, being read.
    imports: Imports,
    /// The URL hash as last seen or written, on the web.
    #[cfg(target_arch = "wasm32")]
    seen_hash: Option<String>,
    /// When the lab started, the origin of the frame reports' times.
    origin: Instant,
    /// When this frame's logic began.
    frame_start: Option<Instant>,
    /// The lab's own work per frame.
    frame_stats: FrameStats,
    /// This frame's [`Panel::logic`], in s.
    panel_logic_s: f64,
    /// When (egui time, s) the hash was last written, on the web.
    #[cfg(target_arch = "wasm32")]
    hash_written_s: f64,
    /// The panel the page's title names, on the web.
    #[cfg(target_arch = "wasm32")]
    titled: Option<usize>,
}

impl LabApp {
    /// The lab with the registered panels, restored from eframe's storage
    /// and, on the web, the URL hash.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        let stored_state = cc
            .storage
            .and_then(|storage| storage.get_string(STORAGE_KEY));
        #[cfg(target_arch = "wasm32")]
        let url_hash = super::url_hash::read();
        #[cfg(not(target_arch = "wasm32"))]
        let url_hash = std::env::args().nth(1);
        #[allow(unused_mut)]
        let mut app = Self::from_start(
            panels(),
            StartUp {
                stored_state,
                url_hash: url_hash.clone(),
            },
        );
        #[cfg(target_arch = "wasm32")]
        {
            app.seen_hash = url_hash;
        }
        app
    }

    /// The lab with these panels (the first is the default), started from
    /// `start`. Anything unreadable in `start` is replaced by defaults and
    /// reported in a note; nothing here panics.
    pub fn from_start(mut panels: Vec<Box<dyn Panel>>, start: StartUp) -> Self {
        let mut notes = Notes::default();
        let mut save_now = false;
        let state = match start.stored_state.as_deref() {
            None => AppState::default(),
            Some(text) => decode_state(text).unwrap_or_else(|err| {
                notes.push(err.to_string());
                save_now = true;
                AppState::default()
            }),
        };
        for panel in &mut panels {
            if let Some(settings) = state.panels.get(panel.id()) {
                if let Err(reason) = panel.load_settings(settings.clone()) {
                    save_now = true;
                    notes.push(format!(
                        "The stored settings of the {} panel could not be read ({reason}); \
                         it starts from its defaults.",
                        panel.name()
                    ));
                }
            }
        }
        let infos: Vec<PanelInfo> = panels
            .iter()
            .map(|panel| PanelInfo {
                name: panel.name(),
                id: panel.id(),
            })
            .collect();
        let mut app = Self {
            panels,
            infos,
            active: 0,
            theme: state.theme,
            applied_theme: None,
            notes,
            started: false,
            save_now,
            teacher: state.teacher,
            help_open: false,
            copied: None,
            narrow_controls_open: false,
            imports: Imports::default(),
            #[cfg(target_arch = "wasm32")]
            seen_hash: None,
            origin: Instant::now(),
            frame_start: None,
            frame_stats: FrameStats::default(),
            panel_logic_s: 0.0,
            #[cfg(target_arch = "wasm32")]
            hash_written_s: 0.0,
            #[cfg(target_arch = "wasm32")]
            titled: None,
        };
        match app.open_hash(start.url_hash.as_deref().unwrap_or_default()) {
            Route::Empty => {
                if let Route::Unknown(shown) = app.route(&state.panel) {
                    let note = format!(
                        "The panel \"{shown}\" shown last time is not in this lab; showing {}.",
                        app.default_name()
                    );
                    app.notes.push(note);
                }
            }
            Route::Panel(_) | Route::Unknown(_) => {}
        }
        app
    }

    /// Opens a URL hash: shows the panel it names and, where the hash has a
    /// `?`, the settings it gives (the paper's defaults, then each
    /// parameter; one that cannot be used is skipped with a note) and
    /// teacher mode as it says. A bare `#panel` keeps the stored settings.
    /// An unknown panel gets a note.
    fn open_hash(&mut self, hash: &str) -> Route {
        let parts = split_hash(hash);
        for note in parts.notes {
            self.notes.push(note);
        }
        let route = self.route(&parts.id);
        match &route {
            Route::Panel(_) if !parts.has_query => {}
            Route::Panel(index) => {
                let mut teacher = false;
                let mut rest = Vec::new();
                for (key, value) in parts.pairs {
                    if key != TEACHER_KEY {
                        rest.push((key, value));
                    } else if let Some(on) = parse_flag(&value) {
                        teacher = on;
                    } else {
                        self.notes.push(format!(
                            "URL parameter {TEACHER_KEY}={value} ignored: not 1 or 0."
                        ));
                    }
                }
                self.teacher = teacher;
                let notes = self.panels[*index].apply_url_state(&rest);
                for note in notes {
                    self.notes.push(note);
                }
            }
            Route::Unknown(shown) => {
                let shown = shown.clone();
                self.note_unknown_hash(&shown);
            }
            Route::Empty => {}
        }
        route
    }

    /// The URL hash of the view shown: the panel, `?`, its settings that
    /// differ from the paper's defaults, and teacher mode when on. Opening it
    /// (`StartUp::url_hash`, or the page's URL) restores the view.
    pub fn url_hash(&self) -> String {
        let Some(panel) = self.panels.get(self.active) else {
            return String::new();
        };
        let mut pairs = panel.url_state();
        if self.teacher {
            pairs.push((TEACHER_KEY.to_owned(), "1".to_owned()));
        }
        join_hash(panel.id(), &pairs)
    }

    /// Whether teacher mode is on.
    pub fn teacher(&self) -> bool {
        self.teacher
    }

    /// Whether the help overlay shows.
    pub fn help_open(&self) -> bool {
        self.help_open
    }

    /// The link to the view shown: the page's address with
    /// [`LabApp::url_hash`] on the web; natively the hash alone (the native
    /// lab opens it as its first argument: `cafvi-lab '#cargo?seed=3'`).
    pub fn share_link(&self) -> String {
        let hash = self.url_hash();
        #[cfg(target_arch = "wasm32")]
        {
            format!("{}{hash}", super::url_hash::page_address())
        }
        #[cfg(not(target_arch = "wasm32"))]
        hash
    }

    /// Resolves a panel id or URL hash and shows that panel if it names one.
    fn route(&mut self, hash: &str) -> Route {
        let ids: Vec<&str> = self.infos.iter().map(|info| info.id).collect();
        let route = route_from_hash(hash, &ids);
        match route {
            Route::Panel(index) => self.active = index,
            Route::Unknown(_) => self.active = 0,
            Route::Empty => {}
        }
        route
    }

    fn note_unknown_hash(&mut self, shown: &str) {
        let note = format!(
            "There is no panel \"#{shown}\" in this lab; showing {}.",
            self.default_name()
        );
        self.notes.push(note);
    }

    fn default_name(&self) -> &'static str {
        self.infos.first().map_or("nothing", |info| info.name)
    }

    /// The registered panels, in tab order.
    pub fn panel_infos(&self) -> &[PanelInfo] {
        &self.infos
    }

    /// The panel shown now.
    pub fn active_panel(&self) -> Option<PanelInfo> {
        self.infos.get(self.active).copied()
    }

    /// The notes showing now.
    pub fn notes(&self) -> &[String] {
        self.notes.messages()
    }

    /// The colour scheme chosen now.
    pub fn theme(&self) -> ThemeChoice {
        self.theme
    }

    /// What [`eframe::App::save`] stores.
    pub fn state(&self) -> AppState {
        AppState {
            theme: self.theme,
            panel: self
                .active_panel()
                .map(|info| info.id.to_owned())
                .unwrap_or_default(),
            panels: self
                .panels
                .iter()
                .filter_map(|panel| Some((panel.id().to_owned(), panel.save_settings()?)))
                .collect(),
            teacher: self.teacher,
            ..AppState::default()
        }
    }

    /// Shows the panel at `index` because a person asked for it.
    fn select(&mut self, index: usize) {
        if index < self.panels.len() {
            self.active = index;
            #[cfg(target_arch = "wasm32")]
            {
                let hash = self.url_hash();
                super::url_hash::push(&hash);
                self.seen_hash = Some(hash);
            }
        }
    }

    /// Does what this frame's key presses ask.
    fn handle_keys(&mut self, ctx: &egui::Context) {
        for action in pressed(ctx) {
            match action {
                KeyAction::Run(command) => {
                    if let Some(panel) = self.panels.get_mut(self.active) {
                        panel.run_command(command);
                    }
                }
                KeyAction::Panel(index) => self.select(index),
                KeyAction::ToggleHelp => self.help_open = !self.help_open,
                KeyAction::CloseHelp => self.help_open = false,
            }
        }
    }

    /// Loads the files dropped onto the lab and says, in a note, what each did.
    fn handle_drops(&mut self, ctx: &egui::Context) {
        for file in self.imports.collect(ctx) {
            self.import(file);
        }
    }

    /// Loads one dropped file: settings for their panel (or the panel
    /// shown), applied field by field, or a learned theta for the panel
    /// that plans with one.
    pub fn import(&mut self, (name, bytes): ReadFile) {
        let parsed = bytes.and_then(|bytes| parse_import(&bytes));
        let outcome = match parsed {
            Err(reason) => Err(reason),
            Ok(Imported::Theta(file)) => self
                .panels
                .iter_mut()
                .enumerate()
                .find_map(|(index, panel)| Some((index, panel.import_theta(&file)?)))
                .map_or(
                    Err("no panel plans with a learned theta".to_owned()),
                    |(index, done)| {
                        self.active = index;
                        done
                    },
                ),
            Ok(Imported::Settings { panel, settings }) => self.import_settings(panel, &settings),
        };
        match outcome {
            Ok(done) => self.notes.push(format!("Imported {name}: {done}")),
            Err(reason) => self.notes.push(format!("{name} not imported: {reason}.")),
        }
    }

    fn import_settings(
        &mut self,
        panel: Option<String>,
        settings: &serde_json::Value,
    ) -> Result<String, String> {
        if let Some(id) = panel {
            let ids: Vec<&str> = self.infos.iter().map(|info| info.id).collect();
            match route_from_hash(&id, &ids) {
                Route::Panel(index) => self.select(index),
                _ => return Err(format!("the file is for a panel \"{id}\" this lab has not")),
            }
        }
        let panel = self.panels.get_mut(self.active).ok_or("no panel")?;
        if panel.default_settings().is_none() {
            return Err(format!("the {} panel has no settings", panel.name()));
        }
        // Every leaf, applied as a URL's parameters are: field by field.
        let pairs = super::url_state::settings_pairs(settings, &serde_json::Value::Null);
        let skipped = panel.apply_url_state(&pairs);
        let name = panel.name();
        let done = format!(
            "the {name} panel's settings ({} of {} fields used)",
            pairs.len() - skipped.len(),
            pairs.len()
        );
        for note in skipped {
            self.notes.push(note);
        }
        Ok(done)
    }

    /// Saves the shown panel's settings as a JSON file that dropping onto
    /// the lab loads again.
    fn save_settings_file(&self, ctx: &egui::Context) {
        let Some(panel) = self.panels.get(self.active) else {
            return;
        };
        let settings = panel.save_settings().unwrap_or(serde_json::Value::Null);
        let text =
            serde_json::to_string_pretty(&settings_file(panel.id(), settings)).unwrap_or_default();
        let file = super::export::file_name(&format!("{}-settings", panel.id()), "json");
        super::export::save(ctx, &file, "application/json", text.into_bytes());
    }

    /// Copies the link to the view shown to the clipboard.
    fn copy_link(&mut self, ctx: &egui::Context) {
        let link = self.share_link();
        ctx.copy_text(link.clone());
        self.copied = Some((ctx.input(|i| i.time), link));
    }

    /// Follows a URL hash changed by a person (typed, or back/forward), and
    /// keeps the hash naming the view shown (rewritten at most four times a
    /// second while a slider moves; browsers throttle faster history edits).
    #[cfg(target_arch = "wasm32")]
    fn sync_url_hash(&mut self, now_s: f64) {
        let hash = super::url_hash::read().unwrap_or_default();
        if self.seen_hash.as_deref() != Some(hash.as_str()) {
            self.open_hash(&hash);
            self.seen_hash = Some(hash.clone());
            self.hash_written_s = f64::NEG_INFINITY;
        }
        let canonical = self.url_hash();
        if canonical != hash && now_s - self.hash_written_s >= 0.25 {
            super::url_hash::replace(&canonical);
            self.seen_hash = Some(canonical);
            self.hash_written_s = now_s;
        }
        if self.titled != Some(self.active) {
            self.titled = Some(self.active);
            let name = self.active_panel().map_or("", |info| info.name);
            super::web::set_title(&format!("cafvi-lab: {name}"));
        }
    }

    /// Copy link, Reset to paper defaults and Help, after the tabs.
    fn tools_ui(&mut self, ui: &mut egui::Ui) {
        ui.separator();
        if ui
            .button("Copy link")
            .on_hover_text("A link that opens this view: the panel and its settings")
            .clicked()
        {
            self.copy_link(ui.ctx());
        }
        let has_defaults = self
            .panels
            .get(self.active)
            .is_some_and(|panel| panel.default_settings().is_some());
        if ui
            .add_enabled(has_defaults, egui::Button::new("Reset to paper defaults"))
            .on_hover_text("This panel's settings back to the paper's values")
            .clicked()
        {
            if let Some(panel) = self.panels.get_mut(self.active) {
                panel.reset_settings();
            }
        }
        if ui
            .selectable_label(self.help_open, "Help (F1)")
            .on_hover_text("Keys, and what the lab keeps")
            .clicked()
        {
            self.help_open = !self.help_open;
        }
        let now = ui.input(|i| i.time);
        if let Some((at, message)) = super::export::status(ui.ctx()) {
            if now - at < super::export::STATUS_SHOWN_S {
                // Gone at the first frame after STATUS_SHOWN_S (no repaint
                // is asked for, so an idle lab stays idle).
                ui.weak(message);
            }
        }
        if let Some((at, link)) = &self.copied {
            if now - at < COPIED_SHOWN_S {
                ui.weak("Link copied").on_hover_text(link.as_str());
            }
        }
    }

    /// The help overlay: the keys, the buttons they match, and teacher mode.
    fn help_ui(&mut self, ctx: &egui::Context) {
        let mut open = self.help_open;
        let mut run = None;
        egui::Window::new("Help: keys and links")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
            .show(ctx, |ui| {
                egui::Grid::new("help keys")
                    .striped(true)
                    .spacing([16.0, 4.0])
                    .show(ui, |ui| {
                        for (key, what) in KEY_HELP {
                            ui.strong(key);
                            ui.label(what);
                            ui.end_row();
                        }
                    });
                ui.horizontal(|ui| {
                    ui.label("The same by mouse or touch:");
                    for (label, command) in [
                        ("Pause / resume (Space)", RunCommand::PauseResume),
                        ("Step (.)", RunCommand::Step),
                        ("Reset run (R)", RunCommand::Reset),
                    ] {
                        if ui.button(label).clicked() {
                            run = Some(command);
                        }
                    }
                });
                ui.separator();
                ui.label(
                    "The URL names the panel and every setting that differs from the paper's                      (Copy link copies it); a setting it gives that cannot be used is skipped                      with a note. Settings are also kept in this browser between visits.",
                );
                ui.checkbox(&mut self.teacher, "Teacher mode: hide advanced controls")
                    .on_hover_text("the URL flag teacher=1");
                ui.separator();
                ui.horizontal(|ui| {
                    if ui.button("Save settings (JSON)").clicked() {
                        self.save_settings_file(ui.ctx());
                    }
                    ui.label(format!(
                        "Drop such a file, or a learned theta (cafvi learn --json), onto the \
                         lab to load it (at most {} kB).",
                        MAX_IMPORT_BYTES / 1000
                    ));
                });
            });
        if let (Some(command), Some(panel)) = (run, self.panels.get_mut(self.active)) {
            panel.run_command(command);
        }
        self.help_open = open && self.help_open;
    }

    /// The top bar: the dark/light switch, then one tab per panel.
    fn top_bar_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            theme_switch_ui(ui, &mut self.theme);
            ui.separator();
            ui.strong("cafvi-lab");
            ui.separator();
            let mut clicked = None;
            for (index, info) in self.infos.iter().enumerate() {
                if ui
                    .selectable_label(index == self.active, info.name)
                    .clicked()
                {
                    clicked = Some(index);
                }
            }
            if let Some(index) = clicked {
                self.select(index);
            }
            self.tools_ui(ui);
        });
    }

    /// The whole window.
    fn shell_ui(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("top_bar").show(ui, |ui| {
            ui.add_space(2.0);
            self.top_bar_ui(ui);
            if !self.notes.is_empty() {
                ui.separator();
                self.notes.bar_ui(ui);
            }
            ui.add_space(2.0);
        });
        let Some(panel) = self.panels.get_mut(self.active) else {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.label("This lab has no panels.");
            });
            return;
        };
        let narrow = ui.available_width() < NARROW_WIDTH;
        if narrow {
            // A phone held upright: the controls fold above the content.
            let open = &mut self.narrow_controls_open;
            // Open: 45 % of the screen's height, scrolled; closed: one line.
            let folded = if *open {
                let height = ui.ctx().content_rect().height() * 0.45;
                egui::Panel::top("controls_narrow_open").exact_size(height)
            } else {
                egui::Panel::top("controls_narrow")
            };
            folded.show(ui, |ui| {
                let label = if *open {
                    "Hide controls"
                } else {
                    "Show controls"
                };
                if ui.selectable_label(*open, label).clicked() {
                    *open = !*open;
                }
                if *open {
                    egui::ScrollArea::vertical()
                        .auto_shrink([false, false])
                        .show(ui, |ui| panel.controls_ui(ui));
                }
            });
        } else {
            egui::Panel::left("controls")
                .resizable(true)
                .default_size(240.0)
                .size_range(160.0..=480.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        ui.add_space(4.0);
                        panel.controls_ui(ui);
                    });
                });
        }
        let mut nav = Nav::new(&self.infos);
        egui::CentralPanel::default().show(ui, |ui| {
            if narrow {
                // A phone: tables and plots wider than the screen, and
                // panels drawn for a desktop's height, scroll.
                // Text wraps at the screen's width; only what cannot wrap
                // (a table's columns) reaches past it.
                let width = ui.available_width();
                egui::ScrollArea::both()
                    .id_salt("narrow content")
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        ui.set_max_width(width);
                        panel.content_ui(ui, &mut nav);
                    });
            } else {
                panel.content_ui(ui, &mut nav);
            }
        });
        if let Some(index) = nav.requested() {
            self.select(index);
        }
    }
}

impl eframe::App for LabApp {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        self.frame_start = Some(Instant::now());
        #[cfg(target_arch = "wasm32")]
        self.sync_url_hash(ctx.input(|i| i.time));
        self.handle_keys(ctx);
        self.handle_drops(ctx);
        teacher::set(ctx, self.teacher);
        if self.applied_theme != Some(self.theme) {
            self.theme.apply(ctx);
            self.applied_theme = Some(self.theme);
        }
        set_work_budget(ctx, self.frame_stats.work_budget());
        if let Some(panel) = self.panels.get_mut(self.active) {
            let start = Instant::now();
            panel.logic(ctx);
            self.panel_logic_s = start.elapsed().as_secs_f64();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.shell_ui(ui);
        if self.help_open {
            let ctx = ui.ctx().clone();
            self.help_ui(&ctx);
        }
        if self.save_now {
            self.save_now = false;
            if let Some(storage) = frame.storage_mut() {
                eframe::App::save(self, storage);
                storage.flush();
            }
        }
        if !self.started {
            self.started = true;
            log::info!("cafvi-lab started");
        }
        if let Some(start) = self.frame_start.take() {
            let now_s = self.origin.elapsed().as_secs_f64();
            let frame = FrameTime {
                total_s: start.elapsed().as_secs_f64(),
                logic_s: std::mem::take(&mut self.panel_logic_s),
            };
            if let Some(summary) = self.frame_stats.record(frame, now_s) {
                log::info!("{summary}");
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        storage.set_string(STORAGE_KEY, encode_state(&self.state()));
    }
}

/// `1`/`true` or `0`/`false`.
fn parse_flag(text: &str) -> Option<bool> {
    match text {
        "1" | "true" => Some(true),
        "0" | "false" => Some(false),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start(stored_state: Option<&str>, url_hash: Option<&str>) -> LabApp {
        LabApp::from_start(
            panels(),
            StartUp {
                stored_state: stored_state.map(str::to_owned),
                url_hash: url_hash.map(str::to_owned),
            },
        )
    }

    #[test]
    fn a_fresh_start_shows_the_default_panel_without_notes() {
        let app = start(None, None);
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert!(app.notes().is_empty());
        assert_eq!(app.theme(), ThemeChoice::Dark);
    }

    #[test]
    fn an_unknown_hash_falls_back_to_the_default_with_a_note() {
        let app = start(None, Some("#no-such-panel"));
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert_eq!(app.notes().len(), 1);
        assert!(
            app.notes()[0].contains("#no-such-panel"),
            "{:?}",
            app.notes()
        );
    }

    #[test]
    fn malformed_stored_state_is_reset_with_a_note() {
        let app = start(Some("{\"theme\": \"Light\", "), Some("#paper"));
        assert_eq!(app.theme(), ThemeChoice::Dark);
        assert_eq!(app.notes().len(), 1);
        assert!(app.notes()[0].contains("reset"), "{:?}", app.notes());
    }

    #[test]
    fn only_unreadable_stored_state_is_overwritten_at_once() {
        assert!(!start(None, None).save_now);
        assert!(!start(None, Some("#nonsense")).save_now);
        assert!(start(Some("[]"), None).save_now);
        let stored = r#"{"version": 1, "panels": {"paper": "yes"}}"#;
        assert!(start(Some(stored), None).save_now);
        let stored = encode_state(&AppState::default());
        assert!(!start(Some(&stored), None).save_now);
    }

    #[test]
    fn stored_state_is_restored() {
        let mut app = start(None, None);
        app.theme = ThemeChoice::Light;
        let stored = encode_state(&app.state());
        let restored = start(Some(&stored), None);
        assert_eq!(restored.theme(), ThemeChoice::Light);
        assert_eq!(restored.state(), app.state());
        assert!(restored.notes().is_empty());
    }

    #[test]
    fn bad_panel_settings_and_unknown_stored_panels_get_notes() {
        let stored = r#"{"version": 1, "theme": "Light", "panel": "gone",
                         "panels": {"paper": {"show_method": 3}}}"#;
        let app = start(Some(stored), None);
        assert_eq!(app.theme(), ThemeChoice::Light);
        assert_eq!(app.active_panel().map(|p| p.id), Some("paper"));
        assert_eq!(app.notes().len(), 2, "{:?}", app.notes());
        assert!(app.notes()[0].contains("Paper panel"));
        assert!(app.notes()[1].contains("\"gone\""));
    }

    #[test]
    fn no_panels_is_not_a_panic() {
        let app = LabApp::from_start(Vec::new(), StartUp::default());
        assert_eq!(app.active_panel(), None);
        assert_eq!(app.state().panel, "");
    }
}
