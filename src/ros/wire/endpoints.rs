//! Creating a process's topics, subscriptions and publishers under its resolved names (with
//! `--ros-args` remapping and namespace), and the two QoS profiles of SPEC §4. Shared by the
//! node and the simulator.

use super::logging::Logger;
use super::messages::RosMessage;
use super::ros_args::{Names, RosArgsError};
use ros2_client::log::LogLevel;
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher,
    Subscription,
};

/// Why an endpoint could not be made.
#[derive(Debug, thiserror::Error)]
pub enum EndpointError {
    #[error("DDS: {0}")]
    Dds(String),
    #[error(transparent)]
    Name(#[from] RosArgsError),
}

fn dds<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> EndpointError + '_ {
    move |e| EndpointError::Dds(format!("{what}: {e}"))
}

/// Reliable, volatile, keep-last `depth`.
pub fn reliable(depth: usize) -> QosProfile {
    QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// Best effort, volatile, keep-last `depth`.
pub fn best_effort(depth: usize) -> QosProfile {
    QosProfile::subscription_default()
        .reliability_best_effort()
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth })
}

/// The DDS topic of the relative ROS name `name` for messages of type `M`.
pub fn topic<M: RosMessage>(
    node: &mut Node,
    names: &Names,
    name: &str,
    qos: &QosProfile,
) -> Result<ros2_client::dds::rustdds::Topic, EndpointError> {
    let resolved = names.resolve(name)?;
    let n = Name::parse(&resolved).map_err(dds(&resolved))?;
    node.create_topic(&n, MessageTypeName::new(M::PACKAGE, M::NAME), qos)
        .map_err(dds(&resolved))
}

/// A subscription on `name` with `qos`.
pub fn subscribe<M: RosMessage>(
    node: &mut Node,
    names: &Names,
    name: &str,
    qos: QosProfile,
) -> Result<Subscription<M>, EndpointError> {
    let t = topic::<M>(node, names, name, &qos)?;
    node.create_subscription::<M>(&t, Some(qos))
        .map_err(dds(name))
}

/// A publisher on `name` with `qos`.
pub fn advertise<M: RosMessage>(
    node: &mut Node,
    names: &Names,
    name: &str,
    qos: QosProfile,
) -> Result<Publisher<M>, EndpointError> {
    let t = topic::<M>(node, names, name, &qos)?;
    node.create_publisher::<M>(&t, Some(qos)).map_err(dds(name))
}

/// Joins DDS domain `domain_id` as the node `names` (with /rosout, without ros2-client's own
/// parameter services: ours answer both service mappings), and its logger from `min` up.
pub fn join(
    domain_id: u16,
    names: &Names,
    min: LogLevel,
) -> Result<(Context, Node, Logger), EndpointError> {
    let ctx = Context::with_options(ContextOptions::new().domain_id(domain_id))
        .map_err(dds("context"))?;
    let node_name = NodeName::new(&names.namespace, &names.node).map_err(dds("node name"))?;
    let node = ctx
        .new_node(
            node_name,
            NodeOptions::new()
                .enable_rosout(true)
                .start_parameter_services(false),
        )
        .map_err(dds("node"))?;
    let log = Logger::new(node.logging_handle(), names.fully_qualified_node(), min);
    Ok((ctx, node, log))
}
