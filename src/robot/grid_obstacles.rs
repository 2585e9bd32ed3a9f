//! Obstacles from an occupancy grid (`nav_msgs/OccupancyGrid`: Nav2's costmaps, a
//! `map_server` map): occupied cells grouped into blobs (8-connected); a small blob becomes
//! one circle around it, a larger one its outline: the cell edges between its cells and free
//! ones, merged along rows and columns into straight thin walls. In the grid's frame: cell
//! (i, j) covers [i, i + 1] × [j, j + 1] · `resolution` from the origin pose.
//!
//! Pure: the grid's numbers in, obstacles out; the node moves them into its frame via TF.

use crate::world::geometry::{Circle, Point};
use crate::world::scene::Obstacles;
use crate::world::segment::Segment;

/// An occupancy grid: `data[i + j · width]` is cell (i, j), row-major from the origin.
#[derive(Debug, Clone, Copy)]
pub struct Grid<'a> {
    pub width: usize,
    pub height: usize,
    /// Cell size (m).
    pub resolution: f64,
    /// Where cell (0, 0)'s outer corner is in the grid's frame, and the grid's rotation
    /// (rad) there.
    pub origin: Point,
    pub origin_yaw: f64,
    /// 0–100 occupancy (Nav2's costmaps: 100 lethal, 99 inscribed, 1–98 inflated), −1
    /// unknown.
    pub data: &'a [i8],
}

/// What counts as occupied and what becomes a circle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridParams {
    /// A cell of this value or more is occupied (default 100: Nav2's lethal cells and a
    /// map's occupied ones; 99 adds the costmap's inscribed cells, which already allow for
    /// Nav2's own robot radius).
    pub occupied_threshold: i8,
    /// Unknown cells (−1) count as occupied (default false: free, what is not seen is not
    /// an obstacle, as the scan treats no return).
    pub unknown_is_occupied: bool,
    /// A blob whose bounding box's half-diagonal is under this (m) becomes one circle of that
    /// radius about the box's centre (default 0.3); larger blobs give their outline.
    pub max_circle_radius: f64,
}

impl Default for GridParams {
    fn default() -> Self {
        GridParams {
            occupied_threshold: 100,
            unknown_is_occupied: false,
            max_circle_radius: 0.3,
        }
    }
}

/// Why a grid is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    #[error("data has {len} cells, width x height is {width} x {height}")]
    SizeMismatch {
        len: usize,
        width: usize,
        height: usize,
    },
    #[error("resolution {0} m is not a positive number")]
    BadResolution(f64),
    #[error("origin ({0}, {1}, yaw {2}) is not finite")]
    BadOrigin(f64, f64, f64),
}

/// The obstacles of `grid` (m, the grid's frame).
pub fn grid_obstacles(grid: &Grid, p: &GridParams) -> Result<Obstacles, GridError> {
    check(grid)?;
    let occupied: Vec<bool> = (grid.data.iter())
        .map(|&v| v >= p.occupied_threshold || (v < 0 && p.unknown_is_occupied))
        .collect();
    let (mut walls, circles) = split_blobs(grid, &occupied, p);
    let mut segments = Vec::new();
    outline(grid.width, grid.height, &mut walls, &mut segments);
    let place = |q: Point| to_frame(grid, q);
    Ok(Obstacles {
        circles: (circles.iter())
            .map(|c| {
                let at = place(c.center);
                Circle::new(at.x, at.y, c.radius)
            })
            .collect(),
        segments: (segments.iter())
            .map(|(a, b)| Segment::new(place(*a), place(*b)))
            .collect(),
    })
}

fn check(grid: &Grid) -> Result<(), GridError> {
    let cells = grid.width.checked_mul(grid.height);
    if cells != Some(grid.data.len()) {
        return Err(GridError::SizeMismatch {
            len: grid.data.len(),
            width: grid.width,
            height: grid.height,
        });
    }
    if !(grid.resolution.is_finite() && grid.resolution > 0.0) {
        return Err(GridError::BadResolution(grid.resolution));
    }
    let (o, yaw) = (grid.origin, grid.origin_yaw);
    if !(o.x.is_finite() && o.y.is_finite() && yaw.is_finite()) {
        return Err(GridError::BadOrigin(o.x, o.y, yaw));
    }
    Ok(())
}

