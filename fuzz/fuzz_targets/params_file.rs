//! An arbitrary ROS 2 `--params-file` applied to the node's parameters.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav_fuzz as _; // its allocation limit

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut params = NodeParams::default();
    let path = std::path::Path::new("params.yaml");
    if params
        .apply_file_text(text, path, "reflex_nav", "/reflex_nav")
        .is_ok()
    {
        let _ = params.effective_save_path();
        let _ = params.room_units();
    }
});
