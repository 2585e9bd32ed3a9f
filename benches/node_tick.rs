//! Cost of the node's work per pose without DDS: `NodeLogic::on_pose` + `tick` (checks,
//! unit conversion, reinforcement of the previous step, encoding, step, twist) at 3 and
//! 1,000 obstacles, deterministic and learning; and the local plan the node publishes after
//! each step (`local_plan_steps` 20: the deterministic look-ahead from the step taken) at 3
//! and 1,000 obstacles. `cargo bench --bench node_tick`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::{DEFAULT_MODEL, Model, SHIPPED_MODEL};
use std::hint::black_box;
use std::path::Path;

fn obstacles(n: usize) -> CircleObstacleArray {
    let mut list = vec![(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)];
    let mut i = 0usize;
    while list.len() < n {
        let (x, y) = (0.25 + 0.3 * (i % 32) as f64, 0.25 + 0.3 * (i / 32) as f64);
        i += 1;
        if (x - 3.0f64).hypot(y - 3.0) > 1.0 {
            list.push((x, y, 0.05));
        }
    }
    list.truncate(n);
    CircleObstacleArray {
        header: Header {
            frame_id: "map".into(),
            ..Default::default()
        },
        obstacles: list
            .into_iter()
            .map(|(x, y, r)| CircleObstacle {
                center: Point { x, y, z: 0.0 },
                radius: r,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

fn pose(x: f64, y: f64) -> PoseStamped {
    let mut p = PoseStamped {
        header: Header {
            frame_id: "map".into(),
            ..Default::default()
        },
        ..Default::default()
    };
    p.pose.position = Point { x, y, z: 0.0 };
    p
}

fn bench(c: &mut Criterion) {
    let model = Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(SHIPPED_MODEL))
        .expect("shipped model");
    let mut g = c.benchmark_group("node_pose_to_step");
    for learning in [false, true] {
        for n in [3usize, 1000] {
            let params = NodeParams {
                control_rate_hz: 1000.0,
                stuck_timeout_s: 0.0,
                learning,
                ..Default::default()
            };
            let mut logic = NodeLogic::new(params, model.clone());
            logic.on_goal(&pose(8.0, 8.0), 0.0).expect("goal");
            logic.on_obstacles(&obstacles(n), 0.0).expect("obstacles");
            let mut t = 0.0;
            let mut flip = false;
            let name = if learning {
                "learning"
            } else {
                "deterministic"
            };
            g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| {
                    t += 0.01;
                    // Alternate two poses so that each tick has a fresh pose and a step to learn from.
                    flip = !flip;
                    let x = if flip { 3.0 } else { 3.05 };
                    logic.on_pose(&pose(x, 3.0), t).expect("pose");
                    black_box(logic.tick(t))
                })
            });
        }
    }
    g.finish();
}

/// The look-ahead of the local plan (`local_plan_steps` 20) of the node's default model from
/// the robot's pose, which the
/// node computes after each step while `local_plan` has a subscriber (after the command went
/// out, so not in the pose → command latency, but on the thread of the next tick).
fn bench_local_plan(c: &mut Criterion) {
    let model = Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(DEFAULT_MODEL))
        .expect("default model");
    let mut g = c.benchmark_group("node_local_plan");
    for n in [3usize, 1000] {
        let mut logic = NodeLogic::new(NodeParams::default(), model.clone());
        logic.on_goal(&pose(8.0, 8.0), 0.0).expect("goal");
        logic.on_obstacles(&obstacles(n), 0.0).expect("obstacles");
        let at = reflex_nav::world::geometry::Point::new(3.0, 3.0);
        let ahead = logic.local_plan(at, 20);
        eprintln!(
            "node_local_plan/{n}: {} steps, {:?}",
            ahead.points.len(),
            ahead.end
        );
        g.bench_with_input(BenchmarkId::new("steps_20", n), &n, |b, _| {
            b.iter(|| black_box(logic.local_plan(at, 20)))
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30).measurement_time(std::time::Duration::from_secs(2)).warm_up_time(std::time::Duration::from_millis(500));
    targets = bench, bench_local_plan
}
criterion_main!(benches);
