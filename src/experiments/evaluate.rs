//! Beyond the paper: the trained path-finder and a Khatib potential field, with the same step
//! post-processing, on seeded random non-maze-like workspaces (3–12 obstacles of mixed radii;
//! start and goal at least 0.5 from every obstacle; a workspace with no collision-free path
//! is drawn again). Success, collision, timeout and qo rates, length over straight-line
//! distance, minimum clearance and SPL (success weighted by shortest-path length over path
//! length, Anderson et al. 2018).

use super::maps::path_with;
use super::stats::mean;
use super::{OutFile, Params, Report, Ticker, par_runs};
use crate::geometry::{Circle, Point};
use crate::model::Model;
use crate::potential_field::PotentialField;
use crate::rng::Rng;
use crate::simulator::{Outcome, PathResult};
use crate::svg::{Figure, Panel, colour};
use crate::workspace::Workspace;
use rand::RngExt;
use serde::Serialize;
use std::collections::BinaryHeap;
use std::fmt::Write;

/// One random episode: a workspace, a start, and the shortest collision-free path length.
#[derive(Clone, Debug)]
pub struct Episode {
    pub workspace: Workspace,
    pub start: Point,
    /// Shortest path length on the grid (16-connected; an upper bound of the true geodesic).
    pub shortest: f64,
    /// Draws it took to find a non-maze-like workspace.
    pub draws: usize,
}

/// The free-space grid of `ws`: cells whose centre is `margin` clear of every obstacle and
/// wall.
struct Grid {
    x0: f64,
    y0: f64,
    h: f64,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

impl Grid {
    fn new(ws: &Workspace, h: f64, margin: f64) -> Grid {
        let r = ws.room;
        let nx = ((r.x1 - r.x0) / h).round().max(1.0) as usize;
        let ny = ((r.y1 - r.y0) / h).round().max(1.0) as usize;
        let mut free = vec![false; nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                let p = Point::new(r.x0 + (i as f64 + 0.5) * h, r.y0 + (j as f64 + 0.5) * h);
                let wall = (p.x - r.x0).min(r.x1 - p.x).min(p.y - r.y0).min(r.y1 - p.y);
                free[j * nx + i] = wall > margin
                    && ws
                        .obstacles
                        .iter()
                        .all(|o| (p - o.center).norm() - o.radius > margin);
            }
        }
        Grid {
            x0: r.x0,
            y0: r.y0,
            h,
            nx,
            ny,
            free,
        }
    }

    fn cell(&self, p: Point) -> Option<(usize, usize)> {
        let i = ((p.x - self.x0) / self.h).floor();
        let j = ((p.y - self.y0) / self.h).floor();
        if i < 0.0 || j < 0.0 || i as usize >= self.nx || j as usize >= self.ny {
            return None;
        }
        Some((i as usize, j as usize))
    }

    fn is_free(&self, i: i64, j: i64) -> bool {
        i >= 0
            && j >= 0
            && (i as usize) < self.nx
            && (j as usize) < self.ny
            && self.free[j as usize * self.nx + i as usize]
    }

