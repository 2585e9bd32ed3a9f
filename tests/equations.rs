//! One test per equation of the paper, with values worked out by hand (or by a few lines of
//! independent arithmetic, quoted in the comments), so that a wrong equation fails here.

#![allow(clippy::needless_range_loop)]

use reflex_nav::pathfinder::agent::{Agent, Decision};
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::constants::HiddenInputs;
use reflex_nav::pathfinder::critic::Critic;
use reflex_nav::pathfinder::encoding::{
    self, Signals, encode, intensity, limit, obstacle_factors, quadrant, squash,
};
use reflex_nav::pathfinder::network::{
    Activity, HiddenLayer, Principle, StepGenerator, Traces, Units, eligibility_factor,
    output_function,
};
use reflex_nav::pathfinder::output::StepBound;
use reflex_nav::pathfinder::reinforcement::{StepOutcome, reinforce};
use reflex_nav::pathfinder::version::{Baseline, Eligibility, Version};
use reflex_nav::rng::seeded;
use reflex_nav::world::geometry::{Circle, Point, Room};
use reflex_nav::world::scene::Scene;
use reflex_nav::world::segment::Segment;

fn k() -> Constants {
    Constants::paper()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn eq2_attraction_is_inverse_exponential_of_goal_distance() {
    let c = k().signals;
    assert!(close(encoding::attraction(4.0, &c), (-0.4f64).exp()));
    let s = encode(Point::new(0.0, 0.0), Point::new(3.0, 4.0), &[], &c);
    assert!(close(s.ia, (-0.5f64).exp()));
    assert_eq!(s.r, [0.0; 4], "D3: empty quadrants give 0");
}

#[test]
fn eq38_limit_magnifies_beyond_perception_range() {
    let c = k().signals;
    assert_eq!(limit(1.5, &c), 1.5);
    assert_eq!(limit(2.0, &c), 2.0);
    assert_eq!(limit(2.5, &c), 250.0);
}

#[test]
fn d1_quadrants_counter_clockwise_from_the_spv() {
    let spv = Point::new(1.0, 0.0);
    assert_eq!(
        quadrant(spv, Point::new(1.0, 0.0)),
        0,
        "exactly ahead is quadrant 1"
    );
    assert_eq!(quadrant(spv, Point::new(1.0, 1.0)), 0);
    assert_eq!(
        quadrant(spv, Point::new(0.0, 1.0)),
        1,
        "90° starts quadrant 2"
    );
    assert_eq!(quadrant(spv, Point::new(-1.0, 1.0)), 1);
    assert_eq!(
        quadrant(spv, Point::new(-1.0, 0.0)),
        2,
        "180° starts quadrant 3"
    );
    assert_eq!(quadrant(spv, Point::new(-1.0, -1.0)), 2);
    assert_eq!(
        quadrant(spv, Point::new(0.0, -1.0)),
        3,
        "270° starts quadrant 4"
    );
    assert_eq!(quadrant(spv, Point::new(1.0, -1.0)), 3);
    // The SPV pointing north: an obstacle to the west is front-left... at 90°: quadrant 2.
    assert_eq!(quadrant(Point::new(0.0, 2.0), Point::new(-1.0, 0.0)), 1);
}

#[test]
fn eqs30_to_37_factors_when_the_spv_crosses_the_obstacle() {
    // Robot (0,0), goal (4,0), obstacle (1,−0.5) of radius 0.75.
    // eq. 30: p_c = −((1)(−4) + (−0.5)(0))/16 = 0.25 → conflict point (1, 0); dist 0.5 < 0.75.
    // eq. 35: r_a = 0; eq. 36: r_b = 1 − √(0.75² − 0.5²) = 0.44098300562505255; eq. 37: r_c = 0.25.
    let c = k().signals;
    let f = obstacle_factors(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &Circle::new(1.0, -0.5, 0.75),
        &c,
    );
    assert_eq!(f.ra, 0.0);
    assert!(close(f.rb, 0.44098300562505255));
    assert!(close(f.rc, 0.25));
    assert_eq!(f.quadrant, 3, "below the SPV, ahead: quadrant 4");
    assert!(!f.inside);
}

#[test]
fn eqs30_to_37_factors_when_the_spv_misses_and_beyond_range() {
    let c = k().signals;
    // Obstacle (2,1.5) r 0.5: p_c = 0.5, conflict (2,0), dist 1.5 → r_a = 1.0, r_b = 2.0, r_c = 0.
    let f = obstacle_factors(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &Circle::new(2.0, 1.5, 0.5),
        &c,
    );
    assert!(close(f.ra, 1.0) && close(f.rb, 2.0) && f.rc == 0.0 && f.quadrant == 0);
    // Obstacle (3,0.8) r 0.5: conflict (3,0) → r_a = 0.3, r_b = limit(3) = 300.
    let f = obstacle_factors(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &Circle::new(3.0, 0.8, 0.5),
        &c,
    );
    assert!(close(f.ra, 0.3) && close(f.rb, 300.0) && f.rc == 0.0);
    // Behind the robot: p_c is clamped to 0 by box₁ (eq. 31), the conflict point is the robot.
    let f = obstacle_factors(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &Circle::new(-1.0, -1.0, 0.5),
        &c,
    );
    assert!(close(f.rb, 0.0) && close(f.ra, 2f64.sqrt() - 0.5) && f.quadrant == 2);
    // Beyond the goal: p_c is clamped to 1, the conflict point is the goal.
    let f = obstacle_factors(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &Circle::new(5.0, 0.0, 0.5),
        &c,
    );
    assert!(close(f.rb, 400.0) && close(f.ra, 0.5));
}

#[test]
fn eq39_d2_intensity_is_a_centred_logistic_in_the_penetration() {
    let c = k().signals;
    // r_c = 0: the logistic term is exactly ½ and cancels.
    assert!(close(intensity(1.0, 2.0, 0.0, &c), (-0.4f64).exp()));
    // 1.2341597541587983 = exp(−0.1·0.44098…) + 1/(1 + exp(−5·0.25)) − ½.
    assert!(close(
        intensity(0.0, 0.44098300562505255, 0.25, &c),
        1.2341597541587983
    ));
}

#[test]
fn eq40_d3_quadrant_signal_is_squashed_onto_unit_interval() {
    let c = k().signals;
    assert_eq!(squash(0.0, &c), 0.0);
    assert!(close(squash(1.2341597541587983, &c), 0.5490915983326621));
    assert!(squash(1e3, &c) <= 1.0);
}

#[test]
fn full_encoding_sums_intensities_per_quadrant() {
    let c = k().signals;
    let obstacles = [
        Circle::new(1.0, -0.5, 0.75),
        Circle::new(2.0, 1.5, 0.5),
        Circle::new(3.0, 0.8, 0.5),
    ];
    let s = encode(Point::new(0.0, 0.0), Point::new(4.0, 0.0), &obstacles, &c);
    assert!(close(s.ia, 0.6703200460356393));
    // r¹ = squash(exp(−0.4) + exp(−30.06)) = 0.32314963831996013
    assert!(close(s.r[0], 0.32314963831996013));
    assert_eq!(s.r[1], 0.0);
    assert_eq!(s.r[2], 0.0);
    assert!(close(s.r[3], 0.5490915983326621));
}

#[test]
fn eq40_inside_an_obstacle_its_quadrant_signal_is_one() {
    let c = k().signals;
    let s = encode(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        &[Circle::new(-0.2, 0.3, 0.5)],
        &c,
    );
    assert_eq!(s.r[1], 1.0);
    assert_eq!([s.r[0], s.r[2], s.r[3]], [0.0; 3]);
}

fn wide_room() -> Room {
    Room {
        x0: -10.0,
        y0: -10.0,
        x1: 10.0,
        y1: 10.0,
    }
}

#[test]
fn eq6_reinforcement_cases() {
    let c = k().signals;
    let g = Point::new(4.0, 0.0);
    // Free step, clearance ≥ 1: r = 0, z = a = exp(−0.1·3).
    let o = reinforce(
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        g,
        &[],
        &wide_room(),
        &c,
    );
    assert!(close(o.z, 0.7408182206817179) && !o.collision && !o.goal_reached);
    // A wall 0.5 away: eq. 5 r = 1 − 0.5, eq. 6 z = a − 0.75·0.5.
    let room = Room {
        x0: -1.0,
        y0: -0.5,
        x1: 10.0,
        y1: 10.0,
    };
    let o = reinforce(
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        g,
        &[],
        &room,
        &c,
    );
    assert!(close(o.clearance, 0.5) && close(o.z, 0.3658182206817179));
    // A wall 0.05 away: r = 0.95 > 1 − rep_ε, z = −r.
    let room = Room {
        x0: -1.0,
        y0: -0.05,
        x1: 10.0,
        y1: 10.0,
    };
    let o = reinforce(
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        g,
        &[],
        &room,
        &c,
    );
    assert!(close(o.z, -0.95));
    // eq. 5 takes r¹, r⁴ of the new configuration: obstacle ahead-left of (1,0).
    let obstacles = [Circle::new(2.0, 1.5, 0.5)];
    let o = reinforce(
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        g,
        &obstacles,
        &wide_room(),
        &c,
    );
    let s = encode(Point::new(1.0, 0.0), g, &obstacles, &c);
    assert!(s.r[0] > 0.0);
    assert!(close(o.z, s.ia - 0.75 * s.r[0].max(1.0 - o.clearance)));
}

#[test]
fn d6_goal_collision_and_walls() {
    let c = k().signals;
    let g = Point::new(4.0, 0.0);
    let o = reinforce(
        Point::new(3.0, 0.0),
        Point::new(3.96, 0.0),
        g,
        &[],
        &wide_room(),
        &c,
    );
    assert!(o.goal_reached && o.z == 1.0);
    // The segment crosses a disc: collision even though it ends at the goal.
    let o = reinforce(
        Point::new(3.0, 0.0),
        Point::new(3.99, 0.0),
        g,
        &[Circle::new(3.5, 0.1, 0.2)],
        &wide_room(),
        &c,
    );
    assert!(o.collision && o.z == -1.0 && o.clearance == 0.0);
    // Leaving the room.
    let o = reinforce(
        Point::new(9.5, 0.0),
        Point::new(10.5, 0.0),
        g,
        &[],
        &wide_room(),
        &c,
    );
    assert!(o.collision && o.z == -1.0);
}

#[test]
fn eq10_output_function_is_bipolar_logistic_with_gain_beta() {
    assert_eq!(output_function(0.0, 0.4), 0.0);
    assert!(close(
        output_function(2.0, 0.4),
        2.0 / (1.0 + (-0.8f64).exp()) - 1.0
    ));
    assert!(close(
        output_function(-2.0, 0.4),
        -output_function(2.0, 0.4)
    ));
}

#[test]
fn eqs7_to_9_deterministic_and_stochastic_units() {
    let mut g = StepGenerator::zeros();
    g.direct[0] = [1.0, 0.0, 0.0, 0.0, 0.0, 0.5]; // θ₁ = 0.5
    g.direct[1] = [0.0, -1.0, 0.0, 0.0, 0.0, 0.0];
    let x = [0.5, 0.2, 0.0, 0.0, 0.0, 1.0];
    let mut rng = seeded(3);
    let d = g.forward(x, Units::Deterministic, 0.3, 0.4, &mut rng);
    assert_eq!(d.mu, [1.0, -0.2]);
    assert_eq!(d.a, d.mu, "deterministic units: a = μ");
    assert_eq!(d.s[0], output_function(1.0, 0.4));
    // Stochastic: a − μ is N(0, σ): over many draws, mean ≈ 0 and sd ≈ σ.
    let n = 20000;
    let (mut m, mut v) = (0.0, 0.0);
    for _ in 0..n {
        let s = g.forward(x, Units::Stochastic, 0.3, 0.4, &mut rng);
        let e = s.a[0] - s.mu[0];
        m += e;
        v += e * e;
    }
    m /= n as f64;
    v = (v / n as f64 - m * m).sqrt();
    assert!(m.abs() < 0.01 && (v - 0.3).abs() < 0.01, "mean {m}, sd {v}");
}

fn activity(units: Units) -> Activity {
    let mut g = StepGenerator::zeros();
    g.direct[0] = [0.4, 0.0, 0.0, 0.0, 0.0, 0.1];
    let x = [0.5, 0.2, 0.0, 0.3, 0.0, 1.0];
    let mut a = g.forward(x, units, 0.25, 0.4, &mut seeded(0));
    a.a = [a.mu[0] + 0.1, a.mu[1] - 0.05];
    a.s = [output_function(a.a[0], 0.4), output_function(a.a[1], 0.4)];
    a
}

#[test]
fn eq24_the_five_eligibility_factors() {
    let a = activity(Units::Stochastic);
    let (s, mu, act, sig) = (a.s[0], a.mu[0], a.a[0], a.sigma);
    assert_eq!(
        eligibility_factor(Eligibility::Hebbian, s, mu, act, sig, 0.4),
        s
    );
    assert_eq!(
        eligibility_factor(Eligibility::Discrepancy, s, mu, act, sig, 0.4),
        s - output_function(mu, 0.4)
    );
    assert!(close(
        eligibility_factor(Eligibility::Gullapalli, s, mu, act, sig, 0.4),
        0.1 / 0.25
    ));
    assert!(close(
        eligibility_factor(Eligibility::Williams, s, mu, act, sig, 0.4),
        0.1 / 0.0625
    ));
}

fn changes(
    g: &StepGenerator,
    a: &Activity,
    h: f64,
    rule: Eligibility,
    traces: &mut Traces,
) -> StepGenerator {
    let mut d = g.zeroed_like();
    g.accumulate_changes(a, h, rule, 0.125, 0.125, 0.4, traces, 0.2, &mut d);
    d
}

#[test]
fn eq11_as_rule_for_every_eligibility_and_threshold() {
    let g = StepGenerator::zeros();
    let a = activity(Units::Stochastic);
    let h = 0.6;
    for rule in Eligibility::ALL {
        let mut t = Traces::default();
        let d = changes(&g, &a, h, rule, &mut t);
        for i in 0..2 {
            let f = match rule {
                Eligibility::Hebbian => a.s[i],
                Eligibility::HebbianTrace => 0.2 * a.s[i], // et(0) = 0: γ·s_i·s_j
                Eligibility::Discrepancy => a.s[i] - output_function(a.mu[i], 0.4),
                Eligibility::Gullapalli => (a.a[i] - a.mu[i]) / 0.25,
                Eligibility::Williams => (a.a[i] - a.mu[i]) / 0.0625,
            };
            for j in 0..6 {
                assert!(
                    close(d.direct[i][j], 0.125 * h * a.x[j] * f),
                    "{rule:?} w[{i}][{j}]"
                );
            }
            // The threshold learns as a weight on the constant input 1.
            assert!(close(d.direct[i][5], 0.125 * h * f));
        }
    }
}

#[test]
fn eq25_trace_accumulates_over_steps() {
    let g = StepGenerator::zeros();
    let a = activity(Units::Stochastic);
    let mut t = Traces::default();
    changes(&g, &a, 1.0, Eligibility::HebbianTrace, &mut t);
    let d = changes(&g, &a, 1.0, Eligibility::HebbianTrace, &mut t);
    // et(2) = γ·s·x + (1 − γ)·γ·s·x
    let e = 0.2 * a.s[0] * a.x[0] + 0.8 * 0.2 * a.s[0] * a.x[0];
    assert!(close(d.direct[0][0], 0.125 * e));
}

#[test]
fn d11_deterministic_units_learn_with_the_hebbian_rule_whatever_the_version() {
    let g = StepGenerator::zeros();
    let a = activity(Units::Deterministic);
    let d = changes(&g, &a, 0.5, Eligibility::Williams, &mut Traces::default());
    assert!(close(d.direct[0][0], 0.125 * 0.5 * a.s[0] * a.x[0]));
}

fn hidden_generator(principle: Principle) -> StepGenerator {
    StepGenerator {
        direct: [
            [0.3, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 0.2, 0.0, 0.0, 0.0, 0.0],
        ],
        hidden: Some(HiddenLayer {
            principle,
            inputs: HiddenInputs::All,
            input: vec![
                [0.5, -0.2, 0.1, 0.0, 0.3, 0.05],
                [-0.4, 0.6, 0.0, 0.2, -0.1, 0.0],
            ],
            output: [vec![0.7, -0.3], vec![0.2, 0.4]],
        }),
    }
}

#[test]
fn eqs26_27_mf_hidden_units_follow_andersons_approximate_gradient() {
    let g = hidden_generator(Principle::ModularFunctionality);
    let x = [0.5, 0.2, 0.0, 0.3, 0.1, 1.0];
    let mut a = g.forward(x, Units::Stochastic, 0.25, 0.4, &mut seeded(9));
    // MF hidden units are deterministic logistic units.
    for j in 0..2 {
        let net: f64 = (0..6)
            .map(|k| g.hidden.as_ref().map_or(0.0, |h| h.input[j][k]) * x[k])
            .sum();
        assert!(close(a.hidden_s[j], 1.0 / (1.0 + (-net).exp())));
    }
    a.a = [a.mu[0] + 0.1, a.mu[1] - 0.2];
    a.s = [output_function(a.a[0], 0.4), output_function(a.a[1], 0.4)];
    let h = -0.4;
    let d = changes(&g, &a, h, Eligibility::Williams, &mut Traces::default());
    assert_eq!(d.direct, [[0.0; 6]; 2], "D12: direct weights are frozen");
    let layer = g.hidden.clone().unwrap_or_else(|| unreachable!());
    let dl = d.hidden.unwrap_or_else(|| unreachable!());
    let f = [(a.a[0] - a.mu[0]) / 0.0625, (a.a[1] - a.mu[1]) / 0.0625];
    for j in 0..2 {
        let sj = a.hidden_s[j];
        // eq. 27: δ_j = Σ_i [h·e_ij/s_j · w_ij]·s_j(1 − s_j), e_ij = s_j·f_i.
        let delta: f64 = (0..2)
            .map(|i| h * (sj * f[i]) / sj * layer.output[i][j])
            .sum::<f64>()
            * sj
            * (1.0 - sj);
        for k in 0..6 {
            assert!(
                close(dl.input[j][k], 0.125 * delta * x[k]),
                "eq. 26 w[{j}][{k}]"
            );
        }
        for i in 0..2 {
            assert!(
                close(dl.output[i][j], 0.125 * h * sj * f[i]),
                "eq. 11 hidden→output"
            );
        }
    }
}

#[test]
fn eh_hidden_units_are_stochastic_and_learn_by_the_as_rule() {
    let g = hidden_generator(Principle::ExtensionHomogeneity);
    let x = [0.5, 0.2, 0.0, 0.3, 0.1, 1.0];
    let a = g.forward(x, Units::Stochastic, 0.25, 0.4, &mut seeded(9));
    assert!(
        a.hidden_a[0] != a.hidden_mu[0],
        "EH hidden units draw a ~ N(μ, σ)"
    );
    assert!(close(a.hidden_s[0], output_function(a.hidden_a[0], 0.4)));
    let d = changes(&g, &a, 0.3, Eligibility::Gullapalli, &mut Traces::default());
    let dl = d.hidden.unwrap_or_else(|| unreachable!());
    let f0 = (a.hidden_a[0] - a.hidden_mu[0]) / 0.25;
    assert!(close(dl.input[0][1], 0.125 * 0.3 * x[1] * f0));
}

#[test]
fn d12_hidden_layer_starts_out_behaving_like_the_first_generator() {
    let mut first = StepGenerator::zeros();
    first.direct[0] = [0.3, -0.2, 0.1, 0.0, 0.4, 0.2];
    first.direct[1] = [0.0, 0.5, -0.3, 0.2, -0.5, 0.0];
    let x = [0.5, 0.2, 0.0, 0.3, 0.1, 1.0];
    for p in [
        Principle::ExtensionHomogeneity,
        Principle::ModularFunctionality,
    ] {
        let second = StepGenerator::with_hidden(&first, p, 4, 0.5, &mut seeded(1));
        let a = first.forward(x, Units::Deterministic, 0.1, 0.4, &mut seeded(0));
        let b = second.forward(x, Units::Deterministic, 0.1, 0.4, &mut seeded(0));
        assert_eq!(a.s, b.s);
    }
}

fn decision_with(agent: &Agent, z_hat: f64) -> Decision {
    let a = activity(Units::Stochastic);
    Decision {
        critic: agent.critic.evaluate(&a.x),
        signals: Signals::from_array([0.5, 0.2, 0.0, 0.3, 0.0]),
        output: a.s,
        displacement: Point::new(0.1, 0.0),
        target: Point::new(0.1, 0.0),
        bound: StepBound::Kept,
        z_hat,
        activity: a,
    }
}

fn outcome(z: f64) -> StepOutcome {
    StepOutcome {
        z,
        clearance: 1.0,
        collision: z == -1.0,
        goal_reached: false,
        signals: Signals::from_array([0.5, 0.0, 0.0, 0.0, 0.0]),
    }
}

#[test]
fn eq17_d9_the_five_baselines() {
    let c = k();
    for b in Baseline::ALL {
        let v = Version {
            baseline: b,
            eligibility: Eligibility::Williams,
        };
        let mut agent = Agent::fresh(v, c, &mut seeded(1));
        agent.state.prev_z = 0.3;
        agent.state.bt = -0.2;
        let d = decision_with(&agent, 0.45);
        let h = agent.learn(&d, &outcome(0.5), None);
        let expect = match b {
            Baseline::Null => 0.5,
            Baseline::ShortTerm => 0.5 - 0.3,
            Baseline::LongTerm => 0.5 + 0.2,
            Baseline::Predicted | Baseline::HeuristicPredicted => 0.5 - 0.45,
        };
        assert!(close(h, expect), "{b:?}: h = {h}");
        // eq. 18 and the short-term memory move on.
        assert!(close(agent.state.bt, 0.2 * 0.5 + 0.8 * -0.2));
        assert_eq!(agent.state.prev_z, 0.5);
    }
    // eq. 16: heuristic predicted comparison ignores the prediction on a collision.
    let v = Version {
        baseline: Baseline::HeuristicPredicted,
        eligibility: Eligibility::Williams,
    };
    let mut agent = Agent::fresh(v, c, &mut seeded(1));
    assert_eq!(
        agent.learn(&decision_with(&agent, -0.9), &outcome(-1.0), None),
        -1.0
    );
    let v = Version {
        baseline: Baseline::Predicted,
        eligibility: Eligibility::Williams,
    };
    let mut agent = Agent::fresh(v, c, &mut seeded(1));
    assert!(close(
        agent.learn(&decision_with(&agent, -0.9), &outcome(-1.0), None),
        -0.1
    ));
}

#[test]
fn eqs19_20_d8_sigma() {
    let c = k();
    let mut agent = Agent::fresh(Version::BEST, c, &mut seeded(1));
    assert!(
        close(agent.sigma(0.9), 2.0 * 0.5),
        "σ = k_σ·ĥ(0) with ĥ(0) = 0.5"
    );
    agent.learn(&decision_with(&agent, 0.45), &outcome(0.5), None);
    // eq. 20: ĥ = ξ·|h| + (1 − ξ)·ĥ = 0.75·0.05 + 0.25·0.5
    assert!(close(agent.state.h_hat, 0.75 * 0.05 + 0.25 * 0.5));
    assert!(close(agent.sigma(0.0), 2.0 * agent.state.h_hat));
    agent.state.h_hat = 0.0;
    assert_eq!(agent.sigma(0.0), c.learning.sigma_min, "σ is floored");
    // eq. 19′ for baseline 1: σ = k_σ·(1 − ẑ).
    let v = Version {
        baseline: Baseline::Null,
        eligibility: Eligibility::Williams,
    };
    let agent = Agent::fresh(v, c, &mut seeded(1));
    assert!(close(agent.sigma(0.25), 2.0 * 0.75));
}

#[test]
fn d10_critic_learns_after_every_step_on_the_previous_input() {
    let c = k();
    let mut agent = Agent::fresh(Version::BEST, c, &mut seeded(1));
    let before = agent.critic.clone();
    let d = decision_with(&agent, 0.0);
    agent.learn(&d, &outcome(0.5), None);
    let mut expected: Critic = before;
    expected.train(&d.activity.x, 0.5, 0.5, 0.5);
    assert_eq!(agent.critic, expected);
}

#[test]
fn delayed_learning_accumulates_without_touching_the_weights() {
    let c = k();
    let mut agent = Agent::fresh(Version::BEST, c, &mut seeded(1));
    let before = agent.generator.clone();
    let mut acc = agent.generator.zeroed_like();
    let d = decision_with(&agent, 0.2);
    agent.learn(&d, &outcome(0.5), Some(&mut acc));
    agent.learn(&d, &outcome(0.5), Some(&mut acc));
    assert_eq!(agent.generator, before);
    assert!(acc.weights().any(|w| w != 0.0));
}

/// The second generator of `d12_*` with hidden units fed by r¹…r⁴ only and hidden → output
/// weights already learnt (not 0), so that only the feeding rule can keep the first
/// generator's behaviour.
fn repulsion_generator(p: Principle, inputs: HiddenInputs) -> (StepGenerator, StepGenerator) {
    let mut first = StepGenerator::zeros();
    first.direct[0] = [0.3, -0.2, 0.1, 0.0, 0.4, 0.2];
    first.direct[1] = [0.0, 0.5, -0.3, 0.2, -0.5, 0.0];
    let mut second = StepGenerator::with_hidden_inputs(&first, p, 2, 0.5, inputs, &mut seeded(3));
    if let Some(h) = second.hidden.as_mut() {
        h.output = [vec![0.7, -0.3], vec![0.2, 0.4]];
    }
    (first, second)
}

#[test]
fn d12_repulsion_fed_hidden_units_are_silent_where_no_obstacle_is_perceived() {
    let free = [0.5, 0.0, 0.0, 0.0, 0.0, 1.0]; // ia only: r¹ = … = r⁴ = 0
    let near = [0.5, 0.6, 0.0, 0.0, 0.2, 1.0];
    for p in [
        Principle::ExtensionHomogeneity,
        Principle::ModularFunctionality,
    ] {
        let (first, second) = repulsion_generator(p, HiddenInputs::Repulsion);
        let h = second.hidden.as_ref().unwrap_or_else(|| unreachable!());
        // The weights of ia and of the threshold's 1 start at 0; r¹…r⁴'s are drawn.
        assert!(h.input.iter().all(|w| w[0] == 0.0 && w[5] == 0.0));
        assert!(h.input.iter().all(|w| w[1..5].iter().all(|v| *v != 0.0)));
        let run =
            |g: &StepGenerator, x| g.forward(x, Units::Deterministic, 0.1, 0.4, &mut seeded(0));
        let b = run(&second, free);
        // μ_j = 0 ⇒ s_j = f(0) = 0 (EH), 2·logistic(0) − 1 = 0 (MF): the outputs are the
        // first generator's, bit for bit, whatever the hidden → output weights.
        assert_eq!(&b.hidden_s[..2], &[0.0, 0.0], "{p:?}");
        assert_eq!(run(&first, free).s, b.s, "{p:?}");
        assert_ne!(run(&first, near).s, run(&second, near).s, "{p:?}");
        // Fed by every input (the other reading), the same weights change the free output.
        let (first, all) = repulsion_generator(p, HiddenInputs::All);
        assert_ne!(run(&first, free).s, run(&all, free).s, "{p:?}");
    }
}

#[test]
fn d12_repulsion_fed_hidden_units_never_learn_weights_for_ia_or_the_threshold() {
    let x = [0.5, 0.6, 0.0, 0.3, 0.2, 1.0];
    let h = -0.4;
    // EH, Hebbian (deterministic units): Δw_jk = α·h·x_k·s_j for k in r¹…r⁴, 0 otherwise.
    let (_, g) = repulsion_generator(Principle::ExtensionHomogeneity, HiddenInputs::Repulsion);
    let a = g.forward(x, Units::Deterministic, 0.1, 0.4, &mut seeded(0));
    let d = changes(&g, &a, h, Eligibility::Williams, &mut Traces::default());
    let dl = d.hidden.unwrap_or_else(|| unreachable!());
    for j in 0..2 {
        assert_eq!((dl.input[j][0], dl.input[j][5]), (0.0, 0.0));
        for k in 1..5 {
            assert!(close(dl.input[j][k], 0.125 * h * x[k] * a.hidden_s[j]));
        }
    }
    // MF with centred units s_j = 2·logistic(μ_j) − 1: eq. 27's slope is ds/dμ = (1 − s²)/2.
    let (_, g) = repulsion_generator(Principle::ModularFunctionality, HiddenInputs::Repulsion);
    let layer = g.hidden.clone().unwrap_or_else(|| unreachable!());
    let a = g.forward(x, Units::Deterministic, 0.1, 0.4, &mut seeded(0));
    for j in 0..2 {
        let net: f64 = (0..6).map(|k| layer.input[j][k] * x[k]).sum();
        assert!(close(a.hidden_s[j], 2.0 / (1.0 + (-net).exp()) - 1.0));
    }
    let d = changes(&g, &a, h, Eligibility::Williams, &mut Traces::default());
    let dl = d.hidden.unwrap_or_else(|| unreachable!());
    for j in 0..2 {
        let sj = a.hidden_s[j];
        // Hebbian e_ij = s_j·s_i, so e_ij/s_j = s_i.
        let back: f64 = (0..2).map(|i| h * a.s[i] * layer.output[i][j]).sum();
        let delta = back * 0.5 * (1.0 - sj * sj);
        assert_eq!((dl.input[j][0], dl.input[j][5]), (0.0, 0.0));
        for k in 1..5 {
            assert!(
                close(dl.input[j][k], 0.125 * delta * x[k]),
                "eq. 26 w[{j}][{k}]"
            );
        }
    }
}

/// The critic's fixed-size path (four hidden units) gives exactly the numbers of eq. 15
/// written out plainly, and so does the general path (three hidden units).
#[test]
fn critic_fast_path_matches_eq_15_written_out_bit_for_bit() {
    fn logistic(x: f64) -> f64 {
        1.0 / (1.0 + (-x).exp())
    }
    fn plain_step(c: &mut Critic, x: &[f64; 6], z: f64, eps: f64, eta: f64) -> f64 {
        let n = c.hidden.len();
        let s: Vec<f64> = c
            .hidden
            .iter()
            .map(|v| logistic(v.iter().zip(x).map(|(a, b)| a * b).sum()))
            .collect();
        let net = s.iter().zip(&c.output).map(|(a, b)| a * b).sum::<f64>() + c.output[n];
        let z_hat = 2.0 / (1.0 + (-net).exp()) - 1.0;
        let d_out = (z - z_hat) * 0.5 * (1.0 - z_hat * z_hat);
        let m = c
            .momentum
            .get_or_insert_with(|| reflex_nav::pathfinder::critic::CriticMomentum {
                hidden: vec![[0.0; 6]; n],
                output: vec![0.0; n + 1],
            });
        for j in 0..n {
            let d_h = d_out * c.output[j] * s[j] * (1.0 - s[j]);
            for k in 0..6 {
                let dv = eps * d_h * x[k] + eta * m.hidden[j][k];
                m.hidden[j][k] = dv;
                c.hidden[j][k] += dv;
            }
        }
        for j in 0..=n {
            let input = if j < n { s[j] } else { 1.0 };
            let dv = eps * d_out * input + eta * m.output[j];
            m.output[j] = dv;
            c.output[j] += dv;
        }
        z_hat
    }
    for n in [4, 3] {
        let mut rng = seeded(11);
        let mut fast = Critic::random(n, 0.5, &mut rng);
        let mut plain = fast.clone();
        for t in 0..50 {
            let f = t as f64;
            let x = [0.1 * (f % 7.0), 0.3, 0.05 * (f % 3.0), 0.0, 0.7, 1.0];
            let z = if t % 5 == 0 { -1.0 } else { 0.4 - 0.01 * f };
            let act = fast.evaluate(&x);
            let want = plain_step(&mut plain, &x, z, 0.5, 0.5);
            assert_eq!(act.z_hat.to_bits(), want.to_bits(), "n {n}, step {t}");
            fast.train_from(&x, &act, z, 0.5, 0.5);
            assert_eq!(fast, plain, "n {n}, step {t}");
        }
    }
}

/// `decide_step` (encode + forward, no critic) is the displacement of `decide`, bit for bit,
/// for the shipped hidden-layer model and for a two-layer generator with non-zero weights.
#[test]
fn decide_step_is_the_decisions_displacement() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(reflex_nav::training::model::SHIPPED_MODEL);
    let shipped = reflex_nav::training::model::Model::load(&path)
        .map(|m| m.to_agent())
        .unwrap_or_else(|e| panic!("{e}"));
    let mut two = Agent::fresh(Version::BEST, Constants::paper(), &mut seeded(3));
    two.generator.direct = [
        [0.3, -0.2, 0.5, 0.1, -0.4, 0.05],
        [-0.1, 0.6, -0.3, 0.2, 0.1, -0.02],
    ];
    let obstacles = [
        Circle::new(3.0, 6.0, 0.75),
        Circle::new(6.0, 6.0, 0.75),
        Circle::new(6.0, 3.0, 0.75),
    ];
    let goal = Point::new(8.0, 8.0);
    for agent in [&shipped, &two] {
        let mut moved = 0;
        for i in 0..20 {
            for j in 0..20 {
                let robot = Point::new(0.25 + 0.5 * i as f64, 0.25 + 0.5 * j as f64);
                let d = agent.decide(robot, goal, &obstacles);
                let step = agent.decide_step(robot, goal, &obstacles);
                assert_eq!(step.x.to_bits(), d.displacement.x.to_bits(), "{robot:?}");
                assert_eq!(step.y.to_bits(), d.displacement.y.to_bits(), "{robot:?}");
                moved += usize::from(step.norm() > 0.011);
            }
        }
        assert!(moved > 100, "the outputs are not all zero: {moved}");
    }
}

