//! Fuzzing by proptest (issue 7): what reaches the lab from outside never
//! panics. The URL hash (any text, and real keys with hostile values) and
//! the stored settings (any text, and hostile JSON) as the lab starts from
//! them; a dropped file's bytes (any bytes, and mutations of a valid
//! settings file and of a learned theta).
//!
//! More cases: `PROPTEST_CASES=20000 cargo test --release --features gui --test fuzz_lab`.
#![cfg(feature = "gui")]

use cafvi_lab::app::import::parse_import;
use cafvi_lab::app::{panels, LabApp, StartUp};
use proptest::prelude::*;

/// Starts the lab; reads back what it shows of the start.
fn start(stored_state: Option<String>, url_hash: Option<String>) {
    let app = LabApp::from_start(
        panels(),
        StartUp {
            stored_state,
            url_hash,
        },
    );
    let hash = app.url_hash();
    assert!(hash.starts_with('#'), "{hash:?}");
    for note in app.notes() {
        assert!(!note.is_empty());
    }
}

/// Keys the panels read from a hash, and a few they do not.
const KEYS: [&str; 16] = [
    "seed",
    "learn.gamma",
    "learn.n_s",
    "learn.max_iterations",
    "policy",
    "start_m",
    "speed",
    "policies",
    "camera.distance_m",
    "vehicles",
    "robots",
    "robot_accel_m_s2",
    "disturbance.process_noise",
    "max_dim",
    "teacher",
    "no.such.key",
];

const PANELS: [&str; 8] = [
    "paper",
    "policies",
    "scaling",
    "learner",
    "cargo",
    "rendezvous",
    "robustness",
    "nowhere",
];

/// Values a hostile link holds.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("NaN".to_owned()),
        Just("inf".to_owned()),
        Just("-1e308".to_owned()),
        Just("1e400".to_owned()),
        Just("18446744073709551616".to_owned()),
        Just("-1".to_owned()),
        Just("".to_owned()),
        Just("%FF%FE".to_owned()),
        Just("1,2".to_owned()),
        Just("true".to_owned()),
        (-1e6f64..1e6).prop_map(|v| format!("{v}")),
        "[a-z0-9,.%-]{0,12}",
    ]
}

fn hostile_hash() -> impl Strategy<Value = String> {
    (
        prop::sample::select(PANELS.to_vec()),
        prop::collection::vec((prop::sample::select(KEYS.to_vec()), value()), 0..6),
    )
        .prop_map(|(panel, pairs)| {
            let query: Vec<String> = pairs.iter().map(|(k, v)| format!("{k}={v}")).collect();
            format!("#{panel}?{}", query.join("&"))
        })
}

const SETTINGS_FILE: &str = r#"{"format":"cafvi-lab settings","panel":"learner","settings":{"seed":3,"learn":{"gamma":0.9,"n_s":200}}}"#;
const THETA_FILE: &str = r#"{"task":"cargo","policy":"convex-sum","seed":0,"theta":[-23.3,-0.3,-44.0,-0.6],"viable":true}"#;

fn mutated(valid: &'static str) -> impl Strategy<Value = Vec<u8>> {
    prop::collection::vec((0usize..valid.len(), any::<u8>(), any::<bool>()), 1..6).prop_map(
        move |edits| {
            let mut bytes = valid.as_bytes().to_vec();
            for (at, b, insert) in edits {
                let at = at.min(bytes.len().saturating_sub(1));
                if insert || bytes.is_empty() {
                    bytes.insert(at, b);
                } else {
                    bytes.remove(at);
                }
            }
            bytes
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn any_hash_starts_the_lab(hash in ".{0,80}") {
        start(None, Some(hash));
    }

    #[test]
    fn hostile_links_start_the_lab(hash in hostile_hash()) {
        start(None, Some(hash));
    }

    #[test]
    fn any_stored_settings_start_the_lab(stored in ".{0,120}") {
        start(Some(stored), None);
    }

    #[test]
    fn hostile_stored_settings_start_the_lab(
        panel in prop::sample::select(PANELS.to_vec()),
        key in prop::sample::select(KEYS.to_vec()),
        v in value(),
    ) {
        let leaf = key.rsplit('.').next().unwrap_or(key);
        let stored = format!(
            r#"{{"version": 1, "panel": "{panel}", "panels": {{"{panel}": {{"{leaf}": {v}}}}}}}"#
        );
        start(Some(stored), Some(format!("#{panel}")));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn any_dropped_bytes_are_read_or_refused(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let _ = parse_import(&bytes);
    }

    #[test]
    fn a_mutated_settings_file_is_read_or_refused(bytes in mutated(SETTINGS_FILE)) {
        let _ = parse_import(&bytes);
    }

    #[test]
    fn a_mutated_theta_file_is_read_or_refused(bytes in mutated(THETA_FILE)) {
        let _ = parse_import(&bytes);
    }
}

#[test]
fn the_valid_files_are_read_as_what_they_are() {
    use cafvi_lab::app::import::Imported;
    let settings = parse_import(SETTINGS_FILE.as_bytes()).unwrap();
    assert!(
        matches!(&settings, Imported::Settings { panel: Some(p), .. } if p == "learner"),
        "{settings:?}"
    );
    assert!(matches!(
        parse_import(THETA_FILE.as_bytes()).unwrap(),
        Imported::Theta(_)
    ));
}

#[test]
fn bad_rendezvous_disturbances_in_a_link_are_refused_with_a_note() {
    for (value, wanted) in [
        ("disturbance.process_noise=NaN", "disturbance.process_noise"),
        ("disturbance.process_noise=5", "process noise must be in"),
        ("disturbance.robot_accel_scale=1e300", "true accel"),
        (
            "disturbance.axis_samples=2",
            "axis samples k must be in [3, 21], got 2",
        ),
        ("disturbance.gust_m_s2=-1", "gust sd (m/s^2) must be in"),
        ("disturbance.gust_m_s2=NaN", "disturbance.gust_m_s2"),
        (
            "disturbance.gust_m_s2=1e300",
            "gust sd (m/s^2) must be in [0, 2], got 1e300",
        ),
        ("disturbance.lag_s=0", "actuator lag (s) must be in"),
        ("disturbance.lag_s=1e9", "actuator lag (s) must be in"),
        (
            "disturbance.cable_length_m=0",
            "cable length (m) must be in",
        ),
        (
            "disturbance.cable_length_m=-0.5",
            "cable length (m) must be in",
        ),
        ("disturbance.lag_on=maybe", "disturbance.lag_on"),
    ] {
        let app = LabApp::from_start(
            panels(),
            StartUp {
                stored_state: None,
                url_hash: Some(format!("#rendezvous?{value}")),
            },
        );
        assert!(
            app.notes().iter().any(|n| n.contains(wanted)),
            "{value}: {:?}",
            app.notes()
        );
    }
}
