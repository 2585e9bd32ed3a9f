//! CDR of `scan` (LaserScan) through the node's decoder, TF lookup, scan → circles and
//! walls detector and tracker, then the node's logic (`obstacle_source: both`) and a
//! control tick. The laser is on /tf_static at (3, 3) in `map`, turned 0.5 rad; a scan
//! stamped after the newest transform waits for it and is retried once the tolerance has
//! passed, as the DDS task does. Asserts: every circle is finite with a positive radius,
//! inside the room; every wall finite; the step and twist as in `reflex_nav_fuzz::cdr`; an
//! accepted scan reads back from its log copy.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::bag_log::{cdr_bytes, from_cdr_bytes};
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::{NodeParams, ObstacleSource};
use reflex_nav::ros::node::tf_scan::{ScanOutcome, TfScanInputs};
use reflex_nav::ros::wire::tf_scan_messages::LaserScan;
use reflex_nav_fuzz::cdr::{check, pose, primed_with};
use reflex_nav_fuzz::tf::{edge, static_laser};
use std::sync::OnceLock;

fn primed() -> &'static NodeLogic {
    static LOGIC: OnceLock<NodeLogic> = OnceLock::new();
    LOGIC.get_or_init(|| {
        primed_with(NodeParams {
            obstacle_source: ObstacleSource::BOTH,
            ..NodeParams::default()
        })
    })
}

fuzz_target!(|data: &[u8]| {
    let mut logic = primed().clone();
    let now = 0.05;
    let msg = match from_cdr_bytes::<LaserScan>(data) {
        Ok(msg) => msg,
        Err(e) => {
            let _ = logic.on_unreadable("scan", e, now);
            return;
        }
    };
    let again = cdr_bytes(&msg).expect("a decoded scan serialises");
    assert!(
        from_cdr_bytes::<LaserScan>(&again).is_ok(),
        "the log copy reads back"
    );
    let params = logic.params().clone();
    let mut inputs = TfScanInputs::default();
    let _ = inputs.on_tf(&static_laser(), true);
    let mut outcome = inputs.on_scan(msg, &params, now);
    if outcome == ScanOutcome::Waiting {
        // A later /tf edge (not the laser's) and the retry after the tolerance.
        let _ = inputs.on_tf(&edge("map", "odom", 0.0, 0.0, 0.0, 1.0), false);
        let later = now + params.transform_tolerance + 0.01;
        outcome = inputs
            .retry_pending(&params, later)
            .unwrap_or(ScanOutcome::Rejected("still waiting".into()));
    }
    if let ScanOutcome::Obstacles(c) = outcome {
        let room = params.room.expect("the default room");
        for w in &c.obstacles.segments {
            let ends = [w.a.x, w.a.y, w.b.x, w.b.y, w.radius];
            assert!(ends.iter().all(|v| v.is_finite()), "non-finite wall {w:?}");
        }
        for k in &c.obstacles.circles {
            assert!(
                k.center.x.is_finite() && k.center.y.is_finite() && k.radius.is_finite(),
                "non-finite circle {k:?}"
            );
            assert!(k.radius > 0.0, "circle of radius {}", k.radius);
            assert!(
                k.center.x > room.x0
                    && k.center.x < room.x1
                    && k.center.y > room.y0
                    && k.center.y < room.y1,
                "circle outside the room {k:?}"
            );
        }
        logic.on_scan_obstacles(c.obstacles, now);
    }
    let _ = logic.on_pose(&pose(3.2, 3.1, 1), now);
    let max_speed = logic.params().max_speed;
    if let Some(out) = logic.tick(now) {
        check(&out, max_speed);
    }
});
