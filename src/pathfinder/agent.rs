//! The path-finder as one plain struct (§4, Fig. 3): step generator, critic, the chosen
//! version of the AS rule, and the learning state (traces ĥ, bt, et). No I/O, no clock;
//! randomness is passed in.

use crate::pathfinder::constants::{Constants, LearningConstants};
use crate::pathfinder::critic::{Critic, CriticActivity};
use crate::pathfinder::encoding::{Signals, encode};
use crate::pathfinder::network::{Activity, Principle, StepGenerator, Traces, Units};
use crate::pathfinder::output::{StepBound, bound_step, bounded_by_clearance, displacement};
use crate::pathfinder::reinforcement::StepOutcome;
use crate::pathfinder::units::INPUTS;
use crate::pathfinder::version::{Baseline, Version};
use crate::rng::Rng;
use crate::world::geometry::Point;
use crate::world::scene::Scene;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;

/// The learning state that is not weights: reset when the networks are reinitialised.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LearningState {
    /// eq. 20: ĥ, the trace of |h| (ĥ(0) = h_hat_initial, D8).
    pub h_hat: f64,
    /// eq. 18: bt, the long-term trace of z.
    pub bt: f64,
    /// z of the previous step of this path (short-term baseline); 0 at a path's start.
    pub prev_z: f64,
    /// eq. 25: Hebbian traces.
    pub traces: Traces,
    /// The last heuristic reinforcement h(t) (for logs).
    pub last_h: f64,
}

impl LearningState {
    pub fn new(l: &LearningConstants) -> LearningState {
        LearningState {
            h_hat: l.h_hat_initial,
            bt: 0.0,
            prev_z: 0.0,
            traces: Traces::default(),
            last_h: 0.0,
        }
    }
}

/// One decision of the path-finder: what it perceived and the step it chose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decision {
    /// X(t).
    pub signals: Signals,
    /// Y(t) = (Δx, Δy) relative to the SPV.
    pub output: [f64; 2],
    /// The step in the room's frame (eqs. 3–4).
    pub displacement: Point,
    /// robot + displacement.
    pub target: Point,
    /// What the model's own step bound (`signals.step_over_clearance`) did to eqs. 3–4's
    /// step, so that a caller can say why the step is shorter or turned.
    pub bound: StepBound,
    /// ẑ(X(t)), the critic's prediction (the baseline of versions 4 and 5).
    pub z_hat: f64,
    /// The critic's evaluation of X(t), reused by its training step after the move.
    pub critic: CriticActivity,
    /// Everything the learning rule needs about this forward pass.
    pub activity: Activity,
}

/// The path-finder: step generator + critic + version + learning state (serialisable so
/// that a shard can record the path-finders it trained, docs/scale-out.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Agent {
    pub generator: StepGenerator,
    pub critic: Critic,
    pub version: Version,
    pub constants: Constants,
    pub state: LearningState,
}

impl Agent {
    /// A fresh §5.1 path-finder: step-generator weights zero, critic weights random (D10).
    pub fn fresh(version: Version, constants: Constants, rng: &mut Rng) -> Agent {
        let l = &constants.learning;
        Agent {
            generator: StepGenerator::zeros(),
            critic: Critic::random(l.critic_hidden_units, l.critic_init_range, rng),
            version,
            constants,
            state: LearningState::new(l),
        }
    }

    /// Reinitialises both networks and the learning state, as Fig. 5 does after
    /// `limit_of_iterations` alternations.
    pub fn reinitialise(&mut self, rng: &mut Rng) {
        *self = Agent::fresh(self.version, self.constants, rng);
    }

    /// σ(t): k_σ·ĥ(t) for baselines 2–5 (eq. 19), k_σ·(1 − ẑ(t)) for baseline 1 (eq. 19′),
    /// floored at σ_min (D8).
    pub fn sigma(&self, z_hat: f64) -> f64 {
        let l = &self.constants.learning;
        let s = match self.version.baseline {
            Baseline::Null => l.k_sigma * (1.0 - z_hat),
            _ => l.k_sigma * self.state.h_hat,
        };
        if l.sigma_min > 0.0 {
            // s.max(σ_min) by comparison: with σ_min > 0 (not NaN, not a zero), a NaN s gives
            // σ_min either way, and equal operands are identical numbers.
            if s > l.sigma_min { s } else { l.sigma_min }
        } else {
            s.max(l.sigma_min)
        }
    }

    /// This path-finder with no `signals.step_over_clearance` bound (nor its slide): its
    /// learned step generator's own steps (eqs. 3–4 only).
    pub fn without_step_bound(&self) -> Agent {
        let mut a = self.clone();
        a.constants.signals.step_over_clearance = None;
        a.constants.signals.slide_at_edge = false;
        a
    }

