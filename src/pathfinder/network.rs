//! The step generator (§4.1, §5.2.2): stochastic and deterministic real-valued units
//! (eqs. 7–10), the AS rule's weight changes (eq. 11) with the five eligibility factors
//! (eq. 24), and the hidden layer under the EH and MF principles (eqs. 26–27, SPEC.md D12).
//!
//! Inputs are X = (ia, r¹, r², r³, r⁴) plus a constant 1 whose weights are the thresholds θ
//! (D8). Outputs are y₁ = Δx, y₂ = Δy (D5).

use crate::pathfinder::constants::HiddenInputs;
use crate::pathfinder::units::{INPUTS, MAX_UNITS, logistic};
use crate::pathfinder::version::Eligibility;
use crate::rng::Rng;
use rand::RngExt;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// Output units: Δx and Δy.
pub const OUTPUTS: usize = 2;

/// How the hidden layer of the second step generator learns (§5.2.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Principle {
    /// Extension and homogeneity: hidden units are stochastic/deterministic units of the
    /// outputs' kind, trained by the same AS rule.
    #[serde(rename = "EH")]
    ExtensionHomogeneity,
    /// Modular and functionality: deterministic logistic hidden units trained by Anderson's
    /// approximate gradient (eqs. 26–27).
    #[serde(rename = "MF")]
    ModularFunctionality,
}

/// Stochastic units explore (eq. 9); deterministic ones take a = μ (§4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Units {
    Stochastic,
    Deterministic,
}

/// The hidden layer: input → hidden and hidden → output weights.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HiddenLayer {
    pub principle: Principle,
    /// The inputs that feed the hidden units; the others' weights are 0 and never learn.
    #[serde(default)]
    pub inputs: HiddenInputs,
    /// Input (and threshold) → hidden weights, one row per hidden unit.
    pub input: Vec<[f64; INPUTS]>,
    /// Hidden → output weights, one row per output unit.
    pub output: [Vec<f64>; OUTPUTS],
}

/// The step generator's weights. With a hidden layer, `direct` (input → output, thresholds
/// included) comes from the first path-finder and stays frozen (D12).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepGenerator {
    /// Input (and threshold) → output weights, one row per output unit.
    pub direct: [[f64; INPUTS]; OUTPUTS],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hidden: Option<HiddenLayer>,
}

/// What one forward pass did: everything the eligibility factors need (e(t−1) of eq. 11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Activity {
    pub units: Units,
    /// σ(t) used by the stochastic units.
    pub sigma: f64,
    /// Inputs s_k (bias last).
    pub x: [f64; INPUTS],
    pub hidden_count: usize,
    pub hidden_mu: [f64; MAX_UNITS],
    pub hidden_a: [f64; MAX_UNITS],
    pub hidden_s: [f64; MAX_UNITS],
    /// eq. 7: μ_i.
    pub mu: [f64; OUTPUTS],
    /// eq. 9: a_i.
    pub a: [f64; OUTPUTS],
    /// eq. 10: s_i = y_i.
    pub s: [f64; OUTPUTS],
}

impl Activity {
    /// The activity of a pass not yet made: inputs `x`, `units` and σ set, the rest zero.
    #[inline(always)]
    pub fn start(units: Units, sigma: f64, x: [f64; INPUTS]) -> Activity {
        Activity {
            units,
            sigma,
            x,
            hidden_count: 0,
            hidden_mu: [0.0; MAX_UNITS],
            hidden_a: [0.0; MAX_UNITS],
            hidden_s: [0.0; MAX_UNITS],
            mu: [0.0; OUTPUTS],
            a: [0.0; OUTPUTS],
            s: [0.0; OUTPUTS],
        }
    }
}

impl Activity {
    /// Makes this activity what [`Activity::start`] returns, for a new pass of the same step
    /// generator that made it: the hidden entries at and beyond `hidden_count` are already
    /// zero (a pass writes `hidden_count` of them and nothing else), so only the ones
    /// before are cleared; μ, a and s are all written by the pass.
    #[inline(always)]
    pub(crate) fn restart(&mut self, units: Units, sigma: f64, x: [f64; INPUTS]) {
        let n = self.hidden_count.min(MAX_UNITS);
        self.hidden_mu[..n].fill(0.0);
        self.hidden_a[..n].fill(0.0);
        self.hidden_s[..n].fill(0.0);
        self.hidden_count = 0;
        self.units = units;
        self.sigma = sigma;
        self.x = x;
    }
}

