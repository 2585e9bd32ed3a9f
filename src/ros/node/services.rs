//! The node's services on DDS (dual mapping, `ros::wire::dual_service`): its own
//! `~/set_learning` and `~/save_model`, and the six standard rcl_interfaces parameter services,
//! read as one stream of calls ([`Services::calls`]) and answered from [`NodeLogic`]
//! ([`Services::answer`]). Nothing here decides anything.

use super::logic::NodeLogic;
use super::node_error::NodeError;
use super::param_events::ParamEvents;
use super::params::{SPECS, spec};
use crate::ros::wire::dual_service::{DualServer, Incoming, Mappings, ReplyTo, ServiceHost};
use crate::ros::wire::endpoints::reliable;
use crate::ros::wire::logging::Logger;
use crate::ros::wire::messages::{SetBoolRequest, SuccessResponse, TriggerRequest};
use crate::ros::wire::param_value::{from_raw, to_raw};
use crate::ros::wire::ros_args::Names;
use futures::StreamExt;
use futures::stream::{LocalBoxStream, SelectAll};
use ros2_client::Context;
use ros2_client::dds::rustdds::{GUID, QosPolicies};
use ros2_client::parameters::{self as rparams, ParameterDescriptor, raw};
use ros2_client::rcl_interfaces as rcl;

/// A request to one of the node's services, as read.
pub(super) enum ServiceCall {
    SetLearning(Incoming<SetBoolRequest>),
    SaveModel(Incoming<TriggerRequest>),
    List(Incoming<rcl::ListParametersRequest>),
    Get(Incoming<rcl::GetParametersRequest>),
    GetTypes(Incoming<rcl::GetParameterTypesRequest>),
    Set(Incoming<rcl::SetParametersRequest>),
    SetAtomically(Incoming<rcl::SetParametersRequest>),
    Describe(Incoming<rcl::DescribeParametersRequest>),
}

/// The node's services: its own two and the six standard parameter services.
pub(super) struct Services {
    set_learning: DualServer<SetBoolRequest, SuccessResponse>,
    save_model: DualServer<TriggerRequest, SuccessResponse>,
    list: DualServer<rcl::ListParametersRequest, rcl::ListParametersResponse>,
    get: DualServer<rcl::GetParametersRequest, rcl::GetParametersResponse>,
    get_types: DualServer<rcl::GetParameterTypesRequest, rcl::GetParameterTypesResponse>,
    set: DualServer<rcl::SetParametersRequest, rcl::SetParametersResponse>,
    set_atomically: DualServer<rcl::SetParametersRequest, rcl::SetParametersAtomicallyResponse>,
    describe: DualServer<rcl::DescribeParametersRequest, rcl::DescribeParametersResponse>,
}

impl Services {
    /// Their request readers' and reply writers' GUIDs (for `ros_discovery_info`).
    pub(super) fn guids(&self) -> (Vec<GUID>, Vec<GUID>) {
        let all = [
            self.set_learning.guids(),
            self.save_model.guids(),
            self.list.guids(),
            self.get.guids(),
            self.get_types.guids(),
            self.set.guids(),
            self.set_atomically.guids(),
            self.describe.guids(),
        ];
        all.into_iter().unzip()
    }

    pub(super) fn new(
        ctx: &Context,
        names: &Names,
        mappings: Mappings,
    ) -> Result<Services, NodeError> {
        let qos: QosPolicies = (&reliable(10)).into();
        let host = ServiceHost::new(ctx.domain_participant(), &qos)?;
        macro_rules! server {
            ($name:literal, $pkg:literal, $ty:literal) => {
                DualServer::new(&host, &names.resolve($name)?, $pkg, $ty, &qos, mappings)?
            };
        }
        Ok(Services {
            set_learning: server!("~/set_learning", "std_srvs", "SetBool"),
            save_model: server!("~/save_model", "std_srvs", "Trigger"),
            list: server!("~/list_parameters", "rcl_interfaces", "ListParameters"),
            get: server!("~/get_parameters", "rcl_interfaces", "GetParameters"),
            get_types: server!(
                "~/get_parameter_types",
                "rcl_interfaces",
                "GetParameterTypes"
            ),
            set: server!("~/set_parameters", "rcl_interfaces", "SetParameters"),
            set_atomically: server!(
                "~/set_parameters_atomically",
                "rcl_interfaces",
                "SetParametersAtomically"
            ),
            describe: server!(
                "~/describe_parameters",
                "rcl_interfaces",
                "DescribeParameters"
            ),
        })
    }
}

