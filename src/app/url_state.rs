//! A view in the URL hash: `#cargo?seed=3&start_m=-1.5,-2,1`. The part
//! before `?` names the panel (see [`super::route`]); the pairs after it are
//! the panel's settings that differ from the paper's defaults, one leaf of
//! the settings' JSON per pair, by its dotted path (`learn.gamma=0.95`).
//! The `?` itself says "this is the whole view": `#cargo?` is the paper's
//! defaults, while a bare `#cargo` only selects the panel, which keeps the
//! settings stored from an earlier visit.
//!
//! Pure (no egui), so every rule here is tested natively: splitting and
//! joining a hash with percent-encoding, the pairs of a settings value
//! against its defaults, and applying pairs back field by field, where a
//! value that cannot be read, or that the panel refuses, is skipped with a
//! note and the other fields still apply.

use super::route::shorten;
use serde_json::Value;

/// The longest hash read, in bytes; a longer one is cut there (with a note).
pub const MAX_HASH_BYTES: usize = 8192;

/// The most pairs read from one hash; the rest are ignored (with a note).
pub const MAX_PAIRS: usize = 200;

/// A hash taken apart: the panel's id and its `key=value` pairs (decoded).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct HashParts {
    /// The panel id, before any `?`, trimmed, without `#`.
    pub id: String,
    /// Whether there is a `?`: the hash gives the whole view.
    pub has_query: bool,
    /// The pairs after `?`, percent-decoded, in order.
    pub pairs: Vec<(String, String)>,
    /// What could not be read (a pair without `=`, a bad escape), for a person.
    pub notes: Vec<String>,
}

/// Splits `#id?k=v&k=v` (the `#` optional). Never fails: what cannot be read
/// is left out and described in [`HashParts::notes`].
pub fn split_hash(hash: &str) -> HashParts {
    let mut parts = HashParts::default();
    let mut hash = hash.trim();
    if hash.len() > MAX_HASH_BYTES {
        let mut cut = MAX_HASH_BYTES;
        while !hash.is_char_boundary(cut) {
            cut -= 1;
        }
        hash = &hash[..cut];
        parts.notes.push(format!(
            "The URL's parameters are longer than {MAX_HASH_BYTES} bytes; the rest was ignored."
        ));
    }
    let hash = hash.strip_prefix('#').unwrap_or(hash);
    let (id, query) = hash.split_once('?').unwrap_or((hash, ""));
    parts.id = id.trim().to_owned();
    parts.has_query = hash.contains('?');
    for (index, piece) in query.split('&').filter(|p| !p.is_empty()).enumerate() {
        if index == MAX_PAIRS {
            parts.notes.push(format!(
                "The URL has more than {MAX_PAIRS} parameters; the rest were ignored."
            ));
            break;
        }
        let Some((key, value)) = piece.split_once('=') else {
            parts.notes.push(format!(
                "URL parameter \"{}\" has no value (key=value); ignored.",
                shorten(piece)
            ));
            continue;
        };
        match (percent_decode(key), percent_decode(value)) {
            (Some(key), Some(value)) => parts.pairs.push((key, value)),
            _ => parts.notes.push(format!(
                "URL parameter \"{}\" has a bad %-escape; ignored.",
                shorten(piece)
            )),
        }
    }
    parts
}

/// `#id?` or `#id?k=v&...`, percent-encoding keys and values: the whole
/// view, so always with its `?`.
pub fn join_hash(id: &str, pairs: &[(String, String)]) -> String {
    let mut hash = format!("#{id}?");
    for (index, (key, value)) in pairs.iter().enumerate() {
        if index > 0 {
            hash.push('&');
        }
        hash.push_str(&percent_encode(key));
        hash.push('=');
        hash.push_str(&percent_encode(value));
    }
    hash
}

/// Escapes every byte but ASCII letters, digits and `-._~,:` as `%XX`.
pub fn percent_encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for byte in text.bytes() {
        if byte.is_ascii_alphanumeric() || b"-._~,:".contains(&byte) {
            out.push(char::from(byte));
        } else {
            out.push_str(&format!("%{byte:02X}"));
        }
    }
    out
}

