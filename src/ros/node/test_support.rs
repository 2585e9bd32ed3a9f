//! What the node's unit tests share: a node driving the paper's model and poses in `map`.

use super::logic::NodeLogic;
use super::params::NodeParams;
use crate::ros::wire::messages::{Header, PoseStamped, Quaternion, Time};

/// A node with the paper's model that does not wait for obstacles.
pub fn paper_node() -> NodeLogic {
    let model = crate::training::model::Model::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/config/models/paper.yaml"
    )))
    .expect("config/models/paper.yaml loads");
    let params = NodeParams {
        require_obstacles: false,
        ..Default::default()
    };
    NodeLogic::new(params, model)
}

/// The robot at (x, y) facing +x in `map`, stamped 1000 s + `t`.
pub fn pose_at(x: f64, y: f64, t: f64) -> PoseStamped {
    let mut p = PoseStamped {
        header: Header {
            stamp: Time::from_secs_f64(1000.0 + t),
            frame_id: "map".into(),
        },
        ..Default::default()
    };
    (p.pose.position.x, p.pose.position.y) = (x, y);
    p.pose.orientation = Quaternion::from_yaw(0.0);
    p
}
