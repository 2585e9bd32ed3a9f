//! `reflex-nav node` as a managed (lifecycle) node, `managed:=true` (issue 23), against a
//! Cyclone DDS peer standing in for nav2_lifecycle_manager (tests/py/lifecycle_peer.py,
//! rmw_cyclonedds mapping) and a ros2-client peer (rmw_fastrtps "Enhanced" mapping).
//!
//! Transitions in Nav2's order (configure, activate; deactivate, cleanup, shutdown) with
//! get_state after each and their transition events; a transition that may not start and
//! one that does not exist, refused with the state unchanged and the reason logged; no
//! motion while Unconfigured or Inactive (FollowPath goals rejected, goal_pose ignored);
//! goal_pose ignored while Active too (only FollowPath moves a managed node); a running
//! goal aborted and the robot stopped on deactivate; bond heartbeats while Active, and the
//! robot stopped when the manager's side of the bond goes silent. Domains 224, 225 and 226.

mod common;

use common::node_proc::{NodeProc, trained_model};
use futures::FutureExt;
use reflex_nav::ros::wire::lifecycle_messages as lm;
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::{
    Context, ContextOptions, Name, NodeName, NodeOptions, ServiceMapping, ServiceTypeName,
};
use serde_json::{Value, json};
use std::time::Duration;

const ABORTED: i64 = 6;

fn managed_node(domain: u16, dir: &std::path::Path) -> NodeProc {
    let model_path = trained_model(dir);
    NodeProc::start(
        domain,
        dir,
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            "managed:=true",
        ],
        &[],
    )
}

