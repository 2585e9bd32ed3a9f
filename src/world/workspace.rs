//! Workspaces: a room, circular obstacles (optionally moving), a goal (optionally moving)
//! and the training starts of §5.2, read from YAML (SPEC.md §3) and validated.

use crate::world::geometry::{Circle, Point, Room};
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
    #[serde(default)]
    training_starts: Vec<[f64; 2]>,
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
            training_starts.push(p);
        }
        Ok(Workspace {
            name: raw.name.unwrap_or_else(|| "workspace".into()),
            room,
            goal,
            goal_velocity: Point::new(goal_velocity[0], goal_velocity[1]),
            obstacles,
            training_starts,
        })
    }

    /// The workspace as YAML (the same keys it was read from).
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
    }

    /// True when the workspace has moving obstacles or a moving goal.
    pub fn is_dynamic(&self) -> bool {
        self.goal_velocity != Point::zeros()
            || self.obstacles.iter().any(|o| o.velocity != Point::zeros())
    }
}
