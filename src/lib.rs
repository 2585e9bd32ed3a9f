//! reflex-nav: the reinforcement connectionist path-finder of Millán & Torras (1992),
//! "A Reinforcement Connectionist Approach to Robot Path Finding in Non-Maze-Like
//! Environments", as a pure core (no ROS, no MCAP, no I/O but files the caller names) with
//! thin ROS 2 and rosbag2 adapters beside it.
//!
//! Read with `shared/SPEC.md` §2: the equation numbers in the docs are the paper's.
//!
//! The core, from the bottom up (a module imports only from those above it in this list;
//! `tests/layering.rs` fails when one does not):
//! - [`rng`]: the one seeded generator (D14);
//! - [`world`]: geometry, workspaces, the planner, the simulated world and laser;
//! - [`pathfinder`]: the paper's path-finder (§3–4) and its paths (§5);
//! - [`baselines`]: the controllers it is measured against;
//! - [`training`]: Fig. 5, §5.2, the curriculum, on-line learning, model files;
//! - [`robot`]: TF, scan → obstacles, the safety shield;
//! - [`figures`]: the figures, as SVG text;
//! - [`experiments`]: the paper's experiments and the evaluation.
//!
//! The adapters: [`bag`] (rosbag2 / MCAP / SQLite) and [`ros`] (ros2-client). No core module
//! imports them.

// Index loops keep the paper's subscripts (i outputs, j hidden, k inputs) visible.
#![allow(clippy::needless_range_loop)]

pub mod baselines;
pub mod experiments;
pub mod figures;
pub mod pathfinder;
pub mod rng;
pub mod robot;
pub mod training;
pub mod world;

pub mod bag;
pub mod ros;
