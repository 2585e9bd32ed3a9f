//! The `follow_path` action on DDS (issue 10 §5), in ROS 2's action naming: services
//! `<action>/_action/send_goal`, `cancel_goal`, `get_result` (reliable, volatile) served in
//! both service mappings like the parameter services (`ros::wire::dual_service`), and the
//! topics `<action>/_action/feedback` (reliable, volatile, depth 10) and
//! `<action>/_action/status` (reliable, transient local, depth 1). The goal logic is
//! [`super::follow_path::FollowPath`]; nothing here decides anything.
//!
//! Why not ros2-client's `AsyncActionServer`: it takes one service mapping per server, and
//! its `abort_executing_goal` never answers `get_result`; this way every goal's end answers
//! its waiting `get_result` requests, in the mapping each came in.

use super::follow_path::Effects;
use crate::ros::wire::action_messages::{
    CancelGoalRequest, CancelGoalResponse, FeedbackMessage, GetResultRequest, GetResultResponse,
    GoalStatusArray, SendGoalRequest, SendGoalResponse,
};
use crate::ros::wire::dual_service::{DualServer, Mappings, ReplyTo, ServiceError, ServiceHost};
use crate::ros::wire::endpoints::reliable;
use crate::ros::wire::logging::Logger;
use crate::ros::wire::security::Padded;
use ros2_client::dds::rustdds::{
    self, GUID, QosPolicies, RTPSEntity, TopicKind, no_key::DataWriter,
    serialization::CDRSerializerAdapter,
};
use ros2_client::qos::{Durability, History};

/// CDR-padded (`security::Padded`: RustDDS's secured readers need it).
type CdrWriter<T> = DataWriter<Padded<T>, CDRSerializerAdapter<Padded<T>, byteorder::LittleEndian>>;

/// The action's DDS endpoints.
pub struct ActionEndpoints {
    pub name: String,
    pub send_goal: DualServer<SendGoalRequest, SendGoalResponse>,
    pub cancel_goal: DualServer<CancelGoalRequest, CancelGoalResponse>,
    pub get_result: DualServer<GetResultRequest, GetResultResponse>,
    feedback: CdrWriter<FeedbackMessage>,
    status: CdrWriter<GoalStatusArray>,
}

fn create_err(name: &str) -> impl Fn(&dyn std::fmt::Display) -> ServiceError + '_ {
    move |e| ServiceError::Create {
        service: name.into(),
        message: e.to_string(),
    }
}

/// A raw CDR writer on the DDS topic `rt<topic>` of DDS type `type_name`.
fn writer<T: serde::Serialize>(
    host: &ServiceHost,
    topic: &str,
    type_name: &str,
    qos: &QosPolicies,
) -> Result<CdrWriter<T>, ServiceError> {
    let err = create_err(topic);
    let t = host
        .participant
        .create_topic(
            format!("rt{topic}"),
            type_name.into(),
            qos,
            TopicKind::NoKey,
        )
        .map_err(|e| err(&e))?;
    host.publisher
        .create_datawriter_no_key_cdr::<Padded<T>>(&t, Some(qos.clone()))
        .map_err(|e| err(&e))
}

impl ActionEndpoints {
    /// The endpoints of the absolute action name `action` (e.g. `/follow_path`) of type
    /// `nav2_msgs/action/FollowPath`.
    pub fn new(
        participant: rustdds::DomainParticipant,
        action: &str,
        mappings: Mappings,
    ) -> Result<ActionEndpoints, ServiceError> {
        let services: QosPolicies = (&reliable(10)).into();
        let host = ServiceHost::new(participant, &services)?;
        let base = format!("{action}/_action");
        let ty = |s: &str| {
            (
                format!("nav2_msgs::action::dds_::FollowPath_{s}_Request_"),
                format!("nav2_msgs::action::dds_::FollowPath_{s}_Response_"),
            )
        };
        let latched: QosPolicies = (&reliable(1)
            .durability(Durability::TransientLocal)
            .history(History::KeepLast { depth: 1 }))
            .into();
        Ok(ActionEndpoints {
            name: action.into(),
            send_goal: DualServer::with_types(
                &host,
                &format!("{base}/send_goal"),
                ty("SendGoal"),
                &services,
                mappings,
            )?,
            cancel_goal: DualServer::new(
                &host,
                &format!("{base}/cancel_goal"),
                "action_msgs",
                "CancelGoal",
                &services,
                mappings,
            )?,
            get_result: DualServer::with_types(
                &host,
                &format!("{base}/get_result"),
                ty("GetResult"),
                &services,
                mappings,
            )?,
            feedback: writer(
                &host,
                &format!("{base}/feedback"),
                "nav2_msgs::action::dds_::FollowPath_FeedbackMessage_",
                &services,
            )?,
            status: writer(
                &host,
                &format!("{base}/status"),
                "action_msgs::msg::dds_::GoalStatusArray_",
                &latched,
            )?,
        })
    }

    /// Readers' and writers' GUIDs, for `ros_discovery_info`.
    pub fn guids(&self) -> (Vec<GUID>, Vec<GUID>) {
        let (a, b) = self.send_goal.guids();
        let (c, d) = self.cancel_goal.guids();
        let (e, f) = self.get_result.guids();
        (
            vec![a, c, e],
            vec![b, d, f, self.feedback.guid(), self.status.guid()],
        )
    }

    /// Sends what the goal logic asks for: results, feedback, status; logs goal ends.
    pub fn apply(
        &self,
        fx: Effects<ReplyTo>,
        status: impl FnOnce() -> GoalStatusArray,
        log: &Logger,
    ) {
        for (to, resp) in &fx.results {
            if let Err(e) = self.get_result.reply(to, resp) {
                log.warn(&e.to_string());
            }
        }
        if let Some(f) = fx.feedback
            && let Err(e) = self.feedback.write(Padded(f), None)
        {
            log.warn(&format!("{}: cannot publish feedback: {e}", self.name));
        }
        if fx.status_changed
            && let Err(e) = self.status.write(Padded(status()), None)
        {
            log.warn(&format!("{}: cannot publish status: {e}", self.name));
        }
        for (id, status, res) in &fx.ended {
            log.info(&format!(
                "{} goal {} ended: status {status}, error_code {} {}",
                self.name,
                hex(id),
                res.error_code,
                res.error_msg
            ));
        }
    }
}

/// A goal id as hex.
pub fn hex(id: &[u8; 16]) -> String {
    id.iter().map(|b| format!("{b:02x}")).collect()
}
