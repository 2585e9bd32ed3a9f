//! The path-finder's constants (Tables 1 and 2 of the paper, plus the values the paper
//! leaves open), read from YAML and validated once.
//!
//! The defaults live in `config/constants.yaml`, embedded at build time; no constant of the
//! paper is a literal in code. Parsing is strict: an unknown key, a missing key or an
//! out-of-range value is an error that names the key and the file.

use crate::pathfinder::units::{INPUTS, MAX_UNITS};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The shipped constants file, as read by [`Constants::paper`].
pub const PAPER_CONSTANTS_YAML: &str = include_str!("../../config/constants.yaml");

/// Table 1: the factors and thresholds used to compute the input and reinforcement signals.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalConstants {
    /// eq. 1: the goal counts as reached below this distance (paper: 0.05).
    pub goal_epsilon: f64,
    /// eq. 2: ia = exp(-k_att·d) (paper: 0.1).
    pub k_att: f64,
    /// eq. 38: `limit(x) = k_pa·x` beyond the perception range (paper: 100).
    pub k_pa: f64,
    /// eqs. 4 and 38 (paper: 2.0, a fifth of the room).
    pub perception_range: f64,
    /// eq. 39 (paper: 0.2).
    pub k_ra: f64,
    /// eq. 39 (paper: 0.1).
    pub k_rb: f64,
    /// eq. 39 (paper: 5.0).
    pub k_rc: f64,
    /// eq. 40 (paper: 1.0).
    pub k_rep: f64,
    /// eq. 3: the minimum step (paper: 0.01).
    pub step_epsilon: f64,
    /// eq. 6 (paper: 0.75).
    pub k_ar: f64,
    /// eq. 6 (paper: 0.1).
    pub rep_epsilon: f64,
    /// What the five inputs hold (default `paper`; `free_ahead` is beyond the paper, see
    /// [`Encoding`]). Not written when `paper`.
    #[serde(default, skip_serializing_if = "Encoding::is_paper")]
    pub encoding: Encoding,
    /// Beyond the paper (issue 9): a step is at most this share of the robot's clearance, the
    /// distance from it to the nearest obstacle's edge (eq. 4 bounds the step by what the
    /// robot perceives and by the goal; this bounds it by the nearest thing it perceives, so
    /// that a straight step cannot enter an obstacle). In (0, 1); absent (the default, and the
    /// paper) = no bound. Not written when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_over_clearance: Option<f64>,
    /// Beyond the paper (issue 9), with `step_over_clearance` only: where that bound leaves
    /// no step (the robot at an obstacle's edge), the step is slid along the edge instead of
    /// held ([`crate::pathfinder::output::bounded_by_clearance`]), so that the robot does not stop for
    /// good in front of an obstacle it pushes into. Default false (hold); not written when
    /// false.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub slide_at_edge: bool,
    /// Beyond the paper: how straight obstacles (walls) enter the encoding (default
    /// `capsule`, reading S1; `circles` for a chain of circles covering each). Not written
    /// when `capsule`.
    #[serde(default, skip_serializing_if = "SegmentReading::is_capsule")]
    pub segment_reading: SegmentReading,
}

/// Table 2: the factors used in the learning rules, and the open values of D8, D10, D12.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LearningConstants {
    /// eq. 10: gain of the output function, in (0, 1] (paper: 0.4).
    pub beta: f64,
    /// eq. 11: step-generator learning rate (paper: 0.125).
    pub alpha: f64,
    /// eq. 15: critic learning rate ε (paper: 0.5).
    pub critic_epsilon: f64,
    /// eq. 15: critic momentum η (paper: 0.5).
    pub critic_eta: f64,
    /// eq. 18: long-term baseline trace λ (paper: 0.2).
    pub lambda: f64,
    /// eq. 25: eligibility trace γ (paper: 0.2).
    pub gamma: f64,
    /// eqs. 19, 19′ (paper: 2.0 in §5.1, 1.0 in §5.2).
    pub k_sigma: f64,
    /// eq. 20: trace of |h| (paper: 0.75).
    pub xi: f64,
    /// eq. 26: MF hidden-layer learning rate α_h (paper: 0.125).
    pub alpha_hidden: f64,
    /// D8: σ never falls below this (default 1e-3).
    pub sigma_min: f64,
    /// D8: ĥ(0) (default 0.5).
    pub h_hat_initial: f64,
    /// D10: hidden units of the critic (paper: 4).
    pub critic_hidden_units: usize,
    /// D10: critic weights start in U(−r, r) (default 0.5).
    pub critic_init_range: f64,
    /// D12: hidden units of the second step generator (paper: 4).
    pub hidden_units: usize,
    /// D12: input→hidden weights start in U(−r, r); hidden→output weights start at 0 so
    /// that the new step generator first behaves exactly like the first one (default 0.5).
    pub hidden_init_range: f64,
    /// D12 reading: the inputs that feed the hidden units of the second step generator,
    /// `all` (X and the threshold's 1) or `repulsion` (r¹…r⁴ only, and MF units centred, so
    /// that a hidden unit is silent where no obstacle is perceived and the first
    /// path-finder's rules are kept there).
    pub hidden_inputs: HiddenInputs,
}

