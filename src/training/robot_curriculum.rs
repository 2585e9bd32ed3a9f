//! Beyond the paper (issue 22): robot worlds in the curriculum (`robot_worlds`).
//!
//! After the workspace files and the random generator's circles, the curriculum can train on
//! the seeded robot worlds of `experiment evaluate` (src/world/robot_world.rs): circles, boxes
//! and thin walls in a room whose four sides are walls, a round body of radius `body`. Each
//! world is learnt in the body's configuration space ([`Workspace::grown_by`]), as the
//! evaluation's robot rows and the node (`robot_radius`) see it: every circle and segment
//! grown by the body, the room shrunk; the segments (walls, the boxes' edges, the room's
//! sides) reach the encoding through the workspace's scene as they do there. The kinds are
//! interleaved (the first world of each kind, then the second of each, ...), so that the
//! memory of §4.2's keep rule holds both kinds from the start.
//!
//! [`Workspace::grown_by`]: crate::world::workspace::Workspace::grown_by

use crate::world::geometry::Room;
use crate::world::random_workspace::RandomWorkspace;
use crate::world::robot_world::{ObstacleMix, RobotWorldSpec, for_seed};
use rayon::prelude::*;
use serde::Deserialize;

/// The `robot_worlds` key as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRobotWorlds {
    room: [f64; 4],
    body: f64,
    endpoint_clearance: f64,
    min_start_goal: f64,
    free_margin: f64,
    max_draws: usize,
    kinds: Vec<RawKind>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawKind {
    mix: ObstacleMix,
    /// First world seed and number of worlds.
    seeds: [u64; 2],
}

/// A validated `robot_worlds` key: one generator per kind with its seeds [first, count].
#[derive(Clone, Debug, PartialEq)]
pub struct RobotWorlds {
    /// The body every kind is drawn for and grown by.
    pub body: f64,
    pub kinds: Vec<(RobotWorldSpec, [u64; 2])>,
}

impl RobotWorlds {
    /// The training worlds, kinds interleaved, each in the body's configuration space.
    pub fn workspaces(&self) -> Vec<RandomWorkspace> {
        let longest = self.kinds.iter().map(|k| k.1[1]).max().unwrap_or(0);
        let order: Vec<(usize, u64)> = (0..longest)
            .flat_map(|i| (0..self.kinds.len()).map(move |k| (k, i)))
            .filter(|&(k, i)| i < self.kinds[k].1[1])
            .collect();
        order
            .par_iter()
            .map(|&(k, i)| {
                let (spec, seeds) = &self.kinds[k];
                let mut w = for_seed(spec, seeds[0] + i);
                w.workspace = w.workspace.grown_by(self.body);
                w
            })
            .collect()
    }

    /// The seed ranges [first, count], one per kind.
    pub fn seeds(&self) -> Vec<[u64; 2]> {
        self.kinds.iter().map(|k| k.1).collect()
    }
}

/// Validates the key; `Err((key, reason))` names what is wrong.
pub(crate) fn validate(raw: RawRobotWorlds) -> Result<RobotWorlds, (&'static str, String)> {
    let bad = |key: &'static str, reason: &str| Err((key, reason.to_string()));
    let [x0, y0, x1, y1] = raw.room;
    let room = Room { x0, y0, x1, y1 };
    let finite = raw.room.iter().all(|v| v.is_finite());
    if !(finite && x1 - x0 > 1.0 && y1 - y0 > 1.0) {
        return bad("robot_worlds.room", "needs x1 - x0 > 1 and y1 - y0 > 1");
    }
    if !(raw.body.is_finite() && (0.0..1.0).contains(&raw.body)) {
        return bad("robot_worlds.body", "must lie in [0, 1)");
    }
    let nonneg = |v: f64| v.is_finite() && v >= 0.0;
    if !(nonneg(raw.endpoint_clearance) && nonneg(raw.free_margin)) {
        return bad(
            "robot_worlds.endpoint_clearance",
            "endpoint_clearance and free_margin must be >= 0",
        );
    }
    if !(raw.min_start_goal.is_finite() && raw.min_start_goal > 0.0) {
        return bad("robot_worlds.min_start_goal", "must be > 0");
    }
    if raw.max_draws == 0 || raw.kinds.is_empty() {
        return bad(
            "robot_worlds.kinds",
            "needs at least one kind and max_draws >= 1",
        );
    }
    let mut kinds = Vec::with_capacity(raw.kinds.len());
    for k in raw.kinds {
        check_mix(&k.mix)?;
        if k.seeds[1] == 0 || k.seeds[0].checked_add(k.seeds[1]).is_none() {
            return bad("robot_worlds.kinds.seeds", "needs at least one world");
        }
        let spec = RobotWorldSpec {
            room,
            mix: k.mix,
            body: raw.body,
            endpoint_clearance: raw.endpoint_clearance,
            min_start_goal: raw.min_start_goal,
            free_margin: raw.free_margin,
            max_draws: raw.max_draws,
        };
        kinds.push((spec, k.seeds));
    }
    Ok(RobotWorlds {
        body: raw.body,
        kinds,
    })
}

/// Counts `[min, max]` with min ≤ max ≤ 100, sizes `[min, max]` with 0 < min ≤ max.
fn check_mix(m: &ObstacleMix) -> Result<(), (&'static str, String)> {
    let counts = [m.circles, m.boxes, m.walls];
    if counts.iter().any(|c| c[0] > c[1] || c[1] > 100) {
        return Err((
            "robot_worlds.kinds.mix",
            "counts need min <= max <= 100".into(),
        ));
    }
    let sizes = [m.circle_radius, m.box_side, m.wall_length];
    if (sizes.iter()).any(|s| !(s[0].is_finite() && s[1].is_finite() && 0.0 < s[0] && s[0] <= s[1]))
    {
        return Err(("robot_worlds.kinds.mix", "sizes need 0 < min <= max".into()));
    }
    Ok(())
}

/// True when the seed ranges `a` and `b` ([first, count]) share a seed.
pub fn overlap(a: [u64; 2], b: [u64; 2]) -> bool {
    let (a0, a1) = (a[0], a[0].saturating_add(a[1]));
    let (b0, b1) = (b[0], b[0].saturating_add(b[1]));
    a0 < b1 && b0 < a1
}
