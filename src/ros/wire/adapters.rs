//! Message <-> core conversions: frame checks, finiteness checks and the metre <->
//! workspace-unit scale (`units_per_metre`). A message either converts whole or is rejected
//! with the reason; nothing here keeps state.

use super::messages::{self as m, CircleObstacleArray, Header, Odometry, PoseStamped};
use crate::world::geometry::{Circle, Point};

/// A pose in workspace units with its heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseUnits {
    pub position: Point,
    /// Yaw (rad, REP-103) from the message's orientation.
    pub yaw: f64,
    pub stamp: m::Time,
}

/// Why an incoming message was not used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum InputError {
    #[error("empty frame_id (expected `{expected}`)")]
    EmptyFrame { expected: String },
    #[error("frame `{got}` is not the node's frame `{expected}`")]
    ForeignFrame { got: String, expected: String },
    #[error("{what} is not finite")]
    NotFinite { what: String },
    #[error("obstacle {index}: radius {radius} must be > 0")]
    BadRadius { index: usize, radius: String },
    #[error("plan has no poses")]
    EmptyPlan,
    #[error("cannot decode the message: {0}")]
    Unreadable(String),
    /// A `speed_limit` that is not a speed (`robot::speed_limit`'s reason).
    #[error("{0}; the last good speed limit is kept")]
    BadSpeedLimit(String),
}

/// Checks that `header` is in `frame` (a leading `/` is ignored on both, as tf2 does).
pub fn check_frame(header: &Header, frame: &str) -> Result<(), InputError> {
    let got = header.frame_id.trim_start_matches('/');
    let expected = frame.trim_start_matches('/');
    if got.is_empty() {
        return Err(InputError::EmptyFrame {
            expected: expected.into(),
        });
    }
    if got != expected {
        return Err(InputError::ForeignFrame {
            got: got.into(),
            expected: expected.into(),
        });
    }
    Ok(())
}

fn finite(what: &str, values: &[f64]) -> Result<(), InputError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(InputError::NotFinite { what: what.into() })
    }
}

fn pose_units(
    pose: &m::Pose,
    stamp: m::Time,
    what: &str,
    units_per_metre: f64,
) -> Result<PoseUnits, InputError> {
    let p = pose.position;
    let q = pose.orientation;
    finite(&format!("{what} position"), &[p.x, p.y, p.z])?;
    finite(&format!("{what} orientation"), &[q.x, q.y, q.z, q.w])?;
    let position = Point::new(p.x, p.y) * units_per_metre;
    finite(
        &format!("{what} position in workspace units"),
        &[position.x, position.y],
    )?;
    // Finite but huge components (1e185) overflow in the yaw formula: a NaN yaw made a NaN
    // cmd_vel (found by the `cdr_pose` fuzz target).
    let yaw = q.yaw();
    finite(&format!("{what} orientation's yaw"), &[yaw])?;
    Ok(PoseUnits {
        position,
        yaw,
        stamp,
    })
}

/// A PoseStamped (pose or goal) in workspace units.
pub fn pose_stamped(
    msg: &PoseStamped,
    frame: &str,
    units_per_metre: f64,
    what: &str,
) -> Result<PoseUnits, InputError> {
    check_frame(&msg.header, frame)?;
    pose_units(&msg.pose, msg.header.stamp, what, units_per_metre)
}

/// The pose of an Odometry message in workspace units (its twist must be finite too).
pub fn odometry(
    msg: &Odometry,
    frame: &str,
    units_per_metre: f64,
) -> Result<PoseUnits, InputError> {
    check_frame(&msg.header, frame)?;
    odometry_twist(msg)?;
    pose_units(
        &msg.pose.pose,
        msg.header.stamp,
        "odometry",
        units_per_metre,
    )
}

/// The twist of an odometry message (in its `child_frame_id`, the base), if finite; its
/// header frame is not checked (the twist does not depend on it).
pub fn odometry_twist(msg: &Odometry) -> Result<m::Twist, InputError> {
    let t = msg.twist.twist;
    finite(
        "odometry twist",
        &[
            t.linear.x,
            t.linear.y,
            t.linear.z,
            t.angular.x,
            t.angular.y,
            t.angular.z,
        ],
    )?;
    Ok(t)
}

/// Obstacles in workspace units; velocities become units per second.
pub fn obstacles(
    msg: &CircleObstacleArray,
    frame: &str,
    units_per_metre: f64,
) -> Result<Vec<Circle>, InputError> {
    check_frame(&msg.header, frame)?;
    msg.obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| {
            finite(
                &format!("obstacle {i} center"),
                &[o.center.x, o.center.y, o.center.z],
            )?;
            finite(
                &format!("obstacle {i} velocity"),
                &[o.velocity.x, o.velocity.y, o.velocity.z],
            )?;
            if !(o.radius.is_finite() && o.radius > 0.0) {
                return Err(InputError::BadRadius {
                    index: i,
                    radius: o.radius.to_string(),
                });
            }
            Ok(Circle {
                center: Point::new(o.center.x, o.center.y) * units_per_metre,
                radius: o.radius * units_per_metre,
                velocity: Point::new(o.velocity.x, o.velocity.y) * units_per_metre,
            })
        })
        .collect()
}

