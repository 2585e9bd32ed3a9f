//! Messages only the simulator uses: rosgraph_msgs/msg/Clock for `/clock` (sim time), and
//! the std_srvs/srv/SetBool request and response as ros2-client service types, so that the
//! demo can call the node's `~/set_learning` through the same service interface as any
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

/// std_srvs/srv/SetBool response.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct SetBoolAnswer {
    pub success: bool,
    pub message: String,
}
impl ros2_client::Message for SetBoolAnswer {}
