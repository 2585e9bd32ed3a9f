//! `reflex-nav node` against independent peers on loopback DDS (issue 4, item 9):
//! Eclipse Cyclone DDS through its Python binding (tests/py/node_peer.py, rmw_cyclonedds
//! service mapping), and a ros2-client peer (rmw_fastrtps "Enhanced" mapping). Each test
//! has its own ROS_DOMAIN_ID so that tests running at once do not hear each other.

mod common;

use common::node_proc::{NodeProc, trained_model};
use futures::FutureExt;
use reflex_nav::pathfinder::encoding::encode;
use reflex_nav::ros::wire::messages::{SetBoolRequest, StepCommand, SuccessResponse, Twist};
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::{Circle, Point};
use ros2_client::dds::rustdds::RepresentationIdentifier;
use ros2_client::dds::rustdds::serialization::deserialize_from_cdr_with_rep_id as decode_cdr;
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::rcl_interfaces as rcl;
use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, NodeName, NodeOptions, ServiceMapping,
    ServiceTypeName,
};
use serde_json::Value;

const CDR_LE: RepresentationIdentifier = RepresentationIdentifier::CDR_LE;
use std::time::Duration;

fn paper_obstacles() -> Vec<Circle> {
    vec![
        Circle::new(3.0, 6.0, 0.75),
        Circle::new(6.0, 6.0, 0.75),
        Circle::new(6.0, 3.0, 0.75),
    ]
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn pt(v: &Value) -> Point {
    Point::new(f(&v[0]), f(&v[1]))
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
        "{what}: {a} != {b}"
    );
}

/// Checks a step the peer received against the core's deterministic step for the pose it
/// sent, and the holonomic twist (20 Hz, max_speed cap, robot facing +x).
fn check_step(step: &Value, model: &Model, goal: Point, max_speed: f64) {
    let agent = model.to_agent();
    let robot = pt(&step["sent"]);
    let obs = paper_obstacles();
    let want = agent.decide(robot, goal, &obs);
    let signals = encode(robot, goal, &obs, &model.constants.signals).as_array();
    assert_eq!(step["mode"], StepCommand::MODE_DETERMINISTIC, "{step}");
    assert_eq!(step["frame"], "map");
    for (i, s) in signals.iter().enumerate() {
        close(f(&step["signals"][i]), *s, "signal");
    }
    close(f(&step["displacement"][0]), want.displacement.x, "dx");
    close(f(&step["displacement"][1]), want.displacement.y, "dy");
    close(f(&step["target"][0]), want.target.x, "target x");
    close(f(&step["target"][1]), want.target.y, "target y");
    let mut v = want.displacement * 20.0;
    if v.norm() > max_speed {
        v *= max_speed / v.norm();
    }
    let tw = &step["twist"];
    close(f(&tw[0]), v.x, "twist vx");
    close(f(&tw[1]), v.y, "twist vy");
    assert_eq!(f(&tw[5]), 0.0);
}

#[test]
fn cyclone_peer_gets_the_cores_steps_and_twists_for_goal_pose_obstacles_and_plan() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let model = Model::load(&model_path).unwrap();
    let node = NodeProc::start(
        61,
        dir.path(),
        &["-p", &format!("model_path:={}", model_path.display())],
        &[],
    );
    let out = node.peer("drive", &["--steps", "6"]);
    let steps = out["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 6);
    for s in steps {
        check_step(s, &model, Point::new(8.0, 8.0), 0.5);
        assert_eq!(
            (s["subgoal_index"].as_u64(), s["subgoal_count"].as_u64()),
            (Some(0), Some(1))
        );
    }
    // The robot follows the steps: it gets nearer the goal.
    let d = |s: &Value| (pt(&s["sent"]) - Point::new(8.0, 8.0)).norm();
    assert!(d(&steps[5]) < d(&steps[0]) - 1.0);
    // The plan's first waypoint is the subgoal.
    for s in out["plan_steps"].as_array().unwrap() {
        assert_eq!(
            (s["subgoal_index"].as_u64(), s["subgoal_count"].as_u64()),
            (Some(0), Some(2))
        );
        check_step(s, &model, Point::new(2.0, 8.0), 0.5);
    }
}

