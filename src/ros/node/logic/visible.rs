//! What the node shows of itself (issue 23, "visible"): the steps the path-finder would take
//! next from a point (the local plan), the shield's verdict on the last step and the state
//! of the inputs (/diagnostics). Read-only views of the logic; nothing here decides.

use super::{NodeLogic, ShieldVerdict, scaled};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::lookahead::{LookAhead, look_ahead};
use crate::ros::node::params::PoseSource;
use crate::training::online_learning::Phase;
use crate::world::geometry::Point;
use crate::world::planner::Subgoals;

/// The node's inputs and state at one instant, for /diagnostics. Ages are seconds on the
/// node's clock since receipt (None: never received).
#[derive(Debug, Clone, PartialEq)]
pub struct Health {
    pub pose_age: Option<f64>,
    /// `pose_source: tf`: the age of the transform the pose came from, by its stamp.
    pub tf_age: Option<f64>,
    pub goal_age: Option<f64>,
    pub obstacles_age: Option<f64>,
    /// Why there is no usable pose (the robot is stopped), if there is none.
    pub pose_problem: Option<String>,
    /// Why the obstacles stop the robot (none yet while required, or too old), if they do.
    pub obstacles_problem: Option<String>,
    pub learning: bool,
    /// On-line learning's running (or last) episode number; 0 when not learning.
    pub episodes: u64,
    /// The last step was the escape's (following an obstacle's boundary).
    pub escaping: bool,
}

impl NodeLogic {
    /// What the shield did to the last step decided (None: no step was decided then).
    pub fn shield_verdict(&self) -> Option<&ShieldVerdict> {
        self.shield_verdict.as_ref()
    }

    /// When the goal or plan was last accepted (s, the node's clock).
    pub fn plan_at(&self) -> Option<f64> {
        self.plan_at
    }

    /// The goal or plan's waypoints (m, `frame_id`), the last being the goal.
    pub fn waypoints(&self) -> Option<&[Point]> {
        self.plan.as_ref().map(|p| p.waypoints.as_slice())
    }

    /// The path-finder whose deterministic units drive now: the learner during its
    /// learning phases, else the best model (the node's own agent when not learning).
    fn driving_agent(&self) -> &Agent {
        match self.online.as_ref().filter(|_| self.params.learning) {
            Some(l) => match l.phase() {
                Some(Phase::Best) | None => l.best(),
                Some(_) => l.learner(),
            },
            None => &self.agent,
        }
    }

    /// Up to `steps` deterministic steps from `from_m` (m, `frame_id`) towards the plan's
    /// current subgoal onwards, among the last perceived obstacles grown by the body and in
    /// the room ([`look_ahead`]); points in metres. The escape is not rolled forward (it
    /// keeps a memory of the robot's past). Empty without a plan.
    pub fn local_plan(&self, from_m: Point, steps: usize) -> LookAhead {
        let u = self.params.units_per_metre;
        let Some(plan) = self.plan.as_ref() else {
            return LookAhead {
                points: Vec::new(),
                end: crate::pathfinder::lookahead::LookAheadEnd::NoStep,
            };
        };
        let perceived = self.obstacle_input().map(|o| o.value).unwrap_or_default();
        let obstacles = scaled(&perceived.grown_by(self.params.body_radius()), u);
        let plan_u = Subgoals {
            waypoints: plan.waypoints.iter().map(|w| w * u).collect(),
            index: plan.index,
            tolerance: self.params.subgoal_tolerance * u,
        };
        let room = self.params.room_units();
        let mut ahead = look_ahead(
            self.driving_agent(),
            from_m * u,
            &plan_u,
            obstacles.scene(),
            &room,
            steps,
        );
        ahead.points.iter_mut().for_each(|p| *p /= u);
        ahead
    }

    /// The inputs' ages and problems, and the learning and escape state, at `now`.
    pub fn health(&self, now: f64) -> Health {
        let pose = self.pose.as_ref();
        let tf_age = (self.params.pose_source == PoseSource::Tf)
            .then(|| pose.map(|p| now - p.value.stamp.as_secs_f64()))
            .flatten();
        let obstacles_at = self.obstacle_input().map(|o| o.at);
        Health {
            pose_age: pose.map(|p| now - p.at),
            tf_age,
            goal_age: self.plan_at.map(|t| now - t),
            obstacles_age: obstacles_at.map(|t| now - t),
            pose_problem: self.pose_problem(now),
            obstacles_problem: self.obstacles_problem(obstacles_at, now),
            learning: self.params.learning,
            episodes: self.online.as_ref().map_or(0, |l| l.episode_index()),
            escaping: self.escaping,
        }
    }

    /// Why the obstacles received at `at` stop the robot at `now`, as the tick says it.
    fn obstacles_problem(&self, at: Option<f64>, now: f64) -> Option<String> {
        let timeout = self.params.obstacles_timeout_s;
        match at {
            None if self.params.require_obstacles => Some(self.no_obstacles_reason()),
            Some(t) if timeout > 0.0 && now - t > timeout => Some(format!(
                "obstacles are {:.3} s old (obstacles_timeout_s {timeout})",
                now - t
            )),
            _ => None,
        }
    }
}
