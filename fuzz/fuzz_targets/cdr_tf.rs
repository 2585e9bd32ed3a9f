//! CDR of `/tf` and `/tf_static` (TFMessage) through the node's decoder and TF buffer,
//! with `pose_source: tf`: the message goes (as /tf, and separately as /tf_static) into a
//! buffer that holds map -> odom (static) and odom -> base_link; then the robot's pose from
//! TF, a goal and a plan in `odom` moved into `map`, and a control tick. Asserts: the step
//! and twist as in `reflex_nav_fuzz::cdr` (nothing non-finite, the speed cap, whatever
//! pose, goal or plan TF made of the edges); the message reads back from its log copy.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::bag_log::{cdr_bytes, from_cdr_bytes};
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{NodeParams, PoseSource};
use reflex_nav::ros::node::tf_scan::TfScanInputs;
use reflex_nav::ros::wire::messages::{Path, PoseStamped};
use reflex_nav::ros::wire::tf_scan_messages::TFMessage;
use reflex_nav_fuzz::cdr::{check, pose, primed_with};
use reflex_nav_fuzz::tf::edge;
use std::sync::OnceLock;

fn primed() -> &'static NodeLogic {
    static LOGIC: OnceLock<NodeLogic> = OnceLock::new();
    LOGIC.get_or_init(|| {
        primed_with(NodeParams {
            pose_source: PoseSource::Tf,
            ..NodeParams::default()
        })
    })
}

fn in_odom(mut p: PoseStamped) -> PoseStamped {
    p.header.frame_id = "odom".into();
    p
}

fn run(msg: &TFMessage, is_static: bool) {
    let mut logic = primed().clone();
    let params = logic.params().clone();
    let now = 0.05;
    let mut inputs = TfScanInputs::default();
    let _ = inputs.on_tf(&edge("map", "odom", -1.0, 0.5, 0.2, 0.0), true);
    let _ = inputs.on_tf(&edge("odom", "base_link", 4.0, 2.0, 0.1, 0.0), false);
    let _ = inputs.on_tf(msg, is_static);
    let p = inputs.pose(&params, now);
    logic.on_tf_pose(p.map_err(|e| e.to_string()), now);
    let goal = in_odom(pose(5.0, 5.0, 0));
    if let Ok(g) = inputs.goal_into_global(&goal, &params) {
        let _ = logic.on_goal(&g, now);
    }
    let plan = Path {
        header: goal.header.clone(),
        poses: vec![in_odom(pose(4.0, 4.0, 0)), goal],
    };
    if let Ok(p) = inputs.plan_into_global(&plan, &params) {
        let _ = logic.on_plan(&p, now);
    }
    let max_speed = params.max_speed;
    if let Some(out) = logic.tick(now) {
        check(&out, max_speed);
    }
}

fuzz_target!(|data: &[u8]| {
    let msg = match from_cdr_bytes::<TFMessage>(data) {
        Ok(msg) => msg,
        Err(e) => {
            let _ = primed().clone().on_unreadable("tf", e, 0.05);
            return;
        }
    };
    let again = cdr_bytes(&msg).expect("a decoded TF message serialises");
    assert!(
        from_cdr_bytes::<TFMessage>(&again).is_ok(),
        "the log copy reads back"
    );
    run(&msg, false);
    run(&msg, true);
});
