//! Messages only the simulator uses: rosgraph_msgs/msg/Clock for `/clock` (sim time), and
//! std_srvs' SetBool and Trigger requests and responses as ros2-client service types, so
//! that the demo can call the node's `~/set_learning` and `~/save_model` through the same service interface as any
//! ROS 2 client.

use super::messages::{RosMessage, Time};
use serde::{Deserialize, Serialize};

/// rosgraph_msgs/msg/Clock: the simulation time that nodes with `use_sim_time` follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Clock {
    pub clock: Time,
}

impl RosMessage for Clock {
    const PACKAGE: &'static str = "rosgraph_msgs";
    const NAME: &'static str = "Clock";
}

/// std_srvs/srv/SetBool request, as a ros2-client client sends it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SetBoolCall {
    pub data: bool,
}
impl ros2_client::Message for SetBoolCall {}

/// std_srvs/srv/Trigger request: an empty structure, one `uint8` on the wire.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct TriggerCall {
    pub structure_needs_at_least_one_member: u8,
}
impl ros2_client::Message for TriggerCall {}

/// std_srvs/srv/SetBool and std_srvs/srv/Trigger response (the same fields).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SetBoolAnswer {
    pub success: bool,
    pub message: String,
}
impl ros2_client::Message for SetBoolAnswer {}
