//! Fig. 14 (§5.2.3): the trained path-finder in dynamic workspaces. A: every obstacle moves
//! north-west (towards the goal); B: the goal moves north-east. Objects move by their velocity
//! after every robot step (the simulator's convention), so the robot has always taken a step
//! before they move. The fixed panels use the settings' velocities; `--runs` random starts
//! with random speeds give the rates.

use super::maps::{Rates, grid_points, outcome_colour, path_legend, path_with, valid_starts};
use super::settings::DynamicSettings;
use super::{OutFile, Params, Report, Ticker, par_runs_sharded};
use crate::figures::svg::{Figure, Panel, colour};
use crate::pathfinder::agent::Agent;
use crate::pathfinder::paths::{Outcome, PathResult};
use crate::training::model::Model;
use crate::world::geometry::{Circle, Point};
use crate::world::workspace::Workspace;
use rand::RngExt;
use std::fmt::Write;

/// Panel A's workspace: obstacles moving with velocity `v`.
pub fn moving_obstacles(base: &Workspace, v: Point) -> Workspace {
    let mut ws = base.clone();
    ws.name = "obstacles moving".into();
    for o in ws.obstacles.iter_mut() {
        o.velocity = v;
    }
    ws
}

/// Panel B's workspace: the goal starting at `g` and moving with velocity `v`.
pub fn moving_goal(base: &Workspace, g: Point, v: Point) -> Workspace {
    let mut ws = base.clone();
    ws.name = "goal moving".into();
    ws.goal = g;
    ws.goal_velocity = v;
    ws
}

/// Rates of dynamic paths: the goal is "reached" when the robot caught the moving goal; qo is
/// not meaningful when the goal moves and is judged against the start–goal distance at t = 0.
fn rates(ws: &Workspace, agent: &Agent, paths: &[(Point, PathResult)]) -> Rates {
    Rates::of(ws, agent, paths)
}

fn unit(v: [f64; 2]) -> Point {
    let p = Point::new(v[0], v[1]);
    let n = p.norm();
    if n > 0.0 { p / n } else { p }
}

/// Fig. 14 and the random runs.
pub fn run(p: &Params, model: &Model, tick: Ticker<'_>) -> Report {
    let agent = model.to_agent();
    let d = &p.settings.dynamic;
    let base = &p.workspace;
    let vo = Point::new(d.obstacle_velocity[0], d.obstacle_velocity[1]);
    let g0 = Point::new(d.goal_start[0], d.goal_start[1]);
    let vg = Point::new(d.goal_velocity[0], d.goal_velocity[1]);
    let wa = moving_obstacles(base, vo);
    let wb = moving_goal(base, g0, vg);
    let mut figure =
        Figure::new("Fig. 14: (a) obstacles moving north-west, (b) goal moving north-east");
    let mut md = intro(d, vo, g0, vg);
    let mut json = Vec::new();
    let mut csv = String::from("panel,set,paths,goal,qo,acceptable,collision,timeout\n");
    for (pi, (label, ws)) in [("(a) obstacles moving", &wa), ("(b) goal moving", &wb)]
        .into_iter()
        .enumerate()
    {
        let starts = valid_starts(ws, p);
        let paths: Vec<(Point, PathResult)> = starts
            .iter()
            .map(|s| (*s, path_with(&agent, ws, *s, None)))
            .collect();
        let fixed = rates(ws, &agent, &paths);
        figure.panels.push(panel(label, ws, &paths, &fixed));
        let moving = Moving::of(pi, base, d);
        let random = random_runs(p, &agent, &moving, tick);
        let rr: Vec<Rates> = random
            .iter()
            .map(|(speed, s, r)| rates(&moving.world(*speed), &agent, &[(*s, r.clone())]))
            .collect();
        let pooled = Rates::pool(&rr);
        let reached = random
            .iter()
            .filter(|(_, _, r)| r.outcome == Outcome::Goal)
            .count();
        let _ = writeln!(md, "| {label} | the training starts | {}", fixed.md_cells());
        let _ = writeln!(
            md,
            "| {label} | {} random starts and speeds | {}",
            p.runs,
            pooled.md_cells()
        );
        for (set, r) in [("training starts", &fixed), ("random", &pooled)] {
            let _ = writeln!(
                csv,
                "{pi},{set},{},{:.4},{:.4},{:.4},{:.4},{:.4}",
                r.paths, r.goal, r.qo, r.acceptable, r.collision, r.timeout
            );
        }
        json.push(serde_json::json!({"panel": label, "training_starts": fixed, "random": pooled, "random_reached": reached}));
    }
    path_legend(&mut figure);
    md.push_str(
        "\nqo is judged against the start–goal distance at the start, so with a moving goal it \
         only says the path was short and clear.\n\n![Fig. 14]({dir}/fig14.svg)\n",
    );
    Report {
        name: "dynamic".into(),
        json: serde_json::json!({"panels": json, "runs": p.runs}),
        markdown: md,
        files: vec![
            OutFile {
                name: "fig14.svg".into(),
                contents: figure.render(),
            },
            OutFile {
                name: "dynamic.csv".into(),
                contents: csv,
            },
        ],
    }
}

