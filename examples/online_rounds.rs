//! On-line learning (Fig. 5 across episodes, src/training/online_learning.rs) without DDS: rounds of
//! every training start of a workspace, each episode in the core simulator (no shield),
//! from a model file. Prints per round the goals and qo-paths, and the best model's; at the
//! end the goals per round and from how many starts the best model (the one `~/save_model`
//! writes) reaches the goal on its own.
//! `cargo run --release --example online_rounds -- MODEL WORKSPACE ROUNDS SEED [STOCHASTIC_EPISODES
//! [SIGMA_INITIAL]]` (the last two override `online_stochastic_episodes`, `online_sigma_initial`;
//! `QUIET=1` prints only the end; `SAVE=FILE` writes the best model; `NOTES=1` prints why each
//! refused candidate was refused).
use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::rng::seeded;
use reflex_nav::training::model::Model;
use reflex_nav::training::online_learning::{OnlineConfig, OnlineLearner, simulate_episode};
use reflex_nav::training::trainer::verify;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

/// From how many of `ws`'s training starts `ag`, driving alone, reaches the goal, and by how
/// many qo-paths (one path per start).
fn starts(ag: &Agent, ws: &Workspace) -> (usize, usize) {
    let paths = ws.training_starts.iter().map(|s| verify(ag, ws, *s));
    paths.fold((0, 0), |(g, q), p| {
        let goal = p.outcome == reflex_nav::pathfinder::paths::Outcome::Goal;
        (
            g + usize::from(goal),
            q + usize::from(p.qo(&ag.constants.criteria)),
        )
    })
}

fn main() -> anyhow::Result<()> {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 5 {
        anyhow::bail!(
            "usage: online_rounds MODEL WORKSPACE ROUNDS SEED [STOCHASTIC_EPISODES [SIGMA_INITIAL]]"
        );
    }
    let model = Model::load(Path::new(&a[1]))?;
    let ws = Workspace::load(Path::new(&a[2]))?;
    let rounds: usize = a[3].parse()?;
    let mut rng = seeded(a[4].parse()?);
    let agent = model.to_agent();
    let qo = |ag: &Agent| starts(ag, &ws).1;
    println!(
        "start model: {} qo of {}",
        qo(&agent),
        ws.training_starts.len()
    );
    let mut cfg = OnlineConfig::default();
    if let Some(v) = a.get(5) {
        cfg.stochastic_episodes = v.parse()?;
    }
    if let Some(v) = a.get(6) {
        cfg.sigma_initial = v.parse()?;
    }
    let reached = |ag: &Agent| starts(ag, &ws).0;
    let first_goals = reached(&agent);
    let mut l = OnlineLearner::new(agent, cfg);
    let mut per_round = Vec::new();
    for r in 1..=rounds {
        let mut line = String::new();
        let mut goals = 0;
        for s in &ws.training_starts {
            let e = simulate_episode(&mut l, &ws, *s, &mut rng);
            goals += usize::from(e.ending == reflex_nav::training::online_learning::Ending::Goal);
            line += &format!(" {:?}/{:?}/{}", e.phase, e.ending, e.steps);
        }
        per_round.push(goals);
        if std::env::var("NOTES").is_ok() {
            for n in l
                .take_notes()
                .iter()
                .filter(|n| n.contains("best model stays"))
            {
                println!("  {n}");
            }
        }
        if std::env::var("QUIET").is_err() {
            println!(
                "round {r}: goals {goals}, best model qo {}:{line}",
                qo(l.best())
            );
        }
    }
    println!(
        "goals per round {per_round:?}; best model reaches the goal from {} of {} (the first model: {first_goals})",
        reached(l.best()),
        ws.training_starts.len()
    );
    let paper = Workspace::paper();
    println!(
        "on the paper workspace's 14 starts (goal, qo): first model {:?}, best model {:?}",
        starts(&model.to_agent(), &paper),
        starts(l.best(), &paper)
    );
    println!("end: best model qo {} {:?}", qo(l.best()), l.stats());
    if let Ok(out) = std::env::var("SAVE") {
        let m = Model::from_agent(l.best(), model.seed, model.training.clone());
        m.save(Path::new(&out))?;
    }
    Ok(())
}
