//! The node's logic without DDS: inputs in, step commands and twists out (SPEC §4, issue 4
//! items 4-7). Times are given explicitly, so nothing here depends on the clock.

use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::encoding::encode;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng;
use reflex_nav::ros::node::logic::{
    AFTER_EPISODE_REASON, NodeLogic, Output, REJECT_REPORT_PERIOD_S,
};
use reflex_nav::ros::node::params::{Drive, NodeParams, ParamError, ParamValue};
use reflex_nav::ros::wire::adapters::InputError;
use reflex_nav::ros::wire::messages::*;
use reflex_nav::training::model::{Model, TrainingRecord};
use reflex_nav::world::geometry::{Circle, Point};

/// A model whose deterministic units step forward along the SPV (threshold weight of y1 > 0)
/// and a little to the left.
fn model() -> Model {
    let mut r = rng::seeded(7);
    let mut agent = Agent::fresh(Version::BEST, Constants::paper(), &mut r);
    agent.generator.direct[0][5] = 2.0;
    agent.generator.direct[1][5] = 0.3;
    Model::from_agent(&agent, 7, TrainingRecord::default())
}

fn header(frame: &str, sec: i32) -> Header {
    Header {
        stamp: Time { sec, nanosec: 0 },
        frame_id: frame.into(),
    }
}

fn pose(x: f64, y: f64, yaw: f64) -> PoseStamped {
    let mut p = PoseStamped {
        header: header("map", 100),
        ..Default::default()
    };
    p.pose.position = reflex_nav::ros::wire::messages::Point { x, y, z: 0.0 };
    p.pose.orientation = Quaternion::from_yaw(yaw);
    p
}

fn obstacles(list: &[(f64, f64, f64)]) -> CircleObstacleArray {
    CircleObstacleArray {
        header: header("map", 100),
        obstacles: list
            .iter()
            .map(|&(x, y, r)| CircleObstacle {
                center: reflex_nav::ros::wire::messages::Point { x, y, z: 0.0 },
                radius: r,
                velocity: Vector3::default(),
            })
            .collect(),
    }
}

const PAPER_OBSTACLES: [(f64, f64, f64); 3] =
    [(3.0, 6.0, 0.75), (6.0, 6.0, 0.75), (6.0, 3.0, 0.75)];

fn node(params: NodeParams) -> NodeLogic {
    NodeLogic::new(params, model())
}

/// A node with the paper's obstacles and goal (8, 8), at time 0.
fn ready(params: NodeParams) -> NodeLogic {
    let mut n = node(params);
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 0.0).unwrap();
    n
}

/// The robot at (x, y) at time `t` (stamped 100 s + t: each time is a new state).
fn step_at(n: &mut NodeLogic, x: f64, y: f64, yaw: f64, t: f64) -> Output {
    let mut p = pose(x, y, yaw);
    p.header.stamp = Time {
        sec: 100 + t.floor() as i32,
        nanosec: ((t - t.floor()) * 1e9).round() as u32,
    };
    n.on_pose(&p, t).unwrap();
    n.tick(t).expect("an output")
}

#[test]
fn deterministic_step_matches_the_core_in_metres_with_units_per_metre() {
    let params = NodeParams {
        units_per_metre: 2.0,
        max_speed: 100.0,
        ..Default::default()
    };
    let mut n = ready(params);
    let out = step_at(&mut n, 1.5, 1.5, 0.0, 0.0);
    assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC);
    assert_eq!(out.step.header.frame_id, "map");
    assert_eq!(
        out.step.header.stamp,
        Time {
            sec: 100,
            nanosec: 0
        }
    );
    // The core, in workspace units (metres * 2).
    let m = model();
    let agent = m.to_agent();
    let obs: Vec<Circle> = PAPER_OBSTACLES
        .iter()
        .map(|&(x, y, r)| Circle::new(2.0 * x, 2.0 * y, 2.0 * r))
        .collect();
    let robot = Point::new(3.0, 3.0);
    let goal = Point::new(16.0, 16.0);
    let d = agent.decide(robot, goal, &obs);
    assert_eq!(
        out.step.signals,
        encode(robot, goal, &obs, &m.constants.signals).as_array()
    );
    assert_eq!(out.step.output, d.output);
    assert_eq!(out.step.displacement.x, d.displacement.x / 2.0);
    assert_eq!(out.step.displacement.y, d.displacement.y / 2.0);
    assert_eq!(out.step.target.x, d.target.x / 2.0);
    assert_eq!(out.step.subgoal.x, 8.0);
    assert_eq!((out.step.subgoal_index, out.step.subgoal_count), (0, 1));
    // Holonomic twist = step / period, robot facing +x.
    let period = 1.0 / n.params().control_rate_hz;
    assert!((out.twist.linear.x - out.step.displacement.x / period).abs() < 1e-12);
    assert!((out.twist.linear.y - out.step.displacement.y / period).abs() < 1e-12);
    assert_eq!(out.twist.angular.z, 0.0);
}

#[test]
fn holonomic_twist_is_in_the_robot_frame_and_capped() {
    let mut n = ready(NodeParams {
        max_speed: 0.1,
        ..Default::default()
    });
    let out = step_at(&mut n, 3.0, 3.0, std::f64::consts::FRAC_PI_2, 0.0);
    let d = out.step.displacement;
    let speed = (out.twist.linear.x.powi(2) + out.twist.linear.y.powi(2)).sqrt();
    assert!((speed - 0.1).abs() < 1e-12, "capped at max_speed: {speed}");
    // Facing +y: world +x is the robot's -y, world +y the robot's +x.
    let scale = 0.1 / (d.x.powi(2) + d.y.powi(2)).sqrt();
    assert!((out.twist.linear.x - d.y * scale).abs() < 1e-12);
    assert!((out.twist.linear.y + d.x * scale).abs() < 1e-12);
}

