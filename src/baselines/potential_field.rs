//! A classic artificial potential field controller (Khatib 1986), the baseline of
//! `reflex-nav experiment evaluate`. It sees what the path-finder sees (the goal and the
//! circular obstacles, not the walls) and its output goes through the same step
//! post-processing (eqs. 3–4, SPEC.md D5), so only the decision rule differs.
//!
//! Force: a conic attraction of constant magnitude towards the goal plus, for every obstacle
//! whose edge is closer than ρ₀, Khatib's repulsion η·(1/ρ − 1/ρ₀)/ρ² along the outward
//! normal, ρ being the distance to the obstacle's edge.

use crate::world::geometry::{Point, spv_frame};
use crate::world::scene::Scene;
use serde::{Deserialize, Serialize};

/// The controller's gains.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PotentialField {
    /// Magnitude of the attraction (a conic well: constant magnitude).
    pub attraction: f64,
    /// η of the repulsion.
    pub repulsion: f64,
    /// ρ₀: obstacles whose edge is farther than this do not repel.
    pub influence: f64,
}

/// Inside an obstacle the repulsion is evaluated at this edge distance (it is unbounded at 0).
const MIN_RHO: f64 = 1e-3;

impl PotentialField {
    /// The total force at `robot`.
    pub fn force<'a>(&self, robot: Point, goal: Point, obstacles: impl Into<Scene<'a>>) -> Point {
        let obstacles = obstacles.into();
        let to_goal = goal - robot;
        let d = to_goal.norm();
        let mut f = if d > 0.0 {
            to_goal / d * self.attraction
        } else {
            Point::zeros()
        };
        let circles = obstacles.circles.iter().map(|o| (o.center, o.radius));
        let segments = (obstacles.segments.iter()).map(|s| (s.nearest_point(robot), s.radius));
        for (from, radius) in circles.chain(segments) {
            if let Some(push) = self.repulsion_from(robot, from, radius) {
                f += push;
            }
        }
        f
    }

    /// The repulsion of an obstacle whose nearest point (a circle's centre) is `from`, its
    /// edge `radius` beyond; None beyond the influence (or at that point).
    fn repulsion_from(&self, robot: Point, from: Point, radius: f64) -> Option<Point> {
        let away = robot - from;
        let dist = away.norm();
        if dist == 0.0 {
            return None;
        }
        let rho = (dist - radius).max(MIN_RHO);
        if rho >= self.influence {
            return None;
        }
        let mag = self.repulsion * (1.0 / rho - 1.0 / self.influence) / (rho * rho);
        Some(away / dist * mag)
    }

    /// The force as the step generator's outputs: (Δx along the SPV, Δy to its left), in
    /// units of the attraction and clamped to [−1, 1] like y₁, y₂ (D5).
    pub fn output<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
    ) -> [f64; 2] {
        let f = self.force(robot, goal, obstacles) / self.attraction;
        let (e1, e2) = spv_frame(robot, goal);
        [f.dot(&e1).clamp(-1.0, 1.0), f.dot(&e2).clamp(-1.0, 1.0)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::baselines::drive::drive;
    use crate::pathfinder::constants::Constants;
    use crate::pathfinder::output::displacement;
    use crate::pathfinder::paths::Outcome;
    use crate::world::geometry::Circle;
    use crate::world::workspace::Workspace;

    fn pf() -> PotentialField {
        PotentialField {
            attraction: 1.0,
            repulsion: 0.25,
            influence: 1.5,
        }
    }

    #[test]
    fn free_space_output_is_a_full_step_along_the_spv() {
        let y = pf().output(Point::new(1.0, 1.0), Point::new(5.0, 1.0), &[]);
        assert_eq!(y, [1.0, 0.0]);
    }

    #[test]
    fn an_obstacle_on_the_left_pushes_right_and_back() {
        let o = [Circle::new(2.0, 1.5, 0.5)];
        let y = pf().output(Point::new(1.5, 0.8), Point::new(5.0, 0.8), &o);
        assert!(y[1] < 0.0, "{y:?}");
        // Far obstacles do nothing.
        let far = [Circle::new(2.0, 9.0, 0.5)];
        assert_eq!(
            pf().output(Point::new(1.5, 0.8), Point::new(5.0, 0.8), &far),
            [1.0, 0.0]
        );
    }

    #[test]
    fn reaches_the_goal_in_an_empty_room() {
        let mut ws = Workspace::paper();
        ws.obstacles.clear();
        let k = Constants::paper().signals;
        let r = drive(&ws, Point::new(1.0, 1.0), 500, &k, None, &mut |r, g, o| {
            displacement(pf().output(r, g, o), r, g, &k)
        });
        assert_eq!(r.outcome, Outcome::Goal);
        assert!((r.length - r.start_distance).abs() < 1e-9);
    }
}
