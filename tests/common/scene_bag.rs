//! The replay scene bag (goal, then obstacles and a pose every period), shared by
//! tests/replay.rs (the scene of `bag_peer.py write-scene`) and benches/replay_speed.rs.
//! A plain file so that the bench can include it with `#[path]`.

use reflex_nav::bag::{BagDirWriter, BagWriterOptions, QosProfile, TopicSpec};
use reflex_nav::ros::node::bag_log::cdr_bytes;
use reflex_nav::ros::wire::messages::{self as m, PoseStamped};
use reflex_nav::ros::wire::schema::ros2msg_schema;
use std::path::Path;

/// The first message's time (ns).
const T0: u64 = 1_700_000_000_000_000_000;

fn header(t: u64) -> m::Header {
    m::Header {
        stamp: m::Time {
            sec: (t / 1_000_000_000) as i32,
            nanosec: (t % 1_000_000_000) as u32,
        },
        frame_id: "map".into(),
    }
}

fn pose(t: u64, x: f64, y: f64) -> PoseStamped {
    let mut ps = PoseStamped {
        header: header(t),
        ..Default::default()
    };
    ps.pose.position.x = x;
    ps.pose.position.y = y;
    ps
}

/// The paper's three obstacles (r 0.75) at time `t`.
fn obstacles(t: u64) -> m::CircleObstacleArray {
    m::CircleObstacleArray {
        header: header(t),
        obstacles: [(3.0, 6.0), (6.0, 6.0), (6.0, 3.0)]
            .iter()
            .map(|&(x, y)| m::CircleObstacle {
                center: m::Point { x, y, z: 0.0 },
                radius: 0.75,
                velocity: m::Vector3::default(),
            })
            .collect(),
    }
}

/// Writes the bag to `dir`: the goal (8, 8) at T0, then for k = 1..=n, at T0 + k·period_ns,
/// the obstacles and the pose `at(k)`.
pub fn write_scene(dir: &Path, n: u64, period_ns: u64, at: impl Fn(u64) -> (f64, f64)) {
    let mut w = BagDirWriter::create(dir, BagWriterOptions::default()).unwrap();
    let spec = |topic: &str, ty: &str| TopicSpec {
        topic: topic.into(),
        type_name: ty.into(),
        schema_text: ros2msg_schema(ty).unwrap(),
        offered_qos: vec![QosProfile::reliable(10)],
    };
    let g = w
        .add_topic(spec("/goal_pose", "geometry_msgs/msg/PoseStamped"))
        .unwrap();
    let o = w
        .add_topic(spec(
            "/obstacles",
            "reflex_nav_msgs/msg/CircleObstacleArray",
        ))
        .unwrap();
    let p = w
        .add_topic(spec("/pose", "geometry_msgs/msg/PoseStamped"))
        .unwrap();
    w.write(g, T0, T0, &cdr_bytes(&pose(T0, 8.0, 8.0)).unwrap())
        .unwrap();
    for k in 1..=n {
        let t = T0 + k * period_ns;
        w.write(o, t, t, &cdr_bytes(&obstacles(t)).unwrap())
            .unwrap();
        let (x, y) = at(k);
        w.write(p, t, t, &cdr_bytes(&pose(t, x, y)).unwrap())
            .unwrap();
    }
    w.close().unwrap();
}