#[test]
fn differential_drive_turns_towards_the_target_before_driving() {
    let params = NodeParams {
        drive: Drive::Differential,
        max_angular_speed: 1.0,
        ..Default::default()
    };
    let mut n = ready(params);
    // Facing away from the goal: turn at the cap, no forward motion.
    let out = step_at(&mut n, 3.0, 3.0, -3.0 * std::f64::consts::FRAC_PI_4, 0.0);
    assert_eq!(out.twist.linear.x, 0.0);
    assert_eq!(out.twist.angular.z.abs(), 1.0);
    // Facing the step: forward, small turn.
    let d = out.step.displacement;
    let heading = d.y.atan2(d.x);
    let out = step_at(&mut n, 3.0, 3.0, heading, 1.0);
    assert!(out.twist.linear.x > 0.0 && out.twist.linear.x <= 0.5);
    assert!(out.twist.angular.z.abs() < 1e-9);
}

#[test]
fn stale_pose_missing_obstacles_and_missing_pose_stop_the_robot() {
    let mut n = node(NodeParams::default());
    assert_eq!(n.tick(0.0), None, "no goal: nothing to say");
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    let out = n.tick(0.0).unwrap();
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(out.step.reason.contains("no pose"), "{}", out.step.reason);
    n.on_pose(&pose(3.0, 3.0, 0.0), 1.0).unwrap();
    let out = n.tick(1.0).unwrap();
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        out.step.reason.contains("no obstacle message"),
        "{}",
        out.step.reason
    );
    assert_eq!(out.twist, Twist::default());
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 1.0).unwrap();
    let out = n.tick(1.1).unwrap();
    assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC);
    // The pose gets older than pose_timeout_s (0.5 s): zero twist, stopped, with the age.
    let out = n.tick(1.7).unwrap();
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        out.step.reason.contains("pose is 0.700 s old"),
        "{}",
        out.step.reason
    );
    assert_eq!(out.twist, Twist::default());
}

#[test]
fn a_hold_without_new_poses_is_repeated_once_per_second_not_at_the_control_rate() {
    let mut n = ready(NodeParams::default());
    step_at(&mut n, 3.0, 3.0, 0.0, 0.0);
    let first = n.tick(0.6).expect("stale pose: stop");
    assert_eq!(first.step.mode, StepCommand::MODE_STOPPED);
    for i in 1..20 {
        assert_eq!(n.tick(0.6 + 0.05 * i as f64), None, "tick {i}");
    }
    assert_eq!(
        n.tick(1.6).expect("repeated").step.mode,
        StepCommand::MODE_STOPPED
    );
    // A new pose is always answered.
    assert_eq!(
        step_at(&mut n, 3.0, 3.0, 0.0, 1.65).step.mode,
        StepCommand::MODE_DETERMINISTIC
    );
}

#[test]
fn obstacles_are_optional_when_not_required_and_can_expire() {
    let mut n = node(NodeParams {
        require_obstacles: false,
        obstacles_timeout_s: 1.0,
        ..Default::default()
    });
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    assert_eq!(
        step_at(&mut n, 3.0, 3.0, 0.0, 0.0).step.mode,
        StepCommand::MODE_DETERMINISTIC
    );
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 0.5).unwrap();
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 2.0);
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        out.step.reason.contains("obstacles are 1.500 s old"),
        "{}",
        out.step.reason
    );
}

#[test]
fn one_output_per_control_period_and_each_pose_used_once() {
    let mut n = ready(NodeParams {
        control_rate_hz: 10.0,
        ..Default::default()
    });
    step_at(&mut n, 3.0, 3.0, 0.0, 0.0);
    n.on_pose(&pose(3.1, 3.0, 0.0), 0.05).unwrap();
    assert_eq!(n.tick(0.05), None, "within the period");
    let out = n.tick(0.1).expect("the pending pose at the next tick");
    assert!(out.step.target.x > 3.1);
    assert_eq!(n.tick(0.2), None, "no new pose, pose still fresh");
}

