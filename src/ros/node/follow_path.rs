//! The `follow_path` action (`nav2_msgs/action/FollowPath`, issue 10 §5) without DDS: goals,
//! their status, results, cancels and feedback, driving [`NodeLogic`]. The DDS side
//! (`follow_path_dds`) only moves requests in and replies out; `R` is its reply address.
//!
//! A goal's path becomes the plan (its poses are the subgoals, as on `plan`); a new goal
//! preempts the running one (ended aborted, as Nav2's controller_server does); cancel stops
//! the robot and ends the goal canceled. Results follow Nav2's codes: NONE at the goal,
//! FAILED_TO_MAKE_PROGRESS when stuck, NO_VALID_CONTROL when the shield holds longer than
//! `failure_tolerance`, INVALID_PATH for an empty or bad path, TF_ERROR when no usable pose
//! has been had for `failure_tolerance`.

use super::logic::{NodeLogic, Output, PathTracking};
use crate::ros::wire::action_messages::{
    CancelGoalRequest, CancelGoalResponse, FeedbackMessage, FollowPathFeedback, FollowPathResult,
    GetResultRequest, GetResultResponse, GoalId, GoalInfo, GoalStatus, GoalStatusArray,
    RollingFeedbackMessage, SendGoalRequest, SendGoalResponse, TrackingFeedback,
};
use crate::ros::wire::messages::{Header, Pose, PoseStamped, Quaternion, StepCommand, Time};

/// Finished goals kept for late `get_result` requests.
pub const KEPT_GOALS: usize = 32;

#[derive(Debug, Clone)]
struct Goal<R> {
    info: GoalInfo,
    status: i8,
    result: Option<FollowPathResult>,
    /// `get_result` requests waiting for the end.
    waiting: Vec<R>,
}

/// What the DDS side must send after a call.
#[derive(Debug, Clone, PartialEq)]
pub struct Effects<R> {
    pub results: Vec<(R, GetResultResponse)>,
    pub feedback: Option<Feedback>,
    /// Publish [`FollowPath::status_array`].
    pub status_changed: bool,
    /// Goals that ended: (id, status, result), for the log.
    pub ended: Vec<(GoalId, i8, FollowPathResult)>,
}

impl<R> Default for Effects<R> {
    fn default() -> Self {
        Effects {
            results: Vec::new(),
            feedback: None,
            status_changed: false,
            ended: Vec::new(),
        }
    }
}

/// One tick's feedback in both layouts (`follow_path_layout` picks the one sent).
#[derive(Debug, Clone, PartialEq)]
pub struct Feedback {
    /// Jazzy/Kilted: `distance_to_goal` is the length left along the path.
    pub jazzy: FeedbackMessage,
    /// Rolling: a TrackingFeedback (`distance_to_goal` straight to the last pose).
    pub rolling: RollingFeedbackMessage,
}

/// Rolling's TrackingFeedback from where the robot is on the path (all zero but `speed`
/// before the first pose).
fn tracking_feedback(t: Option<PathTracking>, speed: f64, frame: &str) -> TrackingFeedback {
    let Some(t) = t else {
        return TrackingFeedback {
            speed: speed as f32,
            ..Default::default()
        };
    };
    let header = Header {
        stamp: t.stamp,
        frame_id: frame.into(),
    };
    let mut pose = Pose {
        orientation: Quaternion::from_yaw(t.yaw),
        ..Default::default()
    };
    (pose.position.x, pose.position.y) = (t.position.x, t.position.y);
    TrackingFeedback {
        header: header.clone(),
        position_tracking_error: t.cross_track as f32,
        heading_tracking_error: t.heading_error as f32,
        current_path_index: u32::try_from(t.segment).unwrap_or(u32::MAX),
        robot_pose: PoseStamped { header, pose },
        distance_to_goal: t.to_goal as f32,
        speed: speed as f32,
        remaining_path_length: t.remaining as f32,
    }
}

/// The action server's state.
#[derive(Debug, Clone)]
pub struct FollowPath<R> {
    goals: Vec<Goal<R>>,
    active: Option<GoalId>,
    /// Since when the running goal has had no usable pose.
    no_pose_since: Option<f64>,
}

impl<R> Default for FollowPath<R> {
    fn default() -> Self {
        FollowPath {
            goals: Vec::new(),
            active: None,
            no_pose_since: None,
        }
    }
}

fn terminal(status: i8) -> bool {
    matches!(
        status,
        GoalStatus::SUCCEEDED | GoalStatus::CANCELED | GoalStatus::ABORTED
    )
}