/// eqs. 12–13 with D7: acceptability and quasi-optimality of a path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathCriteria {
    /// acceptable: length < k_acc_length·d (paper: 1.5).
    pub k_acc_length: f64,
    /// acceptable: minimum clearance > k_acc_clear (paper: 0.15).
    pub k_acc_clear: f64,
    /// qo: length < k_qo_length·d (paper: 1.15).
    pub k_qo_length: f64,
    /// qo: minimum clearance > k_qo_clear (paper: 0.2).
    pub k_qo_clear: f64,
}

/// Fig. 5 with D11: the budget of the stable-qo strategy.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrategyConstants {
    /// The AS-rule version B,E used when none is given on the command line (paper's best: 4,5).
    pub version: crate::pathfinder::version::Version,
    /// A path ends after this many steps (paper: 500).
    pub max_path_steps: usize,
    /// The deterministic phase ends after this many paths without a qo-path (paper: 500).
    pub max_deterministic_paths: usize,
    /// A stochastic phase with this many paths and no acceptable one is a failed
    /// alternation (D11, default 100).
    pub max_stochastic_paths: usize,
    /// Phase alternations before both networks are reinitialised (D11, default 4).
    pub limit_of_iterations: usize,
    /// Acceptable paths that end the stochastic phase (§5.1: 1).
    pub enough_experience: usize,
    /// The deterministic phase also ends after this many paths in a row that come no
    /// closer to a qo-path than the best of the phase (0: never; §5.1 keeps 0).
    pub deterministic_patience: usize,
    /// Steps after which a run gives up and is reported as a failure.
    pub max_run_steps: u64,
    /// Beyond the paper (issue 24): the escape from sinks and cycles that paths which do
    /// not learn drive with ([`crate::pathfinder::escape`]); absent (the paper's, and
    /// every experiment of the paper): none. Not written when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub escape: Option<EscapeParams>,
}

/// A training that runs with constants of its own ([`Constants::for_phase`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// §5.2's incremental multi-start training.
    Incremental,
    /// The curriculum over many workspaces (`train --curriculum`).
    Curriculum,
}