#[test]
fn bad_messages_are_rejected_counted_and_the_last_good_state_kept() {
    let mut n = ready(NodeParams::default());
    let good = step_at(&mut n, 3.0, 3.0, 0.0, 0.0);

    let mut nan = pose(f64::NAN, 3.0, 0.0);
    let r = n.on_pose(&nan, 0.1).unwrap_err();
    assert_eq!(r.topic, "pose");
    assert!(matches!(r.error, InputError::NotFinite { .. }));
    assert_eq!((r.count, r.report), (1, true));
    nan.pose.position.x = f64::INFINITY;
    let r = n.on_pose(&nan, 0.2).unwrap_err();
    assert_eq!((r.count, r.report), (2, false), "reports are throttled");
    let r = n.on_pose(&nan, 0.1 + REJECT_REPORT_PERIOD_S).unwrap_err();
    assert_eq!((r.count, r.report), (3, true));

    let mut foreign = pose(4.0, 4.0, 0.0);
    foreign.header.frame_id = "odom".into();
    let r = n.on_pose(&foreign, 0.3).unwrap_err();
    assert_eq!(
        r.error,
        InputError::ForeignFrame {
            got: "odom".into(),
            expected: "map".into()
        }
    );
    foreign.header.frame_id.clear();
    assert!(matches!(
        n.on_goal(&foreign, 0.3).unwrap_err().error,
        InputError::EmptyFrame { .. }
    ));

    let r = n
        .on_obstacles(&obstacles(&[(5.0, 5.0, -0.5)]), 0.3)
        .unwrap_err();
    assert!(matches!(r.error, InputError::BadRadius { index: 0, .. }));
    assert!(n.on_obstacles(&obstacles(&[(5.0, 5.0, 0.0)]), 0.3).is_err());
    assert!(
        n.on_obstacles(&obstacles(&[(f64::NAN, 5.0, 1.0)]), 0.3)
            .is_err()
    );
    assert_eq!(n.rejected("pose"), 4);
    assert_eq!(n.rejected("obstacles"), 3);
    assert_eq!(n.rejected("goal_pose"), 1);

    // Same pose again: same step as before, so goal, pose and obstacles were kept.
    let again = step_at(&mut n, 3.0, 3.0, 0.0, 0.4);
    assert_eq!(again.step.signals, good.step.signals);
    assert_eq!(again.step.displacement, good.step.displacement);
    assert_eq!(again.step.subgoal, good.step.subgoal);
}

#[test]
fn extreme_but_finite_inputs_never_produce_a_non_finite_command() {
    let mut n = ready(NodeParams::default());
    for (i, obs) in [
        vec![(3.0, 3.5, 1e300)],
        vec![(3.0, 3.0, 0.5)],
        vec![(1e300, -1e300, 1.0)],
        vec![(3.0 + 1e-300, 3.0, 1e-300)],
    ]
    .into_iter()
    .enumerate()
    {
        n.on_obstacles(&obstacles(&obs), i as f64).unwrap();
        let out = step_at(&mut n, 3.0, 3.0, 0.0, i as f64);
        let t = out.twist;
        assert!(
            [t.linear.x, t.linear.y, t.angular.z]
                .iter()
                .all(|v| v.is_finite()),
            "{obs:?}: {t:?}"
        );
        assert!(
            out.step.signals.iter().all(|v| v.is_finite())
                || out.step.mode == StepCommand::MODE_STOPPED
        );
        if out.step.mode == StepCommand::MODE_STOPPED {
            assert_eq!(t, Twist::default());
        }
    }
    let far = step_at(&mut n, 1e300, -1e300, 0.0, 10.0);
    assert!(far.twist.linear.x.is_finite() && far.twist.linear.y.is_finite());
    let r = n.on_unreadable("pose", "truncated".into(), 11.0);
    assert_eq!(r.error, InputError::Unreadable("truncated".into()));
}

#[test]
fn goal_reached_gives_a_zero_twist_until_a_new_goal() {
    let mut n = ready(NodeParams::default());
    let out = step_at(&mut n, 7.99, 8.0, 0.0, 0.0);
    assert_eq!(out.step.mode, StepCommand::MODE_GOAL_REACHED);
    assert_eq!(out.twist, Twist::default());
    let out = step_at(&mut n, 7.0, 8.0, 0.0, 1.0);
    assert_eq!(
        out.step.mode,
        StepCommand::MODE_GOAL_REACHED,
        "stays reached"
    );
    n.on_goal(&pose(2.0, 8.0, 0.0), 1.5).unwrap();
    assert_eq!(
        step_at(&mut n, 7.0, 8.0, 0.0, 2.0).step.mode,
        StepCommand::MODE_DETERMINISTIC
    );
}

/// The demo's stall (seen once under load): the next episode's start pose arrived before its
/// goal (the same goal again), was answered "goal reached" by the latch, and once the goal
/// came the node waited for a pose that the simulator had already sent.
#[test]
fn a_pose_answered_by_the_goal_latch_is_answered_again_when_the_goal_comes() {
    let mut n = ready(NodeParams::default());
    assert_eq!(
        step_at(&mut n, 7.99, 8.0, 0.0, 0.0).step.mode,
        StepCommand::MODE_GOAL_REACHED
    );
    let latched = step_at(&mut n, 3.0, 3.0, 0.0, 1.0);
    assert_eq!(latched.step.mode, StepCommand::MODE_GOAL_REACHED);
    assert!(n.tick(1.1).is_none(), "the same pose is not answered twice");
    n.on_goal(&pose(8.0, 8.0, 0.0), 1.15).unwrap();
    let again = n.tick(1.2).expect("the pose is answered for the new goal");
    assert_eq!(again.step.mode, StepCommand::MODE_DETERMINISTIC);
    assert_eq!(again.step.header.stamp, latched.step.header.stamp);
    assert!(n.tick(1.3).is_none(), "and only once");
    // At the goal, a repeated goal does not repeat the answer.
    let mut n = ready(NodeParams::default());
    step_at(&mut n, 7.99, 8.0, 0.0, 0.0);
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.1).unwrap();
    assert!(n.tick(0.2).is_none());
}

