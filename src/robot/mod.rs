//! What a real robot needs around the path-finder, with no middleware: a TF buffer,
//! circular obstacles from a laser scan, a safety shield, and the motion that tracks a step.

pub mod motion;
pub mod safety_shield;
pub mod scan_obstacles;
pub mod tf_buffer;
