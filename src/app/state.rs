//! What the lab keeps between starts (eframe storage: a file natively,
//! `localStorage` on the web), and how a stored copy is read back.
//!
//! The state is one JSON document under [`STORAGE_KEY`]. Reading never
//! fails start-up: a damaged or old document is reported as a
//! [`StateError`], and the shell starts from the defaults and says so.

use std::collections::BTreeMap;
use std::fmt;

use serde::{Deserialize, Serialize};

use super::ThemeChoice;

/// The eframe storage key of the lab's state.
pub const STORAGE_KEY: &str = "cafvi-lab";

/// The format's version. Raise it when a change would make an older stored
/// state mean something else; adding a field with a default does not need it.
pub const STATE_VERSION: u32 = 1;

/// The lab's persisted state. Missing fields take their defaults, so adding
/// a field keeps older stored states readable.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AppState {
    /// The format version, [`STATE_VERSION`] when written. Missing means 0,
    /// a state from before versions were written.
    #[serde(default)]
    pub version: u32,
    /// The colour scheme.
    pub theme: ThemeChoice,
    /// The id of the panel shown last; empty for none.
    pub panel: String,
    /// Each panel's settings, by panel id, as the panel saved them.
    pub panels: BTreeMap<String, serde_json::Value>,
    /// Teacher mode (advanced controls hidden); a URL hash overrides it.
    pub teacher: bool,
}

impl Default for AppState {
    fn default() -> Self {
        Self {
            version: STATE_VERSION,
            theme: ThemeChoice::default(),
            panel: String::new(),
            panels: BTreeMap::new(),
            teacher: false,
        }
    }
}

/// Why a stored state was not used.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StateError {
    /// Not JSON of the expected shape; holds the parser's reason.
    Malformed(String),
    /// Written by a lab with another format version.
    Version {
        /// The version found in the stored state.
        found: u32,
    },
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Malformed(reason) => write!(
                f,
                "The stored settings could not be read ({reason}); they were reset to the defaults."
            ),
            Self::Version { found } => write!(
                f,
                "The stored settings are from another version of the lab (format {found}, \
                 this lab reads {STATE_VERSION}); they were reset to the defaults."
            ),
        }
    }
}

impl std::error::Error for StateError {}

/// Reads a stored state.
///
/// # Errors
/// [`StateError::Malformed`] for text that is not a JSON object of the
/// state's shape, [`StateError::Version`] for one of another format version.
pub fn decode_state(text: &str) -> Result<AppState, StateError> {
    let state: AppState =
        serde_json::from_str(text).map_err(|err| StateError::Malformed(err.to_string()))?;
    if state.version == STATE_VERSION {
        Ok(state)
    } else {
        Err(StateError::Version {
            found: state.version,
        })
    }
}

/// Writes a state for storage.
pub fn encode_state(state: &AppState) -> String {
    // A struct of strings, enums and JSON values always serialises.
    serde_json::to_string(state).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_state_reads_back() {
        let mut state = AppState {
            theme: ThemeChoice::Light,
            panel: "paper".to_owned(),
            ..AppState::default()
        };
        state.panels.insert(
            "paper".to_owned(),
            serde_json::json!({"show_results": false}),
        );
        assert_eq!(decode_state(&encode_state(&state)), Ok(state));
    }

    #[test]
    fn missing_fields_take_defaults() {
        let state = decode_state(r#"{"version": 1, "theme": "Light"}"#).unwrap();
        assert_eq!(state.theme, ThemeChoice::Light);
        assert_eq!(state.panel, "");
        assert!(state.panels.is_empty());
    }

    #[test]
    fn malformed_text_is_an_error_not_a_panic() {
        for text in [
            "",
            "{",
            "42",
            "null",
            "[1,2]",
            r#"{"theme": "Purple"}"#,
            "\u{0}",
        ] {
            match decode_state(text) {
                Err(StateError::Malformed(reason)) => assert!(!reason.is_empty()),
                other => panic!("{text:?} gave {other:?}"),
            }
        }
    }

    #[test]
    fn states_of_other_versions_are_refused() {
        assert_eq!(
            decode_state(r#"{"theme": "Light"}"#),
            Err(StateError::Version { found: 0 })
        );
        assert_eq!(
            decode_state(r#"{"version": 99}"#),
            Err(StateError::Version { found: 99 })
        );
    }

    #[test]
    fn the_note_says_what_happened() {
        let note = StateError::Version { found: 0 }.to_string();
        assert!(note.contains("reset"), "{note}");
        let note = decode_state("{").unwrap_err().to_string();
        assert!(note.contains("could not be read"), "{note}");
    }
}
