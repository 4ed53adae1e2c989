//! Import by dropping a file onto the lab: a JSON file of a panel's
//! settings (as "Save settings" writes it, or the settings object alone) or
//! a learned theta (`cafvi learn --json` prints one). At most
//! [`MAX_IMPORT_BYTES`]; anything else is refused with a reason.
//!
//! On the web a dropped file is read asynchronously; [`Imports`] collects
//! what has been read by the next frame.

use serde_json::Value;

/// The largest file imported, in bytes.
pub const MAX_IMPORT_BYTES: usize = 1_000_000;

/// The marker of a settings file written by the lab.
pub const VIEW_FORMAT: &str = "cafvi-lab settings";

/// A dropped file, read: its name and its bytes, or why it could not be read.
pub type ReadFile = (String, Result<Vec<u8>, String>);

/// What a dropped file holds.
#[derive(Clone, Debug, PartialEq)]
pub enum Imported {
    /// Settings for a panel: the panel's id where the file names one (a
    /// file the lab wrote), else `None` (for the panel shown).
    Settings {
        /// The panel the settings are for.
        panel: Option<String>,
        /// The settings, in the panel's `save_settings` shape.
        settings: Value,
    },
    /// A learned theta (an object with a `theta` list).
    Theta(Value),
}

/// A settings file for `panel`, as "Save settings" writes it.
pub fn settings_file(panel: &str, settings: Value) -> Value {
    serde_json::json!({ "format": VIEW_FORMAT, "panel": panel, "settings": settings })
}

/// Reads a dropped file's bytes.
///
/// # Errors
/// A reason for a file over [`MAX_IMPORT_BYTES`], not UTF-8, not JSON, or
/// not a JSON object.
pub fn parse_import(bytes: &[u8]) -> Result<Imported, String> {
    if bytes.len() > MAX_IMPORT_BYTES {
        return Err(format!(
            "{} bytes is more than the {MAX_IMPORT_BYTES} bytes the lab imports",
            bytes.len()
        ));
    }
    let text = std::str::from_utf8(bytes).map_err(|_| "not a text file (UTF-8)".to_owned())?;
    let value: Value = serde_json::from_str(text).map_err(|e| format!("not JSON ({e})"))?;
    let Value::Object(map) = &value else {
        return Err("not a JSON object of settings or a learned theta".to_owned());
    };
    if map.contains_key("theta") {
        return Ok(Imported::Theta(value));
    }
    if map.get("format").and_then(Value::as_str) == Some(VIEW_FORMAT) {
        let panel = map
            .get("panel")
            .and_then(Value::as_str)
            .ok_or("a settings file without its panel")?;
        let settings = map
            .get("settings")
            .cloned()
            .ok_or("a settings file without settings")?;
        return Ok(Imported::Settings {
            panel: Some(panel.to_owned()),
            settings,
        });
    }
    Ok(Imported::Settings {
        panel: None,
        settings: value,
    })
}

/// The files dropped onto the lab, read.
#[derive(Default)]
pub struct Imports {
    /// Web: files whose reading finished since the last frame.
    #[cfg(target_arch = "wasm32")]
    done: std::rc::Rc<std::cell::RefCell<Vec<ReadFile>>>,
}

impl Imports {
    /// The files read since the last call: natively those dropped this
    /// frame (read at once, a file over the limit not read at all); on the
    /// web those whose reading has finished.
    pub fn collect(&mut self, ctx: &egui::Context) -> Vec<ReadFile> {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        #[cfg(not(target_arch = "wasm32"))]
        {
            dropped
                .iter()
                .map(|file| {
                    let name = file_name(file.path());
                    let size = std::fs::metadata(file.path()).map(|m| m.len()).ok();
                    let bytes = match size {
                        Some(n) if n > MAX_IMPORT_BYTES as u64 => Err(format!(
                            "{n} bytes is more than the {MAX_IMPORT_BYTES} bytes the lab imports"
                        )),
                        _ => file.bytes(),
                    };
                    (name, bytes)
                })
                .collect()
        }
        #[cfg(target_arch = "wasm32")]
        {
            for file in dropped {
                let done = self.done.clone();
                let ctx = ctx.clone();
                wasm_bindgen_futures::spawn_local(async move {
                    let name = file_name(file.path());
                    let bytes = file.bytes_async().await;
                    done.borrow_mut().push((name, bytes));
                    ctx.request_repaint();
                });
            }
            std::mem::take(&mut *self.done.borrow_mut())
        }
    }
}

fn file_name(path: &std::path::Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn files_are_told_apart() {
        let theta = br#"{"task": "cargo", "theta": [-1, -2, -3, -4]}"#;
        assert!(matches!(parse_import(theta), Ok(Imported::Theta(_))));
        let file = settings_file("cargo", json!({"seed": 3})).to_string();
        assert_eq!(
            parse_import(file.as_bytes()),
            Ok(Imported::Settings {
                panel: Some("cargo".to_owned()),
                settings: json!({"seed": 3})
            })
        );
        assert_eq!(
            parse_import(br#"{"seed": 3}"#),
            Ok(Imported::Settings {
                panel: None,
                settings: json!({"seed": 3})
            })
        );
    }

    #[test]
    fn bad_files_are_refused_with_a_reason() {
        let big = vec![b' '; MAX_IMPORT_BYTES + 1];
        for (bytes, reason) in [
            (&big[..], "more than"),
            (&[0xff, 0xfe][..], "UTF-8"),
            (&b"{ nope"[..], "not JSON"),
            (&b"[1, 2]"[..], "not a JSON object"),
            (
                &br#"{"format": "cafvi-lab settings"}"#[..],
                "without its panel",
            ),
        ] {
            let err = parse_import(bytes).unwrap_err();
            assert!(err.contains(reason), "{err:?} lacks {reason:?}");
        }
    }
}
