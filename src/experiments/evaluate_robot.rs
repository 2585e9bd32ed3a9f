//! `evaluate`'s robot worlds (issue 22): a round body of `robot_worlds.body_radius` among
//! circles, boxes and thin walls (src/world/robot_world.rs: *clutter* and *walls*), the
//! path-finder against the sampling (DWA-kind) controller, each reactive and with the
//! planner's subgoals. Both see the same obstacles: the true geometry in the body's
//! configuration space (every obstacle grown by the body, the room shrunk by it), where the
//! body is a point, so that the step loop, its collision judgement (eq. 5) and SPL are those
//! of the circles' rows. The robot moves to each step's target, as in those rows, or drives
//! on a differential drive within speed and acceleration limits
//! ([`super::evaluate_drive`]), by the tracking law alone or as the node drives (its
//! escape and shield).
//!
//! Perception: [`Sensing::TrueGeometry`] only. The laser through the node's perception
//! (`crate::robot::scan_obstacles`) is a second variant to add there once that perception
//! gives segments: a [`crate::pathfinder::paths::Perception`] for the path-finder and the
//! same obstacles for the DWA controller.

use super::controllers::{
    Baselines, Controller, Episode, Metrics, metrics, row_name, run_controller, subgoals,
};
use super::evaluate_drive::{Stepper, drive_episode};
use super::{Params, Ticker, par_runs_sharded};
use crate::experiments::settings::{RobotWorldKind, RobotWorldSettings};
use crate::figures::svg::{Figure, Panel, colour};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::escape::EscapeParams;
use crate::pathfinder::paths::{EscapingDriver, PathResult};
use crate::training::model::Model;
use crate::world::robot_world::{RobotWorldSpec, for_seed};
use serde::Serialize;
use std::fmt::Write;

/// What the controllers perceive of a robot world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Sensing {
    /// The obstacles as they are (grown by the body).
    TrueGeometry,
}

/// The two kinds of robot worlds, in the report's order.
pub const KINDS: [&str; 2] = ["clutter", "walls"];

fn kind<'a>(s: &'a RobotWorldSettings, name: &str) -> &'a RobotWorldKind {
    if name == "walls" {
        &s.walls
    } else {
        &s.clutter
    }
}

/// The generator of one kind of robot world, in `p`'s room.
pub fn spec(p: &Params, name: &str) -> RobotWorldSpec {
    let s = &p.settings.robot_worlds;
    RobotWorldSpec {
        room: p.workspace.room,
        mix: kind(s, name).mix,
        body: s.body_radius,
        endpoint_clearance: s.endpoint_clearance,
        min_start_goal: s.min_start_goal,
        free_margin: s.free_margin,
        max_draws: s.max_draws,
    }
}

/// Episode `i` of a kind: world seed `first_seed + i`, its workspace as drawn (the true
/// geometry; the controllers run in its configuration space).
pub fn episode(p: &Params, name: &str, i: usize) -> Episode {
    let s = &p.settings.robot_worlds;
    let w = for_seed(&spec(p, name), kind(s, name).first_seed + i as u64);
    Episode {
        seed: w.seed,
        start: w.workspace.training_starts[0],
        shortest: w.shortest[0],
        draws: w.draws,
        workspace: w.workspace,
    }
}

/// How the robot moves: the rows' column *robot*.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Motion {
    /// To each step's target in one step (the paper's robot, the circles' rows).
    StepTarget,
    /// Velocity commands on a differential drive within `robot_worlds.drive`'s limits, by
    /// the node's tracking law alone: the controller's own steps, no shield, no escape.
    Differential,
    /// The same robot driven as `reflex-nav node` drives it by default: the path-finder's
    /// step with the node's escape, the tracking law's twist through the node's shield
    /// ([`crate::robot::shielded_command::command`], `robot_worlds.drive.node`).
    DifferentialNode,
}

/// One row of a kind: how the robot moves, which controller, with subgoals or not.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Variant {
    motion: Motion,
    controller: Controller,
    subgoals: bool,
}