    /// Dijkstra over 16 neighbours (the knight moves need both cells they cross free).
    fn shortest(&self, a: Point, b: Point) -> Option<f64> {
        let (ai, aj) = self.cell(a)?;
        let (bi, bj) = self.cell(b)?;
        if !self.is_free(ai as i64, aj as i64) || !self.is_free(bi as i64, bj as i64) {
            return None;
        }
        let n = self.nx * self.ny;
        let mut dist = vec![f64::INFINITY; n];
        let start = aj * self.nx + ai;
        let target = bj * self.nx + bi;
        dist[start] = 0.0;
        #[derive(PartialEq)]
        struct Item(f64, usize);
        impl Eq for Item {}
        impl PartialOrd for Item {
            fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
                Some(self.cmp(o))
            }
        }
        impl Ord for Item {
            fn cmp(&self, o: &Self) -> std::cmp::Ordering {
                o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
            }
        }
        let mut heap = BinaryHeap::new();
        heap.push(Item(0.0, start));
        const MOVES: [(i64, i64); 16] = [
            (1, 0),
            (-1, 0),
            (0, 1),
            (0, -1),
            (1, 1),
            (1, -1),
            (-1, 1),
            (-1, -1),
            (2, 1),
            (1, 2),
            (-1, 2),
            (-2, 1),
            (-2, -1),
            (-1, -2),
            (1, -2),
            (2, -1),
        ];
        while let Some(Item(d, u)) = heap.pop() {
            if u == target {
                let ca = Point::new(
                    self.x0 + (ai as f64 + 0.5) * self.h,
                    self.y0 + (aj as f64 + 0.5) * self.h,
                );
                let cb = Point::new(
                    self.x0 + (bi as f64 + 0.5) * self.h,
                    self.y0 + (bj as f64 + 0.5) * self.h,
                );
                // From the exact endpoints to the cell centres.
                return Some((d + (a - ca).norm() + (b - cb).norm()).max((b - a).norm()));
            }
            if d > dist[u] {
                continue;
            }
            let (ui, uj) = ((u % self.nx) as i64, (u / self.nx) as i64);
            for (di, dj) in MOVES {
                let (vi, vj) = (ui + di, uj + dj);
                if !self.is_free(vi, vj) {
                    continue;
                }
                if di.abs() + dj.abs() == 3 {
                    // A knight move crosses the two cells beside its diagonal.
                    let (si, sj) = (di.signum(), dj.signum());
                    let (c1, c2) = if di.abs() == 2 {
                        ((ui + si, uj), (ui + si, uj + sj))
                    } else {
                        ((ui, uj + sj), (ui + si, uj + sj))
                    };
                    if !(self.is_free(c1.0, c1.1) && self.is_free(c2.0, c2.1)) {
                        continue;
                    }
                } else if di != 0
                    && dj != 0
                    && !(self.is_free(ui + di, uj) && self.is_free(ui, uj + dj))
                {
                    continue;
                }
                let v = vj as usize * self.nx + vi as usize;
                let nd = d + self.h * ((di * di + dj * dj) as f64).sqrt();
                if nd < dist[v] {
                    dist[v] = nd;
                    heap.push(Item(nd, v));
                }
            }
        }
        None
    }
}

fn point_clear(p: Point, obstacles: &[Circle], m: f64) -> bool {
    obstacles
        .iter()
        .all(|o| (p - o.center).norm() - o.radius >= m)
}

/// Draws one non-maze-like episode in the paper's room (its goal moved, its obstacles
/// replaced).
pub fn draw_episode(p: &Params, rng: &mut Rng) -> Episode {
    let e = &p.settings.evaluate;
    let room = p.workspace.room;
    let mut last = None;
    for draw in 1..=e.max_draws {
        let n = rng.random_range(e.obstacles[0]..=e.obstacles[1]);
        let obstacles: Vec<Circle> = (0..n)
            .map(|_| {
                let r = rng.random_range(e.radius[0]..e.radius[1]);
                Circle::new(
                    rng.random_range(room.x0..room.x1),
                    rng.random_range(room.y0..room.y1),
                    r,
                )
            })
            .collect();
        let mut pick = || {
            for _ in 0..200 {
                let q = Point::new(
                    rng.random_range(room.x0 + 0.5..room.x1 - 0.5),
                    rng.random_range(room.y0 + 0.5..room.y1 - 0.5),
                );
                if point_clear(q, &obstacles, e.min_endpoint_clearance) {
                    return Some(q);
                }
            }
            None
        };
        let (Some(start), Some(goal)) = (pick(), pick()) else {
            continue;
        };
        if (goal - start).norm() < e.min_start_goal {
            continue;
        }
        let mut ws = p.workspace.clone();
        ws.name = "random".into();
        ws.goal = goal;
        ws.goal_velocity = Point::zeros();
        ws.obstacles = obstacles;
        ws.training_starts = vec![start];
        let grid = Grid::new(&ws, e.grid, e.free_margin);
        if let Some(shortest) = grid.shortest(start, goal) {
            return Episode {
                workspace: ws,
                start,
                shortest,
                draws: draw,
            };
        }
        last = Some((ws, start));
    }
    // Every draw was maze-like: keep the last one with the straight line as its bound.
    let (workspace, start) = last.unwrap_or_else(|| (p.workspace.clone(), Point::new(3.0, 3.0)));
    let shortest = (workspace.goal - start).norm();
    Episode {
        workspace,
        start,
        shortest,
        draws: e.max_draws,
    }
}

