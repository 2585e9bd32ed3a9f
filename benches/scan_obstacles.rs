//! A 720-beam laser scan to circles and walls (`scan_obstacles::detect`, the node's
//! defaults), the scan the simulator's laser sees of the paper's workspace from (3, 3)
//! (three obstacles and the room's four walls), alone and with the node's tracker
//! (`ObstacleTracker::update`, what the node runs per scan). Prints the median and p99 of
//! 10,000 timed calls, then criterion's estimate. `cargo bench --bench scan_obstacles`;
//! issue 22's target: a 720-beam scan → segments and circles under 50 µs (median).

use criterion::{Criterion, criterion_group, criterion_main};
use reflex_nav::robot::obstacle_tracker::{ObstacleTracker, TrackParams};
use reflex_nav::robot::scan_obstacles::{Scan, ScanParams, detect};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::laser::{LaserParams, cast};
use reflex_nav::world::scene::Obstacles;
use reflex_nav::world::workspace::Workspace;
use std::hint::black_box;
use std::time::Instant;

fn ranges() -> (Vec<f32>, LaserParams) {
    let ws = Workspace::paper();
    let p = LaserParams::default();
    let r = cast(
        Point::new(3.0, 3.0),
        0.785,
        &ws.obstacles,
        &ws.room,
        &p,
        &mut reflex_nav::rng::seeded(0),
    );
    (r, p)
}

fn bench(c: &mut Criterion) {
    let (r, p) = ranges();
    let scan = Scan {
        angle_min: p.angle_min(),
        angle_increment: p.angle_increment(),
        range_min: p.range_min,
        range_max: p.range_max,
        ranges: &r,
    };
    let params = ScanParams::default();
    let found = detect(&scan, &params);
    let (median, p99, max) = timed(|| {
        black_box(detect(black_box(&scan), &params));
    });
    println!(
        "scan_obstacles: 720 beams -> {} circles, {} walls ({} segments); 10000 calls: median {median:.2} us, p99 {p99:.2} us, max {max:.2} us",
        found.circles.len(),
        found.walls.len(),
        found.segments.len(),
    );
    let mut tracker = ObstacleTracker::default();
    let tp = TrackParams::default();
    let mut t = 0.0;
    let mut tracked = || {
        t += 0.05;
        let d = detect(black_box(&scan), &params);
        let seen = Obstacles {
            circles: d.circles,
            segments: d.walls,
        };
        black_box(tracker.update(&seen, t, &tp));
    };
    let (median, p99, max) = timed(&mut tracked);
    println!(
        "scan_obstacles + tracker: 10000 calls: median {median:.2} us, p99 {p99:.2} us, max {max:.2} us (target: median <= 50 us)"
    );
    c.bench_function("scan_720_beams_to_circles_and_walls", |b| {
        b.iter(|| detect(black_box(&scan), &params))
    });
    c.bench_function("scan_720_beams_to_tracked_obstacles", |b| {
        b.iter(&mut tracked)
    });
}

/// Median, p99 and largest time (µs) of 10,000 calls of `f`.
fn timed(mut f: impl FnMut()) -> (f64, f64, f64) {
    let mut us: Vec<f64> = (0..10_000)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    us.sort_by(f64::total_cmp);
    (us[us.len() / 2], us[us.len() * 99 / 100], us[us.len() - 1])
}

criterion_group!(benches, bench);
criterion_main!(benches);
