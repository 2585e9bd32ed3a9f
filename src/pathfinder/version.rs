//! The 25 versions of the AS rule (§4.1): a reinforcement baseline (eq. 17) and an
//! eligibility factor (eq. 24), numbered as in the paper.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// eq. 17: what the reinforcement z(t) is compared with, h(t) = z(t) − b(t−1) (D9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Baseline {
    /// 1: b = 0 (no critic in h; σ by eq. 19′).
    Null,
    /// 2: short-term comparison, b = z of the previous step.
    ShortTerm,
    /// 3: long-term comparison, b = the trace bt of eq. 18.
    LongTerm,
    /// 4: predicted comparison, b = the critic's ẑ for X(t−1).
    Predicted,
    /// 5: heuristic predicted comparison (eq. 16): 0 when z(t) = −1, else ẑ.
    HeuristicPredicted,
}

/// eq. 24: how much a weight contributed to the action.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Eligibility {
    /// 1: Hebbian, s_i·s_j.
    Hebbian,
    /// 2: trace of the Hebbian rule (eq. 25).
    HebbianTrace,
    /// 3: discrepancy, s_j·[s_i − f(μ_i)] (eq. 21).
    Discrepancy,
    /// 4: Gullapalli, s_j·(a_i − μ_i)/σ (eq. 22).
    Gullapalli,
    /// 5: Williams, s_j·(a_i − μ_i)/σ² (eq. 23).
    Williams,
}

impl Baseline {
    pub const ALL: [Baseline; 5] = [
        Baseline::Null,
        Baseline::ShortTerm,
        Baseline::LongTerm,
        Baseline::Predicted,
        Baseline::HeuristicPredicted,
    ];
    /// The paper's number, 1–5.
    pub fn number(self) -> u8 {
        Baseline::ALL
            .iter()
            .position(|b| *b == self)
            .map_or(0, |i| i as u8 + 1)
    }
    pub fn from_number(n: u8) -> Option<Baseline> {
        Baseline::ALL.get(usize::from(n).checked_sub(1)?).copied()
    }
}

impl Eligibility {
    pub const ALL: [Eligibility; 5] = [
        Eligibility::Hebbian,
        Eligibility::HebbianTrace,
        Eligibility::Discrepancy,
        Eligibility::Gullapalli,
        Eligibility::Williams,
    ];
    /// The paper's number, 1–5.
    pub fn number(self) -> u8 {
        Eligibility::ALL
            .iter()
            .position(|e| *e == self)
            .map_or(0, |i| i as u8 + 1)
    }
    pub fn from_number(n: u8) -> Option<Eligibility> {
        Eligibility::ALL
            .get(usize::from(n).checked_sub(1)?)
            .copied()
    }
}

/// One of the 25 versions, written `B,E` (e.g. `4,5`, the paper's best).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct Version {
    pub baseline: Baseline,
    pub eligibility: Eligibility,
}

impl Version {
    pub const BEST: Version = Version {
        baseline: Baseline::Predicted,
        eligibility: Eligibility::Williams,
    };

    /// All 25 versions, baseline-major as in Table 3.
    pub fn all() -> impl Iterator<Item = Version> {
        Baseline::ALL.into_iter().flat_map(|baseline| {
            Eligibility::ALL
                .into_iter()
                .map(move |eligibility| Version {
                    baseline,
                    eligibility,
                })
        })
    }
}

impl fmt::Display for Version {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{},{}",
            self.baseline.number(),
            self.eligibility.number()
        )
    }
}

/// A version string that is not `B,E` with B and E in 1..=5.
#[derive(Debug, thiserror::Error)]
#[error("bad version `{0}`: expected B,E with baseline B and eligibility E in 1..=5 (e.g. 4,5)")]
pub struct VersionParseError(pub String);

impl From<Version> for String {
    fn from(v: Version) -> String {
        v.to_string()
    }
}

impl TryFrom<String> for Version {
    type Error = VersionParseError;
    fn try_from(s: String) -> Result<Version, VersionParseError> {
        s.parse()
    }
}

impl FromStr for Version {
    type Err = VersionParseError;
    fn from_str(s: &str) -> Result<Version, VersionParseError> {
        let err = || VersionParseError(s.to_string());
        let (b, e) = s.split_once(',').ok_or_else(err)?;
        let b = b.trim().parse::<u8>().map_err(|_| err())?;
        let e = e.trim().parse::<u8>().map_err(|_| err())?;
        Ok(Version {
            baseline: Baseline::from_number(b).ok_or_else(err)?,
            eligibility: Eligibility::from_number(e).ok_or_else(err)?,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_prints_all_25() {
        let all: Vec<Version> = Version::all().collect();
        assert_eq!(all.len(), 25);
        for v in all {
            assert_eq!(v.to_string().parse::<Version>().ok(), Some(v));
        }
        assert_eq!("4,5".parse::<Version>().ok(), Some(Version::BEST));
        for bad in ["", "4", "0,5", "4,6", "a,b", "4;5"] {
            assert!(bad.parse::<Version>().is_err(), "{bad}");
        }
    }
}