/// §5.2: what the incremental multi-start training changes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IncrementalConstants {
    /// k_σ in §5.2 (paper: 1.0).
    pub k_sigma: f64,
    /// k_qo_length for starts with no obstacle between them and the goal (paper: 1.05).
    pub k_qo_length_unobstructed: f64,
    /// k_qo_length for the other starts (paper: 1.15).
    pub k_qo_length_obstructed: f64,
    /// Acceptable paths that end a stochastic phase (§5.2.2: 3).
    pub enough_experience: usize,
    /// Fig. 5's `limit_of_iterations` in §5.2 (D11: not given; §5.1 keeps the strategy's).
    pub limit_of_iterations: usize,
    /// `strategy.deterministic_patience` in §5.2: a deterministic phase that stopped
    /// approaching a qo-path ends ("detected as quickly as possible", §4.2).
    pub deterministic_patience: usize,
    /// Rounds of "recover the previous starts" allowed after each new start.
    pub max_recovery_rounds: usize,
    /// "Detected as quickly as possible" (§4.2) in the recovery of previous starts: a
    /// deterministic path that repeats the previous one exactly ends that start's
    /// deterministic phase (nothing more can change), and the rounds stop at the first one
    /// that does not reduce the failing starts. `false`: every round runs its full phases.
    pub recovery_stops_when_stalled: bool,
    /// Recover a lost previous start by Fig. 5 in full (stochastic phase first) instead of
    /// "directly deterministic units".
    pub recovery_learns_stochastically: bool,
    /// What §5.2's reinitialisation imposes (Fig. 5's `limit_of_iterations`).
    pub reinit: ReinitRule,
    /// `max_start_steps` bounds a new start's own learning and, when true, also the
    /// recovery of the previous starts that follows it.
    pub start_budget_includes_recovery: bool,
    /// Keep the best path-finder seen while a new start is learnt and the previous ones
    /// recovered (most training starts mastered), not the last one (§4.2: "a new state at
    /// least as good"); with `revert_on: fewer_starts` only.
    pub keep_best_state: bool,
    /// When the path-finder goes back to its state before a new start.
    pub revert_on: RevertRule,
    /// Passes over a phase's starts: later passes retry the starts still without a qo-path
    /// ("repeated until the path-finder is able to generate qo-paths from all", §5.2).
    pub passes: usize,
    /// The order in which the hidden-layer phase learns the obstructed starts (§5.2 leaves
    /// it open: "the first starting configuration in the training set", then the second).
    pub obstructed_order: StartOrder,
    /// Step budget of the learning from one new start (Fig. 5 from it).
    pub max_start_steps: u64,
    /// Step budget of the whole incremental training.
    pub max_run_steps: u64,
}

/// §5.2's reinitialisation: "a new state (at least as good as the initial one)" (§4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReinitRule {
    /// The path-finder as it was when this start's learning began, learning state included
    /// (ĥ, traces): the same σ, the same critic.
    Restore,
    /// The weights as they were when this start's learning began, with a fresh learning
    /// state (ĥ = ĥ(0), traces zero), so that the stochastic phase searches widely again.
    RestoreWeights,
}

/// The order of the obstructed training starts in §5.2's hidden-layer phase.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StartOrder {
    /// The workspace file's order.
    File,
    /// Nearest to the goal first (a stable sort of the file's order by the distance d):
    /// the shorter problems first, so that each later start begins from rules tuned on
    /// the nearer ones.
    NearestFirst,
}

/// When a new start of §5.2 is undone (the path-finder goes back to its state before it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RevertRule {
    /// It masters fewer training starts (the new one included) than before.
    FewerStarts,
    /// The new start has no qo-path or a start mastered before was lost: what is mastered
    /// only grows ("a new state at least as good", §4.2).
    AnyLoss,
}

/// Every constant of the path-finder, validated.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constants {
    pub signals: SignalConstants,
    pub learning: LearningConstants,
    pub criteria: PathCriteria,
    pub strategy: StrategyConstants,
    pub incremental: IncrementalConstants,
}

/// Why a constants file was refused.
#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("cannot read {origin}: {error}")]
    Io {
        origin: String,
        /// The I/O error, in the message (not a `source()`, so that chains print it once).
        error: std::io::Error,
    },
    #[error("{origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("{origin}: `{key}` = {value}: {reason}")]
    Invalid {
        origin: String,
        key: &'static str,
        value: String,
        reason: &'static str,
    },
}

impl Constants {
    /// The constants of a training phase, derived from these in one place.
    ///
    /// - [`Phase::Incremental`] (§5.2): k_σ, Fig. 5's `limit_of_iterations` and the
    ///   deterministic patience are `incremental`'s.
    /// - [`Phase::Curriculum`] (beyond the paper): k_σ only is `incremental`'s; Fig. 5 keeps
    ///   the strategy's `limit_of_iterations` and `deterministic_patience`, the curriculum
    ///   bounding each run by its own budget. This is how config/models/general.yaml was
    ///   trained (its file records limit 4 and patience 0); §5.2's values there would be a
    ///   new model, to be judged on the validation workspaces first.
    pub fn for_phase(mut self, phase: Phase) -> Constants {
        self.learning.k_sigma = self.incremental.k_sigma;
        if phase == Phase::Incremental {
            self.strategy.limit_of_iterations = self.incremental.limit_of_iterations;
            self.strategy.deterministic_patience = self.incremental.deterministic_patience;
        }
        self
    }