/// A point in cell units (x along rows) placed in the grid's frame.
fn to_frame(grid: &Grid, cells: Point) -> Point {
    let q = cells * grid.resolution;
    let (s, c) = grid.origin_yaw.sin_cos();
    grid.origin + Point::new(c * q.x - s * q.y, s * q.x + c * q.y)
}

/// The occupied cells of the large blobs (small ones cleared) and the small blobs' circles
/// (cell units for the centre, metres for the radius).
fn split_blobs(grid: &Grid, occupied: &[bool], p: &GridParams) -> (Vec<bool>, Vec<Circle>) {
    let (w, h) = (grid.width, grid.height);
    let mut keep = occupied.to_vec();
    let mut seen = vec![false; occupied.len()];
    let mut circles = Vec::new();
    let mut stack = Vec::new();
    let mut cells = Vec::new();
    for start in 0..occupied.len() {
        if !occupied[start] || seen[start] {
            continue;
        }
        let (lo, hi) = blob(start, w, h, occupied, &mut seen, &mut stack, &mut cells);
        let size = Point::new((hi.0 - lo.0 + 1) as f64, (hi.1 - lo.1 + 1) as f64);
        let radius = 0.5 * size.norm() * grid.resolution;
        if radius < p.max_circle_radius {
            let centre = Point::new(lo.0 as f64, lo.1 as f64) + size * 0.5;
            circles.push(Circle::new(centre.x, centre.y, radius));
            cells.iter().for_each(|&k| keep[k] = false);
        }
    }
    (keep, circles)
}

/// Flood-fills the 8-connected blob of `start` (marking `seen`; its cells in `cells`); its
/// bounding box (lowest, highest cell).
fn blob(
    start: usize,
    w: usize,
    h: usize,
    occupied: &[bool],
    seen: &mut [bool],
    stack: &mut Vec<usize>,
    cells: &mut Vec<usize>,
) -> ((usize, usize), (usize, usize)) {
    cells.clear();
    stack.push(start);
    seen[start] = true;
    let (mut lo, mut hi) = ((start % w, start / w), (start % w, start / w));
    while let Some(k) = stack.pop() {
        cells.push(k);
        let (i, j) = (k % w, k / w);
        (lo, hi) = ((lo.0.min(i), lo.1.min(j)), (hi.0.max(i), hi.1.max(j)));
        for (ni, nj) in neighbours(i, j, w, h) {
            let n = ni + nj * w;
            if occupied[n] && !seen[n] {
                seen[n] = true;
                stack.push(n);
            }
        }
    }
    (lo, hi)
}

/// The up to 8 cells around (i, j) inside a w × h grid.
fn neighbours(i: usize, j: usize, w: usize, h: usize) -> impl Iterator<Item = (usize, usize)> {
    let (i, j) = (i as isize, j as isize);
    (-1..=1)
        .flat_map(move |dj| (-1..=1).map(move |di| (i + di, j + dj)))
        .filter(move |&(x, y)| (x, y) != (i, j) && x >= 0 && y >= 0)
        .map(|(x, y)| (x as usize, y as usize))
        .filter(move |&(x, y)| x < w && y < h)
}

/// The cell edges between an occupied cell and a free one (or the grid's border), merged
/// into runs along each row line and each column line: (start, end) in cell units.
fn outline(w: usize, h: usize, occupied: &mut [bool], out: &mut Vec<(Point, Point)>) {
    let at = |i: usize, j: usize| i < w && j < h && occupied[i + j * w];
    // Row lines y = j: the edge under cell (i, j) and over cell (i, j − 1).
    for j in 0..=h {
        let edge = |i: usize| at(i, j) != (j > 0 && at(i, j - 1));
        runs(w, edge, |a, b| {
            out.push((
                Point::new(a as f64, j as f64),
                Point::new(b as f64, j as f64),
            ))
        });
    }
    // Column lines x = i: the edge left of cell (i, j) and right of cell (i − 1, j).
    for i in 0..=w {
        let edge = |j: usize| at(i, j) != (i > 0 && at(i - 1, j));
        runs(h, edge, |a, b| {
            out.push((
                Point::new(i as f64, a as f64),
                Point::new(i as f64, b as f64),
            ))
        });
    }
}

