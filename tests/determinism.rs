//! D14: the same seed and build give bit-identical training and paths; other seeds differ.

use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::network::Principle;
use reflex_nav::pathfinder::paths::run_path;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng::seeded;
use reflex_nav::training::model::{Model, TrainingRecord};
use reflex_nav::training::trainer::{
    IncrementalOptions, Quiet, train_incremental, train_single_start,
};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;

fn single(seed: u64) -> (String, Vec<Point>) {
    let ws = Workspace::paper();
    let (agent, stats) = train_single_start(
        &ws,
        Point::new(3.0, 3.0),
        Version::BEST,
        Constants::paper(),
        &mut seeded(seed),
    );
    let m = Model::from_agent(
        &agent,
        seed,
        TrainingRecord {
            single: Some(stats),
            ..Default::default()
        },
    );
    let path = run_path(&agent, &ws, Point::new(3.0, 3.0), 500).points;
    (m.to_yaml().unwrap_or_default(), path)
}

#[test]
fn same_seed_same_bytes_different_seed_different_run() {
    let a = single(11);
    let b = single(11);
    assert_eq!(a.0, b.0, "model files must be identical byte for byte");
    assert_eq!(a.1, b.1);
    let c = single(12);
    assert_ne!(a.0, c.0);
}

#[test]
fn incremental_training_is_reproducible() {
    // A small workspace copy: two unobstructed starts and one obstructed, small budgets.
    let mut ws = Workspace::paper();
    ws.training_starts = vec![
        Point::new(1.0, 9.0),
        Point::new(9.0, 1.0),
        Point::new(3.0, 3.0),
    ];
    let mut c = Constants::paper();
    c.incremental.max_run_steps = 200_000;
    let opts = IncrementalOptions {
        principle: Principle::ExtensionHomogeneity,
        first_phase_only: false,
    };
    let run = || {
        let (agent, stats) =
            train_incremental(&ws, Version::BEST, c, opts, &mut seeded(5), &mut Quiet);
        Model::from_agent(
            &agent,
            5,
            TrainingRecord {
                incremental: Some(stats),
                ..Default::default()
            },
        )
        .to_yaml()
        .unwrap_or_default()
    };
    assert_eq!(run(), run());
}
