//! Does on-line learning repair what the model fails? (issue 24 part 2; docs/online-learning.md.)
//! Draws workspaces of the evaluation's generator with 4 starts each (config/experiments.yaml
//! `evaluate`, `starts: 4`), seeds FIRST_SEED and up, and keeps the first COUNT where MODEL's
//! deterministic path fails (collision or step limit) from exactly one start; in each, on-line
//! learning drives ROUNDS rounds of the 4 starts in the core simulator (as `reflex-nav demo
//! --learning --rounds ROUNDS --workspace W` does over DDS, without the shield), with
//! `relearn_steps` RELEARN, learning seed LEARN_SEED; then judges the best model (the saved one)
//! alone. Prints one line per workspace and the totals; `OUT=DIR` writes each workspace
//! (ws-SEED.yaml) and saved model (learned-SEED.yaml) there.
//! `cargo run --release --example online_repair -- MODEL FIRST_SEED COUNT ROUNDS RELEARN [LEARN_SEED]`
use reflex_nav::experiments::evaluate::spec_in;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::rng::seeded;
use reflex_nav::training::model::Model;
use reflex_nav::training::online_learning::{
    Ending, OnlineConfig, OnlineLearner, simulate_episode,
};
use reflex_nav::training::trainer::verify;
use reflex_nav::world::random_workspace::for_seed;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

fn goals(ag: &Agent, ws: &Workspace) -> Vec<bool> {
    let ok = |s: &_| verify(ag, ws, *s).outcome == Outcome::Goal;
    ws.training_starts.iter().map(ok).collect()
}

/// The per-round goals: [all starts, the failing start].
fn rounds(
    l: &mut OnlineLearner,
    ws: &Workspace,
    n: usize,
    failing: usize,
    seed: u64,
) -> Vec<[usize; 2]> {
    let mut rng = seeded(seed);
    (0..n)
        .map(|_| {
            let mut r = [0, 0];
            for (i, s) in ws.training_starts.iter().enumerate() {
                let g = usize::from(simulate_episode(l, ws, *s, &mut rng).ending == Ending::Goal);
                r[0] += g;
                r[1] += if i == failing { g } else { 0 };
            }
            r
        })
        .collect()
}

fn main() -> anyhow::Result<()> {
    let a: Vec<String> = std::env::args().collect();
    anyhow::ensure!(
        a.len() >= 6,
        "usage: online_repair MODEL FIRST_SEED COUNT ROUNDS RELEARN [LEARN_SEED]"
    );
    let model = Model::load(Path::new(&a[1]))?;
    let (first, count, nrounds): (u64, usize, usize) =
        (a[2].parse()?, a[3].parse()?, a[4].parse()?);
    let relearn: u64 = a[5].parse()?;
    let learn_seed: u64 = a.get(6).map_or(Ok(1), |s| s.parse())?;
    let out = std::env::var("OUT").ok();
    let settings = Settings::default_file();
    let mut spec = spec_in(&settings.evaluate, Workspace::paper().room);
    spec.starts = 4;
    let agent = model.to_agent();
    let (mut found, mut repaired, mut others_kept, mut never_below) = (0, 0, 0, 0);
    let mut seed = first;
    while found < count {
        let ws = for_seed(&spec, seed).workspace;
        seed += 1;
        let before = goals(&agent, &ws);
        if before.iter().filter(|g| !**g).count() != 1 {
            continue;
        }
        found += 1;
        let failing = before.iter().position(|g| !*g).unwrap_or(0);
        let cfg = OnlineConfig {
            relearn_steps: relearn,
            room: Some(ws.room),
            ..OnlineConfig::default()
        };
        let mut l = OnlineLearner::new(agent.clone(), cfg);
        let per_round = rounds(&mut l, &ws, nrounds, failing, learn_seed);
        if std::env::var("NOTES").is_ok() {
            for n in l.take_notes().iter().filter(|n| n.contains("re-learnt")) {
                println!("  {n}");
            }
        }
        let after = goals(l.best(), &ws);
        let fixed = after[failing];
        let kept = (0..4).all(|i| i == failing || after[i] || !before[i]);
        let below = per_round.iter().any(|r| r[0] < per_round[0][0]);
        repaired += usize::from(fixed);
        others_kept += usize::from(kept);
        never_below += usize::from(!below);
        let totals: Vec<usize> = per_round.iter().map(|r| r[0]).collect();
        let at_failing: Vec<usize> = per_round.iter().map(|r| r[1]).collect();
        println!(
            "seed {} start {failing}: goals per round {totals:?}, failing start {at_failing:?}; saved model alone: failing start {}, others kept {kept}; relearn runs {} steps {} promotions {}, on-line promotions {}",
            seed - 1,
            if fixed { "goal" } else { "fails" },
            l.stats().relearn_runs,
            l.stats().relearn_steps,
            l.stats().relearn_promotions,
            l.stats().promotions,
        );
        if let Some(dir) = &out {
            std::fs::create_dir_all(dir)?;
            std::fs::write(format!("{dir}/ws-{}.yaml", seed - 1), ws.to_yaml())?;
            let m = Model::from_agent(l.best(), model.seed, model.training.clone());
            m.save(Path::new(&format!("{dir}/learned-{}.yaml", seed - 1)))?;
        }
    }
    println!(
        "{found} workspaces (seeds {first}–{}): repaired {repaired}, others kept {others_kept}, no round below round 1 {never_below}",
        seed - 1
    );
    Ok(())
}
