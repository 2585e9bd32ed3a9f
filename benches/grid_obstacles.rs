//! A 200 × 200 occupancy grid (5 cm cells: a 10 × 10 m local costmap) to circles and walls
//! (`grid_obstacles`, the node's defaults): an office-like room, its outer walls, two
//! interior walls, one of them diagonal (a staircase of cells), four boxes and a dozen
//! posts, with Nav2-style inflation (1–98) around them that the threshold leaves out.
//! Prints the median and p99 of 2,000 timed calls, then criterion's estimate.
//! `cargo bench --bench grid_obstacles`; issue 22's target: under 1 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use reflex_nav::robot::grid_obstacles::{Grid, GridParams, grid_obstacles};
use reflex_nav::world::geometry::{Circle, Point};
use reflex_nav::world::segment::Segment;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 200;
const RES: f64 = 0.05;

/// The grid's cells: lethal within half a cell of a wall, box or post, inflated costs
/// falling off over 0.5 m around them.
fn cells() -> Vec<i8> {
    let p = |x: f64, y: f64| Point::new(x, y);
    let walls = [
        Segment::new(p(0.2, 0.2), p(9.8, 0.2)),
        Segment::new(p(9.8, 0.2), p(9.8, 9.8)),
        Segment::new(p(9.8, 9.8), p(0.2, 9.8)),
        Segment::new(p(0.2, 9.8), p(0.2, 0.2)),
        Segment::new(p(4.0, 0.2), p(4.0, 6.0)),
        Segment::new(p(6.0, 9.8), p(8.5, 6.0)),
    ];
    let boxes = [(1.5, 7.0), (6.5, 2.0), (8.0, 4.0), (2.5, 3.0)]
        .map(|(x, y)| Segment::new(p(x - 0.4, y), p(x + 0.4, y)).grown(0.3));
    let posts: Vec<Circle> = (0..12)
        .map(|k| Circle::new(1.0 + 0.7 * k as f64, 5.0 + 0.3 * (k % 3) as f64, 0.08))
        .collect();
    (0..N * N)
        .map(|k| {
            let c = Point::new(((k % N) as f64 + 0.5) * RES, ((k / N) as f64 + 0.5) * RES);
            let d = walls
                .iter()
                .chain(&boxes)
                .map(|s| s.edge_distance(c))
                .chain(posts.iter().map(|o| o.edge_distance(c)))
                .fold(f64::INFINITY, f64::min);
            if d <= 0.5 * RES {
                100
            } else if d < 0.5 {
                (98.0 * (1.0 - d / 0.5)).max(1.0) as i8
            } else {
                0
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let data = cells();
    let grid = Grid {
        width: N,
        height: N,
        resolution: RES,
        origin: Point::zeros(),
        origin_yaw: 0.0,
        data: &data,
    };
    let p = GridParams::default();
    let found = grid_obstacles(&grid, &p).expect("a good grid");
    let mut us: Vec<f64> = (0..2_000)
        .map(|_| {
            let t = Instant::now();
            black_box(grid_obstacles(black_box(&grid), &p).ok());
            t.elapsed().as_secs_f64() * 1e6
        })
        .collect();
    us.sort_by(f64::total_cmp);
    println!(
        "grid_obstacles: 200 x 200 cells -> {} circles, {} walls; 2000 calls: median {:.1} us, p99 {:.1} us, max {:.1} us (target: <= 1000 us)",
        found.circles.len(),
        found.segments.len(),
        us[us.len() / 2],
        us[us.len() * 99 / 100],
        us[us.len() - 1]
    );
    c.bench_function("costmap_200x200_to_obstacles", |b| {
        b.iter(|| grid_obstacles(black_box(&grid), &p))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
