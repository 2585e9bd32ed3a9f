//! The networks' units, shared by the step generator (§4.1) and the critic (§4.3): how many
//! inputs they take, how many hidden units they may have, and their activation functions.

/// Inputs of the networks: the five signals plus a constant 1 for the thresholds.
pub const INPUTS: usize = 6;

/// The most hidden units a step generator or a critic may have (their activities live in
/// fixed arrays, so that a step allocates nothing).
pub const MAX_UNITS: usize = 8;

/// Logistic hidden units.
#[inline]
pub fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + f64::exp(-x))
}

/// Bipolar output in (−1, 1): 2/(1 + e^{−x}) − 1.
#[inline]
pub fn bipolar(x: f64) -> f64 {
    2.0 / (1.0 + f64::exp(-x)) - 1.0
}
