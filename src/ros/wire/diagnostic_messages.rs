//! diagnostic_msgs (Jazzy): what the node says of its own health on `/diagnostics`, as
//! `diagnostic_updater` publishes it (rqt_robot_monitor, Foxglove's diagnostics panel and
//! `diagnostic_aggregator` read it). Plain serde structs, field for field as the `.msg`
//! files under `msgs/ros2_std/diagnostic_msgs` (checked by `tests/msg_definitions.rs`).

use super::messages::{Header, RosMessage};
use serde::{Deserialize, Serialize};

macro_rules! ros_message {
    ($ty:ident) => {
        impl RosMessage for $ty {
            const PACKAGE: &'static str = "diagnostic_msgs";
            const NAME: &'static str = stringify!($ty);
        }
    };
}

/// diagnostic_msgs/msg/KeyValue.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct KeyValue {
    pub key: String,
    pub value: String,
}
ros_message!(KeyValue);

/// diagnostic_msgs/msg/DiagnosticStatus: `level` is a `byte` (an octet on the wire).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct DiagnosticStatus {
    pub level: u8,
    pub name: String,
    pub message: String,
    pub hardware_id: String,
    pub values: Vec<KeyValue>,
}
ros_message!(DiagnosticStatus);

impl DiagnosticStatus {
    pub const OK: u8 = 0;
    pub const WARN: u8 = 1;
    pub const ERROR: u8 = 2;
    pub const STALE: u8 = 3;
}

/// diagnostic_msgs/msg/DiagnosticArray.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct DiagnosticArray {
    pub header: Header,
    pub status: Vec<DiagnosticStatus>,
}
ros_message!(DiagnosticArray);
