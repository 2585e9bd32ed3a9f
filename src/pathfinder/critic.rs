//! The critic (§4.3, eq. 15, read as SPEC.md D10): a 5–4–1 network that predicts the
//! reinforcement ẑ that will follow the stimulus X, trained on-line by backpropagation with
//! momentum after every step.

use crate::pathfinder::units::{INPUTS, MAX_UNITS, bipolar, logistic};
use crate::rng::Rng;
use rand::RngExt;
use serde::{Deserialize, Serialize};

/// The critic's weights V and its last changes ΔV (for the momentum term of eq. 15).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Critic {
    /// Input (and threshold) → hidden weights, one row per hidden unit.
    pub hidden: Vec<[f64; INPUTS]>,
    /// Hidden → output weights, with the output's threshold last.
    pub output: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub momentum: Option<CriticMomentum>,
}

/// ΔV(t−1) of eq. 15.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriticMomentum {
    pub hidden: Vec<[f64; INPUTS]>,
    pub output: Vec<f64>,
}

/// One evaluation of the critic: its hidden outputs and its prediction ẑ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CriticActivity {
    pub hidden: [f64; MAX_UNITS],
    pub z_hat: f64,
}

impl Critic {
    /// A critic of `n` hidden units with weights from U(−range, range).
    pub fn random(n: usize, range: f64, rng: &mut Rng) -> Critic {
        let mut w = || rng.random_range(-range..range);
        let hidden = (0..n).map(|_| std::array::from_fn(|_| w())).collect();
        let output = (0..=n).map(|_| w()).collect();
        Critic {
            hidden,
            output,
            momentum: None,
        }
    }

    #[inline]
    fn hidden_activity(&self, x: &[f64; INPUTS], s: &mut [f64]) {
        for (sj, v) in s.iter_mut().zip(&self.hidden) {
            *sj = logistic(net_input(v, x));
        }
    }

    #[inline]
    fn output_of(&self, s: &[f64]) -> f64 {
        let n = self.hidden.len();
        let net: f64 = s[..n]
            .iter()
            .zip(&self.output)
            .map(|(a, b)| a * b)
            .sum::<f64>()
            + self.output[n];
        bipolar(net)
    }

    /// The hidden units' outputs and ẑ(X) for the inputs `x` (bias input last).
    #[inline(always)]
    pub fn evaluate(&self, x: &[f64; INPUTS]) -> CriticActivity {
        let mut hidden = [0.0; MAX_UNITS];
        // The paper's four hidden units (D10) as fixed-size arrays: no per-unit length tests,
        // the same sums in the same order.
        if let (Ok(rows), Ok(w)) = (
            <&[[f64; INPUTS]; 4]>::try_from(self.hidden.as_slice()),
            <&[f64; 5]>::try_from(self.output.as_slice()),
        ) {
            for j in 0..4 {
                hidden[j] = logistic(net_input(&rows[j], x));
            }
            let net: f64 = hidden[..4]
                .iter()
                .zip(&w[..4])
                .map(|(a, b)| a * b)
                .sum::<f64>()
                + w[4];
            return CriticActivity {
                hidden,
                z_hat: bipolar(net),
            };
        }
        self.hidden_activity(x, &mut hidden);
        CriticActivity {
            hidden,
            z_hat: self.output_of(&hidden),
        }
    }

    /// ẑ(X): the predicted reinforcement for the inputs `x` (bias input last).
    pub fn predict(&self, x: &[f64; INPUTS]) -> f64 {
        self.evaluate(x).z_hat
    }

    /// eq. 15: one on-line backpropagation step towards `z` for the inputs `x`, with
    /// learning rate `epsilon` and momentum `eta`. Returns the prediction before the step.
    pub fn train(&mut self, x: &[f64; INPUTS], z: f64, epsilon: f64, eta: f64) -> f64 {
        let act = self.evaluate(x);
        self.train_from(x, &act, z, epsilon, eta)
    }

