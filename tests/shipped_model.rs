//! The shipped model (`config/models/paper.yaml`) does what its statistics claim.

use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::training::model::{Model, PAPER_MODEL};
use reflex_nav::training::trainer::{start_criteria, verify};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

#[test]
fn shipped_model_produces_the_qo_paths_its_statistics_claim() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(PAPER_MODEL);
    let model = Model::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.version.to_string(), "4,5");
    assert!(
        model.generator.hidden.is_some(),
        "§5.2's second path-finder has a hidden layer"
    );
    let stats = model
        .training
        .incremental
        .clone()
        .unwrap_or_else(|| panic!("no incremental statistics"));
    let ws = Workspace::paper();
    assert_eq!(stats.starts.len(), ws.training_starts.len());
    let agent = model.to_agent();
    let mut qo = 0;
    for s in &stats.starts {
        let start = Point::new(s.start[0], s.start[1]);
        let crit = start_criteria(&ws, start, &model.constants);
        let p = verify(&agent, &ws, start);
        assert_eq!(p.qo(&crit), s.qo, "start {:?}", s.start);
        assert_eq!(p.outcome, s.outcome);
        assert_eq!(
            p.length, s.length,
            "bit-identical replay of the recorded path"
        );
        qo += usize::from(p.qo(&crit));
    }
    assert_eq!(qo, stats.qo_starts);
    // Issue 9's target for the median seed of 1–5 (the seed rule of README's shipped-model
    // section): qo-paths from at least 12 of the 14 starts, at most 2× the paper's 77,315.
    assert_eq!(model.seed, 2, "the median seed of 1–5 by total steps");
    assert!(qo >= 12, "{qo} of {} training starts", stats.starts.len());
    assert!(
        stats.total_steps <= 2 * 77_315,
        "{} steps",
        stats.total_steps
    );
    assert!(stats.phase1_steps < stats.total_steps);
    // Judged as an outside program would (goal within goal_ε, length < 1.15·d, clearance
    // > 0.2 for every start): at least as many.
    let loose = stats
        .starts
        .iter()
        .filter(|s| {
            let p = verify(&agent, &ws, Point::new(s.start[0], s.start[1]));
            p.outcome == Outcome::Goal
                && p.length < 1.15 * p.start_distance
                && p.min_clearance > 0.2
        })
        .count();
    assert!(loose >= qo);
    // The seed rule's model (README, "The paper model"): judged so, every one of the 14
    // starts has a path, (1, 5) and (5, 1) (the paper's unhandled case) included; by §5.2's
    // stricter 1.05·d the unobstructed (5, 9) and (2, 8) fall short (1.082·d, 1.089·d).
    assert_eq!(loose, 14, "judged starts");
    let short: Vec<[f64; 2]> = stats
        .starts
        .iter()
        .filter(|s| !s.qo)
        .map(|s| s.start)
        .collect();
    assert_eq!(short, vec![[5.0, 9.0], [2.0, 8.0]]);
}

/// A model file written before the §5.2 readings (commit 215de7d's config/models/paper.yaml,
/// format version 1 without `learning.hidden_inputs` and the new `incremental` keys) loads
/// with the old behaviour's values filled in and replays the paths it recorded.
#[test]
fn model_file_from_before_the_5_2_readings_replays_its_recorded_paths() {
    use reflex_nav::pathfinder::constants::HiddenInputs;
    use reflex_nav::pathfinder::constants::ReinitRule;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/paper-before-5.2.yaml");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{e}"));
    assert!(!text.contains("hidden_inputs"), "the file predates the key");
    let model = Model::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let c = &model.constants;
    assert_eq!(c.learning.hidden_inputs, HiddenInputs::All);
    assert_eq!(c.incremental.reinit, ReinitRule::Restore);
    assert!(!c.incremental.recovery_stops_when_stalled);
    assert!(!c.incremental.recovery_learns_stochastically);
    assert!(!c.incremental.start_budget_includes_recovery);
    assert_eq!(c.incremental.passes, 1);
    assert_eq!(
        c.incremental.limit_of_iterations,
        c.strategy.limit_of_iterations
    );
    let hidden = model.generator.hidden.as_ref().expect("a hidden layer");
    assert_eq!(hidden.inputs, HiddenInputs::All);
    let stats = model.training.incremental.clone().expect("statistics");
    let ws = Workspace::paper();
    let agent = model.to_agent();
    for s in &stats.starts {
        let start = Point::new(s.start[0], s.start[1]);
        let crit = start_criteria(&ws, start, &model.constants);
        let p = verify(&agent, &ws, start);
        assert_eq!(p.outcome, s.outcome, "start {:?}", s.start);
        assert_eq!(p.qo(&crit), s.qo, "start {:?}", s.start);
        assert_eq!(p.length, s.length, "bit-identical replay of {:?}", s.start);
    }
    assert!(stats.starts.iter().any(|s| s.qo));
}

/// config/constants.yaml stays strict: the same keys missing there are refused.
#[test]
fn constants_file_without_the_new_keys_is_refused() {
    use reflex_nav::pathfinder::constants::{Constants, PAPER_CONSTANTS_YAML};
    let without: String = PAPER_CONSTANTS_YAML
        .lines()
        .filter(|l| !l.trim_start().starts_with("hidden_inputs:"))
        .map(|l| format!("{l}\n"))
        .collect();
    let e = Constants::from_yaml_str(&without, "test").expect_err("hidden_inputs is required");
    assert!(e.to_string().contains("hidden_inputs"), "{e}");
}