/// The waypoints of a plan in workspace units, in order. Each pose's own frame, when set,
/// must be the node's frame too.
pub fn plan(msg: &m::Path, frame: &str, units_per_metre: f64) -> Result<Vec<Point>, InputError> {
    check_frame(&msg.header, frame)?;
    if msg.poses.is_empty() {
        return Err(InputError::EmptyPlan);
    }
    msg.poses
        .iter()
        .enumerate()
        .map(|(i, ps)| {
            if !ps.header.frame_id.is_empty() {
                check_frame(&ps.header, frame)?;
            }
            Ok(pose_units(
                &ps.pose,
                ps.header.stamp,
                &format!("plan pose {i}"),
                units_per_metre,
            )?
            .position)
        })
        .collect()
}

/// A workspace point as a ROS point (m).
pub fn to_point(p: Point, units_per_metre: f64) -> m::Point {
    m::Point {
        x: p.x / units_per_metre,
        y: p.y / units_per_metre,
        z: 0.0,
    }
}

/// A workspace displacement as a ROS vector (m).
pub fn to_vector(d: Point, units_per_metre: f64) -> m::Vector3 {
    m::Vector3 {
        x: d.x / units_per_metre,
        y: d.y / units_per_metre,
        z: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(frame: &str) -> Header {
        Header {
            stamp: m::Time { sec: 1, nanosec: 0 },
            frame_id: frame.into(),
        }
    }

    #[test]
    fn frames_are_checked() {
        assert_eq!(check_frame(&header("map"), "map"), Ok(()));
        assert_eq!(check_frame(&header("/map"), "map"), Ok(()));
        assert_eq!(
            check_frame(&header(""), "map"),
            Err(InputError::EmptyFrame {
                expected: "map".into()
            })
        );
        assert_eq!(
            check_frame(&header("odom"), "map"),
            Err(InputError::ForeignFrame {
                got: "odom".into(),
                expected: "map".into()
            })
        );
    }

    #[test]
    fn obstacles_scale_and_reject_bad_radius_or_nan() {
        let mut msg = CircleObstacleArray {
            header: header("map"),
            obstacles: vec![m::CircleObstacle {
                center: m::Point {
                    x: 1.5,
                    y: 3.0,
                    z: 0.0,
                },
                radius: 0.375,
                velocity: m::Vector3 {
                    x: 0.1,
                    y: 0.0,
                    z: 0.0,
                },
            }],
        };
        let c = obstacles(&msg, "map", 2.0).unwrap();
        assert_eq!(
            c,
            vec![Circle {
                center: Point::new(3.0, 6.0),
                radius: 0.75,
                velocity: Point::new(0.2, 0.0)
            }]
        );
        msg.obstacles[0].radius = 0.0;
        assert!(matches!(
            obstacles(&msg, "map", 1.0),
            Err(InputError::BadRadius { index: 0, .. })
        ));
        msg.obstacles[0].radius = -1.0;
        assert!(matches!(
            obstacles(&msg, "map", 1.0),
            Err(InputError::BadRadius { .. })
        ));
        msg.obstacles[0].radius = 1.0;
        msg.obstacles[0].center.y = f64::NAN;
        assert!(matches!(
            obstacles(&msg, "map", 1.0),
            Err(InputError::NotFinite { .. })
        ));
    }

    #[test]
    fn poses_convert_with_yaw_and_reject_infinite_values() {
        let mut ps = PoseStamped {
            header: header("map"),
            ..Default::default()
        };
        ps.pose.position = m::Point {
            x: 1.0,
            y: 2.0,
            z: 0.0,
        };
        ps.pose.orientation = m::Quaternion::from_yaw(0.5);
        let p = pose_stamped(&ps, "map", 10.0, "pose").unwrap();
        assert_eq!(p.position, Point::new(10.0, 20.0));
        assert!((p.yaw - 0.5).abs() < 1e-12);
        ps.pose.orientation.w = f64::INFINITY;
        assert!(matches!(
            pose_stamped(&ps, "map", 1.0, "pose"),
            Err(InputError::NotFinite { .. })
        ));
    }

    #[test]
    fn plans_need_poses_in_the_frame() {
        let mut path = m::Path {
            header: header("map"),
            poses: vec![],
        };
        assert_eq!(plan(&path, "map", 1.0), Err(InputError::EmptyPlan));
        let mut wp = PoseStamped::default();
        wp.pose.position.x = 4.0;
        path.poses.push(wp.clone());
        assert_eq!(plan(&path, "map", 1.0), Ok(vec![Point::new(4.0, 0.0)]));
        wp.header.frame_id = "odom".into();
        path.poses.push(wp);
        assert!(matches!(
            plan(&path, "map", 1.0),
            Err(InputError::ForeignFrame { .. })
        ));
    }
}
