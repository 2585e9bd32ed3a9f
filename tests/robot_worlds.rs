//! The shipped robot workspace (config/workspaces/office.yaml): it loads, its starts and goal
//! are clear of every obstacle and wall by a 0.2 m body and a margin, and the planner takes
//! that body from each start to the goal; the laser sees its walls and furniture.

use reflex_nav::rng::seeded;
use reflex_nav::world::laser::{LaserParams, cast};
use reflex_nav::world::planner::{PlannerParams, plan};
use reflex_nav::world::scene::step_clearance;
use reflex_nav::world::workspace::Workspace;
use std::path::Path;

fn office() -> Workspace {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("config/workspaces/office.yaml");
    Workspace::load(&p).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_office_is_solvable_for_a_body_from_every_start() {
    let ws = office();
    assert_eq!(ws.solids.len(), 7, "the furniture boxes");
    let body = 0.2;
    let c = ws.grown_by(body);
    let p = PlannerParams {
        body,
        margin: 0.1,
        ..PlannerParams::default()
    };
    assert!(ws.training_starts.len() >= 5);
    for s in ws.training_starts.iter().chain([&ws.goal]) {
        assert!(c.scene().clearance(*s) >= 0.3, "{s:?} too close");
        assert!(!ws.occupied(*s));
    }
    let mut blocked = 0;
    for s in &ws.training_starts {
        let route =
            plan(&ws.room, ws.scene(), *s, ws.goal, &p).unwrap_or_else(|e| panic!("{s:?}: {e}"));
        let mut at = *s;
        for q in &route {
            let clear = step_clearance(at, *q, c.scene(), &c.room);
            assert!(
                clear.is_some_and(|d| d >= 0.1),
                "{at:?} -> {q:?}: {clear:?}"
            );
            at = *q;
        }
        blocked += usize::from(step_clearance(*s, ws.goal, c.scene(), &c.room).is_none());
    }
    assert_eq!(
        blocked,
        ws.training_starts.len(),
        "every straight line is blocked"
    );
}

#[test]
fn the_laser_sees_a_desk_and_looks_through_a_doorway() {
    let ws = office();
    let p = LaserParams {
        beams: 4,
        ..LaserParams::default()
    };
    // From (5, 3.5) facing +x: west the desk's face at x = 4.6; south and north the room's
    // walls (the plant at (5.3, 9.3), radius 0.25, is 0.3 beside the beam); east through the
    // partition's doorway (y 2.8–4.0) to the room's wall.
    let r = cast(
        reflex_nav::world::geometry::Point::new(5.0, 3.5),
        0.0,
        ws.scene(),
        &ws.room,
        &p,
        &mut seeded(0),
    );
    let want = [0.4, 3.5, 5.0, 6.5];
    for (got, w) in r.iter().zip(want) {
        assert!((f64::from(*got) - w).abs() < 1e-5, "{r:?}");
    }
    // Beside the doorway the partition stops it.
    let r = cast(
        reflex_nav::world::geometry::Point::new(5.0, 2.0),
        0.0,
        ws.scene(),
        &ws.room,
        &p,
        &mut seeded(0),
    );
    assert!((r[2] - 1.0).abs() < 1e-5, "{r:?}");
}