impl Services {
    /// Every service's requests as one stream, in turn.
    pub(super) fn calls(&self) -> SelectAll<LocalBoxStream<'_, ServiceCall>> {
        futures::stream::select_all([
            self.set_learning
                .requests()
                .map(ServiceCall::SetLearning)
                .boxed_local(),
            self.save_model
                .requests()
                .map(ServiceCall::SaveModel)
                .boxed_local(),
            self.list.requests().map(ServiceCall::List).boxed_local(),
            self.get.requests().map(ServiceCall::Get).boxed_local(),
            self.get_types
                .requests()
                .map(ServiceCall::GetTypes)
                .boxed_local(),
            self.set.requests().map(ServiceCall::Set).boxed_local(),
            self.set_atomically
                .requests()
                .map(ServiceCall::SetAtomically)
                .boxed_local(),
            self.describe
                .requests()
                .map(ServiceCall::Describe)
                .boxed_local(),
        ])
    }

    /// Answers one call from `logic` (a request that could not be read is logged and
    /// dropped); changed parameters are announced on `events`.
    pub(super) fn answer(
        &self,
        call: ServiceCall,
        logic: &mut NodeLogic,
        events: &ParamEvents,
        log: &Logger,
    ) {
        match call {
            ServiceCall::SetLearning(r) => {
                if let Some((req, to)) = bad_request("set_learning", r, log) {
                    let message = logic.set_learning(req.data);
                    log.info(&format!("~/set_learning {}: {message}", req.data));
                    let resp = SuccessResponse {
                        success: true,
                        message,
                    };
                    reply(&self.set_learning, &to, resp, log);
                }
            }
            ServiceCall::SaveModel(r) => {
                if let Some((_, to)) = bad_request("save_model", r, log) {
                    reply(&self.save_model, &to, save_model(logic, log), log);
                }
            }
            ServiceCall::List(r) => {
                if let Some((req, to)) = bad_request("list_parameters", r, log) {
                    reply(&self.list, &to, list_parameters(&req), log);
                }
            }
            ServiceCall::Get(r) => {
                if let Some((req, to)) = bad_request("get_parameters", r, log) {
                    reply(&self.get, &to, get_parameters(logic, &req), log);
                }
            }
            ServiceCall::GetTypes(r) => {
                if let Some((req, to)) = bad_request("get_parameter_types", r, log) {
                    reply(&self.get_types, &to, get_parameter_types(logic, &req), log);
                }
            }
            ServiceCall::Set(r) => {
                if let Some((req, to)) = bad_request("set_parameters", r, log) {
                    reply(
                        &self.set,
                        &to,
                        set_parameters(logic, &req, events, log),
                        log,
                    );
                }
            }
            ServiceCall::SetAtomically(r) => {
                if let Some((req, to)) = bad_request("set_parameters_atomically", r, log) {
                    let resp = set_parameters_atomically(logic, &req, events);
                    reply(&self.set_atomically, &to, resp, log);
                }
            }
            ServiceCall::Describe(r) => {
                if let Some((req, to)) = bad_request("describe_parameters", r, log) {
                    let values = req.names.iter().map(|n| describe(logic, n)).collect();
                    let resp = rcl::DescribeParametersResponse { values };
                    reply(&self.describe, &to, resp, log);
                }
            }
        }
    }
}

/// `get_parameter_types`: each type, `NOT_SET` (0) for an unknown name.
fn get_parameter_types(
    logic: &NodeLogic,
    req: &rcl::GetParameterTypesRequest,
) -> rcl::GetParameterTypesResponse {
    let values = req
        .names
        .iter()
        .map(|n| logic.params().get(n).map_or(0, |v| v.type_id()))
        .collect();
    rcl::GetParameterTypesResponse { values }
}

/// Applies a SetParameters request to `logic`, one result per parameter.
fn set_each(logic: &mut NodeLogic, params: &[raw::Parameter]) -> Vec<raw::SetParametersResult> {
    params
        .iter()
        .map(|p| {
            let r = from_raw(&p.value)
                .and_then(|v| logic.set_param(&p.name, &v).map_err(|e| e.to_string()));
            raw::SetParametersResult {
                successful: r.is_ok(),
                reason: r.err().unwrap_or_default(),
            }
        })
        .collect()
}

/// `describe_parameters`: the declaration's descriptor (range, read-only, description).
fn describe(logic: &NodeLogic, name: &str) -> raw::ParameterDescriptor {
    spec(name).map_or_else(
        || ParameterDescriptor::unknown(name).into(),
        |s| s.descriptor(logic.params()).into(),
    )
}

pub(super) fn reply<Req, Resp: serde::Serialize + 'static>(
    server: &DualServer<Req, Resp>,
    to: &ReplyTo,
    resp: Resp,
    log: &Logger,
) where
    Req: serde::de::DeserializeOwned + 'static,
{
    if let Err(e) = server.reply(to, &resp) {
        log.warn(&e.to_string());
    }
}

