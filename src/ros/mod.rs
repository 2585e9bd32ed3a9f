//! The ROS 2 side of reflex-nav, one folder per role:
//!
//! - [`wire`]: what the node, the simulator and replay share — message structs and their
//!   schemas, topic/QoS helpers, `--ros-args`, `/rosout` logging, message → geometry
//!   adapters, services in both mappings.
//! - [`node`]: the path-finder node — its parameters, pure logic, bag log and DDS task.
//! - [`sim`]: the simulated robot and world — pure logic, DDS task, bag recordings.
//! - [`replay`]: bags read back — re-running the node's logic, or playing them on DDS.
//! - [`demo`]: the node and the simulator in one process; [`demo_report`] reads its report.
//!
//! Only the DDS tasks (`node::dds_task`, `sim::dds_task`, `replay::playback`) and the
//! wire helpers talk to ros2-client; everything else is plain data and functions,
//! testable without a network.

pub mod demo;
pub mod demo_report;
pub mod node;
pub mod replay;
pub mod sim;
pub mod wire;