    /// The paper's constants (`config/constants.yaml` as shipped).
    pub fn paper() -> Constants {
        match Constants::from_yaml_str(PAPER_CONSTANTS_YAML, "config/constants.yaml") {
            Ok(c) => c,
            // The embedded file is part of the build and covered by a test.
            Err(e) => panic!("embedded config/constants.yaml is invalid: {e}"),
        }
    }

    /// Parses and validates constants; `origin` names the source in errors.
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<Constants, ConfigError> {
        let c: Constants = serde_yaml::from_str(text).map_err(|e| ConfigError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        c.validate(origin)?;
        Ok(c)
    }

    /// Reads and validates a constants file.
    pub fn load(path: &Path) -> Result<Constants, ConfigError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| ConfigError::Io {
            origin: origin.clone(),
            error,
        })?;
        Constants::from_yaml_str(&text, &origin)
    }

    /// Checks every value against its meaning; the error names the first bad key.
    pub fn validate(&self, origin: &str) -> Result<(), ConfigError> {
        self.check_positive()
            .and_then(|_| self.check_step_bound())
            .and_then(|_| self.check_non_negative())
            .and_then(|_| self.check_unit_interval())
            .and_then(|_| self.check_counts())
            .and_then(|_| self.check_relations())
            .map_err(|(key, value, reason)| ConfigError::Invalid {
                origin: origin.to_string(),
                key,
                value,
                reason,
            })
    }

    fn check_positive(&self) -> Result<(), Refusal> {
        let (s, l, c, inc) = (
            &self.signals,
            &self.learning,
            &self.criteria,
            &self.incremental,
        );
        let positive: [(&'static str, f64); 22] = [
            ("signals.goal_epsilon", s.goal_epsilon),
            ("signals.k_att", s.k_att),
            ("signals.k_pa", s.k_pa),
            ("signals.perception_range", s.perception_range),
            ("signals.k_ra", s.k_ra),
            ("signals.k_rb", s.k_rb),
            ("signals.k_rc", s.k_rc),
            ("signals.k_rep", s.k_rep),
            ("signals.step_epsilon", s.step_epsilon),
            ("learning.beta", l.beta),
            ("learning.alpha", l.alpha),
            ("learning.critic_epsilon", l.critic_epsilon),
            ("learning.k_sigma", l.k_sigma),
            ("learning.alpha_hidden", l.alpha_hidden),
            ("learning.sigma_min", l.sigma_min),
            ("learning.critic_init_range", l.critic_init_range),
            ("learning.hidden_init_range", l.hidden_init_range),
            ("criteria.k_acc_length", c.k_acc_length),
            ("criteria.k_qo_length", c.k_qo_length),
            ("incremental.k_sigma", inc.k_sigma),
            (
                "incremental.k_qo_length_unobstructed",
                inc.k_qo_length_unobstructed,
            ),
            (
                "incremental.k_qo_length_obstructed",
                inc.k_qo_length_obstructed,
            ),
        ];
        each(
            positive,
            |v| v.is_finite() && v > 0.0,
            "must be a finite number > 0",
        )
    }

    /// `signals.step_over_clearance`, the slide that needs it, and `strategy.escape`.
    fn check_step_bound(&self) -> Result<(), Refusal> {
        if let Some(e) = self.strategy.escape {
            e.check()
                .map_err(|r| ("strategy.escape", format!("{e:?}"), r))?;
        }
        let s = &self.signals;
        if let Some(v) = s.step_over_clearance
            && !(v > 0.0 && v < 1.0)
        {
            return Err((
                "signals.step_over_clearance",
                v.to_string(),
                "must be a number in (0, 1)",
            ));
        }
        if s.slide_at_edge && s.step_over_clearance.is_none() {
            return Err((
                "signals.slide_at_edge",
                "true".to_string(),
                "needs signals.step_over_clearance (it slides where that bound leaves no step)",
            ));
        }
        Ok(())
    }

    fn check_non_negative(&self) -> Result<(), Refusal> {
        let (s, l, c) = (&self.signals, &self.learning, &self.criteria);
        let non_negative: [(&'static str, f64); 5] = [
            ("signals.k_ar", s.k_ar),
            ("signals.rep_epsilon", s.rep_epsilon),
            ("learning.h_hat_initial", l.h_hat_initial),
            ("criteria.k_acc_clear", c.k_acc_clear),
            ("criteria.k_qo_clear", c.k_qo_clear),
        ];
        each(
            non_negative,
            |v| v.is_finite() && v >= 0.0,
            "must be a finite number >= 0",
        )
    }

    fn check_unit_interval(&self) -> Result<(), Refusal> {
        let (s, l) = (&self.signals, &self.learning);
        let unit: [(&'static str, f64); 6] = [
            ("learning.beta", l.beta),
            ("learning.critic_eta", l.critic_eta),
            ("learning.lambda", l.lambda),
            ("learning.gamma", l.gamma),
            ("learning.xi", l.xi),
            ("signals.rep_epsilon", s.rep_epsilon),
        ];
        each(unit, |v| (0.0..=1.0).contains(&v), "must lie in [0, 1]")
    }

    /// Counts of at least 1, and hidden layers that fit the fixed-size networks.
    fn check_counts(&self) -> Result<(), Refusal> {
        let (l, st, inc) = (&self.learning, &self.strategy, &self.incremental);
        let counts: [(&'static str, usize); 10] = [
            ("learning.critic_hidden_units", l.critic_hidden_units),
            ("learning.hidden_units", l.hidden_units),
            ("strategy.max_path_steps", st.max_path_steps),
            (
                "strategy.max_deterministic_paths",
                st.max_deterministic_paths,
            ),
            ("strategy.max_stochastic_paths", st.max_stochastic_paths),
            ("strategy.limit_of_iterations", st.limit_of_iterations),
            ("strategy.enough_experience", st.enough_experience),
            ("incremental.enough_experience", inc.enough_experience),
            ("incremental.passes", inc.passes),
            ("incremental.limit_of_iterations", inc.limit_of_iterations),
        ];
        each(counts, |v| v != 0, "must be at least 1")?;
        let units = [
            ("learning.critic_hidden_units", l.critic_hidden_units),
            ("learning.hidden_units", l.hidden_units),
        ];
        each(units, |v| v <= MAX_UNITS, "must be at most 8 (MAX_UNITS)")
    }

    /// The qo criteria stricter than the acceptable ones (eqs. 12–13), and run budgets.
    fn check_relations(&self) -> Result<(), Refusal> {
        let c = &self.criteria;
        if c.k_qo_length > c.k_acc_length {
            return Err((
                "criteria.k_qo_length",
                c.k_qo_length.to_string(),
                "must not exceed criteria.k_acc_length (qo must be stricter than acceptable)",
            ));
        }
        if c.k_qo_clear < c.k_acc_clear {
            return Err((
                "criteria.k_qo_clear",
                c.k_qo_clear.to_string(),
                "must not be below criteria.k_acc_clear (qo must be stricter than acceptable)",
            ));
        }
        if self.strategy.max_run_steps == 0 || self.incremental.max_run_steps == 0 {
            return Err(("strategy.max_run_steps", "0".into(), "must be at least 1"));
        }
        Ok(())
    }
}

/// A refused key: its name, its value as written, and why.
type Refusal = (&'static str, String, &'static str);

/// The first of `items` that fails `ok`, refused with `reason`.
fn each<T: Copy + ToString, const N: usize>(
    items: [(&'static str, T); N],
    ok: impl Fn(T) -> bool,
    reason: &'static str,
) -> Result<(), Refusal> {
    match items.iter().find(|(_, v)| !ok(*v)) {
        Some((key, v)) => Err((key, v.to_string(), reason)),
        None => Ok(()),
    }
}

/// What the networks' five inputs hold (constants.yaml `signals.encoding`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Encoding {
    /// The paper's X = (ia, r¹, r², r³, r⁴) (eqs. 2, 40).
    #[default]
    Paper,
    /// Beyond the paper (issue 9, part 2): X = (ia, r¹, r_rear, f, r⁴). The rear quadrants 2
    /// and 3 share one repulsion (eq. 40 over the sum of both), and the slot of r³ holds how
    /// free the SPV is ahead ([`free_ahead`]): the distance to what the straight line to the
    /// goal runs into, which the paper's signals blur with how deep the line cuts it (eq. 39).
    FreeAhead,
}

impl Encoding {
    /// For serde's `skip_serializing_if`: the paper's encoding is not written, so model
    /// files of the paper's encoding keep their bytes.
    pub fn is_paper(&self) -> bool {
        *self == Encoding::Paper
    }
}

/// The escape's settings (workspace units, steps).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EscapeParams {
    /// Steps without progress before following a boundary (default 8).
    pub patience: usize,
    /// What counts as progress: this much closer to the goal than the best so far
    /// (default 0.05).
    pub min_progress: f64,
    /// Distance kept from the followed obstacle's edge (default 0.25).
    pub standoff: f64,
    /// Length of a following step (default 0.2).
    pub step: f64,
    /// Steps of one follow before turning to the other side (default 120).
    pub max_follow: usize,
}

impl EscapeParams {
    /// The model's escape for a robot that decides `rate_hz` times a second and may make no
    /// progress for `patience_s` seconds (the node's `escape_patience_s`, default 3):
    /// `patience` in ticks, `max_follow` scaled alike. None when `patience_s` is not > 0
    /// (the escape off).
    pub fn in_ticks(model: EscapeParams, patience_s: f64, rate_hz: f64) -> Option<EscapeParams> {
        if patience_s.is_nan() || patience_s <= 0.0 {
            return None;
        }
        let ticks = (patience_s * rate_hz).ceil();
        let scale = ticks / model.patience as f64;
        Some(EscapeParams {
            patience: ticks as usize,
            max_follow: (model.max_follow as f64 * scale).ceil() as usize,
            ..model
        })
    }
}

impl Default for EscapeParams {
    fn default() -> Self {
        EscapeParams {
            patience: 8,
            min_progress: 0.05,
            standoff: 0.25,
            step: 0.2,
            max_follow: 120,
        }
    }
}

impl EscapeParams {
    /// Why these settings cannot drive, if they cannot.
    pub fn check(&self) -> Result<(), &'static str> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        if self.patience == 0 || self.max_follow == 0 {
            return Err("patience and max_follow must be at least 1");
        }
        if !(pos(self.min_progress) && pos(self.standoff) && pos(self.step)) {
            return Err("min_progress, standoff and step must be finite numbers > 0");
        }
        Ok(())
    }
}

/// How a straight obstacle (a segment's capsule) enters the encoding (`signals.segment_reading`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SegmentReading {
    /// Reading S1: one obstacle, read like the circle it looks like from the SPV
    /// ([`crate::pathfinder::encoding::segment_factors`]).
    #[default]
    Capsule,
    /// The alternative S1 is measured against: a chain of circles covering the capsule,
    /// each an obstacle of eqs. 28–40 ([`crate::world::segment::Segment::covering_circles`],
    /// circles of radius ρ + [`CHAIN_INFLATION`]).
    Circles,
}