pub(super) fn bad_request<T>(server: &str, r: Incoming<T>, log: &Logger) -> Option<(T, ReplyTo)> {
    match r {
        Ok(x) => Some(x),
        Err(e) => {
            log.warn(&format!("ignored a request on {server}: {e}"));
            None
        }
    }
}

/// `~/save_model`: writes the model, answers with its path or the reason it failed.
fn save_model(logic: &NodeLogic, log: &Logger) -> SuccessResponse {
    match logic.save_model() {
        Ok(p) => {
            log.info(&format!("~/save_model wrote {}", p.display()));
            SuccessResponse {
                success: true,
                message: p.display().to_string(),
            }
        }
        Err(e) => {
            log.warn(&format!("~/save_model failed: {e}"));
            SuccessResponse {
                success: false,
                message: e,
            }
        }
    }
}

/// `list_parameters`: the names under any of the prefixes (all when none).
fn list_parameters(req: &rcl::ListParametersRequest) -> rcl::ListParametersResponse {
    let names: Vec<String> = SPECS
        .iter()
        .map(|s| s.name.to_string())
        .filter(|n| {
            req.prefixes.is_empty() || req.prefixes.iter().any(|p| n.starts_with(p.as_str()))
        })
        .collect();
    let result = rcl::ListParametersResult {
        names,
        prefixes: vec![],
    };
    rcl::ListParametersResponse { result }
}

/// `get_parameters`: each value, `NOT_SET` for an unknown name.
fn get_parameters(
    logic: &NodeLogic,
    req: &rcl::GetParametersRequest,
) -> rcl::GetParametersResponse {
    let values = req
        .names
        .iter()
        .map(|n| {
            logic
                .params()
                .get(n)
                .map_or_else(|| rparams::ParameterValue::NotSet.into(), |v| to_raw(&v))
        })
        .collect();
    rcl::GetParametersResponse { values }
}

/// `set_parameters`: each parameter on its own; the changed ones announced and logged.
fn set_parameters(
    logic: &mut NodeLogic,
    req: &rcl::SetParametersRequest,
    events: &ParamEvents,
    log: &Logger,
) -> rcl::SetParametersResponse {
    let results = set_each(logic, &req.parameter);
    let changed: Vec<&str> = req
        .parameter
        .iter()
        .zip(&results)
        .filter(|(_, r)| r.successful)
        .map(|(p, _)| p.name.as_str())
        .collect();
    if !changed.is_empty() {
        events.publish(&changed, logic, false);
    }
    for (p, r) in req.parameter.iter().zip(&results) {
        if r.successful {
            log.info(&format!("parameter {} set", p.name));
        } else {
            log.warn(&format!("parameter {} refused: {}", p.name, r.reason));
        }
    }
    rcl::SetParametersResponse { results }
}

/// `set_parameters_atomically`: all of them on a trial copy, kept only if every one passed.
fn set_parameters_atomically(
    logic: &mut NodeLogic,
    req: &rcl::SetParametersRequest,
    events: &ParamEvents,
) -> rcl::SetParametersAtomicallyResponse {
    let mut trial = logic.clone();
    let results = set_each(&mut trial, &req.parameter);
    let failed: Vec<String> = req
        .parameter
        .iter()
        .zip(&results)
        .filter(|(_, r)| !r.successful)
        .map(|(p, r)| format!("{}: {}", p.name, r.reason))
        .collect();
    let result = if failed.is_empty() {
        *logic = trial;
        let changed: Vec<&str> = req.parameter.iter().map(|p| p.name.as_str()).collect();
        events.publish(&changed, logic, false);
        raw::SetParametersResult {
            successful: true,
            reason: String::new(),
        }
    } else {
        raw::SetParametersResult {
            successful: false,
            reason: failed.join("; "),
        }
    };
    rcl::SetParametersAtomicallyResponse { result }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::wire::param_value::ParamValue;

    #[test]
    fn parameter_values_round_trip_through_the_wire_type() {
        for v in [
            ParamValue::Bool(true),
            ParamValue::Integer(-3),
            ParamValue::Double(0.25),
            ParamValue::String("map".into()),
            ParamValue::DoubleArray(vec![0.0, 1.5]),
        ] {
            let raw = to_raw(&v);
            assert_eq!(raw.ptype, v.type_id());
            assert_eq!(from_raw(&raw), Ok(v));
        }
        let ints = to_raw_int_array(&[1, 2]);
        assert_eq!(from_raw(&ints), Ok(ParamValue::DoubleArray(vec![1.0, 2.0])));
        assert!(from_raw(&rparams::ParameterValue::NotSet.into()).is_err());
    }

    fn to_raw_int_array(a: &[i64]) -> raw::ParameterValue {
        rparams::ParameterValue::IntegerArray(a.to_vec()).into()
    }
}
