//! `/parameter_events` (rcl_interfaces/msg/ParameterEvent): what the node announces when its
//! parameters appear or change.

use super::logic::NodeLogic;
use super::node_error::{NodeError, dds};
use crate::ros::wire::param_value::to_raw;
use crate::ros::wire::ros_args::Names;
use ros2_client::parameters::raw;
use ros2_client::{Context, Node};

/// `/parameter_events`: what the node announces when parameters appear or change.
pub(super) struct ParamEvents {
    publisher: ros2_client::Publisher<raw::ParameterEvent>,
    node: String,
}

impl ParamEvents {
    pub(super) fn advertise(
        ctx: &Context,
        node: &mut Node,
        names: &Names,
    ) -> Result<ParamEvents, NodeError> {
        Ok(ParamEvents {
            publisher: node
                .create_publisher::<raw::ParameterEvent>(&ctx.get_parameter_events_topic(), None)
                .map_err(dds("parameter_events"))?,
            node: names.fully_qualified_node(),
        })
    }

    /// Announces the current values of `names`: as new parameters, or as changed ones.
    pub(super) fn publish(&self, names: &[&str], logic: &NodeLogic, new: bool) {
        let params: Vec<raw::Parameter> = names
            .iter()
            .filter_map(|n| {
                logic.params().get(n).map(|v| raw::Parameter {
                    name: n.to_string(),
                    value: to_raw(&v),
                })
            })
            .collect();
        let (new_parameters, changed_parameters) = if new {
            (params, vec![])
        } else {
            (vec![], params)
        };
        let ev = raw::ParameterEvent {
            stamp: ros2_client::builtin_interfaces::Time::now(),
            node: self.node.clone(),
            new_parameters,
            changed_parameters,
            deleted_parameters: vec![],
        };
        let _ = self.publisher.publish(ev);
    }
}
