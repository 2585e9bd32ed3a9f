//! The shipped model (`config/models/paper.yaml`) does what its statistics claim.

use reflex_nav::geometry::Point;
use reflex_nav::model::{Model, SHIPPED_MODEL};
use reflex_nav::simulator::Outcome;
use reflex_nav::trainer::{start_criteria, verify};
use reflex_nav::workspace::Workspace;
use std::path::Path;

#[test]
fn shipped_model_produces_the_qo_paths_its_statistics_claim() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(SHIPPED_MODEL);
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
    // Every unobstructed start is solved; the failures are obstructed starts (the paper's
    // "obstacle in between ... very close" case).
    for s in &stats.starts {
        assert!(s.qo || s.obstructed, "{:?}", s.start);
    }
}
