//! Workspaces: a room, circular obstacles (optionally moving), straight ones (segments, and
//! boxes and polygons as their edges; not in the paper), a goal (optionally moving) and the
//! training starts of §5.2, read from YAML (SPEC.md §3) and validated.

use crate::world::geometry::{Circle, Point, Room};
use crate::world::scene::Scene;
use crate::world::segment::{Segment, inside_polygon};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The paper's workspace (§5, Fig. 6) with this project's §5.2 training starts.
pub const PAPER_WORKSPACE_YAML: &str = include_str!("../../config/workspaces/paper.yaml");

/// A workspace as written in YAML, before validation.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWorkspace {
    #[serde(default)]
    name: Option<String>,
    room: [f64; 4],
    goal: [f64; 2],
    /// Units per step; the goal moves when non-zero (Fig. 14B).
    #[serde(default)]
    goal_velocity: Option<[f64; 2]>,
    #[serde(default)]
    obstacles: Vec<RawObstacle>,
    /// Walls: thin (radius 0) or thick segments.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    segments: Vec<RawSegment>,
    /// Rectangles, read as their four sides.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    boxes: Vec<RawBox>,
    /// Closed polygons, read as their edges.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    polygons: Vec<Vec<[f64; 2]>>,
    #[serde(default)]
    training_starts: Vec<[f64; 2]>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    a: [f64; 2],
    b: [f64; 2],
    #[serde(default, skip_serializing_if = "is_zero")]
    radius: f64,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBox {
    center: [f64; 2],
    /// Width (along the box's x) and height.
    size: [f64; 2],
    /// Counter-clockwise turn (degrees, default 0).
    #[serde(default)]
    yaw_deg: f64,
}