/// The rows of each kind, in the report's order: per motion, reactive then with subgoals,
/// the path-finder then the DWA controller (the node's drive is the path-finder's only).
const VARIANTS: [Variant; 10] = {
    use Controller::{Dwa, PathFinder};
    use Motion::{Differential, DifferentialNode, StepTarget};
    [
        v(StepTarget, PathFinder, false),
        v(StepTarget, Dwa, false),
        v(StepTarget, PathFinder, true),
        v(StepTarget, Dwa, true),
        v(Differential, PathFinder, false),
        v(Differential, Dwa, false),
        v(Differential, PathFinder, true),
        v(Differential, Dwa, true),
        v(DifferentialNode, PathFinder, false),
        v(DifferentialNode, PathFinder, true),
    ]
};

const fn v(motion: Motion, controller: Controller, subgoals: bool) -> Variant {
    Variant {
        motion,
        controller,
        subgoals,
    }
}

/// The motions of the rows, in order.
const MOTIONS: [Motion; 3] = [
    Motion::StepTarget,
    Motion::Differential,
    Motion::DifferentialNode,
];

/// One episode: the rows' paths (in [`VARIANTS`]' order), and whether a plan was made.
fn run_episode(agent: &Agent, b: &Baselines, p: &Params, e: &Episode) -> (Vec<PathResult>, bool) {
    let body = p.settings.robot_worlds.body_radius;
    let c = Episode {
        workspace: e.workspace.grown_by(body),
        ..e.clone()
    };
    let sg = subgoals(p, &c.workspace, c.start);
    let out = (VARIANTS.iter())
        .map(|v| {
            let with = if v.subgoals { sg.clone() } else { None };
            match v.motion {
                Motion::StepTarget => run_controller(v.controller, agent, b, &c, with),
                m => driven(v.controller, m, agent, b, p, e, &c, with),
            }
        })
        .collect();
    (out, sg.is_some())
}

/// One episode of controller `k` on the differential drive, `motion` saying how its steps
/// become commands: the true world `e`, the controller seeing its configuration space `c`.
#[allow(clippy::too_many_arguments)]
fn driven(
    k: Controller,
    motion: Motion,
    agent: &Agent,
    b: &Baselines,
    p: &Params,
    e: &Episode,
    c: &Episode,
    sg: Option<crate::world::planner::Subgoals>,
) -> PathResult {
    let r = &p.settings.robot_worlds;
    let signals = agent.constants.signals;
    let room = c.workspace.room;
    let as_node = motion == Motion::DifferentialNode;
    let escape = if as_node {
        let rate = 1.0 / r.drive.period;
        let patience = r.drive.node.escape_patience_s;
        (agent.constants.strategy.escape).and_then(|m| EscapeParams::in_ticks(m, patience, rate))
    } else {
        None
    };
    let mut step: Box<Stepper<'_>> = match k {
        Controller::Dwa => Box::new(move |x, g, o| b.dwa.displacement(x, g, o, &room, &signals)),
        _ => {
            let mut driver = EscapingDriver::with_escape(agent, escape);
            Box::new(move |x, g, o| driver.step(x, g, o, &room))
        }
    };
    let node = as_node.then(|| r.drive.command_params(true));
    drive_episode(
        &e.workspace,
        &c.workspace,
        r.body_radius,
        e.start,
        &r.drive,
        node.as_ref(),
        sg,
        &mut *step,
    )
}

/// One row of the robot worlds' table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobotRow {
    pub world: String,
    pub controller: String,
    pub key: String,
    pub subgoals: bool,
    pub motion: Motion,
    pub sensing: Sensing,
    pub metrics: Metrics,
}

/// One kind's results: its rows, episodes, plans made, and the paths (row-major).
struct KindRuns {
    rows: Vec<RobotRow>,
    eps: Vec<Episode>,
    planned: usize,
    paths: Vec<Vec<PathResult>>,
}

