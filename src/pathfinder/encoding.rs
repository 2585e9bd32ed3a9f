//! The five input signals of the path-finder (§3.1, eq. 2 and Appendix A, eqs. 28–40),
//! read as SPEC.md D1–D4.
//!
//! The robot perceives the goal's attraction `ia` and one repulsion per quadrant around the
//! shortest path vector (SPV, robot → goal). Each obstacle contributes one repulsion
//! intensity (eq. 39) to the quadrant of its centre (D1); a quadrant's intensities are summed
//! and squashed onto [0, 1) (eq. 40 with D3). The room's walls are not part of the encoding
//! (D4); perceived walls are, as segments (reading S1, [`segment_factors`]).

use crate::pathfinder::constants::{CHAIN_INFLATION, Encoding, SegmentReading, SignalConstants};
use crate::world::geometry::{Circle, Point, cross};
use crate::world::scene::Scene;
use crate::world::segment::{Segment, closest_points};
use serde::{Deserialize, Serialize};

/// The input pattern X = (ia, r¹, r², r³, r⁴), every signal in [0, 1] (under
/// [`Encoding::FreeAhead`], r² and r³ hold the rear repulsion and the free run ahead).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Signals {
    /// eq. 2: intensity of the goal's attraction.
    pub ia: f64,
    /// eq. 40: repulsion of quadrants 1–4 (counter-clockwise from the SPV, D1).
    pub r: [f64; 4],
}

impl Signals {
    /// (ia, r¹, r², r³, r⁴): the order of the networks' inputs.
    pub fn as_array(&self) -> [f64; 5] {
        [self.ia, self.r[0], self.r[1], self.r[2], self.r[3]]
    }

    /// The inverse of [`Signals::as_array`].
    pub fn from_array(x: [f64; 5]) -> Signals {
        Signals {
            ia: x[0],
            r: [x[1], x[2], x[3], x[4]],
        }
    }
}

/// The three repulsion factors of one obstacle (eqs. 32–34) and where it lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObstacleFactors {
    /// eq. 32: distance from the obstacle's edge to the SPV (after `limit`).
    pub ra: f64,
    /// eq. 33: distance from the robot to the conflict point (after `limit`).
    pub rb: f64,
    /// eq. 34: penetration of the SPV into the obstacle.
    pub rc: f64,
    /// D1: quadrant of the obstacle's centre, 0-based (0 = quadrant 1).
    pub quadrant: usize,
    /// The robot is inside the obstacle (eq. 40's collision case).
    pub inside: bool,
}

/// eq. 2: ia(x) = exp(−k_att·x).
#[inline(always)]
pub fn attraction(distance: f64, k: &SignalConstants) -> f64 {
    f64::exp(-k.k_att * distance)
}

/// eq. 31: box₁ clamps onto [0, 1].
fn box1(x: f64) -> f64 {
    x.clamp(0.0, 1.0)
}

/// eq. 38: distances beyond the perception range are magnified by k_pa so that far
/// obstacles repel almost nothing.
pub fn limit(x: f64, k: &SignalConstants) -> f64 {
    if x > k.perception_range {
        k.k_pa * x
    } else {
        x
    }
}

/// D1: the quadrant (0-based) of `v`, a vector from the robot, counter-clockwise from the
/// SPV direction `spv`. Quadrant 1 is φ ∈ [0°, 90°); a vector exactly ahead (or a zero
/// vector) is in quadrant 1.
pub fn quadrant(spv: Point, v: Point) -> usize {
    quadrant_of(spv.dot(&v), cross(spv, v))
}

/// [`quadrant`] from u ∝ cos φ and w ∝ sin φ (only their comparisons with 0 count).
#[inline(always)]
fn quadrant_of(u: f64, w: f64) -> usize {
    if u > 0.0 && w >= 0.0 {
        0
    } else if u <= 0.0 && w > 0.0 {
        1
    } else if u < 0.0 && w <= 0.0 {
        2
    } else if u >= 0.0 && w < 0.0 {
        3
    } else {
        0 // u == 0 and w == 0: the centre is at the robot (or the robot is at the goal)
    }
}

/// eqs. 28–38: the repulsion factors of `obstacle` for the robot at `robot` heading to `goal`.
pub fn obstacle_factors(
    robot: Point,
    goal: Point,
    obstacle: &Circle,
    k: &SignalConstants,
) -> ObstacleFactors {
    Frame::new(robot, goal).factors(obstacle, k)
}

