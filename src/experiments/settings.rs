//! The experiments' own settings (`config/experiments.yaml`): what the paper's figures show
//! without numbers (goals, added obstacles, velocities, grids) and the baseline's gains.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// The shipped settings, as read by [`Settings::default_file`].
pub const EXPERIMENTS_YAML: &str = include_str!("../../config/experiments.yaml");

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapSettings {
    pub grid_step: f64,
    pub arrow_length: f64,
    pub sample_step: f64,
    pub min_start_clearance: f64,
    pub min_goal_distance: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table3Settings {
    /// Step budget of one §5.1 run (replaces strategy.max_run_steps there).
    pub max_run_steps: u64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table5Settings {
    pub pair: [[f64; 2]; 2],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseSettings {
    pub amplitude: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneralizationSettings {
    pub new_goal: [f64; 2],
    pub extra_obstacles: Vec<[f64; 3]>,
    pub both_goal: [f64; 2],
    pub both_obstacles: Vec<[f64; 3]>,
    pub random_obstacles: [usize; 2],
    pub random_radius: [f64; 2],
    pub relearn_steps: u64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicSettings {
    pub obstacle_velocity: [f64; 2],
    pub goal_start: [f64; 2],
    pub goal_velocity: [f64; 2],
    pub random_speed: [f64; 2],
    pub random_goal_speed: [f64; 2],
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EvaluateSettings {
    pub obstacles: [usize; 2],
    pub radius: [f64; 2],
    pub min_endpoint_clearance: f64,
    pub min_start_goal: f64,
    pub free_margin: f64,
    pub grid: f64,
    pub max_draws: usize,
    /// Evaluation workspace seeds are first_seed .. first_seed + runs (random_workspace).
    pub first_seed: u64,
    /// §6 hybrid: the planner's clearance margins, tried in this order until a plan is made.
    pub planner_margins: Vec<f64>,
    pub planner_max_segment: f64,
    /// A subgoal is passed within this distance.
    pub subgoal_tolerance: f64,
}

/// One kind of robot world of `evaluate` (issue 22): its seeds and its obstacles.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotWorldKind {
    /// World seeds first_seed .. first_seed + runs (src/world/robot_world.rs).
    pub first_seed: u64,
    pub mix: crate::world::robot_world::ObstacleMix,
}

/// `evaluate`'s robot worlds: a round body among circles, boxes and thin walls.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotWorldSettings {
    /// The robot's radius (workspace units: metres in a 10 × 10 m room).
    pub body_radius: f64,
    /// Start and goal keep this much beyond the body from every obstacle and wall.
    pub endpoint_clearance: f64,
    pub min_start_goal: f64,
    /// A world is solvable when the planner joins start and goal this far beyond the body.
    pub free_margin: f64,
    pub max_draws: usize,
    /// Circles and boxes.
    pub clutter: RobotWorldKind,
    /// Thin interior walls and a few boxes.
    pub walls: RobotWorldKind,
    /// The differential-drive robot of the drive rows.
    pub drive: crate::experiments::evaluate_drive::DriveSettings,
}

/// Gains of the Khatib potential-field baseline.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PotentialFieldSettings {
    pub attraction: f64,
    pub repulsion: f64,
    pub influence: f64,
}

/// Every setting of the experiments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    pub map: MapSettings,
    pub table3: Table3Settings,
    pub table5: Table5Settings,
    pub limit_sweep: Vec<usize>,
    pub noise: NoiseSettings,
    pub generalization: GeneralizationSettings,
    pub dynamic: DynamicSettings,
    pub evaluate: EvaluateSettings,
    pub robot_worlds: RobotWorldSettings,
    pub potential_field: PotentialFieldSettings,
    /// The sampling (DWA/DWB-kind) baseline of `evaluate`.
    pub dwa: crate::baselines::dwa::Dwa,
}

/// Why an experiments file was refused.
#[derive(Debug, thiserror::Error)]
pub enum SettingsError {
    #[error("cannot read {origin}: {source}")]
    Io {
        origin: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: `{key}`: {reason}")]
    Invalid {
        origin: String,
        key: &'static str,
        reason: &'static str,
    },
}

impl Settings {
    /// `config/experiments.yaml` as shipped.
    pub fn default_file() -> Settings {
        match Settings::from_yaml_str(EXPERIMENTS_YAML, "config/experiments.yaml") {
            Ok(s) => s,
            Err(e) => panic!("embedded config/experiments.yaml is invalid: {e}"),
        }
    }

    pub fn load(path: &Path) -> Result<Settings, SettingsError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| SettingsError::Io {
            origin: origin.clone(),
            source,
        })?;
        Settings::from_yaml_str(&text, &origin)
    }

    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Settings, SettingsError> {
        let s: Settings = serde_yaml::from_str(text).map_err(|e| SettingsError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        s.validate(origin)?;
        Ok(s)
    }

    fn validate(&self, origin: &str) -> Result<(), SettingsError> {
        let bad = |key: &'static str, reason: &'static str| {
            Err(SettingsError::Invalid {
                origin: origin.to_string(),
                key,
                reason,
            })
        };
        let pos = |v: f64| v.is_finite() && v > 0.0;
        let m = &self.map;
        for (k, v) in [
            ("map.grid_step", m.grid_step),
            ("map.arrow_length", m.arrow_length),
            ("map.sample_step", m.sample_step),
            ("evaluate.grid", self.evaluate.grid),
            (
                "potential_field.attraction",
                self.potential_field.attraction,
            ),
            ("potential_field.influence", self.potential_field.influence),
        ] {
            if !pos(v) {
                return bad(k, "must be a finite number > 0");
            }
        }
        if !(self.noise.amplitude.is_finite() && (0.0..1.0).contains(&self.noise.amplitude)) {
            return bad("noise.amplitude", "must lie in [0, 1)");
        }
        if self.table3.max_run_steps == 0 {
            return bad("table3.max_run_steps", "must be at least 1");
        }
        if self.limit_sweep.is_empty() || self.limit_sweep.contains(&0) {
            return bad("limit_sweep", "needs at least one value, each >= 1");
        }
        let g = &self.generalization;
        if g.random_obstacles[0] > g.random_obstacles[1] {
            return bad("generalization.random_obstacles", "needs min <= max");
        }
        if !(pos(g.random_radius[0]) && g.random_radius[0] < g.random_radius[1]) {
            return bad("generalization.random_radius", "needs 0 < min < max");
        }
        let d = &self.dynamic;
        if !(d.random_speed[0] >= 0.0 && d.random_speed[0] < d.random_speed[1]) {
            return bad("dynamic.random_speed", "needs 0 <= min < max");
        }
        if !(d.random_goal_speed[0] >= 0.0 && d.random_goal_speed[0] < d.random_goal_speed[1]) {
            return bad("dynamic.random_goal_speed", "needs 0 <= min < max");
        }
        let e = &self.evaluate;
        if e.obstacles[0] > e.obstacles[1] {
            return bad("evaluate.obstacles", "needs min <= max");
        }
        if !(pos(e.radius[0]) && e.radius[0] < e.radius[1]) {
            return bad("evaluate.radius", "needs 0 < min < max");
        }
        if e.max_draws == 0 {
            return bad("evaluate.max_draws", "must be at least 1");
        }
        if e.planner_margins.is_empty() || !e.planner_margins.iter().all(|m| pos(*m)) {
            return bad(
                "evaluate.planner_margins",
                "needs at least one margin, each > 0",
            );
        }
        if !(pos(e.planner_max_segment) && pos(e.subgoal_tolerance)) {
            return bad(
                "evaluate.planner_max_segment",
                "planner_max_segment and subgoal_tolerance must be > 0",
            );
        }
        if let Some((key, reason)) = robot_worlds_error(&self.robot_worlds) {
            return bad(key, reason);
        }
        if let Err(err) = self.dwa.validate() {
            return bad(err.key, err.reason);
        }
        let extra = g.extra_obstacles.iter().chain(&g.both_obstacles);
        if extra.into_iter().any(|o| !pos(o[2])) {
            return bad("generalization obstacles", "radii must be > 0");
        }
        Ok(())
    }
}

/// What is wrong with the robot worlds' settings, if anything: (key, reason).
fn robot_worlds_error(r: &RobotWorldSettings) -> Option<(&'static str, &'static str)> {
    let nonneg = |v: f64| v.is_finite() && v >= 0.0;
    if !(nonneg(r.body_radius) && nonneg(r.endpoint_clearance) && nonneg(r.min_start_goal)) {
        return Some((
            "robot_worlds.body_radius",
            "body_radius, endpoint_clearance and min_start_goal must be >= 0",
        ));
    }
    if !(r.free_margin.is_finite() && r.free_margin > 0.0) || r.max_draws == 0 {
        return Some((
            "robot_worlds.free_margin",
            "free_margin must be > 0 and max_draws >= 1",
        ));
    }
    let d = &r.drive;
    let l = &d.limits;
    let pos = |v: f64| v.is_finite() && v > 0.0;
    let drive = [
        d.period,
        d.heading_time_constant,
        d.rotate_in_place_angle,
        d.goal_tolerance,
        d.time_limit,
        l.max_speed,
    ];
    if !(drive
        .iter()
        .chain(&[l.max_angular, l.max_accel, l.max_angular_accel]))
    .all(|v| pos(*v))
    {
        return Some((
            "robot_worlds.drive",
            "every value must be a finite number > 0",
        ));
    }
    let n = &d.node;
    let non_negative = |v: f64| v.is_finite() && v >= 0.0;
    if !(non_negative(n.safety_margin)
        && non_negative(n.safety_ttc_s)
        && non_negative(n.escape_patience_s)
        && pos(n.max_decel))
    {
        return Some((
            "robot_worlds.drive.node",
            "safety_margin, safety_ttc_s and escape_patience_s must be >= 0, max_decel > 0",
        ));
    }
    for (key, k) in [
        ("robot_worlds.clutter.mix", &r.clutter.mix),
        ("robot_worlds.walls.mix", &r.walls.mix),
    ] {
        let counts = [k.circles, k.boxes, k.walls].iter().all(|c| c[0] <= c[1]);
        let sizes = [k.circle_radius, k.box_side, k.wall_length]
            .iter()
            .all(|s| s[0].is_finite() && s[0] > 0.0 && s[0] <= s[1] && s[1].is_finite());
        if !(counts && sizes) {
            return Some((key, "needs min <= max, and sizes 0 < min <= max"));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_file_parses_and_errors_name_the_key() {
        let s = Settings::default_file();
        assert_eq!(s.limit_sweep, vec![2, 4, 8]);
        let unknown = EXPERIMENTS_YAML.replace("limit_sweep:", "limit_swep:");
        let e = Settings::from_yaml_str(&unknown, "x.yaml")
            .err()
            .map(|e| e.to_string());
        assert!(
            e.as_deref()
                .is_some_and(|m| m.contains("x.yaml") && m.contains("limit_swep")),
            "{e:?}"
        );
        let bad = EXPERIMENTS_YAML.replace("amplitude: 0.2", "amplitude: 1.5");
        let e = Settings::from_yaml_str(&bad, "y.yaml")
            .err()
            .map(|e| e.to_string());
        assert!(
            e.as_deref().is_some_and(|m| m.contains("noise.amplitude")),
            "{e:?}"
        );
    }
}
