//! TF and laser messages ↔ the pure core's types: `TransformStamped` → [`Edge`],
//! `LaserScan` → [`Scan`], circles → `CircleObstacleArray` and RViz markers. Conversion
//! only; checks of values are the core's (the buffer refuses bad edges, the detector
//! ignores bad beams) except what makes a scan unreadable as a whole.

use super::adapters::InputError;
use super::messages::{CircleObstacle, CircleObstacleArray, Header, Point, Pose, Vector3};
use super::tf_scan_messages::{ColorRGBA, LaserScan, Marker, MarkerArray, TransformStamped};
use crate::robot::scan_obstacles::Scan;
use crate::robot::tf_buffer::Edge;
use crate::world::geometry::Circle;

/// A TF edge: the header's frame is the parent.
pub fn edge(t: &TransformStamped) -> Edge {
    let (v, q) = (t.transform.translation, t.transform.rotation);
    Edge {
        parent: t.header.frame_id.clone(),
        child: t.child_frame_id.clone(),
        translation: [v.x, v.y, v.z],
        rotation: [q.x, q.y, q.z, q.w],
        stamp_s: t.header.stamp.as_secs_f64(),
    }
}

/// The scan's beams for the detector; a scan without a frame or with a non-finite or zero
/// angle increment or range limits cannot be placed at all.
pub fn scan(msg: &LaserScan) -> Result<Scan<'_>, InputError> {
    if msg.header.frame_id.trim_start_matches('/').is_empty() {
        return Err(InputError::EmptyFrame {
            expected: "the laser's frame".into(),
        });
    }
    let vals = [
        msg.angle_min,
        msg.angle_increment,
        msg.range_min,
        msg.range_max,
    ];
    if vals.iter().any(|v| !v.is_finite()) || msg.angle_increment == 0.0 {
        return Err(InputError::Unreadable(format!(
            "scan geometry not usable: angle_min {}, angle_increment {}, range [{}, {}]",
            msg.angle_min, msg.angle_increment, msg.range_min, msg.range_max
        )));
    }
    Ok(Scan {
        angle_min: f64::from(msg.angle_min),
        angle_increment: f64::from(msg.angle_increment),
        range_min: f64::from(msg.range_min),
        range_max: f64::from(msg.range_max),
        ranges: &msg.ranges,
    })
}

/// Circles (m) as a `CircleObstacleArray` under `header`.
pub fn circles_message(circles: &[Circle], header: &Header) -> CircleObstacleArray {
    CircleObstacleArray {
        header: header.clone(),
        obstacles: circles
            .iter()
            .map(|c| CircleObstacle {
                center: Point {
                    x: c.center.x,
                    y: c.center.y,
                    z: 0.0,
                },
                radius: c.radius,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

/// Circles (m) as RViz cylinders (0.2 m tall, orange), after a DELETEALL that clears the
/// previous scan's.
pub fn markers(circles: &[Circle], header: &Header) -> MarkerArray {
    let clear = Marker {
        header: header.clone(),
        ns: "scan_obstacles".into(),
        action: Marker::DELETEALL,
        ..Default::default()
    };
    let cylinders = circles.iter().enumerate().map(|(i, c)| Marker {
        header: header.clone(),
        ns: "scan_obstacles".into(),
        id: i as i32,
        type_: Marker::CYLINDER,
        action: Marker::ADD,
        pose: Pose {
            position: Point {
                x: c.center.x,
                y: c.center.y,
                z: 0.1,
            },
            ..Default::default()
        },
        scale: Vector3 {
            x: 2.0 * c.radius,
            y: 2.0 * c.radius,
            z: 0.2,
        },
        color: ColorRGBA {
            r: 1.0,
            g: 0.5,
            b: 0.0,
            a: 0.6,
        },
        ..Default::default()
    });
    MarkerArray {
        markers: std::iter::once(clear).chain(cylinders).collect(),
    }
}