/// What the robot worlds add to `evaluate`'s report.
pub struct RobotWorlds {
    pub rows: Vec<RobotRow>,
    pub markdown: String,
    pub csv: String,
    pub svg: String,
    pub json: serde_json::Value,
}

fn run_kind(
    p: &Params,
    model: &Model,
    agent: &Agent,
    b: &Baselines,
    name: &str,
    stream: u64,
    tick: Ticker<'_>,
) -> KindRuns {
    let eps: Vec<Episode> = (0..p.runs).map(|i| episode(p, name, i)).collect();
    let runs = par_runs_sharded(p, stream, p.runs, tick, |i, _| {
        run_episode(agent, b, p, &eps[i])
    });
    let paths: Vec<Vec<PathResult>> = (0..VARIANTS.len())
        .map(|j| runs.iter().map(|r| r.0[j].clone()).collect())
        .collect();
    let rows = (VARIANTS.iter().zip(&paths))
        .map(|(v, column)| RobotRow {
            world: name.into(),
            controller: row_name(v.controller, model),
            key: v.controller.key().into(),
            subgoals: v.subgoals,
            motion: v.motion,
            sensing: Sensing::TrueGeometry,
            metrics: metrics(&eps, column, p),
        })
        .collect();
    KindRuns {
        rows,
        planned: runs.iter().filter(|r| r.1).count(),
        eps,
        paths,
    }
}

/// `p.runs` episodes of each kind of robot world (batches `runs1701`, `runs1702`).
pub fn run(
    p: &Params,
    model: &Model,
    agent: &Agent,
    b: &Baselines,
    tick: Ticker<'_>,
) -> RobotWorlds {
    let kinds: Vec<KindRuns> = KINDS
        .iter()
        .zip([1701, 1702])
        .map(|(name, stream)| run_kind(p, model, agent, b, name, stream, tick))
        .collect();
    let rows: Vec<RobotRow> = kinds.iter().flat_map(|k| k.rows.clone()).collect();
    let mut json = serde_json::json!({
        "episodes": p.runs,
        "settings": p.settings.robot_worlds,
        "rows": rows,
    });
    for (name, k) in KINDS.iter().zip(&kinds) {
        json[*name] = serde_json::json!({
            "planned": k.planned,
            "mean_draws": super::stats::mean(&k.eps.iter().map(|e| e.draws as f64).collect::<Vec<_>>()),
        });
    }
    RobotWorlds {
        markdown: markdown(p, &rows, &kinds),
        csv: csv(&rows),
        svg: figure(&kinds),
        json,
        rows,
    }
}