/// The metrics of one controller over the episodes.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Metrics {
    pub episodes: usize,
    pub success: f64,
    pub collision: f64,
    pub timeout: f64,
    /// eq. 13 with the §5.1 criteria (length < 1.15·d, clearance > 0.2).
    pub qo: f64,
    /// Mean length / straight-line distance over successful episodes.
    pub length_ratio: f64,
    /// Mean of the path's minimum step clearance over successful episodes.
    pub min_clearance: f64,
    /// Mean over all episodes of S·l/max(p, l), l the grid shortest path.
    pub spl: f64,
    /// Mean steps of successful episodes.
    pub steps: f64,
}

fn metrics(eps: &[Episode], paths: &[PathResult], p: &Params) -> Metrics {
    let n = eps.len();
    let c = &p.constants.criteria;
    let ok: Vec<&PathResult> = paths
        .iter()
        .filter(|r| r.outcome == Outcome::Goal)
        .collect();
    let frac =
        |o: Outcome| paths.iter().filter(|r| r.outcome == o).count() as f64 / n.max(1) as f64;
    let spl: Vec<f64> = eps
        .iter()
        .zip(paths)
        .map(|(e, r)| {
            if r.outcome == Outcome::Goal {
                e.shortest / r.length.max(e.shortest)
            } else {
                0.0
            }
        })
        .collect();
    Metrics {
        episodes: n,
        success: frac(Outcome::Goal),
        collision: frac(Outcome::Collision),
        timeout: frac(Outcome::Timeout),
        qo: paths.iter().filter(|r| r.qo(c)).count() as f64 / n.max(1) as f64,
        length_ratio: mean(
            &ok.iter()
                .map(|r| r.length / r.start_distance)
                .collect::<Vec<_>>(),
        ),
        min_clearance: mean(&ok.iter().map(|r| r.min_clearance).collect::<Vec<_>>()),
        spl: mean(&spl),
        steps: mean(&ok.iter().map(|r| r.steps as f64).collect::<Vec<_>>()),
    }
}