/// Reading S1: the repulsion factors of a straight obstacle (a capsule of radius ρ around
/// the segment a–b; README "How the paper is read").
pub fn segment_factors(
    robot: Point,
    goal: Point,
    segment: &Segment,
    k: &SignalConstants,
) -> ObstacleFactors {
    Frame::new(robot, goal).segment_factors(segment, k)
}

/// What the factors of every obstacle share: the robot, the goal and the SPV, computed
/// once per encoding rather than once per obstacle (the same values either way).
#[derive(Clone, Copy)]
struct Frame {
    robot: Point,
    goal: Point,
    /// goal − robot.
    spv: Point,
    /// robot − goal, as eq. 30 is written.
    back: Point,
    len2: f64,
}

impl Frame {
    fn new(robot: Point, goal: Point) -> Frame {
        let spv = goal - robot;
        Frame {
            robot,
            goal,
            spv,
            back: Point::new(robot.x - goal.x, robot.y - goal.y),
            len2: spv.norm_squared(),
        }
    }

    /// eqs. 28–38 for one obstacle.
    #[inline(always)]
    fn factors(&self, obstacle: &Circle, k: &SignalConstants) -> ObstacleFactors {
        let (robot, goal, len2) = (self.robot, self.goal, self.len2);
        let o = obstacle.center;
        let radius = obstacle.radius;
        // robot → centre, for eq. 30, the quadrant and the collision case (‖robot − centre‖
        // is the same number: negation is exact).
        let v = o - robot;
        // eq. 30: the SPV point nearest to the centre (p_c = 0 when the robot is at the goal).
        // num = −v·back, and the quadrant's u = spv·v is the same number, or both are zeros
        // or both NaN: back = robot − goal is −spv exactly (round-to-nearest is symmetric)
        // or, where a coordinate difference is 0, both are +0; so each product of v·back is
        // the negated product of spv·v (or both are zeros), and their sum is the negated sum
        // (or both zeros). The quadrant only compares u with 0, so it takes num.
        let num = -(v.x * self.back.x + v.y * self.back.y);
        let pc = if len2 > 0.0 { box1(num / len2) } else { 0.0 };
        // eq. 28
        let c = robot * (1.0 - pc) + goal * pc;
        let d_oc = (o - c).norm();
        let d_ac = (robot - c).norm();
        // eq. 35 (box₂)
        let ra = if d_oc < radius {
            0.0
        } else {
            limit(d_oc - radius, k)
        };
        // eq. 36 (box₃): when the SPV enters the disc the conflict point is where it enters.
        let rb = if d_oc > radius {
            limit(d_ac, k)
        } else {
            limit(d_ac - (radius * radius - d_oc * d_oc).sqrt(), k)
        };
        // eq. 37 (box₄)
        let rc = if d_oc > radius { 0.0 } else { radius - d_oc };
        ObstacleFactors {
            ra,
            rb,
            rc,
            quadrant: quadrant_of(num, cross(self.spv, v)),
            // Circle::contains(robot)
            inside: v.norm() < radius,
        }
    }
}