#[test]
fn plan_waypoints_are_subgoals_in_order_and_a_goal_replaces_the_plan() {
    let mut n = node(NodeParams::default());
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 0.0).unwrap();
    let plan = Path {
        header: header("map", 100),
        poses: vec![
            pose(3.0, 5.0, 0.0),
            pose(4.5, 7.5, 0.0),
            pose(8.0, 8.0, 0.0),
        ],
    };
    n.on_plan(&plan, 0.0).unwrap();
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 0.0);
    assert_eq!((out.step.subgoal_index, out.step.subgoal_count), (0, 3));
    assert_eq!((out.step.subgoal.x, out.step.subgoal.y), (3.0, 5.0));
    // Within subgoal_tolerance (0.3 m) of waypoint 0: on to waypoint 1.
    let out = step_at(&mut n, 3.0, 4.8, 0.0, 1.0);
    assert_eq!(out.step.subgoal_index, 1);
    assert_eq!((out.step.subgoal.x, out.step.subgoal.y), (4.5, 7.5));
    // The step heads for the subgoal, not the final goal: the SPV points at (4.5, 7.5).
    let d = out.step.displacement;
    let spv = (1.5f64, 2.7f64);
    let cos = (d.x * spv.0 + d.y * spv.1)
        / ((d.x * d.x + d.y * d.y).sqrt() * (spv.0 * spv.0 + spv.1 * spv.1).sqrt());
    assert!(cos > 0.9, "{cos}");
    n.on_goal(&pose(1.0, 9.0, 0.0), 1.5).unwrap();
    let out = step_at(&mut n, 3.0, 4.8, 0.0, 2.0);
    assert_eq!((out.step.subgoal_index, out.step.subgoal_count), (0, 1));
    assert_eq!((out.step.subgoal.x, out.step.subgoal.y), (1.0, 9.0));
    // An empty plan is rejected and the goal kept.
    let empty = Path {
        header: header("map", 100),
        poses: vec![],
    };
    assert_eq!(
        n.on_plan(&empty, 2.5).unwrap_err().error,
        InputError::EmptyPlan
    );
    assert_eq!(step_at(&mut n, 3.0, 4.8, 0.0, 3.0).step.subgoal.x, 1.0);
}

#[test]
fn no_progress_for_stuck_timeout_is_reported_as_stuck() {
    let mut n = ready(NodeParams {
        stuck_timeout_s: 2.0,
        ..Default::default()
    });
    for i in 0..5 {
        let out = step_at(&mut n, 3.0, 3.0, 0.0, i as f64 * 0.4);
        assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC, "tick {i}");
    }
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 2.0);
    assert_eq!(out.step.mode, StepCommand::MODE_STUCK);
    assert!(
        out.step
            .reason
            .contains("no progress towards subgoal 0 for 2.0 s"),
        "{}",
        out.step.reason
    );
    assert_ne!(out.twist, Twist::default(), "still stepping");
    // Progress clears it.
    let out = step_at(&mut n, 4.0, 4.0, 0.0, 2.4);
    assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC);
}

/// Drives the robot to each step's target from (x, y) until a learning event says that the
/// episode ended; the outputs.
fn drive_until_episode_ends(n: &mut NodeLogic, x: f64, y: f64, t0: f64) -> Vec<Output> {
    let mut outs = Vec::new();
    let mut p = Point::new(x, y);
    for i in 0..200 {
        let out = step_at(n, p.x, p.y, 0.0, t0 + i as f64 * 0.1);
        let ended = out
            .learning
            .as_ref()
            .is_some_and(|e| e.note.contains("ended:"));
        p = Point::new(out.step.target.x, out.step.target.y);
        outs.push(out);
        if ended {
            return outs;
        }
    }
    panic!("the episode never ended");
}

/// Clearance of `p` from the paper's obstacles.
fn clearance(p: &reflex_nav::ros::wire::messages::Point) -> f64 {
    PAPER_OBSTACLES
        .iter()
        .map(|(x, y, r)| ((p.x - x).powi(2) + (p.y - y).powi(2)).sqrt() - r)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn learning_runs_the_deterministic_units_first_then_explores_where_they_failed() {
    let run = || {
        let mut n = ready(NodeParams {
            seed: 11,
            ..Default::default()
        });
        let margin = n.params().safety_margin;
        assert!(n.params().safety_shield, "the shield is on while learning");
        assert!(n.set_learning(true).contains("learning on"));
        let before = n.agent().generator.clone();
        // Episode 1: the deterministic units from (3, 3) run into the obstacle at (6, 6);
        // the shield shortens that step, and learning judges the step as proposed.
        let outs = drive_until_episode_ends(&mut n, 3.0, 3.0, 0.0);
        let (last, steps) = outs.split_last().unwrap();
        for (i, out) in steps.iter().enumerate() {
            assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC, "step {i}");
            assert!(
                out.step
                    .reason
                    .starts_with("on-line learning: deterministic phase"),
                "{}",
                out.step.reason
            );
            assert_eq!(
                out.learning.is_some(),
                i > 0,
                "an event per step seen through"
            );
            assert!(clearance(&out.step.target) >= margin - 1e-9, "step {i}");
        }
        let cut = steps.last().unwrap();
        assert!(
            cut.step.reason.contains("shield: step shortened"),
            "{}",
            cut.step.reason
        );
        let ev = last.learning.clone().unwrap();
        assert!(ev.collision, "the proposed step collides");
        assert!(
            clearance(&ev.end) < 0.0,
            "learnt where the proposed step ended"
        );
        assert_eq!((ev.episode, ev.phase.as_str()), (1, "deterministic"));
        for want in [
            "PreventedCollision",
            "delayed weight changes applied",
            "the best model drives on",
        ] {
            assert!(ev.note.contains(want), "{want}: {}", ev.note);
        }
        assert_eq!(ev.sigma, 0.0, "deterministic units");
        // The robot did not collide: it is not stopped, the best model drives on.
        assert_eq!(last.step.mode, StepCommand::MODE_DETERMINISTIC);
        assert!(
            last.step.reason.starts_with(AFTER_EPISODE_REASON),
            "{}",
            last.step.reason
        );
        assert!(clearance(&last.step.target) >= margin - 1e-9);
        let online = n.online().unwrap();
        assert_eq!(online.stats().prevented_collisions, 1);
        assert_eq!(online.stats().collisions, 0);
        assert_ne!(
            online.learner().generator,
            before,
            "learnt from the failure"
        );
        assert_eq!(online.best().generator, before, "the best model is kept");
        // Episode 2 from the same start explores, sigma from online_sigma_initial.
        n.on_goal(&pose(8.0, 8.0, 0.0), 30.0).unwrap();
        let a = step_at(&mut n, 3.0, 3.0, 0.0, 30.1);
        assert_eq!(a.step.mode, StepCommand::MODE_LEARNING);
        assert_eq!(a.step.reason, "on-line learning: stochastic phase");
        let b = step_at(&mut n, a.step.target.x, a.step.target.y, 0.0, 30.2);
        let ev = b.learning.clone().unwrap();
        assert_eq!((ev.episode, ev.phase.as_str()), (2, "stochastic"));
        assert!((ev.sigma - n.params().online.sigma_initial).abs() < 1e-12);
        (outs, a, b, n.online().unwrap().learner().clone())
    };
    assert_eq!(
        run(),
        run(),
        "same inputs and seed: same outputs bit for bit"
    );
}

