//! The on-line re-learning's copy of the evaluation's generator (src/training/relearn.rs)
//! is config/experiments.yaml's.
use reflex_nav::experiments::evaluate::spec_in;
use reflex_nav::experiments::settings::Settings;
use reflex_nav::world::random_workspace::evaluation_spec;
use reflex_nav::world::workspace::Workspace;

#[test]
fn the_relearning_check_set_draws_from_the_evaluations_generator() {
    let room = Workspace::paper().room;
    let shipped = spec_in(&Settings::default_file().evaluate, room);
    assert_eq!(evaluation_spec(room, 1), shipped);
}
