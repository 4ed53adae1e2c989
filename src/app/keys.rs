//! The lab's keys: read them once per frame, and list them in the help
//! overlay. Everything they do is also a button.

use super::panel::RunCommand;
use egui::{Key, Modifiers};

/// What a key press asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    /// Space, `.` or R: for the shown panel's run.
    Run(RunCommand),
    /// 1-9: the panel at this index (0 for key 1).
    Panel(usize),
    /// F1 or `?`: open or close the help overlay.
    ToggleHelp,
    /// Escape: close the help overlay.
    CloseHelp,
}

/// The keys and what they do, for the help overlay.
pub const KEY_HELP: [(&str, &str); 7] = [
    (
        "Space",
        "pause or resume the panel's run (learning, measuring, playback)",
    ),
    (".", "one step of a paused run"),
    ("R", "reset the panel's run to its start"),
    (
        "1 - 9",
        "show the panel with that number (the tabs, left to right)",
    ),
    ("F1 or ?", "open or close this help"),
    ("Esc", "close this help"),
    ("Shift-drag", "in the Cargo 3-D view: move the start"),
];

const DIGITS: [Key; 9] = [
    Key::Num1,
    Key::Num2,
    Key::Num3,
    Key::Num4,
    Key::Num5,
    Key::Num6,
    Key::Num7,
    Key::Num8,
    Key::Num9,
];

/// The key presses of this frame that the lab handles, consumed so that no
/// widget sees them too. Nothing while a text or number field has the
/// keyboard (typing "1" into a field selects no panel).
pub fn pressed(ctx: &egui::Context) -> Vec<KeyAction> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    ctx.input_mut(|input| {
        let mut actions = Vec::new();
        let mut key = |key: Key| input.consume_key(Modifiers::NONE, key);
        if key(Key::Space) {
            actions.push(KeyAction::Run(RunCommand::PauseResume));
        }
        if key(Key::Period) {
            actions.push(KeyAction::Run(RunCommand::Step));
        }
        if key(Key::R) {
            actions.push(KeyAction::Run(RunCommand::Reset));
        }
        for (index, digit) in DIGITS.into_iter().enumerate() {
            if key(digit) {
                actions.push(KeyAction::Panel(index));
            }
        }
        // `?` is Shift-/ on many layouts: either key name counts, once.
        let help = key(Key::F1) | key(Key::Questionmark);
        if help {
            actions.push(KeyAction::ToggleHelp);
        }
        if key(Key::Escape) {
            actions.push(KeyAction::CloseHelp);
        }
        actions
    })
}
