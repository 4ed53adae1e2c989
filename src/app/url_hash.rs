//! The browser's URL hash: read it, write it, and repaint when a person
//! changes it (typing a new one, or back/forward). Web only.

use wasm_bindgen::closure::Closure;
use wasm_bindgen::JsCast as _;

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

/// Asks egui for a frame whenever the hash changes, so the shell can follow
/// it. The listener lives as long as the page.
pub fn repaint_on_change(ctx: &egui::Context) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let ctx = ctx.clone();
    let listener = Closure::<dyn FnMut()>::new(move || ctx.request_repaint());
    if let Err(err) =
        window.add_event_listener_with_callback("hashchange", listener.as_ref().unchecked_ref())
    {
        log::warn!("could not listen for URL hash changes: {err:?}");
    }
    listener.forget();
}
