//! The wire layer the node, the simulator and replay share: message structs (SPEC §4) and
//! their `.msg` definitions and rosbag2 schemas, topic/QoS helpers, `--ros-args`, parameter
//! values, `/rosout` logging, message → geometry adapters, services in both mappings.

pub mod action_messages;
pub mod adapters;
pub mod diagnostic_messages;
pub mod dual_service;
pub mod endpoints;
pub mod lifecycle_messages;
pub mod logging;
pub mod messages;
pub mod msg_def;
pub mod param_value;
pub mod ros_args;
pub mod schema;
pub mod security;
pub mod sim_messages;
pub mod tf_scan_adapters;
pub mod tf_scan_messages;