/// `p.runs` random episodes, both controllers.
pub fn run(p: &Params, model: &Model, tick: Ticker<'_>) -> Report {
    let agent = model.to_agent();
    let s = p.settings.potential_field;
    let apf = PotentialField {
        attraction: s.attraction,
        repulsion: s.repulsion,
        influence: s.influence,
    };
    let k = agent.constants.signals;
    let max = agent.constants.strategy.max_path_steps;
    let runs = par_runs(p, 1700, p.runs, tick, |_, rng| {
        let e = draw_episode(p, rng);
        let ours = path_with(&agent, &e.workspace, e.start, None);
        let base = apf.run_path(&e.workspace, e.start, max, &k);
        (e, ours, base)
    });
    let eps: Vec<Episode> = runs.iter().map(|r| r.0.clone()).collect();
    let ours: Vec<PathResult> = runs.iter().map(|r| r.1.clone()).collect();
    let base: Vec<PathResult> = runs.iter().map(|r| r.2.clone()).collect();
    let m_ours = metrics(&eps, &ours, p);
    let m_base = metrics(&eps, &base, p);
    let both: Vec<usize> = (0..eps.len())
        .filter(|i| ours[*i].outcome == Outcome::Goal && base[*i].outcome == Outcome::Goal)
        .collect();
    let lr = |v: &[PathResult]| {
        mean(
            &both
                .iter()
                .map(|i| v[*i].length / v[*i].start_distance)
                .collect::<Vec<_>>(),
        )
    };
    let redraws = mean(&eps.iter().map(|e| e.draws as f64).collect::<Vec<_>>());
    let mut md = format!(
        "{} seeded random workspaces in the paper's 10 × 10 room: {}–{} obstacles of radius \
         {}–{}, start and goal at least {} from every obstacle and {} apart; a workspace is drawn \
         again until a path {} clear of obstacles and walls exists on a {}-unit grid (mean draws \
         {:.2}). Both controllers see the goal and the obstacles (not the walls), and their \
         outputs go through the same step post-processing (eqs. 3–4). Potential field: \
         attraction {}, η = {}, ρ₀ = {}.\n\n\
         | controller | success | collision | timeout | qo | length / d (successes) | min clearance (successes) | SPL | steps (successes) |\n\
         |---|---|---|---|---|---|---|---|---|\n",
        p.runs,
        p.settings.evaluate.obstacles[0],
        p.settings.evaluate.obstacles[1],
        p.settings.evaluate.radius[0],
        p.settings.evaluate.radius[1],
        p.settings.evaluate.min_endpoint_clearance,
        p.settings.evaluate.min_start_goal,
        p.settings.evaluate.free_margin,
        p.settings.evaluate.grid,
        redraws,
        s.attraction,
        s.repulsion,
        s.influence
    );
    let mut csv = String::from(
        "controller,episodes,success,collision,timeout,qo,length_ratio,min_clearance,spl,steps\n",
    );
    for (name, m) in [
        (format!("path-finder ({})", model.version), &m_ours),
        ("potential field (Khatib)".to_string(), &m_base),
    ] {
        let _ = writeln!(
            md,
            "| {name} | {:.1} % | {:.1} % | {:.1} % | {:.1} % | {:.3} | {:.3} | {:.3} | {:.1} |",
            100.0 * m.success,
            100.0 * m.collision,
            100.0 * m.timeout,
            100.0 * m.qo,
            m.length_ratio,
            m.min_clearance,
            m.spl,
            m.steps
        );
        let _ = writeln!(
            csv,
            "{name},{},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.2}",
            m.episodes,
            m.success,
            m.collision,
            m.timeout,
            m.qo,
            m.length_ratio,
            m.min_clearance,
            m.spl,
            m.steps
        );
    }
    let _ = writeln!(
        md,
        "\nOn the {} episodes that both solved, mean length / d: path-finder {:.3}, potential field {:.3}. \
         SPL's shortest path is the grid's (an upper bound of the true one by a few per cent).\n\n![evaluate]({{dir}}/evaluate.svg)",
        both.len(),
        lr(&ours),
        lr(&base)
    );
    let mut f = Figure::new("Random workspaces: path-finder (solid) vs potential field (dashed)");
    for i in 0..eps.len().min(3) {
        let w = &eps[i].workspace;
        let mut panel = Panel::workspace(format!("episode {i}"), w.room, &w.obstacles, w.goal);
        panel.path(
            &ours[i].points,
            super::maps::outcome_colour(ours[i].outcome),
            false,
        );
        panel.path(&base[i].points, colour::BASELINE, true);
        panel.start(eps[i].start);
        panel.note(format!(
            "path-finder: {:?}; potential field: {:?}",
            ours[i].outcome, base[i].outcome
        ));
        f.panels.push(panel);
    }
    f.legend(colour::GOAL, "path-finder reaches the goal")
        .legend(colour::COLLISION, "path-finder collides")
        .legend(colour::TIMEOUT, "path-finder 500 steps")
        .legend(colour::BASELINE, "potential field");
    Report {
        name: "evaluate".into(),
        json: serde_json::json!({"episodes": p.runs, "path_finder": m_ours, "potential_field": m_base,
            "both_solved": both.len(), "mean_draws": redraws}),
        markdown: md,
        files: vec![
            OutFile {
                name: "evaluate.csv".into(),
                contents: csv,
            },
            OutFile {
                name: "evaluate.svg".into(),
                contents: f.render(),
            },
        ],
    }
}
