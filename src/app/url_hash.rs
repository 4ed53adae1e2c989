//! The browser's URL hash: read it and write it. Web only. (eframe already
//! asks for a frame on every `hashchange`, so the shell sees a hash that a
//! person typed, or went back or forward to, at its next frame.)

/// The page's address without its hash (`https://host/path/`), or an
/// empty string without a window.
pub fn page_address() -> String {
    let Some(window) = web_sys::window() else {
        return String::new();
    };
    let href = window.location().href().unwrap_or_default();
    match href.split_once('#') {
        Some((address, _)) => address.to_owned(),
        None => href,
    }
}

/// The current hash with its `#`, or `None` without a window.
pub fn read() -> Option<String> {
    web_sys::window()?.location().hash().ok()
}

/// Sets the hash as a new history entry, so that "back" returns to the
/// panel before.
pub fn push(hash: &str) {
    if let Some(window) = web_sys::window() {
        if let Err(err) = window.location().set_hash(hash) {
            log::warn!("could not set the URL hash to {hash}: {err:?}");
        }
    }
}

/// Replaces the hash without a new history entry (used to correct an
/// unknown or missing hash).
pub fn replace(hash: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let result = window.history().and_then(|history| {
        history.replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(hash))
    });
    if let Err(err) = result {
        log::warn!("could not replace the URL hash with {hash}: {err:?}");
    }
}