#[test]
fn differential_drive_from_odometry_with_twist_stamped() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let model = Model::load(&model_path).unwrap();
    let node = NodeProc::start(
        69,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            "drive:=differential",
            "-p",
            "cmd_vel_stamped:=true",
        ],
        &[],
    );
    let out = node.peer("drive", &["--odom", "--stamped", "--steps", "3"]);
    let agent = model.to_agent();
    for s in out["steps"].as_array().unwrap() {
        let robot = pt(&s["sent"]);
        let want = agent.decide(robot, Point::new(8.0, 8.0), &paper_obstacles());
        close(f(&s["displacement"][0]), want.displacement.x, "dx");
        close(f(&s["displacement"][1]), want.displacement.y, "dy");
        // Robot facing +x (identity orientation): turn by the step's heading over
        // heading_time_constant_s (0.25 s), capped at max_angular_speed 1.5; drive at the
        // step's speed per 1/20 s capped at max_speed 0.5, then scaled down with the heading
        // error to 0 at rotate_to_heading_min_angle (0.785). (Issue 22: this test encoded
        // the old law, ω = α / period and the cap after the cos factor, which was the bug.)
        let alpha = want.displacement.y.atan2(want.displacement.x);
        let w = (alpha / 0.25).clamp(-1.5, 1.5);
        let c0 = 0.785f64.cos();
        let scale = ((alpha.cos() - c0) / (1.0 - c0)).clamp(0.0, 1.0);
        let v = (want.displacement.norm() * 20.0).min(0.5) * scale;
        let tw = &s["twist"];
        close(f(&tw[0]), v, "v");
        assert_eq!(f(&tw[1]), 0.0);
        close(f(&tw[5]), w, "omega");
    }
    let frames = out["twist_frames"].as_array().unwrap();
    assert!(
        !frames.is_empty() && frames.iter().all(|f| f == "base_link"),
        "{frames:?}"
    );
}