impl Frame {
    /// Reading S1, eqs. 35–37 for a capsule of radius ρ around a–b, as the circle's read
    /// with the capsule's nearest point in place of the centre: c and o are the closest
    /// points of the SPV and of a–b (eq. 28's conflict point and the obstacle's point,
    /// d_oc their distance); r_a = d_oc − ρ (0 when the SPV enters the capsule), r_b the
    /// distance from the robot to c or, when the SPV enters, to where it enters; r_c the
    /// least sideways shift of the SPV that clears the capsule, min(max(s_a, s_b) + ρ,
    /// ρ − min(s_a, s_b)) with s the signed distances of a and b to the left of the SPV
    /// (a circle's ρ − d_oc); the quadrant (D1) that of o, or when the SPV enters, of the
    /// point c + n·(s_a + s_b)/2 on the side where the obstacle extends farther (a circle's
    /// centre).
    fn segment_factors(&self, seg: &Segment, k: &SignalConstants) -> ObstacleFactors {
        let (robot, goal, rho) = (self.robot, self.goal, seg.radius);
        let (c, o, d_oc) = closest_points(robot, goal, seg.a, seg.b);
        let ra = if d_oc < rho {
            0.0
        } else {
            limit(d_oc - rho, k)
        };
        let inside = seg.contains(robot);
        let (rb, rc, centre) = if d_oc > rho || self.len2 == 0.0 {
            (limit((robot - c).norm(), k), (rho - d_oc).max(0.0), o)
        } else {
            let length = self.len2.sqrt();
            let n = Point::new(-self.spv.y, self.spv.x) / length;
            let (sa, sb) = ((seg.a - robot).dot(&n), (seg.b - robot).dot(&n));
            let (hi, lo) = (sa.max(sb), sa.min(sb));
            let entry = if inside {
                0.0
            } else {
                seg.entry(robot, goal, rho)
                    .map_or((robot - c).norm(), |s| s * length)
            };
            let rc = (hi + rho).min(rho - lo).max(0.0);
            (limit(entry, k), rc, c + n * ((hi + lo) / 2.0))
        };
        let v = centre - robot;
        ObstacleFactors {
            ra,
            rb,
            rc,
            quadrant: quadrant_of(self.spv.dot(&v), cross(self.spv, v)),
            inside,
        }
    }
}

/// eq. 39 with D2: ir = exp(−(k_ra·r_a + k_rb·r_b)) + 1/(1 + exp(−k_rc·r_c)) − 1/2.
#[inline(always)]
pub fn intensity(ra: f64, rb: f64, rc: f64, k: &SignalConstants) -> f64 {
    let distance = k.k_ra * ra + k.k_rb * rb;
    if rc == 0.0 {
        // With no penetration the logistic term is exactly ½ (1/(1 + e⁰)); skip its exp.
        // And far obstacles (e.g. r_a beyond the perception range, magnified by k_pa) give
        // exactly 0: for distance ≥ 40, e^{−distance} ≤ 4.3e−18 (also as computed, exp being
        // accurate to 1 ulp) is below half an ulp of ½ (2⁻⁵⁴ ≈ 5.6e−17), so e^{−distance} + ½
        // rounds to ½ and the result is ½ − ½ = +0, whatever exp returns; skip that exp too.
        if distance >= FAR {
            return 0.0;
        }
        return f64::exp(-distance) + 0.5 - 0.5;
    }
    let penetration = 1.0 / (1.0 + f64::exp(-k.k_rc * rc));
    f64::exp(-distance) + penetration - 0.5
}

/// See [`intensity`]: beyond this, e^{−distance} vanishes next to ½ in f64.
const FAR: f64 = 40.0;

/// eq. 40 with D3: rⁱ = 2/(1 + exp(−k_rep·x)) − 1 (0 for an empty quadrant).
#[inline(always)]
pub fn squash(x: f64, k: &SignalConstants) -> f64 {
    if x == 0.0 {
        return 0.0; // exactly 2/(1 + e⁰) − 1
    }
    2.0 / (1.0 + f64::exp(-k.k_rep * x)) - 1.0
}

/// The full encoding X(t) of the robot at `robot` heading for `goal` among `obstacles`
/// (circles, or a [`Scene`] of circles and segments).
#[inline]
pub fn encode<'a>(
    robot: Point,
    goal: Point,
    obstacles: impl Into<Scene<'a>>,
    k: &SignalConstants,
) -> Signals {
    encode_with_distance(robot, goal, obstacles.into(), k).0
}

/// [`encode`] and the robot's distance to the goal (eq. 2's x), which the reinforcement's
/// goal test needs too.
#[inline]
pub(crate) fn encode_with_distance(
    robot: Point,
    goal: Point,
    obstacles: Scene<'_>,
    k: &SignalConstants,
) -> (Signals, f64) {
    if k.segment_reading == SegmentReading::Circles && !obstacles.segments.is_empty() {
        let chain = as_circles(obstacles);
        return encode_with_distance(robot, goal, Scene::from(&chain), k);
    }
    let frame = Frame::new(robot, goal);
    let distance = (goal - robot).norm();
    let circles = obstacles.circles.iter().map(|o| frame.factors(o, k));
    let segments = obstacles
        .segments
        .iter()
        .map(|s| frame.segment_factors(s, k));
    let signals = encode_factors(attraction(distance, k), circles.chain(segments), k);
    (signals, distance)
}