fn markdown(p: &Params, rows: &[RobotRow], kinds: &[KindRuns]) -> String {
    let s = &p.settings.robot_worlds;
    let mix = |k: &RobotWorldKind| {
        let m = k.mix;
        let parts = [
            (
                m.circles,
                format!(
                    "circles of radius {}–{}",
                    m.circle_radius[0], m.circle_radius[1]
                ),
            ),
            (
                m.boxes,
                format!(
                    "boxes of sides {}–{} (turned 0–90°)",
                    m.box_side[0], m.box_side[1]
                ),
            ),
            (
                m.walls,
                format!(
                    "thin walls of {}–{} (any direction)",
                    m.wall_length[0], m.wall_length[1]
                ),
            ),
        ];
        let what: Vec<String> = (parts.iter().filter(|(n, _)| n[1] > 0))
            .map(|(n, t)| format!("{}–{} {t}", n[0], n[1]))
            .collect();
        format!(
            "{}; world seeds {}–{}",
            what.join(", "),
            k.first_seed,
            k.first_seed + (p.runs as u64).saturating_sub(1)
        )
    };
    let planned: Vec<String> = KINDS
        .iter()
        .zip(kinds)
        .map(|(n, k)| format!("{n} {} of {}", k.planned, p.runs))
        .collect();
    let mut md = format!(
        "### Robot worlds (issue 22)\n\n\
         {} worlds of each kind in the 10 × 10 room (metres), whose four sides are walls the \
         robot sees: *clutter*: {}; *walls*: {}. A round body of radius {}: start and goal at \
         least {} beyond it from every obstacle and wall, at least {} apart, the straight line \
         between them blocked for the body, and the planner joining them {} beyond the body \
         (else the world is drawn again). Both controllers see the same obstacles, the true \
         geometry in the body's configuration space (every obstacle grown by the body, the \
         room shrunk by it). *Robot*: *step target*, it moves to each step's target, as in \
         the rows above (500 steps at most); *differential*, each step is a command every {} \
         s by the node's tracking law (src/robot/motion.rs: the speed capped at {} m/s, then \
         scaled by (cos e − cos e₀)/(1 − cos e₀) ≥ 0, ω = e / {} s within ±{} rad/s, e the \
         heading error, e₀ = {} rad: it turns in place first), within \
         accelerations of {} m/s² and {} rad/s², the goal reached within {} m, {} s at most \
         (*steps*: commands), the controller's own steps alone (no shield, no escape); \
         *differential, as the node*: the same robot driven as `reflex-nav node` drives it by \
         default, through the node's own code (src/robot/shielded_command.rs): the \
         path-finder's step with the model's escape after {} s without progress \
         (`escape_patience_s`), the tracking law's twist through the node's safety shield \
         (`safety_margin` {} beyond the body plus the stopping distance v² / 2 · {} m/s², \
         `safety_ttc_s` {} s, each twist checked over two periods; a slowed robot keeps its \
         turn rate where the slowed arc passes the shield). SPL's shortest path is the planner's route (A* on a 0.1 grid, \
         shortened by line of sight). *Subgoals*: as above, planned in the configuration \
         space (plans made: {}).\n\n\
         | world | robot | controller | subgoals | success | collision | timeout | SPL | length / d (successes) | min clearance (successes) | steps (successes) |\n\
         |---|---|---|---|---|---|---|---|---|---|---|\n",
        p.runs,
        mix(&s.clutter),
        mix(&s.walls),
        s.body_radius,
        s.endpoint_clearance,
        s.min_start_goal,
        s.free_margin,
        s.drive.period,
        s.drive.limits.max_speed,
        s.drive.heading_time_constant,
        s.drive.limits.max_angular,
        s.drive.rotate_in_place_angle,
        s.drive.limits.max_accel,
        s.drive.limits.max_angular_accel,
        s.drive.goal_tolerance,
        s.drive.time_limit,
        s.drive.node.escape_patience_s,
        s.drive.node.safety_margin,
        s.drive.node.max_decel,
        s.drive.node.safety_ttc_s,
        planned.join(", "),
    );
    for r in rows {
        let m = &r.metrics;
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {:.1} % | {:.1} % | {:.1} % | {:.3} | {:.3} | {:.3} | {:.1} |",
            r.world,
            motion_name(r.motion),
            r.controller,
            if r.subgoals { "yes" } else { "no" },
            100.0 * m.success,
            100.0 * m.collision,
            100.0 * m.timeout,
            m.spl,
            m.length_ratio,
            m.min_clearance,
            m.steps
        );
    }
    md.push_str("\nMin clearance is the body's (beyond its radius).\n\n");
    md.push_str(&targets(rows));
    md.push_str("\n![robot worlds]({dir}/evaluate-robot.svg)\n");
    md
}

fn motion_name(m: Motion) -> &'static str {
    match m {
        Motion::StepTarget => "step target",
        Motion::Differential => "differential",
        Motion::DifferentialNode => "differential, as the node",
    }
}

