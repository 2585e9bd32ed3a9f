//! An arbitrary workspace YAML file: parsed and validated; one that loads round-trips.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::world::workspace::Workspace;
use reflex_nav_fuzz as _; // its allocation limit

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(ws) = Workspace::from_yaml_str(text, "fuzz.yaml") {
        let again = Workspace::from_yaml_str(&ws.to_yaml(), "round trip");
        assert!(
            again.is_ok(),
            "a valid workspace does not read back: {again:?}"
        );
        let _ = ws.is_dynamic();
    }
});