/// The text above Fig. 14's table, and its header.
fn intro(d: &DynamicSettings, vo: Point, g0: Point, vg: Point) -> String {
    let mut md = String::new();
    let _ = writeln!(
        md,
        "The trained path-finder, no learning. (a) every obstacle moves by ({}, {}) per step; \
         (b) the goal starts at ({}, {}) and moves by ({}, {}) per step. Random runs: a random \
         start and a speed drawn from [{}, {}] (obstacles) or [{}, {}] (goal) units per step in \
         the same direction. The goal counts as caught when the robot ends a step within \
         goal_ε of where the goal has moved to; the path-finder steps to where it sees the goal \
         (no prediction, as the paper notes), so a goal faster than goal_ε per step is never \
         caught and we keep it slower.\n\n\
         | panel | paths from | {}\n|---|---|---|---|---|---|---|---|",
        vo.x,
        vo.y,
        g0.x,
        g0.y,
        vg.x,
        vg.y,
        d.random_speed[0],
        d.random_speed[1],
        d.random_goal_speed[0],
        d.random_goal_speed[1],
        super::maps::RATES_HEADER
    );
    md
}

/// One panel of Fig. 14: the paths from the training starts, where things started (solid)
/// and where they were at the end of the longest path (dashed).
fn panel(label: &str, ws: &Workspace, paths: &[(Point, PathResult)], fixed: &Rates) -> Panel {
    let mut panel = Panel::new(label, ws.room);
    let longest = paths.iter().map(|(_, r)| r.steps).max().unwrap_or(0) as f64;
    for o in &ws.obstacles {
        panel.obstacle(o, false);
        if o.velocity != Point::zeros() {
            let end = Circle::new(
                o.center.x + o.velocity.x * longest,
                o.center.y + o.velocity.y * longest,
                o.radius,
            );
            panel.path(&[o.center, end.center], "#888888", true);
            panel.obstacle(&end, true);
        }
    }
    panel.goal(ws.goal);
    if ws.goal_velocity != Point::zeros() {
        let end = ws.goal + ws.goal_velocity * longest;
        panel.path(&[ws.goal, end], colour::GOAL_MARK, true);
        panel.dot(end, 4.0, colour::GOAL_MARK);
    }
    for (s, r) in paths {
        panel.path(&r.points, outcome_colour(r.outcome), false);
        panel.start(*s);
    }
    panel.note(format!(
        "goal {:.0} %, collisions {:.0} % of {} starts",
        100.0 * fixed.goal,
        100.0 * fixed.collision,
        fixed.paths
    ));
    panel.note("dashed: positions after the longest path");
    panel
}

/// Panel `pi`'s moving workspace: 0 moves the obstacles, 1 the goal.
struct Moving<'a> {
    pi: usize,
    base: &'a Workspace,
    g0: Point,
    /// The unit direction of the motion.
    dir: Point,
    /// The random runs' speeds are drawn from this range.
    speeds: [f64; 2],
}

impl Moving<'_> {
    fn of<'a>(pi: usize, base: &'a Workspace, d: &DynamicSettings) -> Moving<'a> {
        let g0 = Point::new(d.goal_start[0], d.goal_start[1]);
        let (v, speeds) = if pi == 0 {
            (d.obstacle_velocity, d.random_speed)
        } else {
            (d.goal_velocity, d.random_goal_speed)
        };
        Moving {
            pi,
            base,
            g0,
            dir: unit(v),
            speeds,
        }
    }

    /// The moving workspace of a random speed (rebuilt from the speed, so that a run's
    /// result is only numbers and can be recorded for `--shard`).
    fn world(&self, speed: f64) -> Workspace {
        if self.pi == 0 {
            moving_obstacles(self.base, self.dir * speed)
        } else {
            moving_goal(self.base, self.g0, self.dir * speed)
        }
    }
}

/// `p.runs` random runs: a random speed, then a random start on a 0.25 grid of the moving
/// workspace (its path's points dropped: only numbers, for `--shard`).
fn random_runs(
    p: &Params,
    agent: &Agent,
    m: &Moving<'_>,
    tick: Ticker<'_>,
) -> Vec<(f64, Point, PathResult)> {
    par_runs_sharded(p, 1500 + m.pi as u64, p.runs, tick, |_, rng| {
        let speed = rng.random_range(m.speeds[0]..m.speeds[1]);
        let w = m.world(speed);
        let cands = grid_points(
            &w,
            0.25,
            p.settings.map.min_start_clearance,
            p.settings.map.min_goal_distance,
        );
        let s = if cands.is_empty() {
            Point::new(m.base.room.x0 + 1.0, m.base.room.y0 + 1.0)
        } else {
            cands[rng.random_range(0..cands.len())]
        };
        let mut r = path_with(agent, &w, s, None);
        r.points.clear();
        (speed, s, r)
    })
}