/// How much larger than a segment's ρ the circles of [`SegmentReading::Circles`] are (their
/// spacing then lets them cover the capsule): 0.1.
pub const CHAIN_INFLATION: f64 = 0.1;

impl SegmentReading {
    /// For serde's `skip_serializing_if`.
    pub fn is_capsule(&self) -> bool {
        *self == SegmentReading::Capsule
    }
}

/// Which inputs feed the hidden units (a reading of §5.2.2, constants.yaml
/// `learning.hidden_inputs`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HiddenInputs {
    /// Every input and the threshold's constant 1.
    #[default]
    All,
    /// The four repulsion signals r¹…r⁴ only (no ia, no threshold), and MF units centred
    /// (s = 2·logistic(μ) − 1, so eq. 27's s(1 − s) becomes (1 − s²)/2): with no obstacle
    /// perceived every hidden unit is silent (s = 0), so the first path-finder's behaviour
    /// is kept exactly where it needs no non-linearity (§5.2.1–5.2.2).
    Repulsion,
}

impl HiddenInputs {
    /// 1 for an input that feeds the hidden units, 0 for one that does not (bias last).
    pub fn mask(self) -> [f64; INPUTS] {
        match self {
            HiddenInputs::All => [1.0; INPUTS],
            HiddenInputs::Repulsion => [0.0, 1.0, 1.0, 1.0, 1.0, 0.0],
        }
    }
}