/// eq. 10: f(a) = 2/(1 + e^{−βa}) − 1.
#[inline]
pub fn output_function(a: f64, beta: f64) -> f64 {
    2.0 / (1.0 + f64::exp(-beta * a)) - 1.0
}

/// The per-unit part of the eligibility e_ij = s_j·factor (eq. 24, rules 1, 3, 4, 5); rule 2
/// is a per-weight trace and is handled by [`Traces`].
#[inline]
pub fn eligibility_factor(
    rule: Eligibility,
    s: f64,
    mu: f64,
    a: f64,
    sigma: f64,
    beta: f64,
) -> f64 {
    match rule {
        Eligibility::Hebbian | Eligibility::HebbianTrace => s,
        Eligibility::Discrepancy => s - output_function(mu, beta),
        Eligibility::Gullapalli => (a - mu) / sigma,
        Eligibility::Williams => (a - mu) / (sigma * sigma),
    }
}

/// eq. 25: the per-weight traces et_ij of the Hebbian rule (eligibility 2).
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Traces {
    pub direct: [[f64; INPUTS]; OUTPUTS],
    pub hidden_input: Vec<[f64; INPUTS]>,
    pub hidden_output: [Vec<f64>; OUTPUTS],
}

impl StepGenerator {
    /// The two-layer step generator of §5.1, all weights zero.
    pub fn zeros() -> StepGenerator {
        StepGenerator {
            direct: [[0.0; INPUTS]; OUTPUTS],
            hidden: None,
        }
    }

    /// The second step generator (§5.2.2): `first`'s direct weights, frozen, plus `n` hidden
    /// units with input weights from U(−range, range) and hidden → output weights at 0, so
    /// that it starts out behaving exactly like `first`.
    pub fn with_hidden(
        first: &StepGenerator,
        principle: Principle,
        n: usize,
        range: f64,
        rng: &mut Rng,
    ) -> StepGenerator {
        StepGenerator::with_hidden_inputs(first, principle, n, range, HiddenInputs::All, rng)
    }

    /// [`StepGenerator::with_hidden`] with the hidden units fed by `inputs` only: the weights
    /// of the other inputs start at 0 (and never learn), the rest from U(−range, range).
    pub fn with_hidden_inputs(
        first: &StepGenerator,
        principle: Principle,
        n: usize,
        range: f64,
        inputs: HiddenInputs,
        rng: &mut Rng,
    ) -> StepGenerator {
        let mask = inputs.mask();
        let input = (0..n)
            .map(|_| std::array::from_fn(|k| rng.random_range(-range..range) * mask[k]))
            .collect();
        StepGenerator {
            direct: first.direct,
            hidden: Some(HiddenLayer {
                principle,
                inputs,
                input,
                output: [vec![0.0; n], vec![0.0; n]],
            }),
        }
    }

    /// The same shape with every weight zero (an accumulator of delayed changes).
    pub fn zeroed_like(&self) -> StepGenerator {
        StepGenerator {
            direct: [[0.0; INPUTS]; OUTPUTS],
            hidden: self.hidden.as_ref().map(|h| HiddenLayer {
                principle: h.principle,
                inputs: h.inputs,
                input: vec![[0.0; INPUTS]; h.input.len()],
                output: [vec![0.0; h.input.len()], vec![0.0; h.input.len()]],
            }),
        }
    }

    /// Adds `delta` (same shape) to the weights.
    pub fn add(&mut self, delta: &StepGenerator) {
        // Row by row over fixed-size arrays (no `flatten`): the compiler unrolls these loops
        // and drops the bounds checks; every weight gets the same single addition.
        for (row, drow) in self.direct.iter_mut().zip(&delta.direct) {
            add_row(row, drow);
        }
        if let (Some(h), Some(dh)) = (self.hidden.as_mut(), delta.hidden.as_ref()) {
            for (row, drow) in h.input.iter_mut().zip(&dh.input) {
                add_row(row, drow);
            }
            for (row, drow) in h.output.iter_mut().zip(&dh.output) {
                for (w, d) in row.iter_mut().zip(drow) {
                    *w += d;
                }
            }
        }
    }