/// Undoes [`percent_encode`] (any `%XX` escape); `None` for a bad escape or
/// bytes that are not UTF-8.
pub fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// The pairs of `current` that differ from `defaults`: one per leaf (a
/// value that is not an object), keyed by its dotted path, in the JSON
/// object's (sorted) key order.
pub fn settings_pairs(current: &Value, defaults: &Value) -> Vec<(String, String)> {
    let mut pairs = Vec::new();
    diff_into(&mut pairs, "", current, Some(defaults));
    pairs
}

fn diff_into(
    out: &mut Vec<(String, String)>,
    path: &str,
    current: &Value,
    default: Option<&Value>,
) {
    if default == Some(current) {
        return;
    }
    match current {
        Value::Object(map) => {
            let defaults = default.and_then(Value::as_object);
            for (key, value) in map {
                let child = if path.is_empty() {
                    key.clone()
                } else {
                    format!("{path}.{key}")
                };
                diff_into(out, &child, value, defaults.and_then(|d| d.get(key)));
            }
        }
        leaf => out.push((path.to_owned(), leaf_text(leaf))),
    }
}

/// A leaf as URL text: strings as they are, numbers and booleans as JSON,
/// arrays of those joined by commas, anything else as JSON.
pub fn leaf_text(leaf: &Value) -> String {
    match leaf {
        Value::String(text) => text.clone(),
        Value::Array(items) if items.iter().all(is_scalar) => {
            items.iter().map(leaf_text).collect::<Vec<_>>().join(",")
        }
        other => other.to_string(),
    }
}

fn is_scalar(value: &Value) -> bool {
    matches!(value, Value::String(_) | Value::Number(_) | Value::Bool(_))
}

/// Reads URL text as a leaf shaped like `like` (the value it replaces):
/// a string stays text; a number or boolean must parse as one; an array is
/// split at commas, each item shaped like `like`'s first. Without a `like`
/// (a field the defaults leave out), JSON where it parses, else text.
pub fn parse_leaf(text: &str, like: Option<&Value>) -> Result<Value, String> {
    let json = || serde_json::from_str::<Value>(text).ok();
    match like {
        Some(Value::String(_)) => Ok(Value::String(text.to_owned())),
        Some(Value::Number(_)) => {
            parse_number(text).ok_or_else(|| "not a finite number".to_owned())
        }
        Some(Value::Bool(_)) => match text {
            "true" | "1" => Ok(Value::Bool(true)),
            "false" | "0" => Ok(Value::Bool(false)),
            _ => Err("not true or false".to_owned()),
        },
        Some(Value::Array(items)) if text.starts_with('[') => json()
            .filter(Value::is_array)
            .ok_or_else(|| format!("not a list like {}", Value::Array(items.clone()))),
        Some(Value::Array(items)) => {
            if text.is_empty() {
                return Ok(Value::Array(Vec::new()));
            }
            let item_like = items.first();
            text.split(',')
                .map(|item| parse_leaf(item, item_like))
                .collect::<Result<Vec<_>, _>>()
                .map(Value::Array)
        }
        _ => Ok(parse_number(text)
            .or_else(|| json().filter(|v| !v.is_string()))
            .unwrap_or_else(|| Value::String(text.to_owned()))),
    }
}

/// A number as written: an integer where it is one, else the nearest `f64`
/// (Rust's parser, exact to the last bit, so a written `f64` reads back the
/// same); `None` for text that is no finite number.
fn parse_number(text: &str) -> Option<Value> {
    if let Ok(n) = text.parse::<u64>() {
        return Some(Value::from(n));
    }
    if let Ok(n) = text.parse::<i64>() {
        return Some(Value::from(n));
    }
    let x = text.parse::<f64>().ok().filter(|x| x.is_finite())?;
    // Rust reads "inf" and "nan" as numbers; a URL means text there.
    if !text
        .bytes()
        .all(|b| b.is_ascii_digit() || b"+-.eE".contains(&b))
    {
        return None;
    }
    serde_json::Number::from_f64(x).map(Value::Number)
}

/// The value at a dotted path, if every step is an object holding the next.
pub fn get_path<'a>(root: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(root, |at, key| at.get(key))
}

