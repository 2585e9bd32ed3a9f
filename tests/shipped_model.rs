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
    assert!(
        qo * 4 >= stats.starts.len() * 3,
        "at least three quarters of the training starts"
    );
    // Every unobstructed start is solved.
    for s in stats.starts.iter().filter(|s| !s.obstructed) {
        assert!(s.qo && s.outcome == Outcome::Goal, "{:?}", s.start);
    }
}
