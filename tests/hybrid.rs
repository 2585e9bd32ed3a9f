//! The hybrid of §6 on the maze-like workspace: the learned reflexes alone are trapped in
//! the cup; with the planner's subgoals the same path-finder reaches the goal.

use reflex_nav::pathfinder::network::Units;
use reflex_nav::pathfinder::paths::{
    Learning, Outcome, PathOptions, generate_path_with_subgoals, run_path,
};
use reflex_nav::rng::seeded;
use reflex_nav::training::model::{Model, PAPER_MODEL};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::planner::{PlanError, PlannerParams, Subgoals, plan};
use reflex_nav::world::scene::step_clearance;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

fn maze() -> Workspace {
    Workspace::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("config/workspaces/maze.yaml"))
        .unwrap_or_else(|e| panic!("{e}"))
}

fn shipped() -> Model {
    Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(PAPER_MODEL))
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn planned_waypoints_keep_the_margin_and_end_at_the_goal() {
    let ws = maze();
    let p = PlannerParams::default();
    for start in &ws.training_starts {
        let w =
            plan(&ws.room, &ws.obstacles, *start, ws.goal, &p).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(w.last().copied(), Some(ws.goal));
        assert!(w.len() >= 2, "the cup forces a detour");
        let mut from = *start;
        for q in &w {
            let c = step_clearance(from, *q, &ws.obstacles, &ws.room);
            assert!(
                c.is_some_and(|c| c >= p.margin - 1e-9),
                "{from:?} → {q:?}: {c:?}"
            );
            from = *q;
        }
    }
    // A straight line when nothing is in the way.
    let free = Workspace::paper();
    assert_eq!(
        plan(
            &free.room,
            &free.obstacles,
            Point::new(8.0, 6.0),
            free.goal,
            &p
        ),
        Ok(vec![free.goal])
    );
    // A goal inside an obstacle cannot be planned to.
    assert_eq!(
        plan(
            &ws.room,
            &ws.obstacles,
            Point::new(1.5, 5.0),
            Point::new(7.0, 5.0),
            &p
        ),
        Err(PlanError::Blocked("goal"))
    );
}

#[test]
fn reflexes_alone_fail_in_the_maze_and_the_hybrid_succeeds() {
    let ws = maze();
    let agent = shipped().to_agent();
    for start in &ws.training_starts {
        let alone = run_path(&agent, &ws, *start, 500);
        assert_ne!(
            alone.outcome,
            Outcome::Goal,
            "from {start:?} the path-finder alone should be trapped"
        );
        let w = plan(
            &ws.room,
            &ws.obstacles,
            *start,
            ws.goal,
            &PlannerParams::default(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let mut sg = Subgoals::new(w, 0.5);
        let opts = PathOptions {
            units: Units::Deterministic,
            learning: Learning::Off,
            record: true,
            max_steps: 500,
        };
        let (hybrid, _) = generate_path_with_subgoals(
            &mut agent.clone(),
            &ws,
            *start,
            opts,
            &mut seeded(0),
            &mut sg,
            &mut |_| {},
        );
        assert_eq!(hybrid.outcome, Outcome::Goal, "from {start:?}: {hybrid:?}");
        assert!(
            hybrid.min_clearance > 0.2,
            "clearance {}",
            hybrid.min_clearance
        );
        assert_eq!(sg.index + 1, sg.waypoints.len(), "every subgoal was passed");
    }
}

#[test]
fn subgoals_advance_in_order_within_tolerance_and_never_skip_the_last() {
    let mut s = Subgoals::new(
        vec![
            Point::new(1.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(3.0, 0.0),
        ],
        0.3,
    );
    assert_eq!(s.current(Point::new(0.0, 0.0)), Some(Point::new(1.0, 0.0)));
    assert_eq!(s.current(Point::new(0.8, 0.0)), Some(Point::new(2.0, 0.0)));
    assert_eq!(
        s.current(Point::new(1.5, 0.0)),
        Some(Point::new(2.0, 0.0)),
        "not yet within tolerance"
    );
    assert_eq!(s.current(Point::new(1.8, 0.0)), Some(Point::new(3.0, 0.0)));
    assert_eq!(
        s.current(Point::new(2.9, 0.0)),
        Some(Point::new(3.0, 0.0)),
        "within tolerance of the goal: still the goal"
    );
    assert_eq!(s.index, 2);
}
