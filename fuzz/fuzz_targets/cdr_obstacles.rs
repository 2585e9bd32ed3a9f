//! CDR of `obstacles` (CircleObstacleArray) through the node's decoder and logic (see `reflex_nav_fuzz::cdr`).
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::wire::messages::CircleObstacleArray;

fuzz_target!(|data: &[u8]| {
    reflex_nav_fuzz::cdr::run::<CircleObstacleArray>(data, "obstacles", NodeLogic::on_obstacles);
});
