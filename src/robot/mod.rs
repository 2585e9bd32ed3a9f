//! What a real robot needs around the path-finder, with no middleware: a TF buffer,
//! obstacles (circles and walls) from a laser scan or an occupancy grid, kept steady from
//! one scan to the next, the robot's footprint, a safety shield, the motion that tracks
//! a step, and Nav2's progress and goal checkers and speed limit.

pub mod footprint;
pub mod goal_checker;
pub mod grid_obstacles;
pub mod motion;
pub mod obstacle_tracker;
pub mod progress_checker;
pub mod safety_shield;
pub mod scan_obstacles;
pub mod shielded_command;
pub mod speed_limit;
pub mod tf_buffer;