/// Issue 22's targets for the path-finder in each kind of world and robot.
fn targets(rows: &[RobotRow]) -> String {
    let mut md = String::from(
        "Issue 22's targets for the path-finder (true geometry):\n\n\
         | world | robot | target | measured | met |\n|---|---|---|---|---|\n",
    );
    let find = |w: &str, m: Motion, key: &str, sub: bool| {
        rows.iter()
            .find(|r| r.world == w && r.motion == m && r.key == key && r.subgoals == sub)
            .map(|r| r.metrics.clone())
            .unwrap_or_default()
    };
    let pct = |x: f64| format!("{:.1} %", 100.0 * x);
    for (w, m) in KINDS.iter().flat_map(|w| MOTIONS.map(|m| (*w, m))) {
        let pf = find(w, m, Controller::PathFinder.key(), false);
        let sg = find(w, m, Controller::PathFinder.key(), true);
        // The node's drive has no DWA row of its own: the DWA on the same robot's.
        let dwa_motion = if m == Motion::DifferentialNode {
            Motion::Differential
        } else {
            m
        };
        let dwa = find(w, dwa_motion, Controller::Dwa.key(), false);
        let n = sg.episodes as f64;
        let lines = [
            (
                "reactive: success ≥ 90 %",
                pct(pf.success),
                pf.success >= 0.9,
            ),
            (
                "reactive: collisions ≤ 2 %",
                pct(pf.collision),
                pf.collision <= 0.02,
            ),
            (
                "reactive: success ≥ the DWA controller's",
                format!("{} vs {}", pct(pf.success), pct(dwa.success)),
                pf.success >= dwa.success,
            ),
            (
                "subgoals: success ≥ 98 %",
                pct(sg.success),
                sg.success >= 0.98,
            ),
            (
                "subgoals: no collision",
                format!("{} of {}", (sg.collision * n).round(), n),
                sg.collision == 0.0,
            ),
        ];
        for (what, measured, ok) in lines {
            let met = if ok { "yes" } else { "no" };
            let _ = writeln!(
                md,
                "| {w} | {} | {what} | {measured} | {met} |",
                motion_name(m)
            );
        }
    }
    md
}

fn csv(rows: &[RobotRow]) -> String {
    let mut csv = String::from(
        "world,motion,controller,subgoals,sensing,episodes,success,collision,timeout,qo,length_ratio,min_clearance,spl,steps\n",
    );
    for r in rows {
        let m = &r.metrics;
        let _ = writeln!(
            csv,
            "{},{:?},{},{},{:?},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.2}",
            r.world,
            r.motion,
            r.controller,
            r.subgoals,
            r.sensing,
            m.episodes,
            m.success,
            m.collision,
            m.timeout,
            m.qo,
            m.length_ratio,
            m.min_clearance,
            m.spl,
            m.steps
        );
    }
    csv
}

/// The first two episodes of each kind: the path-finder's reactive path (by outcome) and
/// the DWA controller's (grey dashed).
fn figure(kinds: &[KindRuns]) -> String {
    let mut f =
        Figure::new("Robot worlds, reactive: path-finder (by outcome), sampling (grey dashed)");
    for (name, k) in KINDS.iter().zip(kinds) {
        for i in 0..k.eps.len().min(2) {
            let e = &k.eps[i];
            let w = &e.workspace;
            let mut panel = Panel::workspace(
                format!("{name}, seed {}", e.seed),
                w.room,
                &w.obstacles,
                w.goal,
            );
            panel.walls(&w.segments);
            let (ours, dwa) = (&k.paths[0][i], &k.paths[1][i]);
            panel.path(
                &ours.points,
                super::maps::outcome_colour(ours.outcome),
                false,
            );
            panel.path(&dwa.points, colour::ARROW, true);
            panel.start(e.start);
            panel.note(format!(
                "path-finder {:?}, sampling {:?}",
                ours.outcome, dwa.outcome
            ));
            f.panels.push(panel);
        }
    }
    f.legend(colour::GOAL, "path-finder reaches the goal")
        .legend(colour::COLLISION, "path-finder collides")
        .legend(colour::TIMEOUT, "path-finder 500 steps")
        .legend(colour::ARROW, "sampling (DWA/DWB kind)");
    f.render()
}