    /// Sets every weight to zero, keeping the shape (reuses an accumulator of changes
    /// without allocating).
    pub(crate) fn set_zero(&mut self) {
        self.direct = [[0.0; INPUTS]; OUTPUTS];
        if let Some(h) = self.hidden.as_mut() {
            h.input.iter_mut().for_each(|r| *r = [0.0; INPUTS]);
            h.output.iter_mut().for_each(|r| r.fill(0.0));
        }
    }

    /// True when `other` has this one's shape (hidden units and principle).
    pub(crate) fn same_shape(&self, other: &StepGenerator) -> bool {
        match (&self.hidden, &other.hidden) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                a.principle == b.principle
                    && a.input.len() == b.input.len()
                    && a.output
                        .iter()
                        .zip(&b.output)
                        .all(|(x, y)| x.len() == y.len())
            }
            _ => false,
        }
    }

    /// Number of hidden units (0 for the two-layer generator).
    pub fn hidden_count(&self) -> usize {
        self.hidden.as_ref().map_or(0, |h| h.input.len())
    }

    /// Every weight, for checks (finite) and statistics.
    pub fn weights(&self) -> impl Iterator<Item = f64> + '_ {
        let h = self.hidden.iter().flat_map(|h| {
            h.input
                .iter()
                .flatten()
                .chain(h.output.iter().flatten())
                .copied()
        });
        self.direct.iter().flatten().copied().chain(h)
    }

    /// eqs. 7–10: one forward pass. Stochastic units draw a = N(μ, σ) from `rng`; EH hidden
    /// units are stochastic too, MF hidden units are deterministic logistic units.
    #[inline]
    pub fn forward(
        &self,
        x: [f64; INPUTS],
        units: Units,
        sigma: f64,
        beta: f64,
        rng: &mut Rng,
    ) -> Activity {
        let mut act = Activity::start(units, sigma, x);
        self.forward_into(&mut act, beta, rng);
        act
    }

    /// [`StepGenerator::forward`] into `act`, whose `units`, `sigma` and `x` are set and
    /// whose other fields are zero ([`Activity::start`]): the caller's [`Activity`] is
    /// filled where it lies (a decision's), not built here and copied.
    #[inline]
    pub fn forward_into(&self, act: &mut Activity, beta: f64, rng: &mut Rng) {
        let sigma = act.sigma;
        match act.units {
            Units::Stochastic => self.forward_with(act, beta, |mu| {
                mu + sigma * rng.sample::<f64, _>(StandardNormal)
            }),
            Units::Deterministic => self.deterministic_into(act, beta),
        }
    }

    /// The deterministic forward pass (a = μ, §4.2) into `act` ([`Activity::start`] with
    /// [`Units::Deterministic`]): draws nothing, so it needs no generator.
    #[inline]
    pub fn deterministic_into(&self, act: &mut Activity, beta: f64) {
        self.forward_with(act, beta, |mu| mu);
    }

    /// eqs. 7–10 with `draw` giving a from μ (eq. 9, or a = μ); the order of the draws is
    /// hidden units first, then the outputs, as the stream of D14 has always been read.
    #[inline(always)]
    fn forward_with(&self, act: &mut Activity, beta: f64, mut draw: impl FnMut(f64) -> f64) {
        let x = act.x;
        if let Some(h) = &self.hidden {
            act.hidden_count = h.input.len();
            for (j, w) in h.input.iter().enumerate() {
                let mu = dot(w, &x);
                act.hidden_mu[j] = mu;
                match h.principle {
                    Principle::ExtensionHomogeneity => {
                        let a = draw(mu);
                        act.hidden_a[j] = a;
                        act.hidden_s[j] = output_function(a, beta);
                    }
                    Principle::ModularFunctionality => {
                        act.hidden_a[j] = mu;
                        act.hidden_s[j] = match h.inputs {
                            HiddenInputs::All => logistic(mu),
                            HiddenInputs::Repulsion => 2.0 * logistic(mu) - 1.0,
                        };
                    }
                }
            }
        }
        for i in 0..OUTPUTS {
            let mut mu = dot(&self.direct[i], &x);
            if let Some(h) = &self.hidden {
                mu += h.output[i]
                    .iter()
                    .zip(&act.hidden_s[..act.hidden_count])
                    .map(|(w, s)| w * s)
                    .sum::<f64>();
            }
            let a = draw(mu);
            act.mu[i] = mu;
            act.a[i] = a;
            act.s[i] = output_function(a, beta);
        }
    }

    /// eq. 11 (and eqs. 26–27 for MF): the weight changes Δw = α·h·e(t−1) for the activity
    /// `act` and heuristic reinforcement `h`, added to `delta` (same shape as `self`).
    ///
    /// Deterministic units always use the Hebbian eligibility (§5.1, D11). With a hidden
    /// layer the direct weights are frozen and get no change.
    #[allow(clippy::too_many_arguments)]
    pub fn accumulate_changes(
        &self,
        act: &Activity,
        h: f64,
        rule: Eligibility,
        alpha: f64,
        alpha_hidden: f64,
        beta: f64,
        traces: &mut Traces,
        gamma: f64,
        delta: &mut StepGenerator,
    ) {
        let (rule, trace, out_factor) = output_factors(act, rule, beta);
        let n = act.hidden_count;
        if trace {
            update_trace(&mut traces.direct, &act.x, &act.s, gamma);
        }
        match (&self.hidden, delta.hidden.as_mut()) {
            (None, _) => {
                for i in 0..OUTPUTS {
                    for k in 0..INPUTS {
                        delta.direct[i][k] +=
                            alpha * h * direct_e(trace, traces, act, &out_factor, i, k);
                    }
                }
            }
            (Some(layer), Some(dl)) => {
                let hs = &act.hidden_s[..n];
                let mask = layer.inputs.mask();
                if trace {
                    if traces.hidden_output[0].len() != n {
                        traces.hidden_output = [vec![0.0; n], vec![0.0; n]];
                        traces.hidden_input = vec![[0.0; INPUTS]; n];
                    }
                    for i in 0..OUTPUTS {
                        for j in 0..n {
                            traces.hidden_output[i][j] = gamma * hs[j] * act.s[i]
                                + (1.0 - gamma) * traces.hidden_output[i][j];
                        }
                    }
                }
                // Hidden → output weights: the AS rule with s_j the hidden outputs.
                // e_ij / s_j is what eq. 27 needs; it is `out_factor` except for the trace.
                let e_over_s = |i: usize, j: usize| -> f64 {
                    if trace {
                        traces.hidden_output[i][j] / hs[j]
                    } else {
                        out_factor[i]
                    }
                };
                match layer.principle {
                    Principle::ModularFunctionality => {
                        // eq. 27 with w_ij(t−1), then eq. 26.
                        for j in 0..n {
                            let back: f64 = (0..OUTPUTS)
                                .map(|i| h * e_over_s(i, j) * layer.output[i][j])
                                .sum();
                            let slope = match layer.inputs {
                                HiddenInputs::All => hs[j] * (1.0 - hs[j]),
                                HiddenInputs::Repulsion => 0.5 * (1.0 - hs[j] * hs[j]),
                            };
                            let delta_j = back * slope;
                            for k in 0..INPUTS {
                                dl.input[j][k] += alpha_hidden * delta_j * act.x[k] * mask[k];
                            }
                        }
                    }
                    Principle::ExtensionHomogeneity => {
                        let mu = &act.hidden_mu[..n];
                        let a = &act.hidden_a[..n];
                        if trace {
                            for j in 0..n {
                                for k in 0..INPUTS {
                                    traces.hidden_input[j][k] = gamma * act.x[k] * hs[j]
                                        + (1.0 - gamma) * traces.hidden_input[j][k];
                                }
                            }
                        }
                        for j in 0..n {
                            let f = eligibility_factor(rule, hs[j], mu[j], a[j], act.sigma, beta);
                            for k in 0..INPUTS {
                                let e = if trace {
                                    traces.hidden_input[j][k]
                                } else {
                                    act.x[k] * f
                                };
                                dl.input[j][k] += alpha * h * e * mask[k];
                            }
                        }
                    }
                }
                for i in 0..OUTPUTS {
                    for j in 0..n {
                        let e = if trace {
                            traces.hidden_output[i][j]
                        } else {
                            hs[j] * out_factor[i]
                        };
                        dl.output[i][j] += alpha * h * e;
                    }
                }
            }
            (Some(_), None) => {}
        }
    }

    /// Immediate learning of the two-layer generator (eq. 11 applied at once): each weight
    /// gets w + (0 + α·h·e), exactly what [`StepGenerator::accumulate_changes`] into a zeroed
    /// accumulator followed by [`StepGenerator::add`] gives (the `0 +` keeps a −0 change
    /// a +0 one, as the accumulator did), without the accumulator.
    ///
    /// Only for a generator without a hidden layer (the direct weights learn).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn learn_direct_now(
        &mut self,
        act: &Activity,
        h: f64,
        rule: Eligibility,
        alpha: f64,
        beta: f64,
        traces: &mut Traces,
        gamma: f64,
    ) {
        debug_assert!(self.hidden.is_none());
        let (_, trace, out_factor) = output_factors(act, rule, beta);
        if trace {
            update_trace(&mut traces.direct, &act.x, &act.s, gamma);
        }
        for i in 0..OUTPUTS {
            for k in 0..INPUTS {
                let change = 0.0 + alpha * h * direct_e(trace, traces, act, &out_factor, i, k);
                self.direct[i][k] += change;
            }
        }
    }
}

