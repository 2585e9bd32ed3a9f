//! The `follow_path` action (`nav2_msgs/action/FollowPath`, issue 10 §5) without DDS: goals,
//! their status, results, cancels and feedback, driving [`NodeLogic`]. The DDS side
//! (`follow_path_dds`) only moves requests in and replies out; `R` is its reply address.
//!
//! A goal's path becomes the plan (its poses are the subgoals, as on `plan`); a new goal
//! preempts the running one (ended aborted, as Nav2's controller_server does); cancel stops
//! the robot and ends the goal canceled. Results follow Nav2's codes: NONE at the goal,
//! FAILED_TO_MAKE_PROGRESS from the progress checker, NO_VALID_CONTROL when the shield
//! holds longer than `failure_tolerance`, INVALID_PATH for an empty or bad path, TF_ERROR
//! when no usable pose has been had for `failure_tolerance`, INVALID_CONTROLLER (or UNKNOWN)
//! for ids the node does not answer to.
//!
//! The checkers as nav2_controller's controller_server.cpp runs them:
//! - Progress ([`ProgressChecker`], SimpleProgressChecker): checked on every tick of a
//!   running goal; reset when a goal starts with none running (`computeControl`), not when
//!   a goal preempts the running one with the same checker (`updateGlobalPath` resets it
//!   only on a change of checker). bt_navigator re-sends the path about once a second, so
//!   a reset per goal would never let FAILED_TO_MAKE_PROGRESS fire.
//! - Goal (SimpleGoalChecker, in the logic: `NodeLogic::check_goal_at`): the path's last
//!   pose, position and heading; a fresh checker with every path (`setPlannerPath`). Once
//!   at the position the robot turns in place to the heading.
//! - Ids (`findControllerId`, `findGoalCheckerId`, `findProgressCheckerId`): an empty id is
//!   the node's own (one plugin of each loaded). For a goal that starts with none running,
//!   an unknown controller id ends it INVALID_CONTROLLER (101) and an unknown checker id
//!   UNKNOWN (100, Nav2's ControllerException). A preempting goal with any unknown id ends
//!   INVALID_CONTROLLER with Kilted's message ("Terminating action, invalid ... requested.";
//!   Jazzy sends error code 0 and no message); the goal it preempts has ended all the same
//!   (`accept_pending_goal` aborts it first) and the robot stops (Nav2 keeps driving the
//!   old path with no goal to report to: not copied).
//! - The clocks of TF_ERROR and NO_VALID_CONTROL (`failure_tolerance`) run on across
//!   preemptions too (controller_server sets `last_valid_cmd_time_` only in
//!   `computeControl`).

use super::logic::{NodeLogic, Output, PathTracking};
use crate::robot::progress_checker::ProgressChecker;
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
    /// The progress checker (its parameters from the node's on every tick).
    progress: ProgressChecker,
}

impl<R> Default for FollowPath<R> {
    fn default() -> Self {
        FollowPath {
            goals: Vec::new(),
            active: None,
            no_pose_since: None,
            progress: ProgressChecker::default(),
        }
    }
}

