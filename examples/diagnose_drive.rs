//! Classifies the failures of `experiment evaluate`'s robot-world rows *differential, as the
//! node* (issue 22: diagnose before changing). Use it on validation world seeds only (a
//! settings file whose `robot_worlds.*.first_seed` differ from the shipped ones), never on
//! the evaluation's:
//!
//! ```sh
//! cargo run --release --example diagnose_drive -- SETTINGS.yaml config/models/general.yaml 100
//! ```
//!
//! Each failure's line: world, seed, outcome, and over its last 10 s the ticks the shield
//! held the robot, the ticks it changed the command, the ticks the escape followed a
//! boundary, the distance driven and the net displacement, and the speed and turn rate at the
//! end (a collision: at the hit). The episode is driven by the same functions as the rows
//! (`shielded_command::command`, the model's escape in the node's ticks). `TRACE=SEED` prints
//! that world's ticks once a second.

use reflex_nav::experiments::Params;
use reflex_nav::experiments::evaluate_robot::{KINDS, episode};
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::escape::{Escape, EscapeAction, EscapeParams};
use reflex_nav::robot::safety_shield::StepAction;
use reflex_nav::robot::shielded_command::command;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::simulated_world::{Drive, Event, World};
use std::path::Path;

/// One tick's record.
struct Tick {
    at: Point,
    held: bool,
    changed: bool,
    following: bool,
    v: f64,
    w: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let settings = Settings::load(Path::new(&args[1]))?;
    let model = Model::load(Path::new(&args[2]))?;
    let n: usize = args[3].parse()?;
    let agent = model.to_agent();
    let mut p = Params::paper(n, 1);
    p.settings = settings;
    let r = p.settings.robot_worlds;
    let cp = r.drive.command_params(true);
    let esc = agent.constants.strategy.escape.and_then(|m| {
        EscapeParams::in_ticks(m, r.drive.node.escape_patience_s, 1.0 / r.drive.period)
    });
    for name in KINDS {
        let mut counts = [0usize; 3];
        for i in 0..n {
            let e = episode(&p, name, i);
            let seen = e.workspace.grown_by(r.body_radius);
            let mut w = World::new(
                e.workspace.clone(),
                e.start,
                Drive::Differential,
                r.drive.period,
                r.drive.goal_tolerance,
            );
            w.body = r.body_radius;
            w.limits = Some(r.drive.limits);
            let mut escape = esc.map(Escape::new);
            let mut ticks = Vec::new();
            let mut outcome = "timeout";
            let limit = (r.drive.time_limit / r.drive.period).ceil() as usize;
            for _ in 0..limit {
                let goal = seen.goal;
                let proposed = agent.decide_step(w.position, goal, seen.scene());
                let (step, action) = match escape.as_mut() {
                    Some(x) => x.step(w.position, goal, seen.scene(), &seen.room, proposed),
                    None => (proposed, EscapeAction::Reflex),
                };
                let c = command(
                    &cp,
                    w.position,
                    w.heading,
                    step,
                    w.twist,
                    seen.scene(),
                    &seen.room,
                );
                let a = c.shielded.map(|s| s.action);
                ticks.push(Tick {
                    at: w.position,
                    held: a == Some(StepAction::Held),
                    changed: a == Some(StepAction::Changed),
                    following: action != EscapeAction::Reflex,
                    v: w.twist.vx,
                    w: w.twist.wz,
                });
                match w.integrate(c.velocity, r.drive.period) {
                    Event::Moving => continue,
                    Event::Collision => outcome = "collision",
                    Event::GoalReached => outcome = "goal",
                }
                break;
            }
            counts[match outcome {
                "goal" => 0,
                "collision" => 1,
                _ => 2,
            }] += 1;
            if std::env::var("TRACE").is_ok_and(|t| t == e.seed.to_string()) {
                for (k, t) in ticks.iter().enumerate().step_by(10) {
                    println!(
                        "  t {:.1} ({:.2}, {:.2}) follow {} held {} changed {} v {:.2} w {:.2} d {:.2}",
                        k as f64 * r.drive.period,
                        t.at.x,
                        t.at.y,
                        t.following,
                        t.held,
                        t.changed,
                        t.v,
                        t.w,
                        (seen.goal - t.at).norm()
                    );
                }
            }
            if outcome != "goal" {
                report(name, e.seed, outcome, &ticks, w.position, seen.goal);
            }
        }
        println!(
            "{name}: goal {} collision {} timeout {}",
            counts[0], counts[1], counts[2]
        );
    }
    Ok(())
}

fn report(name: &str, seed: u64, outcome: &str, ticks: &[Tick], end: Point, goal: Point) {
    let tail = &ticks[ticks.len().saturating_sub(100)..];
    let count = |f: &dyn Fn(&Tick) -> bool| tail.iter().filter(|t| f(t)).count();
    let driven: f64 = tail.windows(2).map(|p| (p[1].at - p[0].at).norm()).sum();
    let net = (end - tail[0].at).norm();
    let last = &ticks[ticks.len() - 1];
    println!(
        "{name} {seed} {outcome}: last {} ticks held {} changed {} following {}; driven {driven:.2} net {net:.2}; end v {:.2} w {:.2}; at ({:.2}, {:.2}) goal ({:.2}, {:.2}) {:.2} away",
        tail.len(),
        count(&|t| t.held),
        count(&|t| t.changed),
        count(&|t| t.following),
        last.v,
        last.w,
        end.x,
        end.y,
        goal.x,
        goal.y,
        (goal - end).norm()
    );
}
