//! Speed of the core: one decision (encode + forward pass) at 3, 100 and 10,000 obstacles
//! and among 200 walls (segments, reading S1; issue 22's target ≤ 20 µs), one learning step,
//! and one whole path. `cargo bench --bench core`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::network::Units;
use reflex_nav::pathfinder::paths::{Learning, PathOptions, generate_path, run_path};
use reflex_nav::pathfinder::reinforcement::reinforce;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng::{Rng, seeded};
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::{Circle, Point};
use reflex_nav::world::scene::Scene;
use reflex_nav::world::segment::Segment;
use reflex_nav::world::workspace::Workspace;
use std::hint::black_box;

fn obstacles(n: usize, rng: &mut Rng) -> Vec<Circle> {
    use rand::RngExt;
    (0..n)
        .map(|_| {
            Circle::new(
                rng.random_range(0.0..10.0),
                rng.random_range(0.0..10.0),
                rng.random_range(0.05..0.5),
            )
        })
        .collect()
}

fn shipped() -> Agent {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(reflex_nav::training::model::SHIPPED_MODEL);
    Model::load(&p)
        .map(|m| m.to_agent())
        .unwrap_or_else(|e| panic!("{e}"))
}

fn decision(c: &mut Criterion) {
    let mut rng = seeded(1);
    let two_layer = Agent::fresh(Version::BEST, Constants::paper(), &mut rng);
    let hidden = shipped();
    let mut g = c.benchmark_group("decision");
    for n in [3usize, 100, 10_000] {
        let obs = obstacles(n, &mut rng);
        g.throughput(Throughput::Elements(1));
        g.bench_with_input(BenchmarkId::new("two_layer", n), &obs, |b, obs| {
            b.iter(|| two_layer.decide(black_box(Point::new(3.0, 3.0)), Point::new(8.0, 8.0), obs))
        });
        g.bench_with_input(BenchmarkId::new("shipped_hidden", n), &obs, |b, obs| {
            b.iter(|| hidden.decide(black_box(Point::new(3.0, 3.0)), Point::new(8.0, 8.0), obs))
        });
        // Encode + forward only (Agent::decide_step: no critic evaluation).
        g.bench_with_input(BenchmarkId::new("two_layer_step", n), &obs, |b, obs| {
            b.iter(|| {
                two_layer.decide_step(black_box(Point::new(3.0, 3.0)), Point::new(8.0, 8.0), obs)
            })
        });
    }
    // 200 walls (a costmap's outline is many short ones): the default model's decision.
    let walls: Vec<Segment> = obstacles(200, &mut rng)
        .iter()
        .map(|c| Segment::new(c.center, c.center + Point::new(c.radius, 0.5)).grown(0.2))
        .collect();
    g.bench_function(BenchmarkId::new("shipped_hidden_walls", 200), |b| {
        let scene = Scene::new(&[], &walls);
        b.iter(|| hidden.decide(black_box(Point::new(3.0, 3.0)), Point::new(8.0, 8.0), scene))
    });
    g.finish();
}

fn learning_step(c: &mut Criterion) {
    let ws = Workspace::paper();
    let k = Constants::paper();
    let mut rng = seeded(2);
    let mut agent = Agent::fresh(Version::BEST, k, &mut rng);
    let mut g = c.benchmark_group("learning");
    g.throughput(Throughput::Elements(1));
    // One full simulated learning step: encode, stochastic forward, move, reinforce (with
    // the new encoding), AS rule and critic update.
    g.bench_function("step_two_layer", |b| {
        b.iter(|| {
            let robot = Point::new(3.0, 3.0);
            let d = agent.explore(robot, ws.goal, &ws.obstacles, &mut rng);
            let o = reinforce(
                robot,
                d.target,
                ws.goal,
                &ws.obstacles,
                &ws.room,
                &k.signals,
            );
            agent.learn(&d, &o, None)
        })
    });
    // Training as it runs: 10,000 learning steps along stochastic paths from (3,3)
    // (paths end at the goal, a collision or 500 steps, then start again).
    let mut trainee = Agent::fresh(Version::BEST, k, &mut rng);
    const STEPS: usize = 10_000;
    g.throughput(Throughput::Elements(STEPS as u64));
    g.bench_function("10k_steps_along_paths_two_layer", |b| {
        b.iter(|| {
            let mut done = 0;
            while done < STEPS {
                let opts = PathOptions {
                    units: Units::Stochastic,
                    learning: Learning::Immediate,
                    record: false,
                    max_steps: 500.min(STEPS - done),
                };
                done += generate_path(&mut trainee, &ws, Point::new(3.0, 3.0), opts, &mut rng)
                    .0
                    .steps;
            }
            done
        })
    });
    // The same along paths with the shipped hidden-layer model (its hidden layer learns,
    // the direct weights are frozen, D12).
    let mut hidden_trainee = shipped();
    g.bench_function("10k_steps_along_paths_hidden", |b| {
        b.iter(|| {
            let mut done = 0;
            while done < STEPS {
                let opts = PathOptions {
                    units: Units::Stochastic,
                    learning: Learning::Immediate,
                    record: false,
                    max_steps: 500.min(STEPS - done),
                };
                done += generate_path(
                    &mut hidden_trainee,
                    &ws,
                    Point::new(3.0, 3.0),
                    opts,
                    &mut rng,
                )
                .0
                .steps;
            }
            done
        })
    });
    g.finish();
}

fn whole_path(c: &mut Criterion) {
    let ws = Workspace::paper();
    let agent = shipped();
    c.bench_function("path/shipped_from_3_3", |b| {
        b.iter(|| run_path(&agent, &ws, black_box(Point::new(3.0, 3.0)), 500))
    });
}

criterion_group!(benches, decision, learning_step, whole_path);
criterion_main!(benches);
