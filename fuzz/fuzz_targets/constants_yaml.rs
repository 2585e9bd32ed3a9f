//! An arbitrary constants YAML file: parsed and validated.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav_fuzz as _; // its allocation limit

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(c) = Constants::from_yaml_str(text, "fuzz.yaml") {
        assert!(c.validate("again").is_ok());
    }
});