/// [`SegmentReading::Circles`]: the scene's circles, then each segment as circles of radius
/// ρ + [`CHAIN_INFLATION`] spaced 2·√(R² − ρ²) apart, whose union covers its capsule.
fn as_circles(obstacles: Scene<'_>) -> Vec<Circle> {
    let chains = obstacles.segments.iter().flat_map(|s| {
        let big = s.radius + CHAIN_INFLATION;
        let spacing = 2.0 * (big * big - s.radius * s.radius).sqrt();
        s.covering_circles(spacing, CHAIN_INFLATION)
    });
    obstacles.circles.iter().copied().chain(chains).collect()
}

/// eqs. 39–40 over precomputed factors; lets the noise experiment (Fig. 10, D13) perturb
/// r_a, r_b, r_c and ia before they are combined.
pub fn encode_factors(
    ia: f64,
    factors: impl IntoIterator<Item = ObstacleFactors>,
    k: &SignalConstants,
) -> Signals {
    let mut sum = [0.0f64; 4];
    let mut inside = [false; 4];
    let mut free = k.perception_range;
    // for_each: a chain of circles and segments is walked as two plain loops.
    factors.into_iter().for_each(|f| {
        sum[f.quadrant] += intensity(f.ra, f.rb, f.rc, k);
        inside[f.quadrant] |= f.inside;
        if f.rc > 0.0 {
            free = free.min(f.rb.max(0.0));
        }
    });
    // eq. 40 with D3; 1 inside an obstacle of the quadrant(s).
    let rep = |x: f64, inside: bool| if inside { 1.0 } else { squash(x, k) };
    let r = match k.encoding {
        Encoding::Paper => std::array::from_fn(|q| rep(sum[q], inside[q])),
        Encoding::FreeAhead => [
            rep(sum[0], inside[0]),
            rep(sum[1] + sum[2], inside[1] || inside[2]),
            free_ahead(free, k),
            rep(sum[3], inside[3]),
        ],
    };
    Signals { ia, r }
}

