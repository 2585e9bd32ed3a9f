//! A 720-beam laser scan to circles (`scan_obstacles::detect`, obstacle_detector's
//! defaults), the scan the simulator's laser sees of the paper's workspace from (3, 3)
//! (three obstacles and the walls). Prints the median and p99 of 10,000 timed calls, then
//! criterion's estimate. `cargo bench --bench scan_obstacles`; the target: under 50 µs.

use criterion::{Criterion, criterion_group, criterion_main};
use reflex_nav::robot::scan_obstacles::{Scan, ScanParams, detect};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::laser::{LaserParams, cast};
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
    let mut us: Vec<f64> = (0..10_000)
        .map(|_| {
            let t = Instant::now();
            black_box(detect(black_box(&scan), &params));
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    us.sort_by(f64::total_cmp);
    println!(
        "scan_obstacles: 720 beams -> {} circles, {} segments; 10000 calls: median {:.2} us, p99 {:.2} us, max {:.2} us",
        found.circles.len(),
        found.segments.len(),
        us[us.len() / 2],
        us[us.len() * 99 / 100],
        us[us.len() - 1]
    );
    c.bench_function("scan_720_beams_to_circles", |b| {
        b.iter(|| detect(black_box(&scan), &params))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