fn no_motion(v: &Value, what: &str) {
    assert_eq!(v["moving_twists"], 0, "{what}: {v}");
    assert_eq!(v["steps"], 0, "{what}: {v}");
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

#[test]
fn a_cyclone_lifecycle_manager_drives_the_node_through_nav2s_order_and_its_bond() {
    let dir = tempfile::tempdir().unwrap();
    let node = managed_node(224, dir.path());
    let out = node.peer_script("lifecycle_peer.py", "manager", &[]);
    check_states_and_transitions(&out);
    check_no_motion_unless_active_with_follow_path(&out);
    check_bond(&out);
    check_events(&out);
    let log = node.log_text();
    for want in [
        "~/change_state refused: unable to start transition 3",
        "transition 42 from current state unconfigured: no such transition",
        "ignoring `goal_pose`",
        "bond with the lifecycle manager broken: no heartbeat",
        "rejected: the managed node is not active",
    ] {
        assert!(log.contains(want), "node log lacks {want:?}:\n{log}");
    }
}

fn check_states_and_transitions(out: &Value) {
    assert_eq!(out["initial"], json!([1, "unconfigured"]));
    let ids: Vec<i64> = out["available_states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s[0].as_i64().unwrap())
        .collect();
    assert_eq!(ids, [0, 1, 2, 3, 4, 10, 11, 12, 13, 14, 15]);
    assert_eq!(
        out["unconfigured_transitions"],
        json!([[1, "configure", 1, 10], [5, "shutdown", 1, 12]])
    );
    assert_eq!(out["activate_from_unconfigured"], false);
    assert_eq!(out["after_refused"], json!([1, "unconfigured"]));
    assert_eq!(out["nonexistent_42"], false);
    assert_eq!(out["after_42"], json!([1, "unconfigured"]));
    assert_eq!(out["configure"], true);
    assert_eq!(out["after_configure"], json!([2, "inactive"]));
    assert_eq!(
        out["inactive_transitions"],
        json!([
            [2, "cleanup", 2, 11],
            [3, "activate", 2, 13],
            [6, "shutdown", 2, 12]
        ])
    );
    assert_eq!(out["activate"], true);
    assert_eq!(out["after_activate"], json!([3, "active"]));
    assert_eq!(out["deactivate"], true);
    assert_eq!(out["after_deactivate"], json!([2, "inactive"]));
    assert_eq!(out["reactivate"], true);
    assert_eq!(out["state_after_bond_broken"], json!([3, "active"]));
    assert_eq!(
        out["down"],
        json!([
            true,
            [2, "inactive"],
            true,
            [1, "unconfigured"],
            true,
            [4, "finalized"]
        ])
    );
    assert_eq!(out["finalized_transitions"], json!([]));
}

fn check_no_motion_unless_active_with_follow_path(out: &Value) {
    no_motion(
        &out["unconfigured_goal_pose"],
        "goal_pose while unconfigured",
    );
    assert_eq!(out["goal_while_inactive_accepted"], false);
    no_motion(&out["inactive_motion"], "inactive");
    no_motion(&out["active_goal_pose"], "goal_pose while active");
    assert_eq!(out["goal_accepted"], true);
    assert!(
        out["follow_path_motion"]["moving_twists"].as_i64().unwrap() >= 5,
        "FollowPath moves the active node: {}",
        out["follow_path_motion"]
    );
    assert_eq!(out["deactivated_goal"]["status"], ABORTED);
    let on_deactivate = &out["on_deactivate"];
    assert_eq!(on_deactivate["zero_twist"], true, "{on_deactivate}");
    assert_eq!(on_deactivate["moving_after_zero"], 0, "{on_deactivate}");
    let reasons = on_deactivate["step_reasons"].to_string();
    assert!(reasons.contains("deactivate"), "{reasons}");
    no_motion(&out["after_deactivate_motion"], "after deactivate");
    assert_eq!(out["second_goal_accepted"], true);
    assert!(out["second_goal_motion"]["moving_twists"].as_i64().unwrap() > 0);
}

fn check_bond(out: &Value) {
    let b = &out["bond_while_active"];
    assert_eq!(b["ids"], json!(["reflex_nav"]), "{b}");
    assert_eq!(b["instances"].as_array().unwrap().len(), 1, "{b}");
    assert_eq!(b["active"], json!([true]), "{b}");
    assert_eq!(b["timeouts"], json!([4.0]), "{b}");
    assert_eq!(b["periods"], json!([0.1]), "{b}");
    assert!(b["count"].as_i64().unwrap() >= 10, "{b}");
    let gap = f(&b["mean_gap"]);
    assert!((0.07..0.2).contains(&gap), "heartbeat period {gap}: {b}");
    let farewell = out["farewell"].as_array().unwrap();
    assert!(
        farewell.contains(&json!(false)),
        "active: false on deactivate: {farewell:?}"
    );
    let again = &out["bond_after_reactivate"]["instances"];
    assert_eq!(again.as_array().unwrap().len(), 1, "{again}");
    assert_ne!(
        again, &b["instances"],
        "a new bond instance on each activation"
    );
    // The manager's side silent: the goal ends and the robot stops after the timeout (4 s).
    assert_eq!(out["silence_goal"]["status"], ABORTED);
    let t = f(&out["silence_to_end_s"]);
    assert!(
        (3.9..6.5).contains(&t),
        "stopped {t} s after the last heartbeat"
    );
    let on_broken = &out["on_bond_broken"];
    assert_eq!(on_broken["zero_twist"], true, "{on_broken}");
    assert_eq!(on_broken["moving_after_zero"], 0, "{on_broken}");
    assert!(
        on_broken["step_reasons"].to_string().contains("bond"),
        "{on_broken}"
    );
    no_motion(&out["after_bond_broken_motion"], "after the bond broke");
    assert_eq!(out["goal_after_bond_broken_accepted"], false);
    assert_eq!(out["heartbeats_after_broken"], 0);
}

fn check_events(out: &Value) {
    let events: Vec<(i64, i64, i64)> = out["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| {
            assert_eq!(e[4], true, "a timestamp: {e}");
            (
                e[0].as_i64().unwrap(),
                e[2].as_i64().unwrap(),
                e[3].as_i64().unwrap(),
            )
        })
        .collect();
    let want = [
        (1, 1, 10),
        (10, 10, 2),
        (3, 2, 13),
        (30, 13, 3),
        (4, 3, 14),
        (40, 14, 2),
        (3, 2, 13),
        (30, 13, 3),
        (4, 3, 14),
        (40, 14, 2),
        (2, 2, 11),
        (20, 11, 1),
        (5, 1, 12),
        (50, 12, 4),
    ];
    assert_eq!(events, want);
}

/// `goal_topics_when_managed:=true` gives goal_pose back to an active managed node; the
/// manager's `active: false` on the bond stops the robot at once.
#[test]
fn goal_topics_when_managed_and_the_managers_farewell_stops_the_robot() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let node = NodeProc::start(
        226,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            "managed:=true",
            "-p",
            "goal_topics_when_managed:=true",
        ],
        &[],
    );
    let out = node.peer_script("lifecycle_peer.py", "farewell", &[]);
    assert_eq!(
        (&out["configure"], &out["activate"]),
        (&json!(true), &json!(true))
    );
    let moved = &out["goal_pose_motion"];
    assert!(moved["moving_twists"].as_i64().unwrap() >= 5, "{moved}");
    let stop = &out["on_farewell"];
    assert_eq!(stop["zero_twist"], true, "{stop}");
    assert_eq!(stop["moving_after_zero"], 0, "{stop}");
    no_motion(
        &out["after_farewell_motion"],
        "after the manager's farewell",
    );
    assert_eq!(out["state"], json!([3, "active"]));
    let log = node.log_text();
    assert!(log.contains("broke the bond (active: false)"), "{log}");
}