impl RawBox {
    fn corners(&self) -> Vec<[f64; 2]> {
        let (s, c) = self.yaw_deg.to_radians().sin_cos();
        let (hw, hh) = (self.size[0] / 2.0, self.size[1] / 2.0);
        [(-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh)]
            .iter()
            .map(|(x, y)| {
                [
                    self.center[0] + c * x - s * y,
                    self.center[1] + s * x + c * y,
                ]
            })
            .collect()
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObstacle {
    center: [f64; 2],
    radius: f64,
    #[serde(default)]
    velocity: Option<[f64; 2]>,
}

/// A validated workspace.
#[derive(Clone, Debug, PartialEq)]
pub struct Workspace {
    pub name: String,
    pub room: Room,
    pub goal: Point,
    /// Units per step (zero: a static goal).
    pub goal_velocity: Point,
    pub obstacles: Vec<Circle>,
    /// Straight obstacles: the file's segments, then the boxes' and polygons' edges.
    pub segments: Vec<Segment>,
    /// The boxes and polygons as closed outlines (their inside is an obstacle too).
    pub solids: Vec<Vec<Point>>,
    pub training_starts: Vec<Point>,
}

/// Why a workspace was refused.
#[derive(Debug, thiserror::Error)]
pub enum WorkspaceError {
    #[error("cannot read {origin}: {error}")]
    Io {
        origin: String,
        /// The I/O error, in the message (not a `source()`, so that chains print it once).
        error: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: `{key}`: {reason}")]
    Invalid {
        origin: String,
        key: String,
        reason: String,
    },
}

impl Workspace {
    /// The paper's workspace (`config/workspaces/paper.yaml`).
    pub fn paper() -> Workspace {
        match Workspace::from_yaml_str(PAPER_WORKSPACE_YAML, "config/workspaces/paper.yaml") {
            Ok(w) => w,
            Err(e) => panic!("embedded paper workspace is invalid: {e}"),
        }
    }

    pub fn load(path: &Path) -> Result<Workspace, WorkspaceError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| WorkspaceError::Io {
            origin: origin.clone(),
            error,
        })?;
        Workspace::from_yaml_str(&text, &origin)
    }

    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Workspace, WorkspaceError> {
        let raw: RawWorkspace = serde_yaml::from_str(text).map_err(|e| WorkspaceError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        let bad = |key: String, reason: String| WorkspaceError::Invalid {
            origin: origin.to_string(),
            key,
            reason,
        };
        let finite = |key: &str, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(bad(key.to_string(), "must be finite numbers".into()))
            }
        };
        finite("room", &raw.room)?;
        let room = Room {
            x0: raw.room[0],
            y0: raw.room[1],
            x1: raw.room[2],
            y1: raw.room[3],
        };
        if room.x1 <= room.x0 || room.y1 <= room.y0 {
            return Err(bad("room".into(), "needs x0 < x1 and y0 < y1".into()));
        }
        finite("goal", &raw.goal)?;
        let goal = Point::new(raw.goal[0], raw.goal[1]);
        if !room.contains(goal) {
            return Err(bad("goal".into(), "must lie inside the room".into()));
        }
        let goal_velocity = raw.goal_velocity.unwrap_or([0.0, 0.0]);
        finite("goal_velocity", &goal_velocity)?;
        let mut obstacles = Vec::with_capacity(raw.obstacles.len());
        for (i, o) in raw.obstacles.iter().enumerate() {
            let key = format!("obstacles[{i}]");
            finite(&key, &o.center)?;
            if !(o.radius.is_finite() && o.radius > 0.0) {
                return Err(bad(
                    format!("{key}.radius"),
                    format!("must be > 0, got {}", o.radius),
                ));
            }
            let v = o.velocity.unwrap_or([0.0, 0.0]);
            finite(&format!("{key}.velocity"), &v)?;
            obstacles.push(Circle {
                center: Point::new(o.center[0], o.center[1]),
                radius: o.radius,
                velocity: Point::new(v[0], v[1]),
            });
        }
        let (segments, solids) = straight_obstacles(&raw).map_err(|(k, r)| bad(k, r))?;
        let mut training_starts = Vec::with_capacity(raw.training_starts.len());
        for (i, s) in raw.training_starts.iter().enumerate() {
            let key = format!("training_starts[{i}]");
            finite(&key, s)?;
            let p = Point::new(s[0], s[1]);
            if !room.contains(p) {
                return Err(bad(key, "must lie inside the room".into()));
            }
            if let Some(j) = obstacles.iter().position(|o| o.contains(p)) {
                return Err(bad(key, format!("lies inside obstacles[{j}]")));
            }
            if Scene::new(&[], &segments).contains(p) || solids.iter().any(|s| inside_polygon(s, p))
            {
                return Err(bad(key, "lies inside a segment, box or polygon".into()));
            }
            training_starts.push(p);
        }
        Ok(Workspace {
            name: raw.name.unwrap_or_else(|| "workspace".into()),
            room,
            goal,
            goal_velocity: Point::new(goal_velocity[0], goal_velocity[1]),
            obstacles,
            segments,
            solids,
            training_starts,
        })
    }

    /// The workspace of a round body of radius `r` as a point robot's (configuration space):
    /// every obstacle grown by `r` (circles' radii, segments' thickness) and the room's walls
    /// moved in by `r`; solids keep their outline (their grown edges cover it). `r` = 0 keeps
    /// every number.
    pub fn grown_by(&self, r: f64) -> Workspace {
        if r == 0.0 {
            return self.clone();
        }
        let grown = self.scene().to_owned().grown_by(r);
        Workspace {
            room: self.room.shrunk(r),
            obstacles: grown.circles,
            segments: grown.segments,
            ..self.clone()
        }
    }

