//! The FollowPath action's requests (nav2_msgs/action/FollowPath `send_goal`, and the same
//! bytes as `cancel_goal` and `get_result`) through the node's service decoder (both
//! service mappings, `dual_service::decode_request`) and its action server with the node's
//! logic. Input: a 4-byte encapsulation header (`00 01` little endian, `00 00` big endian;
//! bit 0 of the third byte: the request came with a related-sample-identity, as from
//! rmw_fastrtps) and the request body. Asserts: a goal is always accepted; the step and
//! twist of the tick after it as in `reflex_nav_fuzz::cdr`; cancelling the goal by its id
//! leaves no goal running; a result request is answered once the goal has ended.
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::ros::node::follow_path::FollowPath;
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::wire::action_messages::{
    CancelGoalRequest, GetResultRequest, GoalInfo, SendGoalRequest,
};
use reflex_nav::ros::wire::dual_service::{Mappings, RawBody, decode_request};
use reflex_nav_fuzz::cdr::{check, pose, primed_with};
use ros2_client::dds::rustdds::{
    GUID, RepresentationIdentifier as R, SampleIdentity, SequenceNumber,
};
use std::sync::OnceLock;

fn primed() -> &'static NodeLogic {
    static LOGIC: OnceLock<NodeLogic> = OnceLock::new();
    LOGIC.get_or_init(|| primed_with(NodeParams::default()))
}

fn decode<T: serde::de::DeserializeOwned>(body: &RawBody, related: bool) -> Option<T> {
    let own = SampleIdentity {
        writer_guid: GUID::from_bytes([7; 16]),
        sequence_number: SequenceNumber::from(3),
    };
    let rel = related.then_some(SampleIdentity {
        writer_guid: GUID::from_bytes([9; 16]),
        sequence_number: SequenceNumber::UNKNOWN,
    });
    decode_request::<T>(body, rel, own, Mappings::Both)
        .ok()
        .map(|(r, _)| r)
}

fuzz_target!(|data: &[u8]| {
    let encoding = match data.get(..2) {
        Some([0, 1]) => R::CDR_LE,
        Some([0, 0]) => R::CDR_BE,
        _ => return,
    };
    let related = data.get(2).is_some_and(|b| b & 1 == 1);
    let body = RawBody {
        bytes: data.get(4..).unwrap_or_default().to_vec(),
        encoding,
    };
    let mut logic = primed().clone();
    let mut fp = FollowPath::<u32>::default();
    let now = 0.05;
    if let Some(req) = decode::<SendGoalRequest>(&body, related) {
        let (resp, _) = fp.send_goal(&req, now, &mut logic);
        assert!(resp.accepted, "a goal is always accepted");
        let waiting = fp.get_result(
            &GetResultRequest {
                goal_id: req.goal_id,
            },
            1,
        );
        let _ = logic.on_pose(&pose(3.2, 3.1, 1), now);
        let max_speed = logic.params().max_speed;
        let out = logic.tick(now);
        if let Some(out) = &out {
            check(out, max_speed);
        }
        let ticked = fp.on_tick(out.as_ref(), now, &mut logic);
        let cancel = CancelGoalRequest {
            goal_info: GoalInfo {
                goal_id: req.goal_id,
                stamp: Default::default(),
            },
        };
        let (_, cancelled) = fp.cancel(&cancel, &mut logic);
        assert!(fp.active().is_none(), "a goal still runs after its cancel");
        let answered = waiting.results.len() + ticked.results.len() + cancelled.results.len();
        assert_eq!(
            answered, 1,
            "the result request was answered {answered} times"
        );
    }
    if let Some(req) = decode::<CancelGoalRequest>(&body, related) {
        let _ = fp.cancel(&req, &mut logic);
    }
    if let Some(req) = decode::<GetResultRequest>(&body, related) {
        let _ = fp.get_result(&req, 2);
    }
});