/// Sets the value at a dotted path, making objects on the way where there
/// is something else (so `learn.fit.SignConstrained.margin` replaces a
/// `learn.fit` of `"LeastSquares"`). Refuses an empty path or empty step.
pub fn set_path(root: &mut Value, path: &str, value: Value) -> Result<(), String> {
    if path.is_empty() || path.split('.').any(str::is_empty) {
        return Err("an empty parameter name".to_owned());
    }
    let mut at = root;
    for key in path.split('.') {
        if !at.is_object() {
            *at = Value::Object(serde_json::Map::new());
        }
        let Value::Object(map) = at else {
            unreachable!("made an object above")
        };
        at = map.entry(key.to_owned()).or_insert(Value::Null);
    }
    *at = value;
    Ok(())
}

/// Applies `pairs` on top of `defaults`, one by one. `accept` is handed each
/// candidate settings value; it loads it (into the panel) and returns the
/// settings as the panel now holds them, or the reason it refuses them. A
/// pair that cannot be read, that `accept` refuses, or that does not survive
/// the loading (an unknown name) is skipped with a note; the others apply.
/// `accept` is last called with the returned value, so the panel ends in it.
///
/// `panel` names the panel in the notes ("the Cargo delivery panel").
pub fn apply_pairs(
    panel: &str,
    defaults: &Value,
    pairs: &[(String, String)],
    mut accept: impl FnMut(&Value) -> Result<Value, String>,
) -> (Value, Vec<String>) {
    let mut notes = Vec::new();
    let mut current = match accept(defaults) {
        Ok(saved) => saved,
        Err(reason) => {
            notes.push(format!(
                "The {panel} panel refused its own defaults ({reason})."
            ));
            return (defaults.clone(), notes);
        }
    };
    let mut last_accepted = true;
    for (key, text) in pairs {
        let shown = format!("{}={}", shorten(key), shorten(text));
        let like = get_path(&current, key).filter(|v| !v.is_object());
        let parsed = parse_leaf(text, like);
        let mut candidate = current.clone();
        let outcome = parsed
            .and_then(|value| {
                set_path(&mut candidate, key, value.clone())?;
                Ok(value)
            })
            .and_then(|value| {
                last_accepted = false;
                let saved = accept(&candidate)?;
                if get_path(&saved, key).is_some_and(|kept| same_leaf(kept, &value)) {
                    Ok(saved)
                } else {
                    Err(format!("the {panel} panel has no such setting"))
                }
            });
        match outcome {
            Ok(saved) => {
                current = saved;
                last_accepted = true;
            }
            Err(reason) => notes.push(format!("URL parameter {shown} ignored: {reason}.")),
        }
    }
    if !last_accepted {
        if let Err(reason) = accept(&current) {
            notes.push(format!(
                "The {panel} panel could not restore its settings ({reason})."
            ));
        }
    }
    (current, notes)
}