    /// Circles and segments, for the encoding and the clearances.
    pub fn scene(&self) -> Scene<'_> {
        Scene::new(&self.obstacles, &self.segments)
    }

    /// True when `p` is inside an obstacle: a circle, a segment's capsule, a box or polygon.
    pub fn occupied(&self, p: Point) -> bool {
        self.scene().contains(p) || self.solids.iter().any(|s| inside_polygon(s, p))
    }

    /// The workspace as YAML (the same keys it was read from; boxes and polygons as their
    /// edges, under `segments`).
    pub fn to_yaml(&self) -> String {
        let raw = RawWorkspace {
            name: Some(self.name.clone()),
            room: [self.room.x0, self.room.y0, self.room.x1, self.room.y1],
            goal: [self.goal.x, self.goal.y],
            goal_velocity: (self.goal_velocity != Point::zeros())
                .then_some([self.goal_velocity.x, self.goal_velocity.y]),
            obstacles: self
                .obstacles
                .iter()
                .map(|o| RawObstacle {
                    center: [o.center.x, o.center.y],
                    radius: o.radius,
                    velocity: (o.velocity != Point::zeros())
                        .then_some([o.velocity.x, o.velocity.y]),
                })
                .collect(),
            segments: self
                .segments
                .iter()
                .map(|s| RawSegment {
                    a: [s.a.x, s.a.y],
                    b: [s.b.x, s.b.y],
                    radius: s.radius,
                })
                .collect(),
            boxes: Vec::new(),
            polygons: Vec::new(),
            training_starts: self.training_starts.iter().map(|p| [p.x, p.y]).collect(),
        };
        serde_yaml::to_string(&raw).unwrap_or_default()
    }

    /// True when the straight line from `start` to the goal passes within `k_qo_clear` of an
    /// obstacle's edge: the paper's "obstacles in between them and the goal" (SPEC.md §2).
    pub fn obstructed(&self, start: Point, k_qo_clear: f64) -> bool {
        self.obstacles
            .iter()
            .any(|o| o.segment_clearance(start, self.goal) < k_qo_clear)
            || (self.segments.iter()).any(|s| s.segment_clearance(start, self.goal) < k_qo_clear)
    }

    /// True when the workspace has moving obstacles or a moving goal.
    pub fn is_dynamic(&self) -> bool {
        self.goal_velocity != Point::zeros()
            || self.obstacles.iter().any(|o| o.velocity != Point::zeros())
    }
}

/// Segments, and the outlines of boxes and polygons.
type Straight = (Vec<Segment>, Vec<Vec<Point>>);

/// The file's segments, then each box's and polygon's edges, validated; and the boxes and
/// polygons as outlines. Errors name the key.
fn straight_obstacles(raw: &RawWorkspace) -> Result<Straight, (String, String)> {
    let pt = |key: &str, v: [f64; 2]| {
        (v[0].is_finite() && v[1].is_finite())
            .then(|| Point::new(v[0], v[1]))
            .ok_or_else(|| (key.to_string(), "must be finite numbers".to_string()))
    };
    let mut segments = Vec::new();
    for (i, s) in raw.segments.iter().enumerate() {
        let key = format!("segments[{i}]");
        let (a, b) = (pt(&key, s.a)?, pt(&key, s.b)?);
        if !(s.radius.is_finite() && s.radius >= 0.0) || (a == b && s.radius == 0.0) {
            return Err((
                key,
                "needs a radius >= 0, and a != b or a radius > 0".into(),
            ));
        }
        segments.push(Segment {
            a,
            b,
            radius: s.radius,
        });
    }
    let mut outlines: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for (i, b) in raw.boxes.iter().enumerate() {
        let key = format!("boxes[{i}]");
        if !(b.size.iter().all(|x| x.is_finite() && *x > 0.0) && b.yaw_deg.is_finite()) {
            return Err((key, "needs a size > 0 and a finite yaw_deg".into()));
        }
        outlines.push((key, b.corners()));
    }
    for (i, p) in raw.polygons.iter().enumerate() {
        outlines.push((format!("polygons[{i}]"), p.clone()));
    }
    let mut solids = Vec::new();
    for (key, corners) in outlines {
        if corners.len() < 3 {
            return Err((key, "needs at least 3 corners".into()));
        }
        let points = corners
            .iter()
            .map(|c| pt(&key, *c))
            .collect::<Result<Vec<_>, _>>()?;
        for (j, a) in points.iter().enumerate() {
            segments.push(Segment::new(*a, points[(j + 1) % points.len()]));
        }
        solids.push(points);
    }
    Ok((segments, solids))
}