/// Each maximal run [a, b) of consecutive k in 0..n with `edge(k)`, given to `found`.
fn runs(n: usize, edge: impl Fn(usize) -> bool, mut found: impl FnMut(usize, usize)) {
    let mut start = None;
    for k in 0..=n {
        match (start, k < n && edge(k)) {
            (None, true) => start = Some(k),
            (Some(a), false) => {
                found(a, k);
                start = None;
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(w: usize, h: usize, data: &[i8]) -> Grid<'_> {
        Grid {
            width: w,
            height: h,
            resolution: 0.1,
            origin: Point::new(1.0, 2.0),
            origin_yaw: 0.0,
            data,
        }
    }

    #[test]
    fn a_wall_of_cells_is_its_outline_and_a_lone_cell_a_circle() {
        // 10 x 4: row 1, columns 0–7 lethal (a 0.8 m wall); a lone cell at (9, 3); inflation
        // (50) and unknown (−1) are free.
        let mut data = vec![0i8; 40];
        (0..8).for_each(|i| data[i + 10] = 100);
        data[9 + 30] = 100;
        data[0] = 50;
        data[1] = -1;
        let o = grid_obstacles(&grid(10, 4, &data), &GridParams::default()).unwrap();
        assert_eq!(o.circles.len(), 1);
        let c = o.circles[0];
        assert!((c.center - Point::new(1.95, 2.35)).norm() < 1e-12, "{c:?}");
        assert!((c.radius - 0.5 * 0.02f64.sqrt()).abs() < 1e-12);
        // The wall: two long sides (y = 2.1 and 2.2, x 1.0–1.8) and two ends.
        assert_eq!(o.segments.len(), 4, "{:?}", o.segments);
        let long: Vec<_> = (o.segments.iter())
            .filter(|s| ((s.b - s.a).norm() - 0.8).abs() < 1e-9)
            .collect();
        assert_eq!(long.len(), 2);
        assert!(long.iter().all(|s| s.radius == 0.0));
        assert!(
            (long[0].a - Point::new(1.0, 2.1)).norm() < 1e-12,
            "{:?}",
            long[0]
        );
        // Unknown as occupied: cell (1, 0) joins the wall's blob; its bottom edge (the grid's
        // border, y = 2.0, x 1.1–1.2) is in the outline.
        let p = GridParams {
            unknown_is_occupied: true,
            ..GridParams::default()
        };
        let o = grid_obstacles(&grid(10, 4, &data), &p).unwrap();
        let bottom = Segment::new(Point::new(1.1, 2.0), Point::new(1.2, 2.0));
        assert!(
            (o.segments.iter()).any(|s| (s.a - bottom.a).norm() + (s.b - bottom.b).norm() < 1e-9),
            "{:?}",
            o.segments
        );
    }

    #[test]
    fn a_rotated_origin_turns_the_obstacles_with_it() {
        let data = [100i8];
        let g = Grid {
            origin_yaw: std::f64::consts::FRAC_PI_2,
            origin: Point::zeros(),
            ..grid(1, 1, &data)
        };
        let o = grid_obstacles(&g, &GridParams::default()).unwrap();
        assert!((o.circles[0].center - Point::new(-0.05, 0.05)).norm() < 1e-12);
    }

    #[test]
    fn a_bad_grid_is_refused_with_the_reason() {
        let data = [0i8; 5];
        let e = grid_obstacles(&grid(2, 3, &data), &GridParams::default()).unwrap_err();
        assert_eq!(e.to_string(), "data has 5 cells, width x height is 2 x 3");
        let bad = |r: f64| Grid {
            resolution: r,
            ..grid(5, 1, &data)
        };
        for r in [0.0, -0.1, f64::NAN, f64::INFINITY] {
            let e = grid_obstacles(&bad(r), &GridParams::default()).unwrap_err();
            assert!(matches!(e, GridError::BadResolution(_)), "{e}");
        }
        let g = Grid {
            origin: Point::new(f64::NAN, 0.0),
            ..grid(5, 1, &data)
        };
        assert!(matches!(
            grid_obstacles(&g, &GridParams::default()),
            Err(GridError::BadOrigin(..))
        ));
        let huge = Grid {
            width: usize::MAX,
            height: 2,
            ..grid(5, 1, &data)
        };
        assert!(matches!(
            grid_obstacles(&huge, &GridParams::default()),
            Err(GridError::SizeMismatch { .. })
        ));
    }
}
