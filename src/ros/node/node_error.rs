//! Why the node could not start or had to stop: one error for the DDS task and its services.

use crate::ros::wire::dual_service::ServiceError;
use crate::ros::wire::endpoints::EndpointError;
use crate::ros::wire::ros_args::RosArgsError;

/// Why the node could not start or had to stop.
#[derive(Debug, thiserror::Error)]
pub enum NodeError {
    #[error("DDS: {0}")]
    Dds(String),
    #[error(transparent)]
    Name(#[from] RosArgsError),
    #[error(transparent)]
    Service(#[from] ServiceError),
    #[error("{0}")]
    Log(String),
}

impl From<EndpointError> for NodeError {
    fn from(e: EndpointError) -> NodeError {
        match e {
            EndpointError::Dds(m) => NodeError::Dds(m),
            EndpointError::Name(n) => NodeError::Name(n),
        }
    }
}

pub(super) fn dds<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> NodeError + '_ {
    move |e| NodeError::Dds(format!("{what}: {e}"))
}
