//! Which panel a URL hash (`#paper`, ...) selects. Pure, so it is tested
//! natively; the browser side lives in `url_hash.rs`.

/// What a URL hash asks for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Route {
    /// No hash (or a bare `#`): the caller picks the panel.
    Empty,
    /// The panel at this index of the registry.
    Panel(usize),
    /// A hash that names no panel; the caller falls back to the default
    /// panel and says so. Holds the hash as given, without `#`, shortened to
    /// [`MAX_SHOWN_CHARS`] characters for display.
    Unknown(String),
}

/// The longest unknown hash repeated back to a person, in characters.
pub const MAX_SHOWN_CHARS: usize = 40;

/// Resolves `hash` (with or without the leading `#`, any case, surrounding
/// white space and any `?parameters` ignored) against the registry's panel
/// ids.
pub fn route_from_hash(hash: &str, ids: &[&str]) -> Route {
    let wanted = hash.trim().trim_start_matches('#');
    let wanted = wanted.split('?').next().unwrap_or_default().trim();
    if wanted.is_empty() {
        return Route::Empty;
    }
    match ids.iter().position(|id| id.eq_ignore_ascii_case(wanted)) {
        Some(index) => Route::Panel(index),
        None => Route::Unknown(shorten(wanted)),
    }
}

/// The URL hash for the panel with this id.
pub fn hash_for(id: &str) -> String {
    format!("#{id}")
}

/// `text`, cut to [`MAX_SHOWN_CHARS`] characters and an ellipsis when longer
/// (for repeating what a person gave back to them).
pub fn shorten(text: &str) -> String {
    if text.chars().count() <= MAX_SHOWN_CHARS {
        text.to_owned()
    } else {
        let mut short: String = text.chars().take(MAX_SHOWN_CHARS).collect();
        short.push('…');
        short
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const IDS: [&str; 2] = ["paper", "policies"];

    #[test]
    fn known_hashes_select_their_panel() {
        assert_eq!(route_from_hash("#paper", &IDS), Route::Panel(0));
        assert_eq!(route_from_hash("policies", &IDS), Route::Panel(1));
        assert_eq!(route_from_hash(" #Policies ", &IDS), Route::Panel(1));
        assert_eq!(route_from_hash("#policies?a=1", &IDS), Route::Panel(1));
        assert_eq!(route_from_hash("#?a=1", &IDS), Route::Empty);
    }

    #[test]
    fn empty_hashes_leave_the_choice_to_the_caller() {
        assert_eq!(route_from_hash("", &IDS), Route::Empty);
        assert_eq!(route_from_hash("#", &IDS), Route::Empty);
        assert_eq!(route_from_hash("  ", &IDS), Route::Empty);
    }

    #[test]
    fn unknown_hashes_are_reported_shortened() {
        assert_eq!(
            route_from_hash("#nonsense", &IDS),
            Route::Unknown("nonsense".to_owned())
        );
        let long = "x".repeat(500);
        match route_from_hash(&long, &IDS) {
            Route::Unknown(shown) => {
                assert_eq!(shown.chars().count(), MAX_SHOWN_CHARS + 1);
                assert!(shown.ends_with('…'));
            }
            other => panic!("expected Unknown, got {other:?}"),
        }
    }

    #[test]
    fn hash_for_round_trips() {
        for (index, id) in IDS.iter().enumerate() {
            assert_eq!(route_from_hash(&hash_for(id), &IDS), Route::Panel(index));
        }
    }
}