#[test]
fn log_path_writes_a_rosbag2_mcap_bag_that_rosbags_and_mcap_ros2_read() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let bag_dir = dir.path().join("log");
    let mut node = NodeProc::start(
        70,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            &format!("log_path:={}", bag_dir.display()),
        ],
        &[],
    );
    let out = node.peer("drive", &["--steps", "3"]);
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    assert!(
        node.log_text().contains("messages, 0 dropped"),
        "{}",
        node.log_text()
    );

    // Our reader: the steps the peer got are in the bag, byte for byte the same values.
    let read = reflex_nav::bag::BagReader::open(&bag_dir)
        .unwrap()
        .read_all();
    assert!(!read.is_partial());
    let steps: Vec<StepCommand> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/step")
        .map(|m| {
            assert_eq!(m.topic.type_name, "reflex_nav_msgs/msg/StepCommand");
            assert_eq!(&m.data[..4], &[0, 1, 0, 0]);
            decode_cdr::<StepCommand>(&m.data[4..], CDR_LE).unwrap().0
        })
        .collect();
    for s in out["steps"].as_array().unwrap() {
        let t = pt(&s["target"]);
        assert!(
            steps
                .iter()
                .any(|b| b.target.x == t.x && b.target.y == t.y && b.mode == 0),
            "step to {t:?} not in the bag"
        );
    }
    assert!(steps.iter().any(|b| b.reason == "node shutting down"));

    // Independent readers decode every topic from the schemas in the file.
    let rb = common::bag_peer(&["read-rosbags", bag_dir.to_str().unwrap()]);
    let topics = rb["topics"].as_object().unwrap();
    for (t, ty) in [
        ("/goal_pose", "geometry_msgs/msg/PoseStamped"),
        ("/pose", "geometry_msgs/msg/PoseStamped"),
        ("/obstacles", "reflex_nav_msgs/msg/CircleObstacleArray"),
        ("/plan", "nav_msgs/msg/Path"),
        ("/step", "reflex_nav_msgs/msg/StepCommand"),
        ("/cmd_vel", "geometry_msgs/msg/Twist"),
    ] {
        assert_eq!(topics[t]["type"], ty, "{t}");
        assert!(topics[t]["count"].as_u64() > Some(0), "{t}");
    }
    let decoded_steps = rb["messages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["topic"] == "/step")
        .count();
    assert_eq!(decoded_steps, steps.len());
    let mcap_file = std::fs::read_dir(&bag_dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| p.extension().is_some_and(|e| e == "mcap"))
        .expect("an .mcap file");
    let mc = common::bag_peer(&["read-mcap", mcap_file.to_str().unwrap()]);
    let n = mc["messages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["topic"] == "/obstacles")
        .count();
    assert!(n > 0);
    assert_eq!(
        mc["messages"].as_array().unwrap().len(),
        read.messages.len()
    );
}

#[test]
fn set_learning_and_save_model_over_the_cyclone_mapping() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let saved_path = dir.path().join("saved.yaml");
    let node = NodeProc::start(
        62,
        dir.path(),
        &[
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            &format!("save_model_path:={}", saved_path.display()),
        ],
        &[],
    );
    let out = node.peer("services", &[]);
    let modes = |k: &str| {
        out[k]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["mode"].as_u64().unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(modes("before"), vec![0, 0]);
    // On-line learning runs the deterministic units first (Fig. 5 across episodes).
    assert_eq!(modes("learning"), vec![0; 5]);
    assert_eq!(modes("after"), vec![0, 0]);
    assert_eq!(out["on"]["success"], true);
    assert!(
        out["on"]["message"]
            .as_str()
            .unwrap()
            .contains("learning on")
    );
    assert_eq!(out["saved"]["success"], true);
    assert_eq!(out["saved"]["message"], saved_path.display().to_string());
    assert_eq!(out["off"]["success"], true);
    assert!(
        out["off"]["message"]
            .as_str()
            .unwrap()
            .contains("learning off after 4 steps"),
        "{}",
        out["off"]
    );
    // One learning event per learning step seen through, on ~/learning_events.
    let events = out["events"].as_array().unwrap();
    assert_eq!(events.len(), 4, "{events:?}");
    for (i, e) in events.iter().enumerate() {
        assert_eq!(e["step_index"], i as u64 + 1);
        assert_eq!(e["start"], out["learning"][i]["sent"]);
        assert_eq!(e["end"], out["learning"][i + 1]["sent"]);
        assert_eq!(e["reinforcement"], out["learning"][i + 1]["reinforcement"]);
        assert_eq!(f(&e["sigma"]), 0.0, "deterministic units");
    }
    let saved = Model::load(&saved_path).expect("the saved model loads");
    let original = Model::load(&model_path).unwrap();
    // The episode has not ended: no delayed change yet, and the best model is the original.
    assert_eq!(
        saved.generator, original.generator,
        "the best model is saved"
    );
    // After learning off, the deterministic units are the best model's.
    let agent = saved.to_agent();
    let last = &out["after"][0];
    let want = agent.decide(pt(&last["sent"]), Point::new(8.0, 8.0), &paper_obstacles());
    close(f(&last["output"][0]), want.output[0], "learned y1");
}

fn check_params(out: &Value, max_speed: f64) {
    let names: Vec<&str> = out["names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    for n in reflex_nav::ros::node::params::SPECS {
        assert!(names.contains(&n.name), "{} listed", n.name);
    }
    let got = &out["got"];
    assert_eq!(got[0], serde_json::json!([max_speed, 3]));
    assert_eq!(got[1], serde_json::json!(["map", 4]));
    assert_eq!(got[2], serde_json::json!(["holonomic", 4]));
    assert_eq!(got[3], serde_json::json!([false, 1]));
    assert_eq!(got[4], serde_json::json!([0, 2]));
    assert_eq!(got[5], serde_json::json!([[0.0, 0.0, 10.0, 10.0], 8]));
    assert_eq!(got[6][1], 0, "unknown parameter: NOT_SET");
    let set = out["set"].as_array().unwrap();
    let ok: Vec<bool> = set
        .iter()
        .map(|r| r["successful"].as_bool().unwrap())
        .collect();
    assert_eq!(ok, vec![true, false, false, false, true, false]);
    assert!(set[1]["reason"].as_str().unwrap().contains("> 0"));
    assert!(set[2]["reason"].as_str().unwrap().contains("read-only"));
    assert!(
        set[3]["reason"]
            .as_str()
            .unwrap()
            .contains("holonomic or differential")
    );
    assert!(set[5]["reason"].as_str().unwrap().contains("string"));
    assert_eq!(
        out["after"],
        serde_json::json!([[0.25, 3], ["differential", 4], [0, 2]])
    );
    // One /parameter_events message for the accepted changes of the set request.
    assert_eq!(
        out["events"],
        serde_json::json!([[
            "/reflex_nav",
            [["max_speed", [0.25, 3]], ["drive", ["differential", 4]]]
        ]])
    );
    assert_eq!(out["describe"][0]["read_only"], true);
    assert_eq!(out["describe"][0]["type"], 2);
    assert_eq!(out["describe"][1]["read_only"], false);
    let d = &out["describe"];
    check_described_ranges(json_ranges(&d[2]), json_ranges(&d[3]));
    assert_eq!(d[2]["constraints"], "> 0, <= 1000");
    assert_eq!(
        d[3]["description"],
        "Scan detector: groups with fewer points are dropped"
    );
}

/// A descriptor's floating point and integer ranges, each as (from, to, step).
type Ranges = (Vec<(f64, f64, f64)>, Vec<(i64, i64, i64)>);

/// The ranges of a descriptor the Cyclone peer printed.
fn json_ranges(d: &Value) -> Ranges {
    let rows = |key: &str| d[key].as_array().unwrap().clone();
    let floats = rows("floating_point_range")
        .iter()
        .map(|r| (f(&r[0]), f(&r[1]), f(&r[2])))
        .collect();
    let int = |v: &Value| v.as_i64().unwrap();
    let ints = rows("integer_range")
        .iter()
        .map(|r| (int(&r[0]), int(&r[1]), int(&r[2])))
        .collect();
    (floats, ints)
}

/// `control_rate_hz` (a double in (0, 1000]) and `scan_min_group_points` (an integer >= 2)
/// as describe_parameters sends them: one inclusive range each, of their own type only
/// (the open end 0 as the nearest double above it).
fn check_described_ranges(rate: Ranges, points: Ranges) {
    let [(from, to, step)] = rate.0[..] else {
        panic!("one floating point range: {rate:?}")
    };
    assert!(from > 0.0 && from < 1e-300, "control_rate_hz from {from}");
    assert_eq!((to, step), (1000.0, 0.0));
    assert!(rate.1.is_empty(), "{rate:?}");
    assert_eq!(points, (vec![], vec![(2, i64::MAX, 1)]));
}

#[test]
fn parameters_over_the_cyclone_mapping() {
    let dir = tempfile::tempdir().unwrap();
    // The shipped model: model_path left at its default.
    let node = NodeProc::start(63, dir.path(), &[], &[]);
    check_params(&node.peer("params", &[]), 0.5);
}

#[test]
fn params_file_and_a_forced_cyclonedds_mapping() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let node = NodeProc::start(
        64,
        dir.path(),
        &[
            "--params-file",
            "config/reflex_nav.yaml",
            "-p",
            &format!("model_path:={}", model_path.display()),
            "-p",
            "max_speed:=0.3",
        ],
        &[("RMW_IMPLEMENTATION", "rmw_cyclonedds_cpp")],
    );
    check_params(&node.peer("params", &[]), 0.3);
    assert!(
        node.log_text().contains("service mapping Cyclone"),
        "{}",
        node.log_text()
    );
}