/// Whether two leaves are the same setting: numbers by value (`20` and
/// `20.0` alike), lists item by item, the rest exactly.
pub fn same_leaf(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => x == y || x.as_f64() == y.as_f64(),
        (Value::Array(x), Value::Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(a, b)| same_leaf(a, b))
        }
        _ => a == b,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn a_hash_splits_into_id_and_pairs() {
        let parts = split_hash("#cargo?seed=3&start_m=-1.5,-2,1");
        assert_eq!(parts.id, "cargo");
        assert_eq!(
            parts.pairs,
            [
                ("seed".to_owned(), "3".to_owned()),
                ("start_m".to_owned(), "-1.5,-2,1".to_owned())
            ]
        );
        assert!(parts.notes.is_empty());
        assert!(parts.has_query);
        assert_eq!(split_hash("paper").id, "paper");
        assert!(!split_hash("#paper").has_query);
        assert_eq!(split_hash("").id, "");
    }

    #[test]
    fn malformed_pairs_are_noted_and_the_rest_kept() {
        let parts = split_hash("#learner?seed&gamma=%ZZ&ok=1&&=2&x=%E2%82");
        assert_eq!(parts.id, "learner");
        assert_eq!(
            parts.pairs,
            [
                ("ok".to_owned(), "1".to_owned()),
                (String::new(), "2".to_owned())
            ]
        );
        assert_eq!(parts.notes.len(), 3, "{:?}", parts.notes);
        let long = format!("#a?{}", "k=v&".repeat(5000));
        let parts = split_hash(&long);
        assert_eq!(parts.pairs.len(), MAX_PAIRS);
        assert_eq!(parts.notes.len(), 2, "{:?}", parts.notes);
    }

    #[test]
    fn encoding_escapes_what_would_break_the_hash() {
        let pairs = vec![("a b".to_owned(), "x&y=z#%é".to_owned())];
        let hash = join_hash("p", &pairs);
        assert_eq!(hash, "#p?a%20b=x%26y%3Dz%23%25%C3%A9");
        assert_eq!(split_hash(&hash).pairs, pairs);
        assert_eq!(join_hash("p", &[]), "#p?");
    }

    #[test]
    fn pairs_are_the_leaves_that_differ() {
        let defaults = json!({"seed": 1, "learn": {"gamma": 0.9, "n_s": 500}, "on": ["a", "b"]});
        let current = json!({"seed": 3, "learn": {"gamma": 0.9, "n_s": 50}, "on": ["b"]});
        assert_eq!(
            settings_pairs(&current, &defaults),
            [
                ("learn.n_s".to_owned(), "50".to_owned()),
                ("on".to_owned(), "b".to_owned()),
                ("seed".to_owned(), "3".to_owned())
            ]
        );
        assert!(settings_pairs(&defaults, &defaults).is_empty());
    }

    #[test]
    fn leaves_parse_by_the_shape_they_replace() {
        assert_eq!(parse_leaf("3", Some(&json!(1))), Ok(json!(3)));
        assert!(parse_leaf("nan", Some(&json!(1.0))).is_err());
        assert!(parse_leaf("1e999", Some(&json!(1.0))).is_err());
        assert_eq!(parse_leaf("3", Some(&json!("x"))), Ok(json!("3")));
        assert_eq!(parse_leaf("0", Some(&json!(true))), Ok(json!(false)));
        assert!(parse_leaf("yes", Some(&json!(true))).is_err());
        assert_eq!(
            parse_leaf("-1.5,2", Some(&json!([0.0]))),
            Ok(json!([-1.5, 2]))
        );
        assert_eq!(parse_leaf("", Some(&json!(["a"]))), Ok(json!([])));
        assert!(parse_leaf("1,x", Some(&json!([0.0]))).is_err());
        assert_eq!(parse_leaf("LeastSquares", None), Ok(json!("LeastSquares")));
        assert_eq!(parse_leaf("0.5", None), Ok(json!(0.5)));
        let x = 9.016_736_295_248_247_f64;
        assert_eq!(parse_leaf(&x.to_string(), Some(&json!(1.0))), Ok(json!(x)));
        assert!(parse_leaf("inf", Some(&json!(1.0))).is_err());
    }

    #[test]
    fn set_path_replaces_leaves_on_the_way() {
        let mut root = json!({"fit": "LeastSquares"});
        set_path(&mut root, "fit.SignConstrained.margin", json!(0.01)).unwrap();
        assert_eq!(root, json!({"fit": {"SignConstrained": {"margin": 0.01}}}));
        assert!(set_path(&mut root, "a..b", json!(1)).is_err());
        assert!(set_path(&mut root, "", json!(1)).is_err());
    }

    /// A stand-in panel: `x` must be in [0, 10]; unknown names are dropped.
    fn accept(value: &Value) -> Result<Value, String> {
        let x = value["x"].as_f64().ok_or("x is not a number")?;
        if !(0.0..=10.0).contains(&x) {
            return Err(format!("x must be in [0, 10], got {x}"));
        }
        Ok(json!({"x": value["x"], "name": value["name"]}))
    }

    #[test]
    fn pairs_apply_field_by_field() {
        let defaults = json!({"x": 1.0, "name": "a"});
        let pairs: Vec<(String, String)> =
            [("x", "20"), ("name", "b"), ("nope", "1"), ("x", "nan")]
                .iter()
                .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
                .collect();
        let (settings, notes) = apply_pairs("Test", &defaults, &pairs, accept);
        assert_eq!(settings, json!({"x": 1.0, "name": "b"}));
        assert_eq!(notes.len(), 3, "{notes:?}");
        assert!(notes[0].contains("x=20") && notes[0].contains("[0, 10]"));
        assert!(notes[1].contains("no such setting"));
        assert!(notes[2].contains("not a finite number"));
    }
}