/// Waits for `fut` at most `secs` seconds.
async fn within<T>(secs: u64, what: &str, fut: impl std::future::Future<Output = T>) -> T {
    futures::select! {
        v = fut.fuse() => v,
        _ = FutureExt::fuse(smol::Timer::after(Duration::from_secs(secs))) => panic!("timed out: {what}"),
    }
}

#[test]
fn lifecycle_services_over_the_fastrtps_mapping_from_a_ros2_client_peer() {
    let dir = tempfile::tempdir().unwrap();
    let _node = managed_node(225, dir.path());
    let ctx = Context::with_options(ContextOptions::new().domain_id(225)).unwrap();
    let mut node = ctx
        .new_node(
            NodeName::new("/", "lifecycle_manager_test").unwrap(),
            NodeOptions::new(),
        )
        .unwrap();
    let qos = QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 });
    let name = |s: &str| Name::new("/reflex_nav", s).unwrap();
    let ty = |s: &str| ServiceTypeName::new("lifecycle_msgs", s);
    let change = node
        .create_client::<lm::ChangeStateRequest, lm::ChangeStateResponse>(
            ServiceMapping::Enhanced,
            &name("change_state"),
            &ty("ChangeState"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let get = node
        .create_client::<lm::EmptyRequest, lm::GetStateResponse>(
            ServiceMapping::Enhanced,
            &name("get_state"),
            &ty("GetState"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let states = node
        .create_client::<lm::EmptyRequest, lm::GetAvailableStatesResponse>(
            ServiceMapping::Enhanced,
            &name("get_available_states"),
            &ty("GetAvailableStates"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let transitions = node
        .create_client::<lm::EmptyRequest, lm::GetAvailableTransitionsResponse>(
            ServiceMapping::Enhanced,
            &name("get_available_transitions"),
            &ty("GetAvailableTransitions"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let spinner = node.spinner().unwrap();
    smol::spawn(spinner.spin()).detach();
    let empty = lm::EmptyRequest::default;
    let to = |id: u8| lm::ChangeStateRequest {
        transition: lm::Transition {
            id,
            label: String::new(),
        },
    };
    smol::block_on(async {
        within(30, "change_state service", change.wait_for_service(&node)).await;
        within(30, "get_state service", get.wait_for_service(&node)).await;
        within(30, "states service", states.wait_for_service(&node)).await;
        within(
            30,
            "transitions service",
            transitions.wait_for_service(&node),
        )
        .await;
        let state = || async {
            let r = within(30, "get_state reply", get.async_call_service(empty())).await;
            let s = r.expect("reply").current_state;
            (s.id, s.label)
        };
        assert_eq!(state().await, (1, "unconfigured".to_string()));
        let call = |req| async {
            let r = within(30, "change_state reply", change.async_call_service(req)).await;
            r.expect("reply").success
        };
        assert!(!call(to(4)).await, "deactivate from unconfigured");
        assert_eq!(state().await.0, 1);
        assert!(call(to(1)).await, "configure");
        assert_eq!(state().await, (2, "inactive".to_string()));
        let by_label = lm::ChangeStateRequest {
            transition: lm::Transition {
                id: 0,
                label: "activate".into(),
            },
        };
        assert!(
            call(by_label).await,
            "activate by its label, as `ros2 lifecycle set`"
        );
        assert_eq!(state().await, (3, "active".to_string()));
        let r = within(
            30,
            "transitions reply",
            transitions.async_call_service(empty()),
        )
        .await;
        let ids: Vec<u8> = r
            .expect("reply")
            .available_transitions
            .iter()
            .map(|t| t.transition.id)
            .collect();
        assert_eq!(ids, [4, 7]);
        let r = within(30, "states reply", states.async_call_service(empty())).await;
        assert_eq!(r.expect("reply").available_states.len(), 11);
        assert!(call(to(7)).await, "shutdown from active");
        assert_eq!(state().await, (4, "finalized".to_string()));
        assert!(!call(to(1)).await, "nothing leaves finalized");
    });
}
