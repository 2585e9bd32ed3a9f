//! Property tests of the encoding (issue: "all signals in [0, 1]; mirroring the scene about
//! the SPV swaps r¹↔r⁴ and r²↔r³; rigid motions change nothing; obstacle order changes nothing").

use proptest::prelude::*;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::encoding::encode;
use reflex_nav::pathfinder::output::{bounded_by_clearance, displacement};
use reflex_nav::world::geometry::{Circle, Point, Room};
use reflex_nav::world::scene::step_clearance;

fn point() -> impl Strategy<Value = Point> {
    (-10.0f64..10.0, -10.0f64..10.0).prop_map(|(x, y)| Point::new(x, y))
}

fn obstacles() -> impl Strategy<Value = Vec<Circle>> {
    prop::collection::vec((point(), 0.05f64..2.0), 0..12).prop_map(|v| {
        v.into_iter()
            .map(|(c, r)| Circle::new(c.x, c.y, r))
            .collect()
    })
}

/// True when no obstacle centre lies (numerically) on a quadrant boundary, where a rigid
/// motion's rounding may legitimately move it to the neighbouring quadrant.
fn off_boundaries(robot: Point, goal: Point, obs: &[Circle]) -> bool {
    let spv = goal - robot;
    let n = spv.norm();
    n > 1e-3
        && obs.iter().all(|o| {
            let v = o.center - robot;
            let m = v.norm();
            m > 1e-3
                && (spv.dot(&v) / (n * m)).abs() > 1e-6
                && ((spv.x * v.y - spv.y * v.x) / (n * m)).abs() > 1e-6
        })
}

fn close(a: [f64; 5], b: [f64; 5]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= 1e-9)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn signals_lie_in_unit_interval(robot in point(), goal in point(), obs in obstacles()) {
        let s = encode(robot, goal, &obs, &Constants::paper().signals);
        for v in s.as_array() {
            prop_assert!((0.0..=1.0).contains(&v), "{v}");
        }
    }

    #[test]
    fn mirroring_about_the_spv_swaps_quadrants(robot in point(), goal in point(), obs in obstacles()) {
        prop_assume!(off_boundaries(robot, goal, &obs));
        let k = Constants::paper().signals;
        // Reflect every point about the line robot→goal.
        let u = (goal - robot).normalize();
        let reflect = |p: Point| {
            let d = p - robot;
            robot + u * (2.0 * d.dot(&u)) - d
        };
        let mirrored: Vec<Circle> = obs.iter().map(|o| Circle { center: reflect(o.center), ..*o }).collect();
        let a = encode(robot, goal, &obs, &k);
        let b = encode(robot, goal, &mirrored, &k);
        prop_assert!(close(b.as_array(), [a.ia, a.r[3], a.r[2], a.r[1], a.r[0]]), "{a:?} {b:?}");
    }

    #[test]
    fn rigid_motions_change_nothing(robot in point(), goal in point(), obs in obstacles(),
                                    angle in 0.0f64..std::f64::consts::TAU, shift in point()) {
        prop_assume!(off_boundaries(robot, goal, &obs));
        let k = Constants::paper().signals;
        let rot = nalgebra::Rotation2::new(angle);
        let m = |p: Point| rot * p + shift;
        let moved: Vec<Circle> = obs.iter().map(|o| Circle { center: m(o.center), ..*o }).collect();
        let a = encode(robot, goal, &obs, &k);
        let b = encode(m(robot), m(goal), &moved, &k);
        prop_assert!(close(a.as_array(), b.as_array()), "{a:?} {b:?}");
    }

    #[test]
    fn obstacle_order_changes_nothing(robot in point(), goal in point(), mut obs in obstacles(), seed in any::<u64>()) {
        let k = Constants::paper().signals;
        let a = encode(robot, goal, &obs, &k);
        // A seeded Fisher–Yates permutation.
        let mut s = seed;
        for i in (1..obs.len()).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            obs.swap(i, (s >> 33) as usize % (i + 1));
        }
        let b = encode(robot, goal, &obs, &k);
        prop_assert!(close(a.as_array(), b.as_array()));
    }
}

/// A robot outside every obstacle (by more than a rounding's worth).
fn outside(robot: Point, obs: &[Circle]) -> bool {
    obs.iter()
        .all(|o| (robot - o.center).norm() - o.radius > 1e-9)
}

