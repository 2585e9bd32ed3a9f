//! What `evaluate` compares: an episode (a workspace, a start, its shortest path), the
//! controllers (the path-finder and two baselines), one episode of one of them, reactive or
//! following the planner's subgoals (§6 hybrid), and the metrics of a row of episodes
//! (success, collision, timeout, qo, SPL). Shared by the circles' rows
//! ([`super::evaluate`]) and the robot worlds' ([`super::evaluate_robot`]).

use super::Params;
use super::maps::path_with;
use super::stats::mean;
use crate::baselines::drive::drive;
use crate::baselines::dwa::Dwa;
use crate::baselines::potential_field::PotentialField;
use crate::experiments::settings::PotentialFieldSettings;
use crate::pathfinder::agent::Agent;
use crate::pathfinder::output::displacement;
use crate::pathfinder::paths::{Outcome, PathOptions, PathResult, generate_path_with_subgoals};
use crate::training::model::Model;
use crate::world::geometry::Point;
use crate::world::planner::{PlannerParams, Subgoals, plan};
use crate::world::workspace::Workspace;
use serde::{Deserialize, Serialize};

/// One random episode: a workspace, a start, and the shortest collision-free path length.
#[derive(Clone, Debug)]
pub struct Episode {
    /// The workspace seed (random_workspace::for_seed).
    pub seed: u64,
    pub workspace: Workspace,
    pub start: Point,
    /// Shortest path length on the grid (16-connected; an upper bound of the true geodesic).
    pub shortest: f64,
    /// Draws it took to find a non-maze-like workspace.
    pub draws: usize,
}

/// The metrics of one controller over the episodes.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub episodes: usize,
    pub success: f64,
    pub collision: f64,
    pub timeout: f64,
    /// eq. 13 with the §5.1 criteria (length < 1.15·d, clearance > 0.2).
    pub qo: f64,
    /// Mean length / straight-line distance over successful episodes.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub length_ratio: f64,
    /// Mean of the path's minimum step clearance over successful episodes.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub min_clearance: f64,
    /// Mean over all episodes of S·l/max(p, l), l the grid shortest path.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub spl: f64,
    /// Mean steps of successful episodes.
    #[serde(deserialize_with = "super::stats::nan_if_null")]
    pub steps: f64,
}

pub fn metrics(eps: &[Episode], paths: &[PathResult], p: &Params) -> Metrics {
    let n = eps.len();
    let c = &p.constants.criteria;
    let ok: Vec<&PathResult> = paths
        .iter()
        .filter(|r| r.outcome == Outcome::Goal)
        .collect();
    let frac =
        |o: Outcome| paths.iter().filter(|r| r.outcome == o).count() as f64 / n.max(1) as f64;
    let spl: Vec<f64> = eps
        .iter()
        .zip(paths)
        .map(|(e, r)| {
            if r.outcome == Outcome::Goal {
                e.shortest / r.length.max(e.shortest)
            } else {
                0.0
            }
        })
        .collect();
    Metrics {
        episodes: n,
        success: frac(Outcome::Goal),
        collision: frac(Outcome::Collision),
        timeout: frac(Outcome::Timeout),
        qo: paths.iter().filter(|r| r.qo(c)).count() as f64 / n.max(1) as f64,
        length_ratio: mean(
            &ok.iter()
                .map(|r| r.length / r.start_distance)
                .collect::<Vec<_>>(),
        ),
        min_clearance: mean(&ok.iter().map(|r| r.min_clearance).collect::<Vec<_>>()),
        spl: mean(&spl),
        steps: mean(&ok.iter().map(|r| r.steps as f64).collect::<Vec<_>>()),
    }
}

/// The controllers compared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Controller {
    PathFinder,
    PotentialField,
    Dwa,
}

impl Controller {
    pub const ALL: [Controller; 3] = [
        Controller::PathFinder,
        Controller::PotentialField,
        Controller::Dwa,
    ];

    /// The JSON key.
    pub fn key(self) -> &'static str {
        match self {
            Controller::PathFinder => "path_finder",
            Controller::PotentialField => "potential_field",
            Controller::Dwa => "dwa",
        }
    }
}

/// The baselines' gains.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Baselines {
    pub potential_field: PotentialFieldSettings,
    pub dwa: Dwa,
}

impl Baselines {
    pub fn of(p: &Params) -> Baselines {
        Baselines {
            potential_field: p.settings.potential_field,
            dwa: p.settings.dwa,
        }
    }
}

/// §6 hybrid: the planner's waypoints from `start`, with the first of `planner_margins`
/// that gives a plan (None when none does: the controller is then reactive alone).
pub fn subgoals(p: &Params, ws: &Workspace, start: Point) -> Option<Subgoals> {
    let e = &p.settings.evaluate;
    e.planner_margins.iter().find_map(|m| {
        let params = PlannerParams {
            margin: *m,
            max_segment: e.planner_max_segment,
            ..PlannerParams::default()
        };
        plan(&ws.room, ws.scene(), start, ws.goal, &params)
            .ok()
            .map(|w| Subgoals::new(w, e.subgoal_tolerance))
    })
}

/// One episode of one controller, reactive (`sg` None) or following subgoals.
pub fn run_controller(
    c: Controller,
    agent: &Agent,
    b: &Baselines,
    e: &Episode,
    sg: Option<Subgoals>,
) -> PathResult {
    let k = agent.constants.signals;
    let max = agent.constants.strategy.max_path_steps;
    let ws = &e.workspace;
    match c {
        Controller::PathFinder => match sg {
            None => path_with(agent, ws, e.start, None),
            Some(mut sg) => {
                let mut a = agent.clone();
                let mut rng = crate::rng::seeded(0);
                let opts = PathOptions::deterministic(max);
                generate_path_with_subgoals(
                    &mut a,
                    ws,
                    e.start,
                    opts,
                    &mut rng,
                    &mut sg,
                    &mut |_| {},
                )
                .0
            }
        },
        Controller::PotentialField => {
            let s = b.potential_field;
            let apf = PotentialField {
                attraction: s.attraction,
                repulsion: s.repulsion,
                influence: s.influence,
            };
            drive(ws, e.start, max, &k, sg, &mut |r, g, o| {
                displacement(apf.output(r, g, o), r, g, &k)
            })
        }
        Controller::Dwa => {
            let room = ws.room;
            let d = b.dwa;
            drive(ws, e.start, max, &k, sg, &mut |r, g, o| {
                d.displacement(r, g, o, &room, &k)
            })
        }
    }
}

/// A controller's name in the tables.
pub fn row_name(c: Controller, model: &Model) -> String {
    match c {
        Controller::PathFinder => {
            format!("path-finder ({}, {})", model.version, model.training.kind)
        }
        Controller::PotentialField => "potential field (Khatib)".into(),
        Controller::Dwa => "sampling (DWA/DWB kind)".into(),
    }
}