/// Reading S1 (README "How the paper is read"): a zero-length segment of radius ρ whose
/// projection falls inside the SPV gives the circle's factors (eqs. 35–37) and quadrant.
#[test]
fn s1_a_point_segment_reads_as_the_circle_it_is() {
    let c = k().signals;
    let (robot, goal) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
    for (x, y, r) in [
        (1.0, -0.5, 0.75),
        (2.0, 1.5, 0.5),
        (3.0, 0.8, 0.5),
        (2.5, 0.3, 1.0),
    ] {
        let circle = obstacle_factors(robot, goal, &Circle::new(x, y, r), &c);
        let p = Point::new(x, y);
        let seg = encoding::segment_factors(robot, goal, &Segment::new(p, p).grown(r), &c);
        assert!(
            close(seg.ra, circle.ra),
            "r_a {x},{y}: {seg:?} vs {circle:?}"
        );
        assert!(
            close(seg.rc, circle.rc),
            "r_c {x},{y}: {seg:?} vs {circle:?}"
        );
        assert_eq!(seg.quadrant, circle.quadrant, "{x},{y}");
        if circle.rc == 0.0 {
            assert!(
                close(seg.rb, circle.rb),
                "r_b {x},{y}: {seg:?} vs {circle:?}"
            );
        } else {
            // Where the SPV enters: the circle's r_b is eq. 36's d_ac − √(ρ² − d_oc²).
            assert!(close(seg.rb, circle.rb), "r_b entering {x},{y}");
        }
    }
}