/// Why a goal's ids are refused: (error code, message), as controller_server answers a
/// goal that starts with none running (`preempting` false) or one that preempts.
fn check_ids(
    goal: &crate::ros::wire::action_messages::FollowPathGoal,
    logic: &NodeLogic,
    preempting: bool,
) -> Result<(), (u16, String)> {
    let p = logic.params();
    let known = |asked: &str, ours: &str| asked.is_empty() || asked == ours;
    let checks = [
        ("controller", &goal.controller_id, &p.controller_id),
        ("goal checker", &goal.goal_checker_id, &p.goal_checker_id),
        (
            "progress checker",
            &goal.progress_checker_id,
            &p.progress_checker_id,
        ),
    ];
    let Some((what, asked, ours)) = checks.into_iter().find(|(_, a, o)| !known(a, o)) else {
        return Ok(());
    };
    let available = if ours.is_empty() {
        "(none)"
    } else {
        ours.as_str()
    };
    if preempting {
        return Err((
            FollowPathResult::INVALID_CONTROLLER,
            format!("Terminating action, invalid {what} {asked} requested. Available: {available}"),
        ));
    }
    let code = match what {
        "controller" => FollowPathResult::INVALID_CONTROLLER,
        _ => FollowPathResult::UNKNOWN,
    };
    Err((
        code,
        format!("Failed to find {what} name: {asked}. Available: {available}"),
    ))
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

    /// `send_goal`: accepted always (as Nav2); a bad path ends at once with INVALID_PATH,
    /// unknown ids with INVALID_CONTROLLER or UNKNOWN ([`check_ids`]); a running goal is
    /// preempted, its progress checker and failure clocks kept.
    pub fn send_goal(
        &mut self,
        req: &SendGoalRequest,
        now: f64,
        logic: &mut NodeLogic,
    ) -> (SendGoalResponse, Effects<R>) {
        let mut fx = Effects::default();
        let stamp = Time::from_secs_f64(now);
        let preempting = self.active.is_some();
        let kept = (self.no_pose_since, logic.held_since());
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
        if let Err((code, msg)) = check_ids(&req.goal, logic, preempting) {
            logic.halt("FollowPath goal with an unknown controller or checker id");
            self.end(
                req.goal_id,
                GoalStatus::ABORTED,
                result(code, &msg),
                logic,
                &mut fx,
            );
            return (
                SendGoalResponse {
                    accepted: true,
                    stamp,
                },
                fx,
            );
        }
        match logic.on_plan(&req.goal.path, now) {
            Ok(()) => self.start(req, preempting, kept, logic),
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

    /// Runs goal `req`, whose path the logic has taken: the goal checker at its last pose;
    /// the progress checker reset unless it preempts a running goal, whose failure clocks
    /// (`kept`: no pose since, shield hold since) go on.
    fn start(
        &mut self,
        req: &SendGoalRequest,
        preempting: bool,
        kept: (Option<f64>, Option<f64>),
        logic: &mut NodeLogic,
    ) {
        self.active = Some(req.goal_id);
        if let Some(last) = req.goal.path.poses.last() {
            let p = last.pose.position;
            let at = crate::world::geometry::Point::new(p.x, p.y);
            logic.check_goal_at(at, last.pose.orientation.yaw());
        }
        if preempting {
            self.no_pose_since = kept.0;
            logic.keep_held_since(kept.1);
        } else {
            self.no_pose_since = None;
            self.progress.reset();
        }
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
        let posed = match logic.pose_problem(now) {
            None => {
                self.no_pose_since = None;
                true
            }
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
            Some(_) => false,
        };
        // As controller_server: the goal check first, then the progress check, with a pose.
        let reached = out.is_some_and(|o| o.step.mode == StepCommand::MODE_GOAL_REACHED);
        if posed
            && !reached
            && let Some(msg) = self.no_progress(logic, now)
        {
            let res = result(FollowPathResult::FAILED_TO_MAKE_PROGRESS, &msg);
            self.end(id, GoalStatus::ABORTED, res, logic, &mut fx);
            return fx;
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

    /// The progress checker at the robot's last pose (with a progress checker id, the
    /// node's parameters): why the goal fails, if it does.
    fn no_progress(&mut self, logic: &NodeLogic, now: f64) -> Option<String> {
        let p = logic.params();
        if p.progress_checker_id.is_empty() {
            return None;
        }
        self.progress.params = p.progress;
        let at = logic.robot_position()?;
        if self.progress.check(at, now) {
            return None;
        }
        Some(format!(
            "Failed to make progress: moved less than required_movement_radius {} m in \
             movement_time_allowance {} s",
            p.progress.required_movement_radius, p.progress.movement_time_allowance
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ros::node::test_support::{paper_node as node, pose_at as pose};
    use crate::ros::wire::messages::{Path, Quaternion};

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

    fn with_ids(
        mut g: SendGoalRequest,
        controller: &str,
        goal: &str,
        progress: &str,
    ) -> SendGoalRequest {
        g.goal.controller_id = controller.into();
        g.goal.goal_checker_id = goal.into();
        g.goal.progress_checker_id = progress.into();
        g
    }

    /// Regression: every new goal reset stuck detection, and bt_navigator re-sends the path
    /// about once a second, so FAILED_TO_MAKE_PROGRESS never fired.
    #[test]
    fn a_path_re_sent_every_second_does_not_reset_the_progress_checker() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        let mut ends = Vec::new();
        for k in 0..14u8 {
            let t0 = f64::from(k);
            let (_, fx) = fp.send_goal(&goal(k + 1, &[(8.0, 8.0)]), t0, &mut n);
            ends.extend(fx.ended.iter().map(|(_, s, r)| (t0, *s, r.error_code)));
            for f in hold_at(&mut fp, &mut n, (2.0, 2.0), t0, 1.0) {
                ends.extend(f.ended.iter().map(|(_, s, r)| (t0, *s, r.error_code)));
            }
            if fp.active().is_none() {
                break;
            }
        }
        let last = ends.last().copied().expect("an end");
        assert_eq!((last.1, last.2), (GoalStatus::ABORTED, 105), "{ends:?}");
        // The baseline is the first tick (t = 0): 105 just after 10 s, in goal 11.
        assert_eq!(last.0, 10.0, "{ends:?}");
        assert!(
            ends[..ends.len() - 1]
                .iter()
                .all(|e| e.2 == FollowPathResult::NONE)
        );
        // A goal after that one ended starts a new baseline.
        fp.send_goal(&goal(40, &[(8.0, 8.0)]), 12.0, &mut n);
        assert!(ended(&hold_at(&mut fp, &mut n, (2.0, 2.0), 12.0, 9.0)).is_empty());
    }

    #[test]
    fn the_goal_checker_turns_in_place_to_the_last_poses_heading_then_succeeds() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        let mut req = goal(7, &[(3.0, 3.0)]);
        let heading = std::f64::consts::FRAC_PI_2;
        req.goal.path.poses[0].pose.orientation = Quaternion::from_yaw(heading);
        fp.send_goal(&req, 0.0, &mut n);
        // 0.2 m from the goal (within xy_goal_tolerance), facing +x: the robot turns, ω only.
        let (mut yaw, mut t, mut turned) = (0.0f64, 0.0, 0);
        let end = loop {
            let mut p = pose(3.2, 3.0, t);
            p.pose.orientation = Quaternion::from_yaw(yaw);
            n.on_pose(&p, t).unwrap();
            let out = n.tick(t).expect("an output every tick");
            let fx = fp.on_tick(Some(&out), t, &mut n);
            if let Some(e) = fx.ended.first() {
                break (e.1, e.2.error_code, yaw);
            }
            let tw = out.twist;
            assert_eq!((tw.linear.x, tw.linear.y), (0.0, 0.0), "{out:?}");
            assert!(tw.angular.z > 0.0 && tw.angular.z <= 1.5, "{out:?}");
            yaw += tw.angular.z * 0.05;
            turned += 1;
            t += 0.05;
            assert!(t < 5.0, "never reached");
        };
        assert_eq!((end.0, end.1), (GoalStatus::SUCCEEDED, 0));
        assert!((heading - end.2).abs() <= 0.25, "{end:?}");
        assert!(turned > 5, "it turned before succeeding");
    }

    #[test]
    fn unknown_ids_end_the_goal_101_or_100_and_a_preempting_one_101() {
        let mut n = node();
        let mut fp = FollowPath::<u8>::default();
        let path = [(8.0, 8.0)];
        let first = |fp: &mut FollowPath<u8>, n: &mut NodeLogic, g| {
            let (resp, fx) = fp.send_goal(&g, 0.0, n);
            assert!(resp.accepted);
            let (_, s, r) = fx.ended.last().cloned().expect("ended");
            (s, r.error_code, r.error_msg)
        };
        let e = first(&mut fp, &mut n, with_ids(goal(1, &path), "DWB", "", ""));
        assert_eq!((e.0, e.1), (GoalStatus::ABORTED, 101));
        assert!(e.2.contains("DWB") && e.2.contains("FollowPath"), "{}", e.2);
        let e = first(&mut fp, &mut n, with_ids(goal(2, &path), "", "precise", ""));
        assert_eq!((e.1, e.2.contains("precise")), (100, true), "{}", e.2);
        let e = first(&mut fp, &mut n, with_ids(goal(3, &path), "", "", "other"));
        assert_eq!(e.1, 100);
        // Empty ids and the node's own are accepted.
        let ok = with_ids(
            goal(4, &path),
            "FollowPath",
            "general_goal_checker",
            "progress_checker",
        );
        let (_, fx) = fp.send_goal(&ok, 0.0, &mut n);
        assert!(fx.ended.is_empty() && fp.active() == Some([4; 16]));
        // Preempting with an unknown id: the running goal ends (preempted), the new one 101.
        let (_, fx) = fp.send_goal(&with_ids(goal(5, &path), "", "precise", ""), 1.0, &mut n);
        let codes: Vec<_> = fx
            .ended
            .iter()
            .map(|(id, s, r)| (id[0], *s, r.error_code))
            .collect();
        assert_eq!(
            codes,
            vec![(4, GoalStatus::ABORTED, 0), (5, GoalStatus::ABORTED, 101)]
        );
        assert_eq!(fp.active(), None);
        let out = hold_at(&mut fp, &mut n, (2.0, 2.0), 1.0, 0.2);
        assert!(out.iter().all(|f| f.ended.is_empty()));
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
