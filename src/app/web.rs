//! Start-up in the browser: find the canvas of `web/index.html`, start the
//! lab on it, and replace the loading text by the lab or by an error that a
//! person can read. With the hash `#bench` the page runs the core timings of
//! [`crate::experiment::timing`] instead and shows them as JSON in
//! `<pre id="bench-results">` (read by `tests/browser/bench.mjs`).

use wasm_bindgen::JsCast as _;

/// The id of the canvas in `web/index.html`.
const CANVAS_ID: &str = "cafvi_canvas";
/// The id of the loading text in `web/index.html`.
const LOADING_ID: &str = "loading";

/// The hash that runs the core timings instead of the lab.
const BENCH_HASH: &str = "#bench";
/// The id of the element the timings are written to.
const BENCH_ID: &str = "bench-results";

/// Starts the lab (returns at once; the lab runs from the browser's event
/// loop).
pub fn start() {
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    let hash = web_sys::window().and_then(|w| w.location().hash().ok());
    if hash.as_deref() == Some(BENCH_HASH) {
        if let Err(message) = bench() {
            log::error!("cafvi-lab timings failed: {message}");
            show_error(&message);
        }
        return;
    }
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

/// Runs the core timings and writes them, as JSON, into a new
/// `<pre id="bench-results">`.
fn bench() -> Result<(), String> {
    use crate::experiment::timing::{run_all, TimingPlan};
    let document = web_sys::window()
        .and_then(|window| window.document())
        .ok_or("no document")?;
    let origin = web_time::Instant::now();
    let now = || origin.elapsed().as_secs_f64();
    let timings = run_all(TimingPlan::default(), &now, &mut |name| {
        log::info!("timing {name}");
    })
    .map_err(|e| e.0)?;
    let json = serde_json::json!({ "runner": "wasm", "timings": timings });
    let pre = document
        .create_element("pre")
        .map_err(|_| "cannot create an element")?;
    pre.set_id(BENCH_ID);
    pre.set_text_content(Some(&json.to_string()));
    document
        .body()
        .ok_or("no body")?
        .append_child(&pre)
        .map_err(|_| "cannot show the timings")?;
    if let Some(loading) = document.get_element_by_id(LOADING_ID) {
        loading.remove();
    }
    Ok(())
}

/// Sets the page's title (the browser's tab, and what tests read).
pub fn set_title(title: &str) {
    if let Some(document) = web_sys::window().and_then(|window| window.document()) {
        document.set_title(title);
    }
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
