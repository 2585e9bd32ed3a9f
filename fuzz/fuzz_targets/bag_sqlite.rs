//! A rosbag2 SQLite storage file (`.db3`) of arbitrary bytes through the bag reader.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = reflex_nav_fuzz::scratch("input_0.db3");
    if std::fs::write(&path, data).is_ok() {
        reflex_nav_fuzz::read_bag(&path);
    }
});