#[test]
fn without_the_shield_the_same_learning_episode_ends_in_a_real_collision() {
    let mut n = ready(NodeParams {
        seed: 11,
        safety_shield: false,
        ..Default::default()
    });
    n.set_learning(true);
    let outs = drive_until_episode_ends(&mut n, 3.0, 3.0, 0.0);
    let last = outs.last().unwrap();
    assert_eq!(last.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        last.step.reason.contains("collision"),
        "{}",
        last.step.reason
    );
    let ev = last.learning.clone().unwrap();
    assert!(
        ev.collision && ev.note.contains("ended: Collision"),
        "{}",
        ev.note
    );
    assert_eq!(n.online().unwrap().stats().collisions, 1);
}

#[test]
fn a_shield_hold_ends_the_learning_episode_and_the_best_model_takes_over() {
    let mut n = ready(NodeParams::default());
    n.set_learning(true);
    // In a pocket: discs at the margin's edge all round the upper half, the goal above.
    // Whatever the step towards it, the shield holds the robot.
    let margin = n.params().safety_margin;
    let d = 0.5 + margin;
    let pocket: Vec<(f64, f64, f64)> = (0..=8)
        .map(|k| {
            let a = std::f64::consts::PI * k as f64 / 8.0;
            (5.0 + d * a.cos(), 5.0 + d * a.sin(), 0.5)
        })
        .collect();
    n.on_obstacles(&obstacles(&pocket), 0.0).unwrap();
    n.on_goal(&pose(5.0, 9.0, 0.0), 0.0).unwrap();
    let out = step_at(&mut n, 5.0, 5.0, 0.0, 0.0);
    let ev = out.learning.clone().expect("the hold's learning event");
    assert!(ev.note.contains("ended: Held"), "{}", ev.note);
    assert_eq!((ev.episode, ev.phase.as_str()), (1, "deterministic"));
    let online = n.online().unwrap();
    assert_eq!((online.stats().holds, online.stats().episodes), (1, 1));
    assert_eq!(online.phase(), None, "no episode runs until a new goal");
    // The best model, from the same pose, is held too (nothing learnt from the hold).
    assert_eq!(online.learner().generator, online.best().generator);
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        out.step.reason.starts_with(AFTER_EPISODE_REASON) && out.step.reason.contains("blocked"),
        "{}",
        out.step.reason
    );
    assert_eq!(out.twist, Twist::default());
}

#[test]
fn switching_learning_off_drives_the_best_model() {
    let mut n = ready(NodeParams::default());
    n.set_learning(true);
    drive_until_episode_ends(&mut n, 3.0, 3.0, 0.0);
    let msg = n.set_learning(false);
    assert!(
        msg.contains("1 episodes") && msg.contains("best model"),
        "{msg}"
    );
    n.on_goal(&pose(8.0, 8.0, 0.0), 30.0).unwrap();
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 30.1);
    assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC);
    let want = model().to_agent().decide(
        Point::new(3.0, 3.0),
        Point::new(8.0, 8.0),
        &[
            Circle::new(3.0, 6.0, 0.75),
            Circle::new(6.0, 6.0, 0.75),
            Circle::new(6.0, 3.0, 0.75),
        ],
    );
    assert_eq!(
        out.step.output, want.output,
        "the failed learning was not kept"
    );
}

#[test]
fn a_collision_while_learning_stops_the_robot_until_a_new_goal() {
    let mut n = ready(NodeParams::default());
    n.set_learning(true);
    step_at(&mut n, 6.0, 1.0, 0.0, 0.0);
    // The robot ends up inside obstacle (6, 3): collision.
    let out = step_at(&mut n, 6.0, 2.5, 0.0, 0.1);
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(out.step.reason.contains("collision"), "{}", out.step.reason);
    assert_eq!(out.twist, Twist::default());
    assert!(out.learning.unwrap().collision);
    let out = step_at(&mut n, 6.0, 1.0, 0.0, 0.2);
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED, "until a new goal");
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.25).unwrap();
    assert_eq!(
        step_at(&mut n, 6.0, 1.0, 0.0, 0.3).step.mode,
        StepCommand::MODE_LEARNING
    );
}