    /// §5.2.2: the second step generator, the first's weights plus a hidden layer of
    /// `learning.hidden_units` units under `principle` (D12), its new weights from
    /// U(−hidden_init_range, hidden_init_range), fed by `learning.hidden_inputs`.
    pub fn add_hidden_layer(&mut self, principle: Principle, rng: &mut Rng) {
        let l = &self.constants.learning;
        self.generator = StepGenerator::with_hidden_inputs(
            &self.generator,
            principle,
            l.hidden_units,
            l.hidden_init_range,
            l.hidden_inputs,
            rng,
        );
    }

    /// The last heuristic reinforcement h(t).
    pub fn last_heuristic_reinforcement(&self) -> f64 {
        self.state.last_h
    }

    /// A decision for the robot at `robot` heading for `goal` among `obstacles`.
    #[inline]
    pub fn act<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
        units: Units,
        rng: &mut Rng,
    ) -> Decision {
        let obstacles = obstacles.into();
        let signals = encode(robot, goal, obstacles, &self.constants.signals);
        self.act_on(signals, robot, goal, obstacles, units, rng)
    }

    /// A decision from already computed signals (the noise experiment perturbs them).
    #[inline]
    pub fn act_on<'a>(
        &self,
        signals: Signals,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
        units: Units,
        rng: &mut Rng,
    ) -> Decision {
        let obstacles = obstacles.into();
        let mut d = Agent::blank_decision(units);
        self.act_on_into(&mut d, signals, robot, goal, obstacles, units, rng);
        d
    }

    /// [`Agent::act_on`] into `d`, a decision of this agent's step generator (from
    /// [`Agent::blank_decision`] or an earlier call): the same decision, written over the
    /// previous one where it lies rather than built and moved (a decision is large: its
    /// activity has room for a hidden layer). The path loop reuses one decision for all its
    /// steps.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // act_on's arguments and the decision to write into
    pub(crate) fn act_on_into(
        &self,
        d: &mut Decision,
        signals: Signals,
        robot: Point,
        goal: Point,
        obstacles: Scene<'_>,
        units: Units,
        rng: &mut Rng,
    ) {
        self.begin_decision(d, signals, units);
        self.generator
            .forward_into(&mut d.activity, self.constants.learning.beta, rng);
        self.finish_decision(d, robot, goal, obstacles);
    }

    /// The first part of every decision: the inputs X (eq. 2), the critic's prediction ẑ
    /// (eq. 15) and σ (eq. 19) for the forward pass that follows.
    #[inline(always)]
    fn begin_decision(&self, d: &mut Decision, signals: Signals, units: Units) {
        let x = inputs(&signals);
        d.signals = signals;
        d.critic = self.critic.evaluate(&x);
        d.z_hat = d.critic.z_hat;
        d.activity.restart(units, self.sigma(d.z_hat), x);
    }

    /// A decision of nobody yet, for [`Agent::act_on_into`] to write its first decision
    /// into: every field zero, the activity [`Activity::start`]'s (so that the first pass
    /// finds the hidden entries zero). A decision overwrites every field.
    #[inline(always)]
    pub(crate) fn blank_decision(units: Units) -> Decision {
        Decision {
            signals: Signals {
                ia: 0.0,
                r: [0.0; 4],
            },
            output: [0.0; 2],
            displacement: Point::zeros(),
            target: Point::zeros(),
            bound: StepBound::Kept,
            z_hat: 0.0,
            critic: CriticActivity {
                hidden: [0.0; crate::pathfinder::units::MAX_UNITS],
                z_hat: 0.0,
            },
            activity: Activity::start(units, 0.0, [0.0; INPUTS]),
        }
    }

    /// The step of a decision whose forward pass is done (eqs. 3–4, D5, and the bound of
    /// `signals.step_over_clearance` when set).
    #[inline(always)]
    fn finish_decision(&self, d: &mut Decision, robot: Point, goal: Point, obstacles: Scene<'_>) {
        let output = d.activity.s;
        let k = &self.constants.signals;
        let (disp, bound) = bound_step(displacement(output, robot, goal, k), robot, obstacles, k);
        d.output = output;
        d.displacement = disp;
        d.target = robot + disp;
        d.bound = bound;
    }

    /// The deterministic step generator's decision (no randomness is drawn, so none is
    /// needed: the same decision that [`Agent::act`] with [`Units::Deterministic`] makes).
    pub fn decide<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
    ) -> Decision {
        let obstacles = obstacles.into();
        let signals = encode(robot, goal, obstacles, &self.constants.signals);
        let mut d = Agent::blank_decision(Units::Deterministic);
        self.begin_decision(&mut d, signals, Units::Deterministic);
        self.generator
            .deterministic_into(&mut d.activity, self.constants.learning.beta);
        self.finish_decision(&mut d, robot, goal, obstacles);
        d
    }

    /// Only the step of [`Agent::decide`] (encode + deterministic forward pass, eqs. 3–10):
    /// its `displacement` (the target is `robot` plus it), without the critic's evaluation
    /// that a decision carries for learning (ẑ, σ). For callers that drive without
    /// learning (evaluation, maps).
    pub fn decide_step<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
    ) -> Point {
        let obstacles = obstacles.into();
        let signals = encode(robot, goal, obstacles, &self.constants.signals);
        // σ is not read by deterministic units (a = μ, §4.2).
        let mut act = Activity::start(Units::Deterministic, 0.0, inputs(&signals));
        self.generator
            .deterministic_into(&mut act, self.constants.learning.beta);
        let k = &self.constants.signals;
        bounded_by_clearance(displacement(act.s, robot, goal, k), robot, obstacles, k)
    }

    /// A stochastic decision, exploring around the deterministic one (eq. 9).
    #[inline]
    pub fn explore<'a>(
        &self,
        robot: Point,
        goal: Point,
        obstacles: impl Into<Scene<'a>>,
        rng: &mut Rng,
    ) -> Decision {
        self.act(robot, goal, obstacles, Units::Stochastic, rng)
    }

    /// Learns from the reinforcement `outcome.z` that followed `decision`, which must come
    /// from this agent's last `act` (no learning in between: e(t−1) and ẑ belong to it).
    ///
    /// h(t) = z(t) − b(t−1) (eqs. 14, 17, D9); the step generator's changes Δw = α·h·e(t−1)
    /// (eq. 11) are applied at once (`delayed` = None) or added to `delayed` for the end of
    /// the path (§4.2); ĥ follows eq. 20, bt eq. 18; the critic takes one step of eq. 15 on
    /// (X(t−1), z(t)) whatever the phase (D10). Returns h(t).
    #[inline]
    pub fn learn(
        &mut self,
        decision: &Decision,
        outcome: &StepOutcome,
        delayed: Option<&mut StepGenerator>,
    ) -> f64 {
        let z = outcome.z;
        let l = &self.constants.learning;
        let b = match self.version.baseline {
            Baseline::Null => 0.0,
            Baseline::ShortTerm => self.state.prev_z,
            Baseline::LongTerm => self.state.bt,
            Baseline::Predicted => decision.z_hat,
            Baseline::HeuristicPredicted => {
                if z == -1.0 {
                    0.0
                } else {
                    decision.z_hat
                }
            }
        };
        let h = z - b;
        let rule = self.version.eligibility;
        // Immediate learning adds this step's changes at once (summed in this thread's reused
        // accumulator, which is zeroed first); delayed learning adds them to the path's sum.
        let changes = |g: &StepGenerator, traces: &mut Traces, acc: &mut StepGenerator| {
            g.accumulate_changes(
                &decision.activity,
                h,
                rule,
                l.alpha,
                l.alpha_hidden,
                l.beta,
                traces,
                l.gamma,
                acc,
            )
        };
        match delayed {
            Some(acc) => changes(&self.generator, &mut self.state.traces, acc),
            // The two-layer generator: the same additions as through a zeroed accumulator
            // (learn_direct_now), without one.
            None if self.generator.hidden.is_none() => self.generator.learn_direct_now(
                &decision.activity,
                h,
                rule,
                l.alpha,
                l.beta,
                &mut self.state.traces,
                l.gamma,
            ),
            // With a hidden layer, the same additions in place too (learn_hidden_now), except
            // for the trace rule, which goes through the accumulator.
            None if self.generator.learn_hidden_now(
                &decision.activity,
                h,
                rule,
                l.alpha,
                l.alpha_hidden,
                l.beta,
            ) => {}
            None => SCRATCH.with(|c| {
                let mut slot = c.borrow_mut();
                if !slot.as_ref().is_some_and(|s| s.same_shape(&self.generator)) {
                    *slot = None;
                }
                let acc = slot.get_or_insert_with(|| self.generator.zeroed_like());
                acc.set_zero();
                changes(&self.generator, &mut self.state.traces, acc);
                self.generator.add(acc);
            }),
        }
        self.state.h_hat = l.xi * h.abs() + (1.0 - l.xi) * self.state.h_hat;
        self.state.bt = l.lambda * z + (1.0 - l.lambda) * self.state.bt;
        self.state.prev_z = z;
        self.state.last_h = h;
        self.critic.train_from(
            &decision.activity.x,
            &decision.critic,
            z,
            l.critic_epsilon,
            l.critic_eta,
        );
        h
    }

    /// Marks the start of a new path (the short-term baseline has no previous step).
    pub fn begin_path(&mut self) {
        self.state.prev_z = 0.0;
    }
}

thread_local! {
    /// Immediate learning's accumulator of changes, reused from step to step so that the
    /// hidden layer's learning step allocates nothing.
    static SCRATCH: RefCell<Option<StepGenerator>> = const { RefCell::new(None) };
}

/// The networks' inputs: X(t) and the constant 1 of the thresholds.
pub fn inputs(s: &Signals) -> [f64; INPUTS] {
    [s.ia, s.r[0], s.r[1], s.r[2], s.r[3], 1.0]
}
