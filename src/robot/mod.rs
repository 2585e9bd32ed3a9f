//! What a real robot needs around the path-finder, with no middleware: a TF buffer,
//! obstacles (circles and walls) from a laser scan or an occupancy grid, kept steady from
//! one scan to the next, the robot's footprint, and a safety shield.

pub mod footprint;
pub mod grid_obstacles;
pub mod obstacle_tracker;
pub mod safety_shield;
pub mod scan_obstacles;
pub mod tf_buffer;