    /// [`Critic::train`] from the activity of an [`Critic::evaluate`] of `x` by these same
    /// weights (the agent evaluates once per step and trains after the step).
    #[inline]
    pub fn train_from(
        &mut self,
        x: &[f64; INPUTS],
        act: &CriticActivity,
        z: f64,
        epsilon: f64,
        eta: f64,
    ) -> f64 {
        let n = self.hidden.len();
        let s = &act.hidden;
        let z_hat = act.z_hat;
        // E = (z − ẑ)²/2; ẑ = 2σ(net) − 1 so dẑ/dnet = (1 − ẑ²)/2.
        let delta_out = (z - z_hat) * 0.5 * (1.0 - z_hat * z_hat);
        let m = self.momentum.get_or_insert_with(|| CriticMomentum {
            hidden: vec![[0.0; INPUTS]; n],
            output: vec![0.0; n + 1],
        });
        // The hidden rows read the output weights before they change. The paper's four
        // hidden units (D10) take fixed-size arrays, which the compiler turns into two-lane
        // vector code: the same operations on each weight, in the same order, so the same
        // numbers (IEEE arithmetic lane by lane; Rust fuses or reorders nothing).
        match (
            <&mut [[f64; INPUTS]; 4]>::try_from(self.hidden.as_mut_slice()),
            <&mut [[f64; INPUTS]; 4]>::try_from(m.hidden.as_mut_slice()),
            <&[f64; 4]>::try_from(&self.output[..n]),
            <&[f64; 4]>::try_from(&s[..n]),
        ) {
            (Ok(v), Ok(mv), Ok(w), Ok(s4)) => {
                for j in 0..4 {
                    train_row(
                        &mut v[j],
                        &mut mv[j],
                        x,
                        delta_out * w[j] * s4[j] * (1.0 - s4[j]),
                        epsilon,
                        eta,
                    );
                }
            }
            _ => {
                let rows = self.hidden.iter_mut().zip(m.hidden.iter_mut());
                for (((v, mv), w), sj) in rows.zip(&self.output[..n]).zip(&s[..n]) {
                    train_row(v, mv, x, delta_out * w * sj * (1.0 - sj), epsilon, eta);
                }
            }
        }
        // The output unit's weights (the threshold's input 1 last), fixed-size for four
        // hidden units as above.
        match (
            <&mut [f64; 5]>::try_from(self.output.as_mut_slice()),
            <&mut [f64; 5]>::try_from(m.output.as_mut_slice()),
        ) {
            (Ok(w), Ok(mw)) if n == 4 => {
                let input = [s[0], s[1], s[2], s[3], 1.0];
                let g = epsilon * delta_out;
                let dv: [f64; 5] = std::array::from_fn(|j| g * input[j] + eta * mw[j]);
                *mw = dv;
                for j in 0..5 {
                    w[j] += dv[j];
                }
            }
            _ => {
                let inputs = s[..n].iter().chain(std::iter::once(&1.0));
                for ((w, mw), input) in self.output.iter_mut().zip(m.output.iter_mut()).zip(inputs)
                {
                    let dv = epsilon * delta_out * input + eta * *mw;
                    *mw = dv;
                    *w += dv;
                }
            }
        }
        z_hat
    }
}

/// One hidden unit's weights, eq. 15: ΔV = ε·δ_h·x + η·ΔV(t−1), V += ΔV.
#[inline(always)]
fn train_row(
    v: &mut [f64; INPUTS],
    mv: &mut [f64; INPUTS],
    x: &[f64; INPUTS],
    delta_h: f64,
    epsilon: f64,
    eta: f64,
) {
    // ε·δ_h·x_k is (ε·δ_h)·x_k, as the expression has always been evaluated.
    let g = epsilon * delta_h;
    let dv: [f64; INPUTS] = std::array::from_fn(|k| g * x[k] + eta * mv[k]);
    *mv = dv;
    for k in 0..INPUTS {
        v[k] += dv[k];
    }
}

/// A unit's net input w·x, summed from the first input to the last.
#[inline(always)]
fn net_input(w: &[f64; INPUTS], x: &[f64; INPUTS]) -> f64 {
    w.iter().zip(x).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::seeded;

    #[test]
    fn one_step_matches_hand_derived_gradient() {
        // One hidden unit, all weights 0.5: hand-compute the eq. 15 step.
        let mut c = Critic {
            hidden: vec![[0.5; INPUTS]],
            output: vec![0.5, 0.5],
            momentum: None,
        };
        let x = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let s = logistic(1.0);
        let zh = bipolar(0.5 * s + 0.5);
        let d_out = (1.0 - zh) * 0.5 * (1.0 - zh * zh);
        let d_h = d_out * 0.5 * s * (1.0 - s);
        let before = c.train(&x, 1.0, 0.5, 0.5);
        assert_eq!(before, zh);
        assert!((c.output[0] - (0.5 + 0.5 * d_out * s)).abs() < 1e-15);
        assert!((c.output[1] - (0.5 + 0.5 * d_out)).abs() < 1e-15);
        assert!((c.hidden[0][0] - (0.5 + 0.5 * d_h)).abs() < 1e-15);
        assert_eq!(c.hidden[0][1], 0.5);
        // Second step: momentum adds η·ΔV(t−1).
        let prev = c.momentum.clone().map(|m| m.output[1]).unwrap_or(0.0);
        let w_before = c.output[1];
        let zh2 = c.predict(&x);
        let d_out2 = (1.0 - zh2) * 0.5 * (1.0 - zh2 * zh2);
        c.train(&x, 1.0, 0.5, 0.5);
        assert!((c.output[1] - (w_before + 0.5 * d_out2 + 0.5 * prev)).abs() < 1e-15);
    }

    #[test]
    fn learns_a_constant_target() {
        let mut rng = seeded(7);
        let mut c = Critic::random(4, 0.5, &mut rng);
        let x = [0.3, 0.1, 0.0, 0.0, 0.2, 1.0];
        for _ in 0..200 {
            c.train(&x, -0.6, 0.5, 0.5);
        }
        assert!((c.predict(&x) + 0.6).abs() < 1e-3);
    }

    #[test]
    fn random_weights_lie_in_range_and_depend_on_seed() {
        let a = Critic::random(4, 0.5, &mut seeded(1));
        let b = Critic::random(4, 0.5, &mut seeded(2));
        assert_ne!(a, b);
        assert!(
            a.hidden
                .iter()
                .flatten()
                .chain(&a.output)
                .all(|w| w.abs() < 0.5)
        );
    }
}
