//! reflex-nav: the reinforcement connectionist path-finder of Millán & Torras (1992),
//! "A Reinforcement Connectionist Approach to Robot Path Finding in Non-Maze-Like
//! Environments", as a pure core (no ROS, no MCAP, no I/O but files the caller names).
//!
//! Read with `shared/SPEC.md` §2: the equation numbers in the docs are the paper's.

// Index loops keep the paper's subscripts (i outputs, j hidden, k inputs) visible.
#![allow(clippy::needless_range_loop)]

pub mod agent;
// MCAP / rosbag2 adapter: not used by the core modules.
pub mod bag;
pub mod config;
pub mod critic;
pub mod curriculum;
pub mod dwa;
pub mod encode_line;
pub mod encoding;
pub mod experiments;
pub mod geometry;
pub mod laser;
pub mod model;
pub mod network;
pub mod online_learning;
pub mod output;
pub mod planner;
pub mod potential_field;
pub mod random_workspace;
pub mod reinforcement;
pub mod rng;
pub mod safety_shield;
// ROS 2 adapter (ros2-client): not used by the core modules.
pub mod ros;
pub mod scan_obstacles;
pub mod simulator;
pub mod svg;
pub mod tf_buffer;
pub mod trainer;
pub mod version;
pub mod workspace;
pub mod world;
