//! The lab's entry point: a native window (`cargo run --release`), or the
//! canvas of `web/index.html` when built for the web by trunk.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    env_logger::Builder::from_env(
        env_logger::Env::default().default_filter_or("warn,cafvi_lab=info"),
    )
    .init();
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("cafvi-lab")
            .with_app_id("cafvi-lab")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([480.0, 320.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "cafvi-lab",
        options,
        Box::new(|cc| Ok(Box::new(cafvi_lab::app::LabApp::new(cc)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    cafvi_lab::app::web::start();
}
