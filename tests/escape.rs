//! The escape from sinks and cycles (issue 24, `strategy.escape`, src/pathfinder/escape.rs):
//! the default model drives with it, the paper's model does not, and a path that the
//! path-finder alone ends stuck in (a timeout) reaches the goal with it.

use reflex_nav::experiments::Params;
use reflex_nav::experiments::evaluate::episode;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::pathfinder::escape::EscapeParams;
use reflex_nav::pathfinder::paths::{Outcome, run_path};
use reflex_nav::training::model::Model;
use std::path::Path;

fn model(name: &str) -> Model {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("config/models")
        .join(name);
    Model::load(&p).expect("shipped model")
}

#[test]
fn the_paper_model_has_no_escape_and_the_default_model_has_the_validated_one() {
    assert_eq!(model("paper.yaml").constants.strategy.escape, None);
    assert_eq!(
        model("general.yaml").constants.strategy.escape,
        Some(EscapeParams::default())
    );
}

/// Validation workspaces (seeds 500000 and up, never the evaluation's): the first episode
/// in which the default model alone times out (a sink or a cycle) reaches the goal with
/// the escape, and no episode that reached the goal without it collides with it.
#[test]
fn the_default_model_stuck_in_a_sink_gets_out_with_the_escape() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut p = Params::paper(1, 1);
    p.settings = Settings::load(&root.join("config/experiments.yaml")).expect("settings");
    p.settings.evaluate.first_seed = 500_000;
    let with = model("general.yaml").to_agent();
    let mut alone = with.clone();
    alone.constants.strategy.escape = None;
    let max = with.constants.strategy.max_path_steps;
    let mut freed = 0;
    for i in 0..60 {
        let e = episode(&p, i);
        let a = run_path(&alone, &e.workspace, e.start, max).outcome;
        let w = run_path(&with, &e.workspace, e.start, max).outcome;
        if a == Outcome::Goal {
            assert_ne!(
                w,
                Outcome::Collision,
                "episode {i}: the escape made a collision"
            );
        }
        if a == Outcome::Timeout {
            assert_eq!(w, Outcome::Goal, "episode {i}: still stuck with the escape");
            freed += 1;
        }
    }
    assert!(freed >= 1, "no stuck episode among the first 60 to free");
}
