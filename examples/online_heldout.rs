//! The models that on-line learning saved, judged alone on the evaluation's generator
//! (config/experiments.yaml `evaluate`, one start each) from workspace seed FIRST_SEED, COUNT
//! workspaces: goals, collisions and timeouts of each model's deterministic path (as
//! `reflex-nav run`). docs/online-learning.md uses the validation seeds 500000–500399.
//! `cargo run --release --example online_heldout -- FIRST_SEED COUNT MODEL...`
use reflex_nav::experiments::evaluate::spec_in;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::training::model::Model;
use reflex_nav::training::trainer::verify;
use reflex_nav::world::random_workspace::for_seed;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

fn main() -> anyhow::Result<()> {
    let a: Vec<String> = std::env::args().collect();
    anyhow::ensure!(
        a.len() >= 4,
        "usage: online_heldout FIRST_SEED COUNT MODEL..."
    );
    let (first, count): (u64, u64) = (a[1].parse()?, a[2].parse()?);
    let settings = Settings::default_file();
    let spec = spec_in(&settings.evaluate, Workspace::paper().room);
    let cases: Vec<_> = (first..first + count)
        .map(|s| for_seed(&spec, s).workspace)
        .collect();
    for path in &a[3..] {
        let agent = Model::load(Path::new(path))?.to_agent();
        let mut n = [0usize; 3];
        for ws in &cases {
            let o = verify(&agent, ws, ws.training_starts[0]).outcome;
            n[match o {
                Outcome::Goal => 0,
                Outcome::Collision => 1,
                Outcome::Timeout => 2,
            }] += 1;
        }
        println!(
            "{path}: goals {} collisions {} timeouts {} of {count}",
            n[0], n[1], n[2]
        );
    }
    Ok(())
}