impl StepGenerator {
    /// Immediate learning of a generator with a hidden layer (eqs. 11, 26–27 applied at
    /// once), for every rule but the Hebbian trace (eligibility 2, which keeps
    /// [`StepGenerator::accumulate_changes`]): exactly what `accumulate_changes` into a
    /// zeroed accumulator followed by [`StepGenerator::add`] gives, without the accumulator.
    ///
    /// Why the same bits: every accumulator entry receives exactly one addition `0 + c`
    /// (its change c, computed by the same expression in the same order as there), and
    /// `add` then gives w + (0 + c); here each weight gets w + (0 + c) directly (the `0 +`
    /// kept: it turns a −0 change into +0, as the accumulator did). The changes read
    /// only the activity and, for MF (eq. 27), the hidden → output weights w_ij(t−1): the
    /// input → hidden rows are updated first, so those reads still see the weights before
    /// the step. The frozen direct weights got w + 0 from the accumulator's zero rows; they
    /// still do (it only turns a −0 weight into +0). Returns false (and changes nothing)
    /// for the trace rule or a generator without a hidden layer.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn learn_hidden_now(
        &mut self,
        act: &Activity,
        h: f64,
        rule: Eligibility,
        alpha: f64,
        alpha_hidden: f64,
        beta: f64,
    ) -> bool {
        let rule = match act.units {
            Units::Deterministic => Eligibility::Hebbian,
            Units::Stochastic => rule,
        };
        let Some(layer) = self.hidden.as_mut() else {
            return false;
        };
        let n = layer.input.len();
        // The trace rule, or a layer whose shape is not the one a pass of it records (one
        // entry per unit, both output rows as long), keeps the accumulator.
        if rule == Eligibility::HebbianTrace
            || n != act.hidden_count
            || n > MAX_UNITS
            || layer.output.iter().any(|o| o.len() != n)
        {
            return false;
        }
        // Written out (std::array::from_fn's closure was not inlined here).
        let factor =
            |i: usize| eligibility_factor(rule, act.s[i], act.mu[i], act.a[i], act.sigma, beta);
        let out_factor: [f64; OUTPUTS] = [factor(0), factor(1)];
        for row in self.direct.iter_mut() {
            for w in row.iter_mut() {
                *w += 0.0;
            }
        }
        // Fixed-size work for each size (every loop bound known at compile time): the same
        // operations per weight in the same order, without per-unit length tests. The checks
        // above make every conversion in hidden_rows succeed.
        let (f, a, ah) = (&out_factor, alpha, alpha_hidden);
        match n {
            0 => hidden_rows::<0>(layer, act, f, h, rule, a, ah, beta),
            1 => hidden_rows::<1>(layer, act, f, h, rule, a, ah, beta),
            2 => hidden_rows::<2>(layer, act, f, h, rule, a, ah, beta),
            3 => hidden_rows::<3>(layer, act, f, h, rule, a, ah, beta),
            4 => hidden_rows::<4>(layer, act, f, h, rule, a, ah, beta),
            5 => hidden_rows::<5>(layer, act, f, h, rule, a, ah, beta),
            6 => hidden_rows::<6>(layer, act, f, h, rule, a, ah, beta),
            7 => hidden_rows::<7>(layer, act, f, h, rule, a, ah, beta),
            8 => hidden_rows::<8>(layer, act, f, h, rule, a, ah, beta),
            _ => unreachable!("n ≤ MAX_UNITS = 8 was checked above"),
        }
    }
}

