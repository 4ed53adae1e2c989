//! Start-up in the browser: find the canvas of `web/index.html`, start the
//! lab on it, and replace the loading text by the lab or by an error that a
//! person can read.

use wasm_bindgen::JsCast as _;

/// The id of the canvas in `web/index.html`.
const CANVAS_ID: &str = "cafvi_canvas";
/// The id of the loading text in `web/index.html`.
const LOADING_ID: &str = "loading";

/// Starts the lab (returns at once; the lab runs from the browser's event
/// loop).
pub fn start() {
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    wasm_bindgen_futures::spawn_local(async {
        if let Err(message) = run().await {
            log::error!("cafvi-lab could not start: {message}");
            show_error(&message);
        }
    });
}

async fn run() -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|window| window.document())
        .ok_or("no document")?;
    let canvas = document
        .get_element_by_id(CANVAS_ID)
        .ok_or_else(|| format!("no element #{CANVAS_ID}"))?
        .dyn_into::<web_sys::HtmlCanvasElement>()
        .map_err(|_| format!("#{CANVAS_ID} is not a canvas"))?;
    eframe::WebRunner::new()
        .start(
            canvas,
            eframe::WebOptions::default(),
            Box::new(|cc| Ok(Box::new(super::LabApp::new(cc)))),
        )
        .await
        .map_err(|err| format!("{err:?}"))?;
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    Ok(())
}

/// Puts `message` where the loading text was.
fn show_error(message: &str) {
    let loading = web_sys::window()
        .and_then(|window| window.document())
        .and_then(|document| document.get_element_by_id(LOADING_ID));
    if let Some(loading) = loading {
        loading.set_class_name("error");
        loading.set_text_content(Some(&format!(
            "The lab could not start: {message}. The browser's console has the details."
        )));
    }
}
