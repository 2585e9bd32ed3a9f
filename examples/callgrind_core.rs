//! A fixed amount of core work for instruction counting, which does not depend on the load:
//!
//! ```sh
//! cargo build --release --example callgrind_core
//! valgrind --tool=callgrind target/release/examples/callgrind_core learn 20000
//! ```
//!
//! Modes: `learn` (two-layer learning steps along stochastic paths from (3, 3), as training
//! runs them), `hidden` (the same with the shipped hidden-layer model), `decide` (encode +
//! deterministic forward pass at the paper's 3 obstacles, with the critic's evaluation a
//! decision carries), `step` (the same without the critic: `Agent::decide_step`), `grid` (Table 3's work: Fig. 5
//! from (3, 3) for each of the 25 versions, each run cut at N steps; prints the steps
//! taken). Run it with N and 2N and divide the difference of the totals by the difference of
//! the steps printed: the per-step cost without the set-up.

use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::network::Units;
use reflex_nav::pathfinder::paths::{Learning, PathOptions, generate_path};
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng::seeded;
use reflex_nav::training::model::Model;
use reflex_nav::training::trainer::train_single_start;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::hint::black_box;

fn shipped() -> Agent {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(reflex_nav::training::model::SHIPPED_MODEL);
    Model::load(&p)
        .map(|m| m.to_agent())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// `n` learning steps along stochastic paths from (3, 3) (paths of at most 500 steps).
fn learn(agent: &mut Agent, n: usize) -> usize {
    let ws = Workspace::paper();
    let mut rng = seeded(2);
    let mut done = 0;
    while done < n {
        let opts = PathOptions {
            units: Units::Stochastic,
            learning: Learning::Immediate,
            record: false,
            max_steps: 500.min(n - done),
        };
        done += generate_path(agent, &ws, Point::new(3.0, 3.0), opts, &mut rng)
            .0
            .steps;
    }
    done
}

/// Fig. 5 from (3, 3) for each of the 25 versions (seeds 1..=25), each run cut at `n` steps:
/// Table 3's kind of work (both phases, every version's rule), whatever its mix.
fn grid(n: u64) -> u64 {
    let mut k = Constants::paper();
    k.strategy.max_run_steps = n;
    let ws = Workspace::paper();
    Version::all()
        .zip(1..)
        .map(|(v, seed)| {
            train_single_start(&ws, Point::new(3.0, 3.0), v, k, &mut seeded(seed))
                .1
                .steps
        })
        .sum()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("learn", String::as_str);
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    match mode {
        "learn" => {
            let mut a = Agent::fresh(Version::BEST, Constants::paper(), &mut seeded(1));
            println!("{}", learn(&mut a, n));
        }
        "hidden" => {
            let mut a = shipped();
            println!("{}", learn(&mut a, n));
        }
        "decide" => {
            let a = shipped();
            let two = Agent::fresh(Version::BEST, Constants::paper(), &mut seeded(1));
            let ws = Workspace::paper();
            let hidden_too = args.get(3).is_some_and(|s| s == "hidden");
            let agent = if hidden_too { &a } else { &two };
            let mut acc = 0.0;
            for i in 0..n {
                let robot = Point::new(3.0 + (i % 7) as f64 * 0.01, 3.0);
                acc += agent
                    .decide(black_box(robot), ws.goal, &ws.obstacles)
                    .target
                    .x;
            }
            println!("{acc}");
        }
        "step" => {
            let a = shipped();
            let two = Agent::fresh(Version::BEST, Constants::paper(), &mut seeded(1));
            let ws = Workspace::paper();
            let hidden_too = args.get(3).is_some_and(|s| s == "hidden");
            let agent = if hidden_too { &a } else { &two };
            let mut acc = 0.0;
            for i in 0..n {
                let robot = Point::new(3.0 + (i % 7) as f64 * 0.01, 3.0);
                acc += agent
                    .decide_step(black_box(robot), ws.goal, &ws.obstacles)
                    .x;
            }
            println!("{acc}");
        }
        "grid" => println!("{}", grid(n as u64)),
        _ => eprintln!("modes: learn N | hidden N | decide N [hidden] | step N [hidden] | grid N"),
    }
}
