//! The `follow_path` action on DDS (issue 10 §5), in ROS 2's action naming: services
//! `<action>/_action/send_goal`, `cancel_goal`, `get_result` (reliable, volatile) served in
//! both service mappings like the parameter services (`ros::wire::dual_service`), and the
//! topics `<action>/_action/feedback` (reliable, volatile, depth 10) and
//! `<action>/_action/status` (reliable, transient local, depth 1). The goal logic is
//! [`super::follow_path::FollowPath`]; nothing here decides anything.
//!
//! `follow_path_layout` picks the goal and feedback types (Jazzy/Kilted or Rolling; the DDS
//! type names are the same): a Rolling goal is handed on without its `path_handler_id`.
//!
//! Why not ros2-client's `AsyncActionServer`: it takes one service mapping per server, and
//! its `abort_executing_goal` never answers `get_result`; this way every goal's end answers
//! its waiting `get_result` requests, in the mapping each came in.

use super::follow_path::Effects;
use super::params::FollowPathLayout;
use crate::ros::wire::action_messages::{
    CancelGoalRequest, CancelGoalResponse, FeedbackMessage, GetResultRequest, GetResultResponse,
    GoalStatusArray, RollingFeedbackMessage, RollingSendGoalRequest, SendGoalRequest,
    SendGoalResponse,
};
use crate::ros::wire::dual_service::{
    DualServer, Incoming, Mappings, ReplyTo, ServiceError, ServiceHost,
};
use crate::ros::wire::endpoints::reliable;
use crate::ros::wire::logging::Logger;
use crate::ros::wire::security::Padded;
use futures::StreamExt;
use ros2_client::dds::rustdds::{
    self, GUID, QosPolicies, RTPSEntity, TopicKind, no_key::DataWriter,
    serialization::CDRSerializerAdapter,
};
use ros2_client::qos::{Durability, History};

/// CDR-padded (`security::Padded`: RustDDS's secured readers need it).
type CdrWriter<T> = DataWriter<Padded<T>, CDRSerializerAdapter<Padded<T>, byteorder::LittleEndian>>;

/// `send_goal` in the layout served.
enum SendGoal {
    Jazzy(DualServer<SendGoalRequest, SendGoalResponse>),
    Rolling(DualServer<RollingSendGoalRequest, SendGoalResponse>),
}

/// The feedback writer in the layout served.
enum Feedback {
    Jazzy(CdrWriter<FeedbackMessage>),
    Rolling(CdrWriter<RollingFeedbackMessage>),
}

/// The action's DDS endpoints.
pub struct ActionEndpoints {
    pub name: String,
    send_goal: SendGoal,
    pub cancel_goal: DualServer<CancelGoalRequest, CancelGoalResponse>,
    pub get_result: DualServer<GetResultRequest, GetResultResponse>,
    feedback: Feedback,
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
    /// `nav2_msgs/action/FollowPath` in `layout`.
    pub fn new(
        participant: rustdds::DomainParticipant,
        action: &str,
        mappings: Mappings,
        layout: FollowPathLayout,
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
        let send_goal = format!("{base}/send_goal");
        let feedback = format!("{base}/feedback");
        let fb_type = "nav2_msgs::action::dds_::FollowPath_FeedbackMessage_";
        let (send_goal, feedback) = match layout {
            FollowPathLayout::Jazzy => (
                SendGoal::Jazzy(DualServer::with_types(
                    &host,
                    &send_goal,
                    ty("SendGoal"),
                    &services,
                    mappings,
                )?),
                Feedback::Jazzy(writer(&host, &feedback, fb_type, &services)?),
            ),
            FollowPathLayout::Rolling => (
                SendGoal::Rolling(DualServer::with_types(
                    &host,
                    &send_goal,
                    ty("SendGoal"),
                    &services,
                    mappings,
                )?),
                Feedback::Rolling(writer(&host, &feedback, fb_type, &services)?),
            ),
        };
        Ok(ActionEndpoints {
            name: action.into(),
            send_goal,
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
            feedback,
            status: writer(
                &host,
                &format!("{base}/status"),
                "action_msgs::msg::dds_::GoalStatusArray_",
                &latched,
            )?,
        })
    }

    /// `send_goal` requests, a Rolling goal as the Jazzy one it extends.
    pub fn goals(
        &self,
    ) -> futures::stream::Fuse<futures::stream::LocalBoxStream<'_, Incoming<SendGoalRequest>>> {
        match &self.send_goal {
            SendGoal::Jazzy(s) => s.requests().boxed_local().fuse(),
            SendGoal::Rolling(s) => s
                .requests()
                .map(|r| r.map(|(q, to)| (q.into(), to)))
                .boxed_local()
                .fuse(),
        }
    }

    /// Answers a `send_goal` request.
    pub fn reply_goal(&self, to: &ReplyTo, resp: &SendGoalResponse) -> Result<(), ServiceError> {
        match &self.send_goal {
            SendGoal::Jazzy(s) => s.reply(to, resp),
            SendGoal::Rolling(s) => s.reply(to, resp),
        }
    }

    /// Readers' and writers' GUIDs, for `ros_discovery_info`.
    pub fn guids(&self) -> (Vec<GUID>, Vec<GUID>) {
        let (a, b) = match &self.send_goal {
            SendGoal::Jazzy(s) => s.guids(),
            SendGoal::Rolling(s) => s.guids(),
        };
        let feedback = match &self.feedback {
            Feedback::Jazzy(w) => w.guid(),
            Feedback::Rolling(w) => w.guid(),
        };
        let (c, d) = self.cancel_goal.guids();
        let (e, f) = self.get_result.guids();
        (vec![a, c, e], vec![b, d, f, feedback, self.status.guid()])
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
        let sent = fx.feedback.map(|f| match &self.feedback {
            Feedback::Jazzy(w) => w.write(Padded(f.jazzy), None).map_err(|e| e.to_string()),
            Feedback::Rolling(w) => w.write(Padded(f.rolling), None).map_err(|e| e.to_string()),
        });
        if let Some(Err(e)) = sent {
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