/// Reading S1: a thin wall across the SPV, farther out on the left (3 m) than on the right
/// (1 m): r_a = 0, r_b = the distance to the crossing, r_c = the shorter side (1), and the
/// quadrant is the side it extends farther (left, ahead: quadrant 1).
#[test]
fn s1_a_wall_across_the_spv_repels_from_its_longer_side() {
    let c = k().signals;
    let (robot, goal) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
    let wall = Segment::new(Point::new(2.0, -1.0), Point::new(2.0, 3.0));
    let f = encoding::segment_factors(robot, goal, &wall, &c);
    assert_eq!(f.ra, 0.0);
    assert!(close(f.rb, 2.0), "{f:?}");
    assert!(close(f.rc, 1.0), "{f:?}");
    assert_eq!(f.quadrant, 0);
    assert!(!f.inside);
    // Mirrored: farther out on the right, quadrant 4; grown by a body of 0.2, r_c = 1.2 and
    // r_b = 1.8 (the capsule's side is met 0.2 before the wall).
    let mirrored = Segment::new(Point::new(2.0, 1.0), Point::new(2.0, -3.0)).grown(0.2);
    let f = encoding::segment_factors(robot, goal, &mirrored, &c);
    assert_eq!(f.quadrant, 3);
    assert!(close(f.rc, 1.2) && close(f.rb, 1.8), "{f:?}");
}

/// Reading S1: a wall beside the SPV: r_a = its distance to the SPV (less ρ), r_b the
/// distance to the SPV's nearest point, r_c = 0, quadrant of its nearest point; inside the
/// capsule counts as eq. 40's collision case.
#[test]
fn s1_a_wall_beside_the_spv_and_a_robot_inside_one() {
    let c = k().signals;
    let (robot, goal) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
    let wall = Segment::new(Point::new(0.5, -1.5), Point::new(1.5, -0.5)).grown(0.1);
    let f = encoding::segment_factors(robot, goal, &wall, &c);
    assert!(close(f.ra, 0.4) && close(f.rb, 1.5) && f.rc == 0.0, "{f:?}");
    assert_eq!(f.quadrant, 3);
    let hugging = Segment::new(Point::new(-1.0, 0.05), Point::new(1.0, 0.05)).grown(0.1);
    let f = encoding::segment_factors(robot, goal, &hugging, &c);
    assert!(f.inside && f.rb == 0.0, "{f:?}");
    let signals = encoding::encode(robot, goal, Scene::new(&[], &[hugging]), &c);
    assert_eq!(
        signals.r[f.quadrant], 1.0,
        "inside: eq. 40's collision case"
    );
}