proptest! {
    /// `signals.step_over_clearance` (beyond the paper): whatever the step generator outputs,
    /// the bounded step never enters an obstacle, because it is shorter than the distance to
    /// the nearest obstacle's edge.
    #[test]
    fn a_step_bounded_by_the_clearance_never_enters_an_obstacle(
        robot in point(), goal in point(), obs in obstacles(),
        y in (-1.0f64..1.0, -1.0f64..1.0), share in 0.05f64..0.99,
    ) {
        prop_assume!(outside(robot, &obs));
        let mut k = Constants::paper().signals;
        k.step_over_clearance = Some(share);
        let disp = bounded_by_clearance(displacement([y.0, y.1], robot, goal, &k), robot, &obs, &k);
        let big = Room { x0: -100.0, y0: -100.0, x1: 100.0, y1: 100.0 };
        prop_assert!(step_clearance(robot, robot + disp, &obs, &big).is_some());
        let clearance = obs.iter().map(|o| (robot - o.center).norm() - o.radius).fold(f64::INFINITY, f64::min);
        prop_assert!(disp.norm() <= share * clearance * (1.0 + 1e-12));
    }

    /// Without the constant (the paper) the bound changes no step, bit for bit.
    #[test]
    fn without_step_over_clearance_the_step_is_eq_4s(
        robot in point(), goal in point(), obs in obstacles(),
        y in (-1.0f64..1.0, -1.0f64..1.0),
    ) {
        let k = Constants::paper().signals;
        let disp = displacement([y.0, y.1], robot, goal, &k);
        let bounded = bounded_by_clearance(disp, robot, &obs, &k);
        prop_assert_eq!(disp.x.to_bits(), bounded.x.to_bits());
        prop_assert_eq!(disp.y.to_bits(), bounded.y.to_bits());
    }
}

proptest! {
    /// `signals.slide_at_edge` (beyond the paper): a robot put at an obstacle's edge, nearer
    /// than step_ε / share where the bound leaves no step, either holds or slides: its step
    /// never enters an obstacle, never comes nearer the centre of the one it is at, is at
    /// most share × its clearance to every other obstacle, and is at least step_ε when it moves.
    /// Without the slide it holds.
    #[test]
    fn a_step_slid_at_an_edge_never_enters_an_obstacle_nor_nears_the_one_it_is_at(
        goal in point(), obs in obstacles(), at in 0usize..12, angle in -3.2f64..3.2,
        depth in 1e-6f64..1.0, y in (-1.0f64..1.0, -1.0f64..1.0), share in 0.05f64..0.99,
    ) {
        prop_assume!(!obs.is_empty());
        let edge = obs[at % obs.len()];
        let mut k = Constants::paper().signals;
        k.step_over_clearance = Some(share);
        let gap = depth * k.step_epsilon / share; // nearer than the bound allows a step
        let robot = edge.center + Point::new(angle.cos(), angle.sin()) * (edge.radius + gap);
        let nearest = obs.iter().map(|o| (robot - o.center).norm() - o.radius).fold(f64::INFINITY, f64::min);
        prop_assume!(outside(robot, &obs) && nearest * share < k.step_epsilon);
        let disp = displacement([y.0, y.1], robot, goal, &k);
        prop_assert_eq!(bounded_by_clearance(disp, robot, &obs, &k), Point::zeros());
        k.slide_at_edge = true;
        let step = bounded_by_clearance(disp, robot, &obs, &k);
        if step == Point::zeros() {
            return Ok(());
        }
        let big = Room { x0: -100.0, y0: -100.0, x1: 100.0, y1: 100.0 };
        prop_assert!(step_clearance(robot, robot + step, &obs, &big).is_some());
        let (i, _) = obs.iter().enumerate()
            .map(|(i, o)| (i, (robot - o.center).norm() - o.radius))
            .min_by(|a, b| a.1.total_cmp(&b.1)).unwrap_or((0, 0.0));
        let c = obs[i].center;
        prop_assert!((robot + step - c).norm() >= (robot - c).norm() * (1.0 - 1e-15));
        let others = obs.iter().enumerate().filter(|&(j, _)| j != i)
            .map(|(_, o)| (robot - o.center).norm() - o.radius).fold(f64::INFINITY, f64::min);
        prop_assert!(step.norm() <= share * others * (1.0 + 1e-12));
        prop_assert!(step.norm() >= k.step_epsilon * (1.0 - 1e-12));
    }
}