fn result(code: u16, msg: &str) -> FollowPathResult {
    FollowPathResult {
        error_code: code,
        error_msg: msg.into(),
        ..Default::default()
    }
}

impl<R> FollowPath<R> {
    /// The running goal, if any.
    pub fn active(&self) -> Option<GoalId> {
        self.active
    }

    /// Every kept goal and its status.
    pub fn status_array(&self) -> GoalStatusArray {
        GoalStatusArray {
            status_list: self
                .goals
                .iter()
                .map(|g| GoalStatus {
                    goal_info: g.info,
                    status: g.status,
                })
                .collect(),
        }
    }

    fn goal_mut(&mut self, id: &GoalId) -> Option<&mut Goal<R>> {
        self.goals.iter_mut().find(|g| &g.info.goal_id == id)
    }

    /// Ends goal `id` with `status` and `res`: answers its waiting `get_result` requests and
    /// stops the robot when it was the running goal.
    fn end(
        &mut self,
        id: GoalId,
        status: i8,
        res: FollowPathResult,
        logic: &mut NodeLogic,
        fx: &mut Effects<R>,
    ) {
        if self.active == Some(id) {
            self.active = None;
            self.no_pose_since = None;
            let why = if res.error_msg.is_empty() {
                "FollowPath goal ended".to_string()
            } else {
                format!("FollowPath goal ended: {}", res.error_msg)
            };
            logic.halt(&why);
        }
        if let Some(g) = self.goal_mut(&id) {
            g.status = status;
            g.result = Some(res.clone());
            for to in g.waiting.drain(..) {
                fx.results.push((
                    to,
                    GetResultResponse {
                        status,
                        result: res.clone(),
                    },
                ));
            }
        }
        fx.status_changed = true;
        fx.ended.push((id, status, res));
    }

    /// Drops the oldest finished goals beyond [`KEPT_GOALS`].
    fn forget_old(&mut self) {
        while self.goals.len() > KEPT_GOALS {
            match self.goals.iter().position(|g| terminal(g.status)) {
                Some(i) => {
                    self.goals.remove(i);
                }
                None => break,
            }
        }
    }

    /// `send_goal`: accepted always (as Nav2); a bad path ends at once with INVALID_PATH; a
    /// running goal is preempted.
    pub fn send_goal(
        &mut self,
        req: &SendGoalRequest,
        now: f64,
        logic: &mut NodeLogic,
    ) -> (SendGoalResponse, Effects<R>) {
        let mut fx = Effects::default();
        let stamp = Time::from_secs_f64(now);
        if let Some(old) = self.active {
            self.end(
                old,
                GoalStatus::ABORTED,
                result(FollowPathResult::NONE, "preempted by a new goal"),
                logic,
                &mut fx,
            );
        }
        let info = GoalInfo {
            goal_id: req.goal_id,
            stamp,
        };
        self.goals.retain(|g| g.info.goal_id != req.goal_id);
        self.goals.push(Goal {
            info,
            status: GoalStatus::EXECUTING,
            result: None,
            waiting: Vec::new(),
        });
        self.forget_old();
        fx.status_changed = true;
        match logic.on_plan(&req.goal.path, now) {
            Ok(()) => {
                self.active = Some(req.goal_id);
                self.no_pose_since = None;
            }
            Err(r) => {
                logic.halt("FollowPath goal with an invalid path");
                let msg = format!("invalid path: {}", r.error);
                self.end(
                    req.goal_id,
                    GoalStatus::ABORTED,
                    result(FollowPathResult::INVALID_PATH, &msg),
                    logic,
                    &mut fx,
                );
            }
        }
        (
            SendGoalResponse {
                accepted: true,
                stamp,
            },
            fx,
        )
    }

    /// Ends the running goal, if any, ABORTED with `why` and stops the robot (a managed node
    /// deactivated, or its bond broken; as Nav2's action server ends its goals then).
    pub fn abort_active(&mut self, why: &str, logic: &mut NodeLogic) -> Effects<R> {
        let mut fx = Effects::default();
        if let Some(id) = self.active {
            let res = result(FollowPathResult::UNKNOWN, why);
            self.end(id, GoalStatus::ABORTED, res, logic, &mut fx);
        }
        fx
    }

