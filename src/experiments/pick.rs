//! Picking one of several trainings of a curriculum (`train --curriculum --seeds`, one learning
//! seed per shard) by a stated rule on held-out validation workspaces (docs/scale-out.md).
//!
//! Every candidate drives the same validation episodes (workspace seeds `first .. first + n`
//! of `evaluate`'s generator, the path-finder alone, no subgoals, no learning). The rule: the
//! highest success rate; on a tie the higher SPL; then the lower collision rate; then the
//! lowest learning seed. The validation seeds must be neither trained on nor evaluated on.

use super::Params;
use super::evaluate::{Episode, Metrics, episode, metrics};
use super::maps::path_with;
use crate::pathfinder::agent::Agent;
use crate::pathfinder::paths::PathResult;
use rayon::prelude::*;
use serde::Serialize;
use std::cmp::Ordering;

/// The default validation workspaces: seeds 500000–500199 (README, docs/RESULTS.md), between
/// the curricula's training seeds (from 1) and the evaluation's (from 1000000).
pub const VALIDATION: [u64; 2] = [500_000, 200];

/// One candidate's validation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// The learning seed it was trained with.
    pub seed: u64,
    pub metrics: Metrics,
}

/// The validation episodes `seeds = [first, count]` of `p`'s evaluate generator.
pub fn validation_episodes(p: &Params, seeds: [u64; 2]) -> Vec<Episode> {
    let mut q = p.clone();
    q.settings.evaluate.first_seed = seeds[0];
    (0..seeds[1] as usize)
        .into_par_iter()
        .map(|i| episode(&q, i))
        .collect()
}

/// `agent` on the validation episodes (reactive: the path-finder alone).
pub fn validate(p: &Params, agent: &Agent, eps: &[Episode]) -> Metrics {
    let paths: Vec<PathResult> = eps
        .par_iter()
        .map(|e| path_with(agent, &e.workspace, e.start, None))
        .collect();
    metrics(eps, &paths, p)
}

/// The rule: better success, then SPL, then fewer collisions, then the lower seed.
fn better(a: &Candidate, b: &Candidate) -> Ordering {
    a.metrics
        .success
        .total_cmp(&b.metrics.success)
        .then(a.metrics.spl.total_cmp(&b.metrics.spl))
        .then(b.metrics.collision.total_cmp(&a.metrics.collision))
        .then(b.seed.cmp(&a.seed))
}

/// The index of the candidate the rule picks (None for no candidates).
pub fn pick(candidates: &[Candidate]) -> Option<usize> {
    (0..candidates.len()).max_by(|i, j| better(&candidates[*i], &candidates[*j]))
}

/// True when the ranges `[first, count]` share a seed.
pub fn overlap(a: [u64; 2], b: [u64; 2]) -> bool {
    let end = |r: [u64; 2]| r[0].saturating_add(r[1]);
    a[1] > 0 && b[1] > 0 && a[0] < end(b) && b[0] < end(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cand(seed: u64, success: f64, spl: f64, collision: f64) -> Candidate {
        Candidate {
            seed,
            metrics: Metrics {
                episodes: 10,
                success,
                collision,
                timeout: 1.0 - success - collision,
                qo: 0.0,
                length_ratio: 1.0,
                min_clearance: 0.5,
                spl,
                steps: 10.0,
            },
        }
    }

    #[test]
    fn the_rule_ranks_success_then_spl_then_collisions_then_the_lower_seed() {
        let c = [cand(1, 0.8, 0.7, 0.1), cand(2, 0.9, 0.5, 0.1)];
        assert_eq!(pick(&c), Some(1));
        let c = [cand(1, 0.9, 0.7, 0.1), cand(2, 0.9, 0.8, 0.1)];
        assert_eq!(pick(&c), Some(1));
        let c = [cand(1, 0.9, 0.8, 0.1), cand(2, 0.9, 0.8, 0.05)];
        assert_eq!(pick(&c), Some(1));
        let c = [cand(3, 0.9, 0.8, 0.1), cand(2, 0.9, 0.8, 0.1)];
        assert_eq!(pick(&c), Some(1));
        assert_eq!(pick(&[]), None);
    }

    #[test]
    fn ranges_overlap_only_when_they_share_a_seed() {
        assert!(overlap([1, 60], [60, 5]));
        assert!(!overlap([1, 60], [61, 5]));
        assert!(!overlap(VALIDATION, [1_000_000, 200]));
        assert!(!overlap([5, 0], [1, 10]));
    }
}
