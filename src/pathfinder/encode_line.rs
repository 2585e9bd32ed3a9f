//! One line of `reflex-nav encode` (SPEC.md §3): a JSON scene in, the five input signals
//! (eq. 2, eqs. 28–40) and, with `prev`, the reinforcement z (eqs. 5–6) out, or why the
//! line was refused.
//! In the library so that the line parser can be fuzzed and tested without the binary.

use crate::pathfinder::constants::Constants;
use crate::pathfinder::encoding::encode;
use crate::pathfinder::reinforcement::reinforce;
use crate::world::geometry::{Circle, Point, Room};
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Scene {
    robot: [f64; 2],
    goal: [f64; 2],
    #[serde(default)]
    obstacles: Vec<[f64; 3]>,
    #[serde(default)]
    prev: Option<[f64; 2]>,
    #[serde(default)]
    room: Option<[f64; 4]>,
}

/// The largest coordinate or radius a line may give (m): squared distances of such values
/// stay finite; beyond about 1e154 they overflow and the encoding's eq. 30 divides
/// infinities (a robot at 3.4e218 gave a NaN signal: fuzz finding 12).
pub const MAX_ABS: f64 = 1e12;

/// One line's answer: the signals and z, or why the line was refused.
pub fn answer(line: &str, k: &Constants) -> Result<serde_json::Value, String> {
    let s: Scene = serde_json::from_str(line).map_err(|e| format!("bad JSON: {e}"))?;
    let finite = |what: &str, v: &[f64]| {
        if v.iter().all(|x| x.is_finite() && x.abs() <= MAX_ABS) {
            Ok(())
        } else {
            Err(format!(
                "{what}: values must be finite and at most {MAX_ABS:e} in magnitude"
            ))
        }
    };
    finite("robot", &s.robot)?;
    finite("goal", &s.goal)?;
    let mut obstacles = Vec::with_capacity(s.obstacles.len());
    for (i, o) in s.obstacles.iter().enumerate() {
        finite(&format!("obstacles[{i}]"), o)?;
        if o[2] <= 0.0 {
            return Err(format!("obstacles[{i}]: radius must be > 0, got {}", o[2]));
        }
        obstacles.push(Circle::new(o[0], o[1], o[2]));
    }
    let room = match s.room {
        Some(r) => {
            finite("room", &r)?;
            if r[2] <= r[0] || r[3] <= r[1] {
                return Err("room: needs x0 < x1 and y0 < y1".into());
            }
            Room {
                x0: r[0],
                y0: r[1],
                x1: r[2],
                y1: r[3],
            }
        }
        None => Room::PAPER,
    };
    let robot = Point::new(s.robot[0], s.robot[1]);
    let goal = Point::new(s.goal[0], s.goal[1]);
    let sig = encode(robot, goal, &obstacles, &k.signals);
    let mut out = serde_json::json!({ "signals": sig.as_array() });
    if let Some(p) = s.prev {
        finite("prev", &p)?;
        let o = reinforce(
            Point::new(p[0], p[1]),
            robot,
            goal,
            &obstacles,
            &room,
            &k.signals,
        );
        out["z"] = serde_json::json!(o.z);
    }
    Ok(out)
}