#[test]
fn save_model_writes_a_loadable_model_and_a_failure_leaves_the_old_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("learned.yaml");
    let mut params = NodeParams::default();
    params
        .set(
            "save_model_path",
            &ParamValue::String(path.display().to_string()),
            true,
        )
        .unwrap();
    let mut n = ready(params);
    n.set_learning(true);
    step_at(&mut n, 3.0, 3.0, 0.0, 0.0);
    step_at(&mut n, 3.05, 3.05, 0.0, 0.1);
    assert_eq!(n.save_model().unwrap(), path);
    let saved = Model::load(&path).unwrap();
    assert_eq!(saved.generator, n.agent().generator);
    let before = std::fs::read(&path).unwrap();
    let bad = dir.path().join("missing-dir").join("x.yaml");
    n.set_param(
        "save_model_path",
        &ParamValue::String(bad.display().to_string()),
    )
    .unwrap();
    let e = n.save_model().unwrap_err();
    assert!(e.contains("missing-dir"), "{e}");
    assert_eq!(std::fs::read(&path).unwrap(), before);
}

#[test]
fn run_time_parameters_are_validated_and_read_only_ones_refused() {
    let mut n = ready(NodeParams::default());
    assert_eq!(
        n.set_param("seed", &ParamValue::Integer(5)),
        Err(ParamError::ReadOnly("seed".into()))
    );
    assert!(
        n.set_param("max_speed", &ParamValue::Double(f64::NAN))
            .is_err()
    );
    n.set_param("learning", &ParamValue::Bool(true)).unwrap();
    assert!(n.learning());
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 0.0);
    assert_eq!(
        out.step.mode,
        StepCommand::MODE_DETERMINISTIC,
        "deterministic first"
    );
    assert!(out.step.reason.contains("on-line learning"));
    assert!(matches!(
        n.set_param("online_learn_below_score", &ParamValue::Double(1.5)),
        Err(ParamError::Invalid { .. })
    ));
    assert!(matches!(
        n.set_param("online_stochastic_episodes", &ParamValue::Integer(0)),
        Err(ParamError::Invalid { .. })
    ));
    // A new frame drops what came in the old one.
    n.set_param("frame_id", &ParamValue::String("odom".into()))
        .unwrap();
    assert_eq!(n.tick(1.0), None, "no goal in frame odom yet");
    let mut p = pose(3.0, 3.0, 0.0);
    assert!(n.on_pose(&p, 1.0).is_err(), "map is now foreign");
    p.header.frame_id = "odom".into();
    n.on_pose(&p, 1.0).unwrap();
}

#[test]
fn the_same_state_on_pose_and_odom_is_one_pose_not_two() {
    let mut n = ready(NodeParams {
        control_rate_hz: 10.0,
        ..Default::default()
    });
    let state = pose(3.0, 3.0, 0.0);
    n.on_pose(&state, 0.0).unwrap();
    let first = n.tick(0.0).expect("a step");
    // The same stamp and position again (as `odom` would repeat `pose`): no second step.
    n.on_pose(&state, 0.15).unwrap();
    assert_eq!(n.tick(0.2), None, "a repeated state is not a new pose");
    // A new stamp at the same place is a new pose (a robot standing still).
    let mut later = state.clone();
    later.header.stamp.sec += 1;
    n.on_pose(&later, 0.3).unwrap();
    let again = n.tick(0.3).expect("a new pose gets a step");
    assert_eq!(again.step.target, first.step.target);
}

/// Regression (tests/demo.rs failed under load: "learning was already on"): the simulator's
/// client repeats a service call after 500 ms without a reply, so a repeated
/// `~/set_learning` must answer with the state it leaves, as the first call did.
#[test]
fn a_repeated_set_learning_answered_learning_was_already_on() {
    let mut n = node(NodeParams::default());
    let first = n.set_learning(true);
    let again = n.set_learning(true);
    assert!(first.starts_with("learning on"), "{first}");
    assert!(again.starts_with("learning on"), "{again}");
    assert!(again.contains("already"), "{again}");
    assert!(n.params().learning);
    let off = n.set_learning(false);
    let off_again = n.set_learning(false);
    assert!(off.starts_with("learning off"), "{off}");
    assert!(off_again.starts_with("learning off"), "{off_again}");
    assert!(!n.params().learning);
}