#[test]
fn bad_messages_are_rejected_with_reasons_on_rosout_and_the_node_survives() {
    let dir = tempfile::tempdir().unwrap();
    // The shipped model: model_path left at its default.
    // (The scenario keeps the robot at one pose for over 10 s: no stuck report wanted.)
    let mut node = NodeProc::start(65, dir.path(), &["-p", "stuck_timeout_s:=60.0"], &[]);
    let out = node.peer("bad", &[]);
    assert_eq!(out["good"][0]["mode"], 0);
    assert_eq!(
        out["after"][0]["mode"], 0,
        "still stepping after the bad messages"
    );
    // The last good goal and obstacles were kept: the same step as before.
    assert_eq!(
        out["after"][0]["displacement"],
        out["good"][0]["displacement"]
    );
    let logs: Vec<String> = out["logs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["msg"].as_str().unwrap().to_string())
        .collect();
    let has = |s: &str| logs.iter().any(|l| l.contains(s));
    for want in [
        "on `pose`: pose position is not finite (1 rejected so far)",
        "on `pose`: pose position is not finite (2 rejected so far)",
        "on `pose`: frame `odom` is not the node's frame `map` (3 rejected so far)",
        "on `goal_pose`: empty frame_id",
        "on `obstacles`: obstacle 0: radius -1 must be > 0",
        "on `obstacles`: obstacle 0: radius 0 must be > 0",
        "on `obstacles`: obstacle 0 center is not finite",
        "on `obstacles`: frame `base_link` is not the node's frame `map`",
        "on `pose`: cannot decode the message",
    ] {
        assert!(has(want), "rosout lacks {want:?}: {logs:#?}");
    }
    assert!(
        out["logs"]
            .as_array()
            .unwrap()
            .iter()
            .any(|l| l["level"] == 30 && l["name"] == "reflex_nav")
    );
    assert!(node.alive());
    assert!(node.log_text().contains("[WARN]"), "also on the terminal");
}

#[test]
fn namespace_node_name_and_remapping() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let model = Model::load(&model_path).unwrap();
    let node = NodeProc::start(
        66,
        dir.path(),
        &[
            "-r",
            "__ns:=/robot1",
            "-r",
            "__node:=nav1",
            "-r",
            "cmd_vel:=/base/cmd_vel",
            "-p",
            &format!("model_path:={}", model_path.display()),
        ],
        &[],
    );
    let out = node.peer(
        "drive",
        &[
            "--ns",
            "/robot1",
            "--node",
            "nav1",
            "--cmd-vel",
            "/base/cmd_vel",
            "--steps",
            "2",
        ],
    );
    for s in out["steps"].as_array().unwrap() {
        check_step(s, &model, Point::new(8.0, 8.0), 0.5);
    }
    let out = node.peer(
        "services",
        &[
            "--ns",
            "/robot1",
            "--node",
            "nav1",
            "--cmd-vel",
            "/base/cmd_vel",
        ],
    );
    assert_eq!(out["on"]["success"], true);
    let graph = node.peer("graph", &[]);
    let nodes = graph["nodes"].as_array().unwrap();
    assert!(
        nodes.iter().any(|n| n["namespace"] == "/robot1"
            && n["name"] == "nav1"
            && n["readers"].as_u64() >= Some(5)),
        "ros_discovery_info: {nodes:?}"
    );
}

