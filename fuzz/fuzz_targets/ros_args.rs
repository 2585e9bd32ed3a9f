//! Arbitrary `--ros-args` (arguments separated by NUL bytes): parsed, the node's names
//! expanded and remapped, and every `-p` applied to the node's parameters, as `reflex-nav
//! node` does before it joins the domain.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::wire::ros_args::{self, Names};
use reflex_nav_fuzz as _; // its allocation limit

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let args: Vec<String> = text.split('\0').map(str::to_string).collect();
    let Ok(ra) = ros_args::parse(&args) else {
        return;
    };
    let Ok(names) = Names::new(&ra, "reflex_nav") else {
        return;
    };
    let _ = names.fully_qualified_node();
    for n in ["goal_pose", "~/save_model", "/obstacles", "step"] {
        let _ = names.resolve(n);
    }
    let mut params = NodeParams::default();
    for (name, value) in &ra.params {
        let _ = params.set(name, value, false);
    }
    let _ = params.effective_save_path();
});
