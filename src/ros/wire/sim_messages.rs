//! Messages only the simulator uses: rosgraph_msgs/msg/Clock for `/clock` (sim time).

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
