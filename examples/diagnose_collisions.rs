//! Classifies a model's reactive collisions on seeded random workspaces of `experiment
//! evaluate`'s generator (issue 9, Part 2: diagnose before changing). Use it on validation
//! seeds only, never on the evaluation's (1000000 and up):
//!
//! ```sh
//! cargo run --release --example diagnose_collisions -- config/models/general.yaml 500000 200
//! ```
//!
//! For every collision: the last step (from, to), what it hit, the five signals at `from`,
//! and a class: `wall`; `blocking-near` (the straight line to the goal runs through the hit
//! obstacle and its edge is within 1 of the robot: the paper's named failure); `blocking-far`
//! (through it, farther); `grazing` (the line to the goal misses the hit obstacle: the step
//! turned into it or clipped it). `step > clearance` says whether the step was longer than the
//! robot's distance to the nearest obstacle edge. The summary line also gives the mean SPL over
//! the episodes (success · shortest / max(length, shortest), the shortest path from the grid),
//! as `experiment evaluate` computes it.

use reflex_nav::experiments::evaluate::spec_in;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::encoding::encode;
use reflex_nav::pathfinder::paths::{Outcome, run_path};
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::{Circle, Point, Room};
use reflex_nav::world::random_workspace::for_seed;
use std::collections::BTreeMap;
use std::path::Path;

fn seg_dist(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let t = if ab.norm_squared() > 0.0 {
        ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

fn hit(from: Point, to: Point, obs: &[Circle], room: &Room) -> Option<usize> {
    obs.iter()
        .enumerate()
        .filter(|(_, o)| seg_dist(o.center, from, to) < o.radius)
        .min_by(|a, b| {
            let da = (a.1.center - from).norm() - a.1.radius;
            let db = (b.1.center - from).norm() - b.1.radius;
            da.total_cmp(&db)
        })
        .map(|(i, _)| i)
        .or(if room.contains(to) {
            None
        } else {
            Some(usize::MAX)
        })
}

/// A timeout's last 50 steps: `stalled` if they cover under 0.5 in all (tiny steps in front
/// of something), `looping` if they cover more but end within 0.5 of where they began.
fn timeout_class(points: &[Point]) -> &'static str {
    let tail = &points[points.len().saturating_sub(51)..];
    let walked: f64 = tail.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    let net = (tail[tail.len() - 1] - tail[0]).norm();
    if walked < 0.5 {
        "stalled"
    } else if net < 0.5 {
        "looping"
    } else {
        "wandering"
    }
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let model = Model::load(Path::new(
        args.get(1).map_or("config/models/general.yaml", |s| s),
    ))?;
    let first: u64 = args.get(2).map_or(Ok(500000), |s| s.parse())?;
    let n: u64 = args.get(3).map_or(Ok(200), |s| s.parse())?;
    let verbose = args.iter().any(|a| a == "-v");
    anyhow::ensure!(
        first + n <= 1_000_000 || first >= 1_000_200,
        "evaluation seeds 1000000-1000199 are held out"
    );
    let spec = spec_in(&Settings::default_file().evaluate, Room::PAPER);
    let agent = model.to_agent();
    let k = agent.constants.signals;
    let mut classes: BTreeMap<&str, usize> = BTreeMap::new();
    let mut timeouts: BTreeMap<&str, usize> = BTreeMap::new();
    let (mut goal, mut coll, mut longer) = (0, 0, 0);
    let mut spl = 0.0;
    for seed in first..first + n {
        let w = for_seed(&spec, seed);
        let ws = &w.workspace;
        let start = ws.training_starts[0];
        let r = run_path(&agent, ws, start, agent.constants.strategy.max_path_steps);
        goal += usize::from(r.outcome == Outcome::Goal);
        if r.outcome == Outcome::Goal {
            spl += w.shortest[0] / r.length.max(w.shortest[0]);
        }
        if r.outcome == Outcome::Timeout {
            *timeouts.entry(timeout_class(&r.points)).or_default() += 1;
            if verbose {
                let end = r.points[r.points.len() - 1];
                println!(
                    "seed {seed} timeout ({}): ends ({:.2},{:.2}), {:.2} from the goal",
                    timeout_class(&r.points),
                    end.x,
                    end.y,
                    (ws.goal - end).norm()
                );
            }
        }
        if r.outcome != Outcome::Collision {
            continue;
        }
        coll += 1;
        let m = r.points.len();
        let (from, to) = (r.points[m - 2], r.points[m - 1]);
        let s = encode(from, ws.goal, &ws.obstacles, &k);
        let clear = ws
            .obstacles
            .iter()
            .map(|o| (from - o.center).norm() - o.radius)
            .fold(f64::INFINITY, f64::min);
        let step = (to - from).norm();
        longer += usize::from(step > clear);
        let (class, what) = match hit(from, to, &ws.obstacles, &ws.room) {
            Some(usize::MAX) | None => ("wall", "wall".to_string()),
            Some(i) => {
                let o = ws.obstacles[i];
                let edge = (from - o.center).norm() - o.radius;
                let blocks = seg_dist(o.center, from, ws.goal) < o.radius;
                let c = match (blocks, edge < 1.0) {
                    (true, true) => "blocking-near",
                    (true, false) => "blocking-far",
                    (false, _) => "grazing",
                };
                (
                    c,
                    format!(
                        "obstacle ({:.2},{:.2}) r {:.2}, edge {:.2}",
                        o.center.x, o.center.y, o.radius, edge
                    ),
                )
            }
        };
        *classes.entry(class).or_default() += 1;
        if verbose {
            let d = (ws.goal - from).norm();
            let ang = (to - from).dot(&(ws.goal - from)) / (step * d).max(1e-12);
            println!(
                "seed {seed} step {} {class}: from ({:.2},{:.2}) step {step:.2} (cos to goal {ang:.2}) clearance {clear:.2}, d {d:.2}; {what}; signals ia {:.3} r {:.3} {:.3} {:.3} {:.3}",
                r.steps, from.x, from.y, s.ia, s.r[0], s.r[1], s.r[2], s.r[3]
            );
        }
    }
    println!(
        "seeds {first}..{}: goal {goal}, collisions {coll} (step longer than clearance: {longer}), SPL {:.3}; classes {classes:?}; timeouts {timeouts:?}",
        first + n - 1,
        spl / n.max(1) as f64
    );
    Ok(())
}
