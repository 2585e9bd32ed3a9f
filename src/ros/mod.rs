//! The ROS 2 side of reflex-nav: messages, their schemas, the node's pure logic and its
//! DDS task. Only `ros::dds` talks to ros2-client; everything else is plain data and
//! functions, testable without a network.

pub mod adapters;
pub mod bag_play;
pub mod bag_replay;
pub mod dds;
pub mod demo;
pub mod dual_service;
pub mod endpoints;
pub mod logging;
pub mod messages;
pub mod msg_def;
pub mod node_log;
pub mod node_logic;
pub mod params;
pub mod ros_args;
pub mod schema;
pub mod sim_bag;
pub mod sim_logic;
pub mod sim_messages;
pub mod sim_node;
pub mod sim_recording;