/// The model's own step bound (`signals.step_over_clearance`, `slide_at_edge`) says in the
/// step's reason what it did: shortened, slid along an edge or held; nothing when it
/// left eqs. 3–4's step alone (and a model without the bound never says so).
#[test]
fn the_models_step_bound_says_what_it_did_to_a_step() {
    let mut m = model();
    m.constants.signals.step_over_clearance = Some(0.6);
    m.constants.signals.slide_at_edge = true;
    let params = NodeParams {
        safety_shield: false,
        max_speed: 100.0,
        ..Default::default()
    };
    let mut n = NodeLogic::new(params.clone(), m);
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 0.0).unwrap();
    // Far from everything (and beside (3, 6)'s nearest edge by more than a step): kept.
    let far = step_at(&mut n, 1.0, 1.0, 0.0, 0.0);
    assert!(!far.step.reason.contains("model:"), "{}", far.step.reason);
    // (5, 5): 0.66 from (6, 6)'s edge, the model's step (0.78) is cut to 0.6 × that.
    let near = step_at(&mut n, 5.0, 5.0, 0.0, 0.1);
    assert!(
        near.step
            .reason
            .contains("model: step shortened to 0.6 x clearance"),
        "{}",
        near.step.reason
    );
    let d = &near.step.displacement;
    let clearance = 2f64.sqrt() - 0.75;
    assert!(((d.x * d.x + d.y * d.y).sqrt() - 0.6 * clearance).abs() < 1e-9);
    // 0.005 from (6, 6)'s edge on the diagonal: the step (along the SPV, a little left) slides.
    let at = 6.0 - (0.75 + 0.005) / 2f64.sqrt();
    let edge = step_at(&mut n, at, at, 0.0, 0.2);
    assert!(
        edge.step
            .reason
            .contains("model: step slid along an obstacle's edge"),
        "{}",
        edge.step.reason
    );
    // The same place with a model that holds there.
    let mut hold = model();
    hold.constants.signals.step_over_clearance = Some(0.6);
    let mut n = NodeLogic::new(params, hold);
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    n.on_obstacles(&obstacles(&PAPER_OBSTACLES), 0.0).unwrap();
    let held = step_at(&mut n, at, at, 0.0, 0.0);
    assert!(
        held.step
            .reason
            .contains("model: no step at an obstacle's edge"),
        "{}",
        held.step.reason
    );
    // Without the bound nothing is said.
    let mut n = ready(NodeParams {
        safety_shield: false,
        ..Default::default()
    });
    let out = step_at(&mut n, at, at, 0.0, 0.0);
    assert!(!out.step.reason.contains("model:"), "{}", out.step.reason);
}

/// An odometry message at (x, y, yaw) stamped 100 s + `t`, moving at (vx, wz) in the base
/// frame.
fn odom(x: f64, y: f64, yaw: f64, t: f64, vx: f64, wz: f64) -> Odometry {
    let p = pose(x, y, yaw);
    let mut o = Odometry {
        header: p.header.clone(),
        child_frame_id: "base_link".into(),
        ..Default::default()
    };
    o.header.stamp = Time::from_secs_f64(100.0 + t);
    o.pose.pose = p.pose;
    o.twist.twist.linear.x = vx;
    o.twist.twist.angular.z = wz;
    o
}

/// The robot-frame velocity `out` commands: (vx, vy, wz).
fn velocity(out: &Output) -> [f64; 3] {
    let t = &out.twist;
    [t.linear.x, t.linear.y, t.angular.z]
}

#[test]
fn acceleration_limits_start_from_the_measured_twist_when_fresh_else_the_last_command() {
    let mut n = ready(NodeParams {
        max_accel: 1.0,
        max_decel: 2.0,
        ..Default::default()
    });
    let period = 1.0 / n.params().control_rate_hz;
    // Measured 0.3 m/s forward: the command is 1 m/s² x 0.05 s = 0.05 m/s away from it,
    // towards the step's velocity (0.5 m/s, capped).
    n.on_odom(&odom(3.0, 3.0, 0.0, 0.0, 0.3, 0.0), 0.0).unwrap();
    let out = n.tick(0.0).expect("a step");
    let d = out.step.displacement;
    let target = Point::new(d.x, d.y) * (0.5 / (d.x.powi(2) + d.y.powi(2)).sqrt());
    let from = Point::new(0.3, 0.0);
    let expected = from + (target - from).normalize() * (1.0 * period);
    let [vx, vy, _] = velocity(&out);
    assert!((vx - expected.x).abs() < 1e-12 && (vy - expected.y).abs() < 1e-12);
    // Odometry now 1 s old (pose_timeout_s 0.5): the limits start from the last command.
    let last = Point::new(vx, vy);
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 1.0);
    let [vx, vy, _] = velocity(&out);
    let change = (Point::new(vx, vy) - last).norm();
    assert!((change - 1.0 * period).abs() < 1e-12, "changed by {change}");
    // A fresh measurement of the robot standing still: 0.05 m/s from rest, however fast
    // the last command was.
    n.on_odom(&odom(3.0, 3.0, 0.0, 2.0, 0.0, 0.0), 2.0).unwrap();
    let out = n.tick(2.0).expect("a step");
    let [vx, vy, _] = velocity(&out);
    assert!(((vx * vx + vy * vy).sqrt() - 1.0 * period).abs() < 1e-12);
}

#[test]
fn differential_drive_decelerates_and_turns_within_its_limits_from_odometry() {
    let mut n = ready(NodeParams {
        drive: Drive::Differential,
        max_accel: 1.0,
        max_decel: 2.0,
        max_angular_accel: 3.0,
        ..Default::default()
    });
    // Facing away from the step while driving at 0.4 m/s: the law asks v = 0 and a turn at
    // the cap; the limits give 0.4 - 2 x 0.05 and 3 x 0.05 rad/s.
    let yaw = -3.0 * std::f64::consts::FRAC_PI_4;
    n.on_odom(&odom(3.0, 3.0, yaw, 0.0, 0.4, 0.0), 0.0).unwrap();
    let out = n.tick(0.0).expect("a step");
    let [vx, vy, wz] = velocity(&out);
    assert!((vx - 0.3).abs() < 1e-12 && vy == 0.0, "{vx}");
    assert!((wz.abs() - 0.15).abs() < 1e-12, "{wz}");
    // Without limits (the default) the same inputs give the law itself: stop, turn at the cap.
    let mut n = ready(NodeParams {
        drive: Drive::Differential,
        ..Default::default()
    });
    n.on_odom(&odom(3.0, 3.0, yaw, 0.0, 0.4, 0.0), 0.0).unwrap();
    let [vx, _, wz] = velocity(&n.tick(0.0).expect("a step"));
    assert_eq!((vx, wz.abs()), (0.0, 1.5));
}

