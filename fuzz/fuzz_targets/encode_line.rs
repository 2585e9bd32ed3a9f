//! An arbitrary line of `reflex-nav encode`: refused with a reason, or answered with five
//! finite signals in [0, 1] and a z in [-1, 1] (SPEC.md §3).
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav_fuzz as _; // its allocation limit
use std::sync::OnceLock;

fuzz_target!(|data: &[u8]| {
    static K: OnceLock<Constants> = OnceLock::new();
    let k = K.get_or_init(Constants::paper);
    let Ok(line) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(v) = reflex_nav::pathfinder::encode_line::answer(line, k) else {
        return;
    };
    let signals = v["signals"].as_array().expect("signals");
    assert_eq!(signals.len(), 5);
    for s in signals {
        let s = s.as_f64().unwrap_or(f64::NAN);
        assert!((0.0..=1.0).contains(&s), "signal {s} for {line}");
    }
    if let Some(z) = v.get("z") {
        let z = z.as_f64().unwrap_or(f64::NAN);
        assert!((-1.0..=1.0).contains(&z), "z {z} for {line}");
    }
});
