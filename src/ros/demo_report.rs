//! Reading a demo's report ([`DemoReport`]): how many reached the goal, the rounds of
//! `--learning` (exploration and the shield apart), the path-finder alone before and after
//! learning, and the figure, the last two judged and drawn in the core
//! (`experiments::demo`).

use crate::experiments::demo::{AloneTally, DrawnEpisode, alone, figure};
use crate::figures::svg::Figure;
use crate::pathfinder::paths::Outcome;
use crate::ros::demo::{DemoOptions, DemoReport};
use crate::ros::sim::logic::EpisodeSummary;
use crate::training::model::{Model, ModelError};
use crate::world::workspace::Workspace;
use std::path::Path;

/// One round's counts (with `--learning`, exploration apart).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RoundTally {
    pub round: usize,
    pub episodes: usize,
    pub goals: usize,
    pub collisions: usize,
    /// Episodes with stochastic (exploring) steps.
    pub exploring: usize,
    /// Collisions of exploring episodes.
    pub exploration_collisions: usize,
    /// Steps the node's safety shield changed (shortened, slid, slowed) and its holds.
    pub shield_steps: usize,
    pub shield_holds: usize,
    /// Exploring episodes in which the shield stepped in.
    pub shielded_exploring: usize,
}

impl RoundTally {
    fn of(round: usize, eps: &[EpisodeSummary]) -> RoundTally {
        let exploring = |e: &&EpisodeSummary| e.exploring_steps > 0;
        let collided = |e: &&EpisodeSummary| e.outcome == Outcome::Collision;
        RoundTally {
            round,
            episodes: eps.len(),
            goals: eps.iter().filter(|e| e.outcome == Outcome::Goal).count(),
            collisions: eps.iter().filter(collided).count(),
            exploring: eps.iter().filter(exploring).count(),
            exploration_collisions: eps.iter().filter(|e| exploring(e) && collided(e)).count(),
            shield_steps: eps.iter().map(|e| e.shield_steps).sum(),
            shield_holds: eps.iter().map(|e| e.shield_holds).sum(),
            shielded_exploring: eps
                .iter()
                .filter(|e| exploring(e) && e.shield_steps + e.shield_holds > 0)
                .count(),
        }
    }
}

/// What learning left: the path-finder alone (core simulator, no shield) from the demo's
/// starts, with the model it started from and with the saved one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathFinderAlone {
    pub start_model: AloneTally,
    pub saved_model: AloneTally,
}

impl DemoReport {
    /// Episodes that reached the goal.
    pub fn reached(&self) -> usize {
        self.episodes
            .iter()
            .filter(|e| e.outcome == Outcome::Goal)
            .count()
    }

    /// The counts of each round of `per_round` episodes.
    pub fn rounds(&self, per_round: usize) -> Vec<RoundTally> {
        self.episodes
            .chunks(per_round.max(1))
            .enumerate()
            .map(|(i, eps)| RoundTally::of(i + 1, eps))
            .collect()
    }

    /// After learning (a saved model): the saved model's own paths beside the first
    /// model's, from the starts of `o`.
    pub fn path_finder_alone(
        &self,
        o: &DemoOptions,
    ) -> Result<Option<PathFinderAlone>, ModelError> {
        let Some(p) = &self.saved_model else {
            return Ok(None);
        };
        let saved = Model::load(Path::new(p))?;
        Ok(Some(PathFinderAlone {
            start_model: alone(&o.model, &o.workspace, &o.starts),
            saved_model: alone(&saved, &o.workspace, &o.starts),
        }))
    }

    /// The figure of the episodes in `ws` (`experiments::demo::figure`).
    pub fn figure(&self, title: &str, ws: &Workspace) -> Figure {
        let drawn: Vec<DrawnEpisode> = self.episodes.iter().map(drawn).collect();
        figure(title, ws, &drawn)
    }
}

fn drawn(e: &EpisodeSummary) -> DrawnEpisode<'_> {
    DrawnEpisode {
        start: e.start,
        outcome: e.outcome,
        path: &e.path,
        collision_at: e.collision_at,
        waypoints: &e.waypoints,
        obstacles_end: &e.obstacles_end,
        goal_end: e.goal_end,
    }
}
