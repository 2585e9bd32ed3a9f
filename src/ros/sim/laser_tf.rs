//! What the simulator publishes with `--scan` in place of `pose`, `odom` and `obstacles`:
//! `/tf_static` (map → odom, base_link → laser), `/tf` (odom → base_link) and a
//! `LaserScan` in `laser` of the world's obstacles and walls ([`crate::world::laser`]). Pure.

use super::logic::StateMessages;
use crate::rng::Rng;
use crate::ros::wire::messages::{Header, Quaternion, Time, Vector3};
use crate::ros::wire::tf_scan_messages::{LaserScan, TFMessage, Transform, TransformStamped};
use crate::world::geometry::Point;
use crate::world::laser::{LaserParams, cast};
use crate::world::simulated_world::World;

/// Where odom is in map (x, y, yaw): not the identity, so that a node must compose the
/// chain to find the robot (as after an odometry drift a localiser corrects).
pub const ODOM_IN_MAP: (f64, f64, f64) = (0.5, -0.25, 0.1);

/// The laser's mount: this far ahead of base_link (m), facing the same way.
pub const LASER_AHEAD: f64 = 0.1;

pub const ODOM_FRAME: &str = "odom";
pub const LASER_FRAME: &str = "laser";

fn planar(
    parent: &str,
    child: &str,
    (x, y, yaw): (f64, f64, f64),
    stamp: Time,
) -> TransformStamped {
    TransformStamped {
        header: Header {
            stamp,
            frame_id: parent.into(),
        },
        child_frame_id: child.into(),
        transform: Transform {
            translation: Vector3 { x, y, z: 0.0 },
            rotation: Quaternion::from_yaw(yaw),
        },
    }
}

/// `/tf_static`: map → odom and base_link → laser.
pub fn static_tf(map: &str, base: &str, stamp: Time) -> TFMessage {
    TFMessage {
        transforms: vec![
            planar(map, ODOM_FRAME, ODOM_IN_MAP, stamp),
            planar(base, LASER_FRAME, (LASER_AHEAD, 0.0, 0.0), stamp),
        ],
    }
}

/// (x, y, yaw) in map → in odom.
fn map_to_odom(x: f64, y: f64, yaw: f64) -> (f64, f64, f64) {
    let (ox, oy, oyaw) = ODOM_IN_MAP;
    let (s, c) = oyaw.sin_cos();
    let (dx, dy) = (x - ox, y - oy);
    (c * dx + s * dy, -s * dx + c * dy, yaw - oyaw)
}

/// `/tf` odom → base_link and the scan, both at the state's stamp.
pub fn tf_and_scan(
    state: &StateMessages,
    world: &World,
    base: &str,
    laser: &LaserParams,
    rng: &mut Rng,
) -> (TFMessage, LaserScan) {
    let p = &state.pose.pose;
    let yaw = p.orientation.yaw();
    let stamp = state.pose.header.stamp;
    let odom = planar(
        ODOM_FRAME,
        base,
        map_to_odom(p.position.x, p.position.y, yaw),
        stamp,
    );
    let at =
        Point::new(p.position.x, p.position.y) + LASER_AHEAD * Point::new(yaw.cos(), yaw.sin());
    let ranges = cast(
        at,
        yaw,
        world.obstacles(),
        &world.workspace.room,
        laser,
        rng,
    );
    let n = ranges.len();
    let scan = LaserScan {
        header: Header {
            stamp,
            frame_id: LASER_FRAME.into(),
        },
        angle_min: laser.angle_min() as f32,
        angle_max: (laser.angle_min() + (n.max(1) - 1) as f64 * laser.angle_increment()) as f32,
        angle_increment: laser.angle_increment() as f32,
        time_increment: 0.0,
        scan_time: 0.0,
        range_min: laser.range_min as f32,
        range_max: laser.range_max as f32,
        ranges,
        intensities: vec![],
    };
    (
        TFMessage {
            transforms: vec![odom],
        },
        scan,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::tf_buffer::TfBuffer;
    use crate::ros::wire::tf_scan_adapters::edge;

    #[test]
    fn the_published_chain_gives_back_the_pose_in_map() {
        let mut tf = TfBuffer::new(TfBuffer::DEFAULT_CACHE);
        for t in static_tf("map", "base_link", Time::default()).transforms {
            tf.insert(&edge(&t), true).unwrap();
        }
        let (x, y, yaw) = map_to_odom(3.0, 4.0, 0.7);
        let stamp = Time {
            sec: 10,
            nanosec: 0,
        };
        tf.insert(
            &edge(&planar("odom", "base_link", (x, y, yaw), stamp)),
            false,
        )
        .unwrap();
        let f = tf.latest("map", "base_link").unwrap();
        let (mx, my) = f.apply_xy(0.0, 0.0);
        assert!(
            (mx - 3.0).abs() < 1e-9 && (my - 4.0).abs() < 1e-9,
            "{mx} {my}"
        );
        assert!((f.yaw() - 0.7).abs() < 1e-9);
        let l = tf.latest("map", "laser").unwrap();
        let (lx, ly) = l.apply_xy(0.0, 0.0);
        assert!((lx - (3.0 + 0.1 * 0.7f64.cos())).abs() < 1e-9);
        assert!((ly - (4.0 + 0.1 * 0.7f64.sin())).abs() < 1e-9);
    }
}