/// [`StepGenerator::learn_hidden_now`] for a layer of exactly `N` hidden units (checked by
/// the caller), with fixed-size rows.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn hidden_rows<const N: usize>(
    layer: &mut HiddenLayer,
    act: &Activity,
    out_factor: &[f64; OUTPUTS],
    h: f64,
    rule: Eligibility,
    alpha: f64,
    alpha_hidden: f64,
    beta: f64,
) -> bool {
    let mask = layer.inputs.mask();
    let x = &act.x;
    let (Ok(rows), [o0, o1]) = (
        <&mut [[f64; INPUTS]; N]>::try_from(layer.input.as_mut_slice()),
        &mut layer.output,
    ) else {
        return false;
    };
    let (Ok(o0), Ok(o1)) = (
        <&mut [f64; N]>::try_from(o0.as_mut_slice()),
        <&mut [f64; N]>::try_from(o1.as_mut_slice()),
    ) else {
        return false;
    };
    let Ok(hs) = <&[f64; N]>::try_from(&act.hidden_s[..N]) else {
        return false;
    };
    match layer.principle {
        Principle::ModularFunctionality => {
            for j in 0..N {
                let delta_j = mf_delta(layer.inputs, hs[j], h, out_factor, &[o0[j], o1[j]]);
                mf_row(&mut rows[j], x, &mask, alpha_hidden, delta_j);
            }
        }
        Principle::ExtensionHomogeneity => {
            for j in 0..N {
                let f = eligibility_factor(
                    rule,
                    hs[j],
                    act.hidden_mu[j],
                    act.hidden_a[j],
                    act.sigma,
                    beta,
                );
                eh_row(&mut rows[j], x, &mask, alpha, h, f);
            }
        }
    }
    for j in 0..N {
        o0[j] += 0.0 + alpha * h * (hs[j] * out_factor[0]);
    }
    for j in 0..N {
        o1[j] += 0.0 + alpha * h * (hs[j] * out_factor[1]);
    }
    true
}

