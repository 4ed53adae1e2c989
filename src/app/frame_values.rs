//! What the shell tells the panels for one frame (teacher mode, the work
//! budget): values in egui's temporary memory, each under its own key.

/// Keeps `value` under `key` for the panels.
pub(crate) fn set<T: Clone + Send + Sync + 'static>(ctx: &egui::Context, key: &str, value: T) {
    ctx.data_mut(|data| data.insert_temp(egui::Id::unique(key), value));
}

/// The value under `key`, if the shell set one.
pub(crate) fn get<T: Clone + Send + Sync + 'static>(ctx: &egui::Context, key: &str) -> Option<T> {
    ctx.data(|data| data.get_temp(egui::Id::unique(key)))
}