/// Waits for `fut` at most `secs` seconds.
async fn within<T>(secs: u64, what: &str, fut: impl std::future::Future<Output = T>) -> T {
    futures::select! {
        v = fut.fuse() => v,
        _ = FutureExt::fuse(smol::Timer::after(Duration::from_secs(secs))) => panic!("timed out: {what}"),
    }
}

#[test]
fn fastrtps_mapping_from_a_ros2_client_peer() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let _node = NodeProc::start(
        67,
        dir.path(),
        &["-p", &format!("model_path:={}", model_path.display())],
        &[],
    );
    let ctx = Context::with_options(ContextOptions::new().domain_id(67)).unwrap();
    let mut node = ctx
        .new_node(NodeName::new("/", "test_peer").unwrap(), NodeOptions::new())
        .unwrap();
    let qos = QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 });
    let get = node
        .create_client::<rcl::GetParametersRequest, rcl::GetParametersResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/reflex_nav", "get_parameters").unwrap(),
            &ServiceTypeName::new("rcl_interfaces", "GetParameters"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let set_learning = node
        .create_client::<SetBoolRequest, SuccessResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/reflex_nav", "set_learning").unwrap(),
            &ServiceTypeName::new("std_srvs", "SetBool"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let set = node
        .create_client::<rcl::SetParametersRequest, rcl::SetParametersResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/reflex_nav", "set_parameters").unwrap(),
            &ServiceTypeName::new("rcl_interfaces", "SetParameters"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let describe = node
        .create_client::<rcl::DescribeParametersRequest, rcl::DescribeParametersResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/reflex_nav", "describe_parameters").unwrap(),
            &ServiceTypeName::new("rcl_interfaces", "DescribeParameters"),
            qos.clone(),
            qos.clone(),
        )
        .unwrap();
    let cmd_topic = node
        .create_topic(
            &Name::new("/", "cmd_vel").unwrap(),
            MessageTypeName::new("geometry_msgs", "Twist"),
            &qos,
        )
        .unwrap();
    let cmd_vel = node
        .create_subscription::<Twist>(&cmd_topic, Some(qos.clone()))
        .unwrap();
    let spinner = node.spinner().unwrap();
    smol::spawn(spinner.spin()).detach();
    smol::block_on(async {
        within(30, "get_parameters service", get.wait_for_service(&node)).await;
        within(
            30,
            "set_learning service",
            set_learning.wait_for_service(&node),
        )
        .await;
        within(30, "cmd_vel publisher", cmd_vel.wait_for_publisher(&node)).await;
        let req = rcl::GetParametersRequest {
            names: vec!["frame_id".into(), "control_rate_hz".into()],
        };
        let resp = within(30, "get_parameters reply", get.async_call_service(req))
            .await
            .expect("reply");
        let values: Vec<ros2_client::ParameterValue> =
            resp.values.into_iter().map(Into::into).collect();
        assert_eq!(
            values,
            vec![
                ros2_client::ParameterValue::String("map".into()),
                ros2_client::ParameterValue::Double(20.0)
            ]
        );
        let resp = within(
            30,
            "set_learning reply",
            set_learning.async_call_service(SetBoolRequest { data: true }),
        )
        .await
        .expect("reply");
        assert!(
            resp.success && resp.message.contains("learning on"),
            "{resp:?}"
        );
        within(30, "set_parameters service", set.wait_for_service(&node)).await;
        let param =
            |name: &str, v: ros2_client::ParameterValue| ros2_client::parameters::raw::Parameter {
                name: name.into(),
                value: v.into(),
            };
        let req = rcl::SetParametersRequest {
            parameter: vec![
                param("max_speed", ros2_client::ParameterValue::Double(0.2)),
                param("units_per_metre", ros2_client::ParameterValue::Double(0.0)),
                param("control_rate_hz", ros2_client::ParameterValue::Double(50.0)),
            ],
        };
        let resp = within(30, "set_parameters reply", set.async_call_service(req))
            .await
            .expect("reply");
        let results: Vec<(bool, String)> = resp
            .results
            .into_iter()
            .map(|r| (r.successful, r.reason))
            .collect();
        assert_eq!(results[0], (true, String::new()));
        assert!(!results[1].0 && results[1].1.contains("> 0"), "{results:?}");
        assert!(
            !results[2].0 && results[2].1.contains("read-only"),
            "{results:?}"
        );
        within(
            30,
            "describe_parameters service",
            describe.wait_for_service(&node),
        )
        .await;
        let req = rcl::DescribeParametersRequest {
            names: vec!["control_rate_hz".into(), "scan_min_group_points".into()],
        };
        let resp = within(30, "describe reply", describe.async_call_service(req))
            .await
            .expect("reply");
        let [rate, points] = &resp.values[..] else {
            panic!("two descriptors: {resp:?}")
        };
        assert!(rate.read_only && !points.read_only);
        check_described_ranges(raw_ranges(rate), raw_ranges(points));
    });
}

/// The ranges of a descriptor as ros2-client read it.
fn raw_ranges(d: &ros2_client::parameters::raw::ParameterDescriptor) -> Ranges {
    let floats = d.floating_point_range.iter();
    let ints = d.integer_range.iter();
    (
        floats.map(|r| (r.from_value, r.to_value, r.step)).collect(),
        ints.map(|r| (r.from_value, r.to_value, r.step)).collect(),
    )
}

#[test]
fn sigterm_sends_a_zero_twist_and_exits_cleanly() {
    use std::io::BufRead;
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let mut node = NodeProc::start(
        68,
        dir.path(),
        &["-p", &format!("model_path:={}", model_path.display())],
        &[],
    );
    let mut watcher = std::process::Command::new(common::pyenv::python())
        .arg(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/node_peer.py"))
        .arg("watch")
        .env("ROS_DOMAIN_ID", "68")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = std::io::BufReader::new(watcher.stdout.take().unwrap()).lines();
    let ready = lines.next().expect("a line").unwrap();
    assert!(ready.contains("ready"), "{ready}");
    // Half a second so that the node's side of discovery has matched the watcher too.
    std::thread::sleep(Duration::from_millis(500));
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    let out: Value = serde_json::from_str(&lines.next().expect("the result").unwrap()).unwrap();
    assert!(watcher.wait().unwrap().success());
    let twists = out["twists"].as_array().unwrap();
    assert!(
        !twists.is_empty(),
        "no twist at shutdown: {}",
        node.log_text()
    );
    assert!(
        twists
            .iter()
            .all(|t| t.as_array().unwrap().iter().all(|x| x == 0.0)),
        "{twists:?}"
    );
    let steps = out["steps"].as_array().unwrap();
    assert!(
        steps
            .iter()
            .any(|s| s["mode"] == StepCommand::MODE_STOPPED && s["reason"] == "node shutting down")
    );
    assert!(node.log_text().contains("shutting down: zero twist sent"));
}