/// [`Encoding::FreeAhead`]'s signal: 1 − min(free, perception range)/perception range, where
/// `free` is how far the robot can go along the SPV before it enters an obstacle (eq. 33's
/// r_b of the obstacles the SPV cuts, r_c > 0); 0 when nothing blocks the SPV within the
/// perception range, 1 at an obstacle's edge.
#[inline]
pub fn free_ahead(free: f64, k: &SignalConstants) -> f64 {
    1.0 - free.min(k.perception_range) / k.perception_range
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pathfinder::constants::Constants;
    use rand::RngExt;

    /// eqs. 28–38 for one obstacle as they were written before the exact shortcuts (the
    /// reference for bit-identity).
    fn reference_factors(
        robot: Point,
        goal: Point,
        obstacle: &Circle,
        k: &SignalConstants,
    ) -> ObstacleFactors {
        let spv = goal - robot;
        let back = Point::new(robot.x - goal.x, robot.y - goal.y);
        let len2 = spv.norm_squared();
        let o = obstacle.center;
        let radius = obstacle.radius;
        let v = o - robot;
        let pc = if len2 > 0.0 {
            box1(-(v.x * back.x + v.y * back.y) / len2)
        } else {
            0.0
        };
        let c = robot * (1.0 - pc) + goal * pc;
        let d_oc = (o - c).norm();
        let d_ac = (robot - c).norm();
        let ra = if d_oc < radius {
            0.0
        } else {
            limit(d_oc - radius, k)
        };
        let rb = if d_oc > radius {
            limit(d_ac, k)
        } else {
            limit(d_ac - (radius * radius - d_oc * d_oc).sqrt(), k)
        };
        let rc = if d_oc > radius { 0.0 } else { radius - d_oc };
        ObstacleFactors {
            ra,
            rb,
            rc,
            quadrant: quadrant(spv, v),
            inside: v.norm() < radius,
        }
    }

    fn reference_encode(
        robot: Point,
        goal: Point,
        obstacles: &[Circle],
        k: &SignalConstants,
    ) -> (Signals, f64) {
        let distance = (goal - robot).norm();
        let f = obstacles
            .iter()
            .map(|o| reference_factors(robot, goal, o, k));
        (encode_factors(attraction(distance, k), f, k), distance)
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    /// A coordinate: mostly in the room, sometimes an edge value (zeros of both signs,
    /// tiny, huge, infinite, NaN).
    fn coord(rng: &mut crate::rng::Rng, edge: bool) -> f64 {
        if edge && rng.random_range(0..6) == 0 {
            let e = [
                0.0,
                -0.0,
                1e-300,
                -1e-300,
                1e300,
                -1e300,
                f64::MAX,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
                5.0,
            ];
            e[rng.random_range(0..e.len())]
        } else {
            rng.random_range(-1.0..11.0)
        }
    }

    fn circle(x: f64, y: f64, radius: f64) -> Circle {
        Circle {
            center: Point::new(x, y),
            radius,
            velocity: Point::zeros(),
        }
    }

    fn free_ahead_constants() -> SignalConstants {
        let mut k = Constants::paper().signals;
        k.encoding = Encoding::FreeAhead;
        k
    }

    #[test]
    fn free_ahead_holds_the_distance_to_what_the_spv_runs_into() {
        let k = free_ahead_constants();
        let (robot, goal) = (Point::new(1.0, 1.0), Point::new(8.0, 1.0));
        // Edge 1.0 ahead on the SPV (centre 1.5 ahead, radius 0.5): 1 − 1/2.
        let s = encode(robot, goal, &[circle(2.5, 1.0, 0.5)], &k);
        assert!((s.r[2] - 0.5).abs() < 1e-12, "{s:?}");
        // The SPV cuts the disc off-centre (0.3 aside, radius 0.5): entry at 1.5 − 0.4.
        let s = encode(robot, goal, &[circle(2.5, 1.3, 0.5)], &k);
        assert!((s.r[2] - (1.0 - 1.1 / 2.0)).abs() < 1e-12, "{s:?}");
        // The nearer of two blocking obstacles counts.
        let two = [circle(4.0, 1.0, 0.5), circle(2.5, 1.0, 0.5)];
        assert!((encode(robot, goal, &two, &k).r[2] - 0.5).abs() < 1e-12);
        // Beside the SPV (it does not cut the disc), beyond the perception range, behind:
        // nothing blocks the way ahead.
        for o in [
            circle(2.5, 1.6, 0.5),
            circle(5.0, 1.0, 0.5),
            circle(0.0, 1.0, 0.5),
        ] {
            assert_eq!(encode(robot, goal, &[o], &k).r[2], 0.0, "{o:?}");
        }
        // At the edge: 1.
        let s = encode(robot, goal, &[circle(1.5, 1.0, 0.5)], &k);
        assert!((s.r[2] - 1.0).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn free_ahead_sums_the_rear_quadrants_and_keeps_the_front_ones() {
        let k = free_ahead_constants();
        let paper = Constants::paper().signals;
        let (robot, goal) = (Point::new(5.0, 5.0), Point::new(9.0, 5.0));
        // Behind-left (quadrant 2), behind-right (3), front-left (1), front-right (4).
        let obs = [
            circle(4.0, 6.0, 0.3),
            circle(4.0, 4.0, 0.4),
            circle(6.0, 6.5, 0.3),
            circle(6.0, 3.5, 0.3),
        ];
        let s = encode(robot, goal, &obs, &k);
        let p = encode(robot, goal, &obs, &paper);
        assert_eq!((s.ia, s.r[0], s.r[3]), (p.ia, p.r[0], p.r[3]));
        let frame = Frame::new(robot, goal);
        let rear: f64 = obs[..2]
            .iter()
            .map(|o| {
                let f = frame.factors(o, &k);
                intensity(f.ra, f.rb, f.rc, &k)
            })
            .sum();
        assert_eq!(s.r[1], squash(rear, &k));
        assert!(s.r[1] > p.r[1].max(p.r[2]), "{s:?} {p:?}");
        assert_eq!(s.r[2], 0.0);
        // Inside a rear obstacle: 1, as eq. 40's collision case.
        let s = encode(robot, goal, &[circle(4.9, 4.9, 0.3)], &k);
        assert_eq!(s.r[1], 1.0);
    }

    #[test]
    fn the_papers_encoding_is_not_written_to_model_files() {
        let paper = serde_yaml::to_string(&Constants::paper().signals).unwrap_or_default();
        assert!(!paper.contains("encoding"), "{paper}");
        let other = serde_yaml::to_string(&free_ahead_constants()).unwrap_or_default();
        assert!(other.contains("encoding: free_ahead"), "{other}");
        let back: SignalConstants = serde_yaml::from_str(&other).expect("reads back");
        assert_eq!(back.encoding, Encoding::FreeAhead);
    }

    #[test]
    fn encoding_shortcuts_give_the_bits_of_the_formulas_as_written() {
        let mut rng = crate::rng::seeded(12);
        let mut ks = vec![Constants::paper().signals];
        let mut odd = Constants::paper().signals;
        odd.k_pa = 1.0; // no magnification: far obstacles are rare
        odd.perception_range = 0.5;
        ks.push(odd);
        let mut cases = 0;
        for i in 0..200_000 {
            let edge = i % 4 == 0;
            let k = &ks[i % ks.len()];
            let robot = Point::new(coord(&mut rng, edge), coord(&mut rng, edge));
            let goal = match i % 7 {
                0 => robot,
                1 => robot + Point::new(1e-9, -1e-9),
                _ => Point::new(coord(&mut rng, edge), coord(&mut rng, edge)),
            };
            let n = rng.random_range(0..6usize);
            let obstacles: Vec<Circle> = (0..n)
                .map(|j| {
                    // Beside, behind, beyond, on the robot, on the goal, on the SPV.
                    let t: f64 = match j % 4 {
                        0 => rng.random_range(-1.5..2.5),
                        1 => 0.0,
                        2 => 1.0,
                        _ => rng.random_range(0.0..1.0),
                    };
                    let on = robot + (goal - robot) * t;
                    let off = if rng.random_range(0..3) == 0 {
                        0.0
                    } else {
                        rng.random_range(-3.0..3.0)
                    };
                    let center = if edge && j == 0 {
                        Point::new(coord(&mut rng, true), coord(&mut rng, true))
                    } else {
                        Point::new(on.x + off, on.y - off * 0.5)
                    };
                    let radius = match rng.random_range(0..8) {
                        0 => 0.0,
                        _ => rng.random_range(0.01..2.0),
                    };
                    Circle {
                        center,
                        radius,
                        velocity: Point::zeros(),
                    }
                })
                .collect();
            let (s, d) = encode_with_distance(robot, goal, (&obstacles).into(), k);
            let (rs, rd) = reference_encode(robot, goal, &obstacles, k);
            let ok = same(d, rd)
                && same(s.ia, rs.ia)
                && s.r.iter().zip(&rs.r).all(|(a, b)| same(*a, *b));
            assert!(
                ok,
                "{robot:?} {goal:?} {obstacles:?}: {s:?} {d} vs {rs:?} {rd}"
            );
            for o in &obstacles {
                let f = obstacle_factors(robot, goal, o, k);
                let r = reference_factors(robot, goal, o, k);
                let ok = same(f.ra, r.ra)
                    && same(f.rb, r.rb)
                    && same(f.rc, r.rc)
                    && f.quadrant == r.quadrant
                    && f.inside == r.inside;
                assert!(ok, "{robot:?} {goal:?} {o:?}: {f:?} vs {r:?}");
            }
            cases += obstacles.len();
        }
        assert!(cases > 400_000);
    }

    #[test]
    fn the_circles_reading_of_a_wall_is_the_encoding_of_its_covering_chain() {
        use crate::pathfinder::constants::{CHAIN_INFLATION, SegmentReading};
        use crate::world::segment::Segment;
        let mut k = Constants::paper().signals;
        k.segment_reading = SegmentReading::Circles;
        let wall = Segment::new(Point::new(2.0, -1.0), Point::new(2.0, 3.0));
        let chain = wall.covering_circles(2.0 * CHAIN_INFLATION, CHAIN_INFLATION);
        assert_eq!(chain.len(), 21, "4 m at 0.2 m: 20 gaps");
        let (robot, goal) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
        let via_reading = encode(robot, goal, Scene::new(&[], &[wall]), &k);
        let by_hand = encode(robot, goal, &chain, &k);
        assert_eq!(via_reading, by_hand);
        let capsule = encode(
            robot,
            goal,
            Scene::new(&[], &[wall]),
            &Constants::paper().signals,
        );
        assert_ne!(capsule, by_hand, "two readings, two encodings");
    }
}