    /// `get_result`: answered now for a finished or unknown goal (status UNKNOWN), else
    /// when the goal ends.
    pub fn get_result(&mut self, req: &GetResultRequest, to: R) -> Effects<R> {
        let mut fx = Effects::default();
        match self.goal_mut(&req.goal_id) {
            Some(g) => match &g.result {
                Some(r) => fx.results.push((
                    to,
                    GetResultResponse {
                        status: g.status,
                        result: r.clone(),
                    },
                )),
                None => g.waiting.push(to),
            },
            None => fx.results.push((
                to,
                GetResultResponse {
                    status: GoalStatus::UNKNOWN,
                    result: result(FollowPathResult::UNKNOWN, "unknown goal id"),
                },
            )),
        }
        fx
    }

    /// `cancel_goal` (action_msgs semantics: a zero id and zero stamp cancel all goals; a
    /// zero id, those accepted at or before the stamp; an id, that goal and those before the
    /// stamp). Canceled goals stop the robot and end CANCELED.
    pub fn cancel(
        &mut self,
        req: &CancelGoalRequest,
        logic: &mut NodeLogic,
    ) -> (CancelGoalResponse, Effects<R>) {
        let mut fx = Effects::default();
        let zero_id = req.goal_info.goal_id == [0; 16];
        let zero_stamp = req.goal_info.stamp == Time::default();
        let picked = |g: &Goal<R>| {
            let by_id = !zero_id && g.info.goal_id == req.goal_info.goal_id;
            let by_stamp =
                !zero_stamp && g.info.stamp.as_secs_f64() <= req.goal_info.stamp.as_secs_f64();
            by_id || by_stamp || (zero_id && zero_stamp)
        };
        let matched: Vec<(GoalInfo, bool)> = self
            .goals
            .iter()
            .filter(|g| picked(g))
            .map(|g| (g.info, terminal(g.status)))
            .collect();
        let canceling: Vec<GoalInfo> = matched
            .iter()
            .filter(|(_, done)| !done)
            .map(|(i, _)| *i)
            .collect();
        for info in &canceling {
            self.end(
                info.goal_id,
                GoalStatus::CANCELED,
                result(FollowPathResult::NONE, "canceled"),
                logic,
                &mut fx,
            );
        }
        let return_code = if !canceling.is_empty() {
            CancelGoalResponse::ERROR_NONE
        } else if !matched.is_empty() {
            CancelGoalResponse::ERROR_GOAL_TERMINATED
        } else {
            CancelGoalResponse::ERROR_UNKNOWN_GOAL_ID
        };
        (
            CancelGoalResponse {
                return_code,
                goals_canceling: canceling,
            },
            fx,
        )
    }

