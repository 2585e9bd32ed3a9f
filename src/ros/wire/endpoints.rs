//! Creating a process's topics, subscriptions and publishers under its resolved names (with
//! `--ros-args` remapping and namespace), and the two QoS profiles of SPEC §4. Shared by the
//! node and the simulator.

use super::logging::Logger;
use super::messages::RosMessage;
use super::ros_args::{Names, RosArgsError};
use super::security::{Join, Padded, SecuritySettings};
use ros2_client::log::LogLevel;
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Subscription,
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
    node.create_publisher::<Padded<M>>(&t, Some(qos))
        .map(Publisher)
        .map_err(dds(name))
}

/// A ros2-client publisher whose messages go out CDR-padded to a multiple of 4 bytes
/// (`security::Padded`: without it RustDDS's secured readers cannot decrypt them).
pub struct Publisher<M: serde::Serialize>(ros2_client::Publisher<Padded<M>>);

impl<M: serde::Serialize> Publisher<M> {
    /// Publishes `message`; the error says why not.
    pub fn publish(&self, message: M) -> Result<(), String> {
        self.0.publish(Padded(message)).map_err(|e| e.to_string())
    }

    /// The DDS writer's GUID.
    pub fn guid(&self) -> ros2_client::dds::rustdds::GUID {
        self.0.guid()
    }

    /// How many readers this publisher of `node` is matched with now.
    pub fn subscription_count(&self, node: &Node) -> usize {
        self.0.get_subscription_count(node)
    }
}

/// The context options for `domain_id` with SROS2 as the environment and `--enclave` ask
/// (`security`); the warning to log when Permissive runs open.
fn context_options(
    domain_id: u16,
    names: &Names,
) -> Result<(ContextOptions, Option<String>), EndpointError> {
    let options = ContextOptions::new().domain_id(domain_id);
    let join = SecuritySettings::from_env(names.enclave.as_deref())
        .join()
        .map_err(|e| EndpointError::Dds(e.to_string()))?;
    Ok(match join {
        Join::Open => (options, None),
        Join::OpenWithWarning(w) => (options, Some(w)),
        #[cfg(feature = "sros2")]
        Join::Secured(dir) => {
            let note = format!("SROS2: secured, enclave {}", dir.display());
            super::security::set_padding(true);
            // SROS2's keys are not encrypted: no password.
            (options.enable_security(&dir, String::new()), Some(note))
        }
        #[cfg(not(feature = "sros2"))]
        Join::Secured(_) => unreachable!("SecuritySettings::join refuses without the feature"),
    })
}

/// Joins DDS domain `domain_id` as the node `names` (with /rosout, without ros2-client's own
/// parameter services: ours answer both service mappings), and its logger from `min` up.
/// SROS2 as `ROS_SECURITY_*` and `--enclave` say (`security`).
pub fn join(
    domain_id: u16,
    names: &Names,
    min: LogLevel,
) -> Result<(Context, Node, Logger), EndpointError> {
    super::security::install_dds_log_from_env();
    let (options, note) = context_options(domain_id, names)?;
    let ctx = Context::with_options(options).map_err(dds("context"))?;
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
    if let Some(n) = note {
        let level = if n.contains("UNSECURED") {
            LogLevel::Warn
        } else {
            LogLevel::Info
        };
        log.log(level, &n);
    }
    Ok((ctx, node, log))
}
