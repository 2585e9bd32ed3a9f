//! TF, laser and map messages ↔ the pure core's types: `TransformStamped` → [`Edge`],
//! `LaserScan` → [`Scan`], `OccupancyGrid` → [`Grid`], circles → `CircleObstacleArray`,
//! circles and walls → RViz markers. Conversion only; checks of values are the core's (the
//! buffer refuses bad edges, the detector ignores bad beams, the grid converter refuses a
//! bad grid) except what makes a message unreadable as a whole.

use super::adapters::InputError;
use super::messages::{
    CircleObstacle, CircleObstacleArray, Header, Point, Pose, SegmentObstacle,
    SegmentObstacleArray, Vector3,
};
use super::tf_scan_messages::{
    ColorRGBA, LaserScan, Marker, MarkerArray, OccupancyGrid, TransformStamped,
};
use crate::robot::grid_obstacles::Grid;
use crate::robot::scan_obstacles::Scan;
use crate::robot::tf_buffer::Edge;
use crate::world::geometry::{Circle, Point as P2};
use crate::world::scene::Obstacles;
use crate::world::segment::Segment;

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

/// The grid's cells for the converter (which checks sizes and numbers); a grid without a
/// frame cannot be placed at all.
pub fn grid(msg: &OccupancyGrid) -> Result<Grid<'_>, InputError> {
    if msg.header.frame_id.trim_start_matches('/').is_empty() {
        return Err(InputError::EmptyFrame {
            expected: "the grid's frame".into(),
        });
    }
    let o = &msg.info.origin;
    Ok(Grid {
        width: msg.info.width as usize,
        height: msg.info.height as usize,
        resolution: f64::from(msg.info.resolution),
        origin: P2::new(o.position.x, o.position.y),
        origin_yaw: o.orientation.yaw(),
        data: &msg.data,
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

/// Walls (m) as a `SegmentObstacleArray` under `header`.
pub fn segments_message(segments: &[Segment], header: &Header) -> SegmentObstacleArray {
    let at = |p: P2| Point {
        x: p.x,
        y: p.y,
        z: 0.0,
    };
    SegmentObstacleArray {
        header: header.clone(),
        segments: (segments.iter())
            .map(|s| SegmentObstacle {
                a: at(s.a),
                b: at(s.b),
                radius: s.radius,
            })
            .collect(),
    }
}

/// Circles (m) as RViz cylinders (0.2 m tall, orange) and walls as one line list (as
/// wide as they are thick, at least 2 cm; red), in namespace `ns`, after a DELETEALL that
/// clears the previous ones.
pub fn markers(obstacles: &Obstacles, header: &Header, ns: &str) -> MarkerArray {
    let clear = Marker {
        header: header.clone(),
        ns: ns.into(),
        action: Marker::DELETEALL,
        ..Default::default()
    };
    let cylinders = (obstacles.circles.iter().enumerate()).map(|(i, c)| cylinder(i, c, header, ns));
    let n = obstacles.circles.len();
    let walls = walls_marker(obstacles, header, n, ns);
    MarkerArray {
        markers: std::iter::once(clear)
            .chain(cylinders)
            .chain(walls)
            .collect(),
    }
}

fn cylinder(i: usize, c: &Circle, header: &Header, ns: &str) -> Marker {
    Marker {
        header: header.clone(),
        ns: ns.into(),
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
    }
}

/// The walls as one LINE_LIST marker (none without walls), id `id`.
fn walls_marker(obstacles: &Obstacles, header: &Header, id: usize, ns: &str) -> Option<Marker> {
    let s = &obstacles.segments;
    if s.is_empty() {
        return None;
    }
    let at = |p: P2| Point {
        x: p.x,
        y: p.y,
        z: 0.1,
    };
    let width = s.iter().map(|w| 2.0 * w.radius).fold(0.02, f64::max);
    Some(Marker {
        header: header.clone(),
        ns: ns.into(),
        id: id as i32,
        type_: Marker::LINE_LIST,
        action: Marker::ADD,
        pose: Pose::default(),
        scale: Vector3 {
            x: width,
            y: 0.0,
            z: 0.0,
        },
        color: ColorRGBA {
            r: 0.9,
            g: 0.1,
            b: 0.1,
            a: 0.8,
        },
        points: s.iter().flat_map(|w| [at(w.a), at(w.b)]).collect(),
        ..Default::default()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markers_draw_circles_as_cylinders_and_walls_as_one_line_list() {
        let o = Obstacles {
            circles: vec![Circle::new(1.0, 2.0, 0.5)],
            segments: vec![Segment::new(P2::new(0.0, 0.0), P2::new(3.0, 0.0)).grown(0.1)],
        };
        let h = Header {
            frame_id: "map".into(),
            ..Default::default()
        };
        let m = markers(&o, &h, "scan_obstacles");
        let kinds: Vec<(i32, i32)> = m.markers.iter().map(|k| (k.type_, k.action)).collect();
        assert_eq!(
            kinds,
            vec![
                (0, Marker::DELETEALL),
                (Marker::CYLINDER, Marker::ADD),
                (Marker::LINE_LIST, Marker::ADD)
            ]
        );
        let line = &m.markers[2];
        assert_eq!((line.points.len(), line.points[1].x), (2, 3.0));
        assert!((line.scale.x - 0.2).abs() < 1e-12);
        assert_eq!(line.id, 1);
        let s = segments_message(&o.segments, &h);
        assert_eq!((s.segments[0].b.x, s.segments[0].radius), (3.0, 0.1));
        let none = markers(&Obstacles::default(), &h, "scan_obstacles");
        assert_eq!(none.markers.len(), 1, "only the DELETEALL");
    }
}