/// The rule a pass learns by (deterministic units learn by the Hebbian rule: a = μ leaves
/// nothing to discover, §4.2), whether it is the Hebbian trace, and the output units'
/// eligibility factors (eq. 24).
#[inline(always)]
fn output_factors(
    act: &Activity,
    rule: Eligibility,
    beta: f64,
) -> (Eligibility, bool, [f64; OUTPUTS]) {
    let rule = match act.units {
        Units::Deterministic => Eligibility::Hebbian,
        Units::Stochastic => rule,
    };
    let factor = std::array::from_fn(|i| {
        eligibility_factor(rule, act.s[i], act.mu[i], act.a[i], act.sigma, beta)
    });
    (rule, rule == Eligibility::HebbianTrace, factor)
}

/// eq. 27 for hidden unit j (not the trace rule): δ_j = (Σ_i h·(e_ij/s_j)·w_ij)·s′_j, the
/// sum and products in [`StepGenerator::accumulate_changes`]'s order.
#[inline(always)]
fn mf_delta(
    inputs: HiddenInputs,
    s: f64,
    h: f64,
    out_factor: &[f64; OUTPUTS],
    w_out: &[f64; OUTPUTS],
) -> f64 {
    let back: f64 = (0..OUTPUTS).map(|i| h * out_factor[i] * w_out[i]).sum();
    let slope = match inputs {
        HiddenInputs::All => s * (1.0 - s),
        HiddenInputs::Repulsion => 0.5 * (1.0 - s * s),
    };
    back * slope
}

/// eq. 26 applied at once to one input → hidden row: w += 0 + α_h·δ_j·x_k·mask_k.
#[inline(always)]
fn mf_row(
    row: &mut [f64; INPUTS],
    x: &[f64; INPUTS],
    mask: &[f64; INPUTS],
    alpha_hidden: f64,
    delta_j: f64,
) {
    for k in 0..INPUTS {
        row[k] += 0.0 + alpha_hidden * delta_j * x[k] * mask[k];
    }
}

/// eq. 11 applied at once to one EH input → hidden row: w += 0 + α·h·(x_k·f)·mask_k.
#[inline(always)]
fn eh_row(
    row: &mut [f64; INPUTS],
    x: &[f64; INPUTS],
    mask: &[f64; INPUTS],
    alpha: f64,
    h: f64,
    f: f64,
) {
    for k in 0..INPUTS {
        let e = x[k] * f;
        row[k] += 0.0 + alpha * h * e * mask[k];
    }
}

