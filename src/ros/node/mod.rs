//! The path-finder node: its parameters ([`params`]), its pure logic ([`logic`]), its bag
//! log ([`bag_log`]), its services ([`services`]) and the thin DDS task that wires them to
//! ROS 2 ([`dds_task`]).

pub mod bag_log;
pub mod bond;
pub mod dds_task;
pub mod discovery;
pub mod follow_path;
pub mod follow_path_dds;
pub mod lifecycle;
pub mod lifecycle_dds;
pub mod logic;
pub mod node_error;
pub mod param_events;
pub mod param_spec;
pub mod params;
pub mod services;
pub mod sim_time;
#[cfg(test)]
mod test_support;
pub mod tf_scan;
pub mod tf_scan_task;
pub mod visible;