/// Issue 22, point 5: with `use_sim_time`, inputs that arrived before the first `/clock`
/// were timed at 0 (the time of a clock not yet started), so the first step at the first
/// `/clock` (100 s) said "pose is 100.000 s old" and held the robot. They count as received
/// at the first `/clock` now, and age from there.
#[test]
fn with_use_sim_time_the_first_step_after_the_first_clock_said_the_pose_was_100_s_old() {
    let sim = NodeParams {
        use_sim_time: true,
        obstacles_timeout_s: 1.0,
        ..Default::default()
    };
    let mut n = ready(sim.clone());
    n.on_pose(&pose(3.0, 3.0, 0.0), 0.0).unwrap();
    let out = n.tick(100.0).expect("a step");
    assert_eq!(
        out.step.mode,
        StepCommand::MODE_DETERMINISTIC,
        "{}",
        out.step.reason
    );
    // From there they age in simulated time as any input does.
    let out = n.tick(100.6).expect("a hold");
    assert_eq!(out.step.mode, StepCommand::MODE_STOPPED);
    assert!(
        out.step.reason.contains("pose is 0.600 s old"),
        "{}",
        out.step.reason
    );
    let out = step_at(&mut n, 3.0, 3.0, 0.0, 101.5);
    assert!(
        out.step.reason.contains("obstacles are 1.500 s old"),
        "{}",
        out.step.reason
    );
    // On the wall clock a pose 100 s old is that old.
    let mut n = ready(NodeParams {
        use_sim_time: false,
        ..sim
    });
    n.on_pose(&pose(3.0, 3.0, 0.0), 0.0).unwrap();
    let out = n.tick(100.0).expect("a hold");
    assert!(
        out.step.reason.contains("pose is 100.000 s old"),
        "{}",
        out.step.reason
    );
}

/// Issue 22: the shield's margin allowed for no stopping distance, so a robot that could
/// only slow down at `max_decel` overran its held target into a wall. It now keeps
/// `safety_margin` plus v² / 2·max_decel at the measured speed v.
#[test]
fn the_shield_keeps_the_stopping_distance_at_the_measured_speed_beyond_its_margin() {
    let near = |max_decel: f64| {
        let mut n = node(NodeParams {
            max_decel,
            ..Default::default()
        });
        n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
        // The edge of a disc 0.5 m ahead on the line to the goal.
        let c = 3.0 + 1.0 / 2f64.sqrt();
        n.on_obstacles(&obstacles(&[(c, c, 0.5)]), 0.0).unwrap();
        n.on_odom(&odom(3.0, 3.0, 0.0, 0.0, 0.8, 0.0), 0.0).unwrap();
        step_at(&mut n, 3.0, 3.0, 0.0, 0.0)
    };
    // The speed towards the disc (the robot faces +x: its frame is the map's).
    let towards = |o: &Output| {
        let [vx, vy, _] = velocity(o);
        (vx + vy) / 2f64.sqrt()
    };
    // Without a deceleration limit the 0.2 m margin is 0.3 m away: the robot drives on.
    let free = near(0.0);
    assert!(
        towards(&free) > 0.05,
        "{}: {:?}",
        free.step.reason,
        velocity(&free)
    );
    // At 0.8 m/s with 1 m/s²: 0.32 m to stop, 0.52 m kept: the robot, inside that, may only
    // move away.
    let kept = near(1.0);
    assert!(
        towards(&kept) <= 1e-9,
        "{}: {:?}",
        kept.step.reason,
        velocity(&kept)
    );
}

/// Regression (Nav2 recipe): after a FollowPath goal ended, a managed node answered every
/// new pose with a zero twist, interleaved with behavior_server's recoveries on the same
/// `cmd_vel_nav`. Now it says its stop once and then nothing until the next goal; the
/// self-starting node keeps answering each new pose.
#[test]
fn a_managed_node_is_silent_after_its_goal_ended_so_recoveries_are_not_interleaved() {
    let silent_after_halt = |managed: bool| {
        let mut n = ready(NodeParams {
            managed,
            ..Default::default()
        });
        let first = step_at(&mut n, 1.5, 1.5, 0.0, 0.0);
        assert_eq!(first.step.mode, StepCommand::MODE_DETERMINISTIC);
        n.halt("FollowPath goal ended");
        let mut outputs = Vec::new();
        for i in 1..=40 {
            let t = 0.05 * f64::from(i);
            let mut p = pose(1.5, 1.5, 0.0);
            p.header.stamp = Time {
                sec: 100,
                nanosec: (t * 1e9).round() as u32,
            };
            n.on_pose(&p, t).unwrap();
            outputs.extend(n.tick(t));
        }
        assert!(outputs.iter().all(|o| o.twist == Twist::default()));
        assert!(
            outputs
                .iter()
                .all(|o| o.step.mode == StepCommand::MODE_STOPPED)
        );
        outputs.len()
    };
    assert_eq!(silent_after_halt(true), 1, "one stop, then nothing");
    assert!(silent_after_halt(false) > 10, "a stop for each new pose");
    // A new goal drives again.
    let mut n = ready(NodeParams {
        managed: true,
        ..Default::default()
    });
    n.halt("FollowPath goal ended");
    n.on_goal(&pose(8.0, 8.0, 0.0), 0.0).unwrap();
    let out = step_at(&mut n, 1.5, 1.5, 0.0, 0.1);
    assert_eq!(out.step.mode, StepCommand::MODE_DETERMINISTIC);
}