/// e_ik of a direct weight (eq. 24): the trace of rule 2, else s_k times the unit's factor.
#[inline(always)]
fn direct_e(
    trace: bool,
    traces: &Traces,
    act: &Activity,
    out_factor: &[f64; OUTPUTS],
    i: usize,
    k: usize,
) -> f64 {
    if trace {
        traces.direct[i][k]
    } else {
        act.x[k] * out_factor[i]
    }
}

fn update_trace(
    t: &mut [[f64; INPUTS]; OUTPUTS],
    x: &[f64; INPUTS],
    s: &[f64; OUTPUTS],
    gamma: f64,
) {
    for i in 0..OUTPUTS {
        for k in 0..INPUTS {
            t[i][k] = gamma * x[k] * s[i] + (1.0 - gamma) * t[i][k];
        }
    }
}

#[inline]
fn add_row(w: &mut [f64; INPUTS], d: &[f64; INPUTS]) {
    for (w, d) in w.iter_mut().zip(d) {
        *w += d;
    }
}

#[inline]
fn dot(w: &[f64; INPUTS], x: &[f64; INPUTS]) -> f64 {
    w.iter().zip(x).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::seeded;

    fn bits(g: &StepGenerator) -> Vec<u64> {
        g.weights().map(f64::to_bits).collect()
    }

    /// learn_hidden_now gives, bit for bit, what the accumulator gave: accumulate_changes
    /// into a zeroed copy, then add; for both principles, both input sets, 1–8 hidden units
    /// (each size has its own fixed-size instance), both kinds of units and every rule but
    /// the trace (which it declines, changing nothing).
    #[test]
    fn immediate_hidden_learning_in_place_equals_the_accumulator() {
        let mut rng = seeded(3);
        let mut first = StepGenerator::zeros();
        for (i, row) in first.direct.iter_mut().enumerate() {
            for (k, w) in row.iter_mut().enumerate() {
                *w = rng.random_range(-1.0..1.0);
                if (i + k) % 5 == 0 {
                    *w = -0.0; // the accumulator's zero rows turned it into +0
                }
            }
        }
        for principle in [
            Principle::ModularFunctionality,
            Principle::ExtensionHomogeneity,
        ] {
            for inputs in [HiddenInputs::All, HiddenInputs::Repulsion] {
                for n in [1, 3, 4, 5, 8] {
                    for rule in crate::pathfinder::version::Eligibility::ALL {
                        for units in [Units::Stochastic, Units::Deterministic] {
                            let mut a = StepGenerator::with_hidden_inputs(
                                &first, principle, n, 0.5, inputs, &mut rng,
                            );
                            let mut b = a.clone();
                            let mut traces = Traces::default();
                            for step in 0..40 {
                                let x = std::array::from_fn(|k| {
                                    if k == INPUTS - 1 {
                                        1.0
                                    } else if (step + k) % 4 == 0 {
                                        0.0
                                    } else {
                                        rng.random_range(0.0..1.0)
                                    }
                                });
                                let sigma = rng.random_range(0.01..0.5);
                                let act = a.forward(x, units, sigma, 1.0, &mut rng);
                                let h = match step % 9 {
                                    0 => 0.0,
                                    1 => -0.0,
                                    _ => rng.random_range(-1.0..1.0),
                                };
                                let mut acc = b.zeroed_like();
                                b.accumulate_changes(
                                    &act,
                                    h,
                                    rule,
                                    0.5,
                                    0.125,
                                    1.0,
                                    &mut traces,
                                    0.2,
                                    &mut acc,
                                );
                                b.add(&acc);
                                let done = a.learn_hidden_now(&act, h, rule, 0.5, 0.125, 1.0);
                                let trace = units == Units::Stochastic
                                    && rule
                                        == crate::pathfinder::version::Eligibility::HebbianTrace;
                                if trace {
                                    assert!(!done);
                                    a = b.clone();
                                } else {
                                    assert!(done);
                                }
                                assert_eq!(
                                    bits(&a),
                                    bits(&b),
                                    "{principle:?} {inputs:?} n={n} {rule:?} {units:?} step {step}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
}
