//! CDR of `odom` (Odometry) through the node's decoder and logic (see `reflex_nav_fuzz::cdr`).
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::wire::messages::Odometry;

fuzz_target!(|data: &[u8]| {
    reflex_nav_fuzz::cdr::run::<Odometry>(data, "odom", NodeLogic::on_odom);
});