    /// After a control tick at `now` (with the output it published, if any): feedback for
    /// the running goal, and its end when the logic says so.
    pub fn on_tick(&mut self, out: Option<&Output>, now: f64, logic: &mut NodeLogic) -> Effects<R> {
        let mut fx = Effects::default();
        let Some(id) = self.active else {
            return fx;
        };
        let tolerance = logic.params().failure_tolerance;
        match logic.pose_problem(now) {
            None => self.no_pose_since = None,
            Some(why) if now - *self.no_pose_since.get_or_insert(now) > tolerance => {
                let msg = format!("no usable robot pose for more than {tolerance} s: {why}");
                self.end(
                    id,
                    GoalStatus::ABORTED,
                    result(FollowPathResult::TF_ERROR, &msg),
                    logic,
                    &mut fx,
                );
                return fx;
            }
            Some(_) => {}
        }
        let Some(out) = out else {
            return fx;
        };
        let speed = out.twist.linear.x.hypot(out.twist.linear.y);
        fx.feedback = Some(Feedback {
            jazzy: FeedbackMessage {
                goal_id: id,
                feedback: FollowPathFeedback {
                    distance_to_goal: logic.distance_to_goal().unwrap_or(0.0) as f32,
                    speed: speed as f32,
                },
            },
            rolling: RollingFeedbackMessage {
                goal_id: id,
                tracking_feedback: tracking_feedback(
                    logic.tracking(),
                    speed,
                    &logic.params().frame_id,
                ),
            },
        });
        let ending = match out.step.mode {
            StepCommand::MODE_GOAL_REACHED => {
                Some((GoalStatus::SUCCEEDED, result(FollowPathResult::NONE, "")))
            }
            StepCommand::MODE_STUCK => Some((
                GoalStatus::ABORTED,
                result(FollowPathResult::FAILED_TO_MAKE_PROGRESS, &out.step.reason),
            )),
            _ => match logic.blocked_for(now) {
                Some(t) if t > tolerance => Some((
                    GoalStatus::ABORTED,
                    result(
                        FollowPathResult::NO_VALID_CONTROL,
                        &format!(
                            "the safety shield has held the robot for {t:.1} s: {}",
                            out.step.reason
                        ),
                    ),
                )),
                _ => None,
            },
        };
        if let Some((status, res)) = ending {
            self.end(id, status, res, logic, &mut fx);
        }
        fx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::params::NodeParams;
    use crate::ros::wire::messages::{Header, Path, Point, PoseStamped, Quaternion};

    fn node() -> NodeLogic {
        let model = crate::training::model::Model::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/config/models/paper.yaml"
        )))
        .unwrap();
        let params = NodeParams {
            require_obstacles: false,
            ..Default::default()
        };
        NodeLogic::new(params, model)
    }

    fn pose(x: f64, y: f64, t: f64) -> PoseStamped {
        let mut p = PoseStamped {
            header: Header {
                stamp: Time::from_secs_f64(1000.0 + t),
                frame_id: "map".into(),
            },
            ..Default::default()
        };
        p.pose.position = Point { x, y, z: 0.0 };
        p.pose.orientation = Quaternion::from_yaw(0.0);
        p
    }

    fn goal(id: u8, points: &[(f64, f64)]) -> SendGoalRequest {
        SendGoalRequest {
            goal_id: [id; 16],
            goal: crate::ros::wire::action_messages::FollowPathGoal {
                path: Path {
                    header: pose(0.0, 0.0, 0.0).header,
                    poses: points.iter().map(|&(x, y)| pose(x, y, 0.0)).collect(),
                },
                ..Default::default()
            },
        }
    }

    /// Ticks with the robot held at (x, y) from `t0` for `secs`; the effects of each tick.
    fn hold_at(
        fp: &mut FollowPath<u8>,
        n: &mut NodeLogic,
        (x, y): (f64, f64),
        t0: f64,
        secs: f64,
    ) -> Vec<Effects<u8>> {
        let mut all = Vec::new();
        let mut t = t0;
        while t < t0 + secs {
            n.on_pose(&pose(x, y, t), t).unwrap();
            let out = n.tick(t);
            all.push(fp.on_tick(out.as_ref(), t, n));
            t += 0.05;
        }
        all
    }

    fn ended(fx: &[Effects<u8>]) -> Vec<(i8, u16)> {
        fx.iter()
            .flat_map(|f| f.ended.iter().map(|(_, s, r)| (*s, r.error_code)))
            .collect()
    }

    #[test]
    fn rolling_feedback_measures_the_robot_against_the_segment_it_follows() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        fp.send_goal(&goal(6, &[(1.0, 1.0), (1.2, 2.0), (1.2, 5.0)]), 0.0, &mut n);
        let mut at = |x: f64, y: f64, t: f64| {
            n.on_pose(&pose(x, y, t), t).unwrap();
            let out = n.tick(t);
            let f = fp
                .on_tick(out.as_ref(), t, &mut n)
                .feedback
                .expect("feedback");
            (f.jazzy.feedback, f.rolling.tracking_feedback)
        };
        // At pose 0 (passed), then within subgoal_tolerance of pose 1: segment 1, going
        // north (+y) from (1.2, 2); the robot faces +x, 0.2 m west (left) of it.
        at(1.0, 1.0, 0.0);
        let (jazzy, tf) = at(1.0, 2.0, 0.1);
        let close = |a: f32, b: f64| (f64::from(a) - b).abs() < 1e-5;
        assert_eq!(tf.current_path_index, 1);
        assert!(close(tf.position_tracking_error, 0.2), "{tf:?}");
        assert!(close(
            tf.heading_tracking_error,
            std::f64::consts::FRAC_PI_2
        ));
        let straight = (0.2f64.powi(2) + 9.0).sqrt();
        assert!(close(tf.distance_to_goal, straight), "{tf:?}");
        // Along the path: to pose 2 (the current subgoal) and nothing after it.
        assert!(close(tf.remaining_path_length, straight));
        assert_eq!(jazzy.distance_to_goal, tf.remaining_path_length);
        assert_eq!(jazzy.speed, tf.speed);
        assert_eq!(
            (tf.robot_pose.pose.position.x, tf.robot_pose.pose.position.y),
            (1.0, 2.0)
        );
        assert_eq!(tf.header.frame_id, "map");
        assert_eq!(tf.header.stamp, Time::from_secs_f64(1000.1));
        // East of the segment: right, negative.
        let (_, tf) = at(1.4, 2.5, 0.2);
        assert!(close(tf.position_tracking_error, -0.2), "{tf:?}");
    }

    #[test]
    fn a_robot_that_does_not_move_is_stuck_105() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        fp.send_goal(&goal(1, &[(8.0, 8.0)]), 0.0, &mut n);
        // A waiting get_result is answered at the end.
        assert!(
            fp.get_result(&GetResultRequest { goal_id: [1; 16] }, 7)
                .results
                .is_empty()
        );
        let fx = hold_at(&mut fp, &mut n, (2.0, 2.0), 0.0, 11.0);
        assert_eq!(ended(&fx), vec![(GoalStatus::ABORTED, 105)]);
        let answered: Vec<_> = fx.iter().flat_map(|f| f.results.clone()).collect();
        assert_eq!(answered.len(), 1);
        assert_eq!(answered[0].0, 7);
        assert!(fx.iter().filter(|f| f.feedback.is_some()).count() > 100);
    }

    #[test]
    fn a_shield_that_holds_longer_than_failure_tolerance_is_106() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        // In the room's corner, within the margin of both walls, with the goal beyond
        // them: every step (and its slide along one wall) goes into a wall.
        fp.send_goal(&goal(2, &[(-1.0, -1.0)]), 0.0, &mut n);
        let fx = hold_at(&mut fp, &mut n, (0.15, 0.15), 0.0, 5.0);
        let e = ended(&fx);
        assert_eq!(e, vec![(GoalStatus::ABORTED, 106)], "{:?}", fx.last());
    }

    #[test]
    fn a_tf_hold_for_failure_tolerance_is_102_with_the_tf_reason() {
        let mut n = node();
        n.set_param(
            "failure_tolerance",
            &crate::ros::node::params::ParamValue::Double(1.0),
        )
        .unwrap();
        let mut fp = FollowPath::<u8>::default();
        fp.send_goal(&goal(5, &[(8.0, 8.0)]), 0.0, &mut n);
        let mut ends = Vec::new();
        let mut t = 0.0;
        while t < 3.0 {
            // A fresh pose from TF until t = 1, then TF is stale (the robot is held).
            if t < 1.0 {
                n.on_tf_pose(
                    Ok(crate::ros::wire::adapters::PoseUnits {
                        position: crate::world::geometry::Point::new(2.0, 2.0 + t),
                        yaw: 0.0,
                        stamp: Time::from_secs_f64(t),
                    }),
                    t,
                );
            } else {
                n.on_tf_pose(Err("TF `map` <- `base_link` is stale".into()), t);
            }
            let out = n.tick(t);
            let fx = fp.on_tick(out.as_ref(), t, &mut n);
            ends.extend(fx.ended.into_iter().map(|(_, s, r)| (t, s, r)));
            t += 0.05;
        }
        assert_eq!(ends.len(), 1, "{ends:?}");
        let (at, status, res) = &ends[0];
        assert_eq!((*status, res.error_code), (GoalStatus::ABORTED, 102));
        assert!(
            (2.0..2.15).contains(at),
            "ended at {at}, not 1 s after TF went stale"
        );
        assert!(
            res.error_msg
                .contains("no pose from TF: TF `map` <- `base_link` is stale"),
            "{}",
            res.error_msg
        );
    }

    #[test]
    fn no_pose_for_failure_tolerance_is_102_and_an_empty_path_103() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        fp.send_goal(&goal(3, &[(8.0, 8.0)]), 0.0, &mut n);
        let mut fx = Vec::new();
        for k in 0..60 {
            let t = k as f64 * 0.05;
            let out = n.tick(t);
            fx.push(fp.on_tick(out.as_ref(), t, &mut n));
        }
        assert_eq!(ended(&fx), vec![(GoalStatus::ABORTED, 102)]);
        let (resp, fx) = fp.send_goal(&goal(4, &[]), 3.0, &mut n);
        assert!(resp.accepted);
        assert_eq!(ended(&[fx]), vec![(GoalStatus::ABORTED, 103)]);
        // Unknown ids: get_result UNKNOWN, cancel ERROR_UNKNOWN_GOAL_ID; a finished one:
        // ERROR_GOAL_TERMINATED.
        let fx = fp.get_result(&GetResultRequest { goal_id: [9; 16] }, 1);
        assert_eq!(fx.results[0].1.status, GoalStatus::UNKNOWN);
        let cancel = |id| CancelGoalRequest {
            goal_info: GoalInfo {
                goal_id: [id; 16],
                stamp: Time::default(),
            },
        };
        let (r, _) = fp.cancel(&cancel(9), &mut n);
        assert_eq!(r.return_code, CancelGoalResponse::ERROR_UNKNOWN_GOAL_ID);
        let (r, _) = fp.cancel(&cancel(4), &mut n);
        assert_eq!(r.return_code, CancelGoalResponse::ERROR_GOAL_TERMINATED);
    }
}
