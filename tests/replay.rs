//! `reflex-nav replay`: offline replay through the node's logic (deterministic, bit for bit),
//! bags written by rosbags and mcap-ros2-support, damaged bags, the sample bags, and
//! playback over DDS to a Cyclone DDS peer.

mod common;

use reflex_nav::bag::{BagDirWriter, BagReader, BagWriterOptions, TopicSpec};
use reflex_nav::ros::node::bag_log::from_cdr_bytes;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::replay::node_replay::{self, ReplayReport};
use reflex_nav::ros::sim::recording::{self, SimRun};
use reflex_nav::ros::wire::messages::{PoseStamped, StepCommand};
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn model() -> Model {
    Model::load(&root().join("config/models/paper.yaml")).unwrap()
}

/// The bag's metadata `custom_data` (empty without).
fn custom_data(bag: &Path) -> std::collections::BTreeMap<String, String> {
    BagReader::open(bag)
        .unwrap()
        .metadata()
        .and_then(|m| m.custom_data.clone())
        .unwrap_or_default()
}

/// Replays `bag` with the parameters it recorded (as `reflex-nav replay` does).
fn replay_recorded(bag: &Path, out: &Path, edit: impl FnOnce(&mut NodeParams)) -> ReplayReport {
    let custom = custom_data(bag);
    let mut params = node_replay::recorded_params(&custom, NodeParams::default()).unwrap();
    edit(&mut params);
    // The model the node ran with, as its recorded parameters name it.
    let model = Model::load(&root().join(&params.model_path)).unwrap();
    node_replay::replay(bag, out, params, model).unwrap()
}

/// How many `/step` messages of `bag` were logged less than `secs` after the one before.
fn steps_received_within(bag: &Path, secs: f64) -> u64 {
    let mut read = BagReader::open(bag).unwrap().read_all();
    read.sort_by_log_time();
    let times: Vec<u64> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/step")
        .map(|m| m.log_time)
        .collect();
    let within = (secs * 1e9) as u64;
    times.windows(2).filter(|w| w[1] - w[0] < within).count() as u64
}

/// The step commands in a bag on `topic`, as CDR bytes.
fn steps_on(bag: &Path, topic: &str) -> Vec<Vec<u8>> {
    let read = BagReader::open(bag).unwrap().read_all();
    read.messages
        .iter()
        .filter(|m| m.topic.topic == topic)
        .map(|m| m.data.clone())
        .collect()
}

fn sample_bags() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("bags"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("metadata.yaml").exists())
        .collect();
    v.sort();
    v
}

#[test]
fn every_sample_bag_replays_to_its_recorded_steps_bit_for_bit() {
    let bags = sample_bags();
    assert!(bags.len() >= 7, "{bags:?}");
    let tmp = tempfile::tempdir().unwrap();
    for bag in bags {
        let size: u64 = std::fs::read_dir(&bag)
            .unwrap()
            .map(|e| e.unwrap().metadata().unwrap().len())
            .sum();
        assert!(size < 2 * 1024 * 1024, "{}: {size} bytes", bag.display());
        let out = tmp.path().join(bag.file_name().unwrap());
        let r = replay_recorded(&bag, &out, |_| {});
        let name = bag.display();
        assert!(!r.partial, "{name}: {:?}", r.damage);
        assert_eq!(r.outcome, "goal reached", "{name}");
        assert_eq!(r.collisions, 0, "{name}");
        assert_eq!(r.inputs_rejected, 0, "{name}");
        assert!(r.steps.recorded >= 8, "{name}: {:?}", r.steps);
        assert_eq!(r.steps.new, r.steps.recorded, "{name}");
        assert_eq!(r.steps.identical, r.steps.recorded, "{name}: {:?}", r.steps);
        assert_eq!(r.steps.max_target_delta_m, 0.0, "{name}");
        assert_eq!(
            r.learning_events_identical, r.learning_events_recorded,
            "{name}"
        );
        // The output bag holds the new steps and the recorded ones, equal byte for byte.
        assert_eq!(steps_on(&out, "/step"), steps_on(&out, "/recorded/step"));
        assert_eq!(steps_on(&out, "/step"), steps_on(&bag, "/step"));
        let base = bag.file_name().unwrap().to_string_lossy().into_owned();
        if base.contains("learning") {
            assert!(r.learning_events_recorded >= 5, "{name}");
        }
        if base.contains("maze") {
            let s: Vec<StepCommand> = steps_on(&bag, "/step")
                .iter()
                .map(|b| from_cdr_bytes(b).unwrap())
                .collect();
            assert!(s.iter().all(|s| s.subgoal_count > 5));
            assert!(s.iter().any(|s| s.subgoal_index > 3), "subgoals followed");
        }
    }
}

#[test]
fn a_recorded_learning_run_replays_identically_and_another_seed_diverges() {
    let tmp = tempfile::tempdir().unwrap();
    let bag = tmp.path().join("run");
    let params = NodeParams {
        control_rate_hz: 10.0,
        learning: true,
        seed: 7,
        model_path: root().join("config/models/paper.yaml"),
        ..NodeParams::default()
    };
    let run = SimRun {
        workspace: Workspace::paper(),
        start: Point::new(4.5, 4.5),
        use_planner: false,
        max_steps: 300,
    };
    let s = recording::record(&run, params, model(), &bag).unwrap();
    assert_eq!(s.dropped, 0);
    assert!(s.steps >= 5, "{s:?}");

    let same = replay_recorded(&bag, &tmp.path().join("same"), |_| {});
    assert_eq!(
        same.steps.identical, same.steps.recorded,
        "{:?}",
        same.steps
    );
    assert!(same.learning_events_recorded >= 5);
    assert_eq!(
        same.learning_events_identical,
        same.learning_events_recorded
    );

    // On-line learning runs the deterministic units first: a first episode does not depend
    // on the seed.
    let seeded = replay_recorded(&bag, &tmp.path().join("seed"), |p| p.seed = 8);
    assert_eq!(seeded.steps.identical, seeded.steps.recorded);
    // Other units per metre step elsewhere: the comparison sees it.
    let other = replay_recorded(&bag, &tmp.path().join("other"), |p| {
        p.units_per_metre = 1.25
    });
    assert!(
        other.steps.identical < other.steps.paired,
        "{:?}",
        other.steps
    );
    assert!(other.steps.max_target_delta_m > 1e-6);
    assert!(other.learning_events_identical < other.learning_events_recorded);

    // The replay's output bag decodes in rosbags, every topic.
    let v = common::bag_peer(&["read-rosbags", tmp.path().join("same").to_str().unwrap()]);
    let topics: Vec<String> = common::peer_messages(&v).into_iter().map(|m| m.0).collect();
    for t in [
        "/pose",
        "/obstacles",
        "/goal_pose",
        "/step",
        "/cmd_vel",
        "/reflex_nav/learning_events",
        "/recorded/step",
    ] {
        assert!(topics.iter().any(|x| x == t), "{t} missing");
    }
    assert_eq!(
        topics.iter().filter(|t| *t == "/step").count(),
        same.steps.new
    );
}

/// The scene of `bag_peer.py write-scene`, written by our own writer.
fn own_scene(dir: &Path, n: u64) {
    common::scene_bag::write_scene(dir, n, 100_000_000, |k| {
        (1.0 + 0.25 * k as f64, 2.0 + 0.125 * k as f64)
    });
}

#[test]
fn bags_written_by_rosbags_and_mcap_ros2_replay_like_our_own() {
    let tmp = tempfile::tempdir().unwrap();
    let ours = tmp.path().join("ours");
    own_scene(&ours, 6);
    let rosbags = tmp.path().join("rosbags");
    let mcap = tmp.path().join("scene.mcap");
    for (kind, path) in [("rosbags", &rosbags), ("mcap", &mcap)] {
        let v = common::bag_peer(&["write-scene", kind, path.to_str().unwrap(), "6"]);
        assert_eq!(common::peer_messages(&v).len(), 13);
    }
    let params = NodeParams::default();
    let run = |bag: &Path, name: &str| {
        let out = tmp.path().join(name);
        let r = node_replay::replay(bag, &out, params.clone(), model()).unwrap();
        (r, steps_on(&out, "/step"))
    };
    let (r_ours, s_ours) = run(&ours, "out_ours");
    assert_eq!(r_ours.inputs, 13);
    assert_eq!(r_ours.inputs_rejected, 0);
    let moving: Vec<StepCommand> = s_ours
        .iter()
        .map(|b| from_cdr_bytes::<StepCommand>(b).unwrap())
        .filter(|s| s.mode == StepCommand::MODE_DETERMINISTIC)
        .collect();
    assert_eq!(moving.len(), 6, "one step per pose");
    assert!(moving.iter().all(|s| s.target.x > s.subgoal.x - 8.0));
    for (bag, name) in [(&rosbags, "out_rosbags"), (&mcap, "out_mcap")] {
        let (r, s) = run(bag, name);
        assert!(!r.partial, "{name}: {:?}", r.damage);
        assert_eq!(r.inputs, 13, "{name}");
        assert_eq!(r.inputs_rejected, 0, "{name}");
        assert_eq!(s, s_ours, "{name}: step commands differ from our own bag's");
        assert_eq!(r.path_length_m, r_ours.path_length_m);
    }
}

#[test]
fn a_truncated_bag_replays_its_readable_part_and_says_where() {
    let tmp = tempfile::tempdir().unwrap();
    let src = root().join("bags/maze_subgoals_from_1_5_5");
    let bag = tmp.path().join("cut");
    std::fs::create_dir(&bag).unwrap();
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, bag.join(p.file_name().unwrap())).unwrap();
    }
    let full = replay_recorded(&bag, &tmp.path().join("full"), |_| {});
    // Small chunks: rewrite the bag with a chunk per few messages, then cut it.
    let small = tmp.path().join("small");
    {
        let read = BagReader::open(&bag).unwrap().read_all();
        let options = BagWriterOptions {
            chunk_bytes: 2_000,
            custom_data: BagReader::open(&bag)
                .unwrap()
                .metadata()
                .unwrap()
                .custom_data
                .clone()
                .unwrap(),
            ..Default::default()
        };
        let mut w = BagDirWriter::create(&small, options).unwrap();
        let mut idx = std::collections::HashMap::new();
        for t in &read.topics {
            let i = w
                .add_topic(TopicSpec {
                    topic: t.topic.clone(),
                    type_name: t.type_name.clone(),
                    schema_text: t.schema_text.clone(),
                    offered_qos: t.offered_qos.clone(),
                })
                .unwrap();
            idx.insert(t.topic.clone(), i);
        }
        for m in &read.messages {
            w.write(idx[&m.topic.topic], m.log_time, m.publish_time, &m.data)
                .unwrap();
        }
        w.close().unwrap();
    }
    let file = small.join("small_0.mcap");
    let len = std::fs::metadata(&file).unwrap().len();
    let f = std::fs::OpenOptions::new().write(true).open(&file).unwrap();
    f.set_len(len * 3 / 10).unwrap();
    drop(f);

    let r = replay_recorded(&small, &tmp.path().join("out"), |_| {});
    assert!(r.partial);
    assert_eq!(r.damage.len(), 1, "{:?}", r.damage);
    let d = &r.damage[0];
    assert!(d.contains("small_0.mcap") && d.contains("byte "), "{d}");
    assert!(
        r.messages_read > 10 && r.messages_read < full.messages_read,
        "{} of {}",
        r.messages_read,
        full.messages_read
    );
    assert!(r.steps.recorded > 3 && r.steps.recorded < full.steps.recorded);
    assert_eq!(r.steps.identical, r.steps.recorded, "what was read replays");

    // The command line says so too.
    let out = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .arg("replay")
        .arg(&small)
        .arg("--out")
        .arg(tmp.path().join("cli_out"))
        .output()
        .unwrap();
    assert!(out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stderr.contains("small_0.mcap: byte "), "{stderr}");
    assert!(stdout.contains("(partial bag)"), "{stdout}");
    let json = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .arg("replay")
        .arg(&small)
        .arg("--json")
        .arg("--out")
        .arg(tmp.path().join("cli_json"))
        .output()
        .unwrap();
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["partial"], true);
    assert_eq!(v["steps"]["identical"], r.steps.identical);
    assert!(v["damage"][0].as_str().unwrap().contains("byte "));
}

#[test]
fn publish_plays_the_bag_to_a_cyclone_dds_peer() {
    let bag = root().join("bags/paper_from_1_2");
    let read = BagReader::open(&bag).unwrap().read_all();
    let poses: Vec<PoseStamped> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/pose")
        .map(|m| from_cdr_bytes(&m.data).unwrap())
        .collect();
    let steps = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/step")
        .count();
    let domain = "72";
    let mut peer = Command::new(common::pyenv::python())
        .arg(root().join("tests/py/play_peer.py"))
        .args([domain, "--count", &(poses.len() + steps).to_string()])
        .args(["--timeout", "60"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(peer.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    assert_eq!(line.trim(), "ready", "peer did not start: {line}");
    let play = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .env("ROS_DOMAIN_ID", domain)
        .arg("replay")
        .arg(&bag)
        .args(["--publish", "--rate", "4", "--clock", "50", "--delay", "5"])
        .args(["--topics", "/pose", "/step"])
        .output()
        .unwrap();
    assert!(
        play.status.success(),
        "{}",
        String::from_utf8_lossy(&play.stderr)
    );
    let out = peer.wait_with_output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bits = |x: f64| format!("f64:{:016x}", x.to_bits());
    let got = v["pose"].as_array().unwrap();
    assert_eq!(got.len(), poses.len(), "{v}");
    for (g, p) in got.iter().zip(&poses) {
        assert_eq!(g["x"], bits(p.pose.position.x));
        assert_eq!(g["y"], bits(p.pose.position.y));
        assert_eq!(g["sec"], p.header.stamp.sec);
    }
    assert_eq!(v["step"].as_array().unwrap().len(), steps);
    assert!(v["obstacles"].as_array().unwrap().is_empty(), "--topics");
    let clock: Vec<u64> = v["clock"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_u64().unwrap())
        .collect();
    assert!(clock.len() >= 3, "{clock:?}");
    assert!(clock.windows(2).all(|w| w[0] <= w[1]));
    let first = read.messages.iter().map(|m| m.log_time).min().unwrap();
    assert!(clock[0] >= first && clock[0] < first + 10_000_000_000);
    let stdout = String::from_utf8_lossy(&play.stdout);
    assert!(
        stdout.contains(&format!("published {} messages", poses.len() + steps)),
        "{stdout}"
    );
}

#[test]
fn the_node_binary_logs_with_dash_dash_log_and_its_bag_replays_to_the_same_steps() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("node_log");
    let log = dir.path().join("node.log");
    let f = std::fs::File::create(&log).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .arg("node")
        .arg("--log")
        .arg(&bag)
        .env("ROS_DOMAIN_ID", "73")
        .env_remove("RMW_IMPLEMENTATION")
        .stdin(Stdio::null())
        .stdout(f.try_clone().unwrap())
        .stderr(f)
        .spawn()
        .unwrap();
    let mut node = common::node_proc::NodeProc {
        child,
        domain: 73,
        log,
    };
    let out = node.peer("drive", &["--steps", "8"]);
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    assert!(node.log_text().contains("0 dropped"), "{}", node.log_text());
    let sent = out["steps"].as_array().unwrap().len();
    assert_eq!(sent, 8);

    // SIGTERM finalised the bag: it reads whole, and its parameters come back.
    let reader = BagReader::open(&bag).unwrap();
    let custom = reader.metadata().unwrap().custom_data.clone().unwrap();
    assert_eq!(
        custom["reflex_nav.log_path"],
        format!("'{}'", bag.display())
    );
    let params = node_replay::recorded_params(&custom, NodeParams::default()).unwrap();
    assert_eq!(
        params.control_rate_hz,
        NodeParams::default().control_rate_hz
    );
    assert!(!reader.read_all().is_partial());

    let out_bag = dir.path().join("replayed");
    let r = replay_recorded(&bag, &out_bag, |_| {});
    assert!(!r.partial);
    // Every deterministic step the node sent is reproduced bit for bit.
    let new = steps_on(&out_bag, "/step");
    let recorded: Vec<Vec<u8>> = steps_on(&bag, "/step")
        .into_iter()
        .filter(|b| {
            from_cdr_bytes::<StepCommand>(b).unwrap().mode == StepCommand::MODE_DETERMINISTIC
        })
        .collect();
    assert!(recorded.len() >= 10, "{}", recorded.len());
    for s in &recorded {
        assert!(
            new.contains(s),
            "a recorded step is not reproduced: {:?}",
            from_cdr_bytes::<StepCommand>(s)
        );
    }
    // And the holds and the shutdown message too: every step, byte for byte.
    assert_eq!(r.steps.recorded, r.steps.identical, "{:?}", r.steps);
    assert_eq!(r.steps.new, r.steps.identical, "{:?}", r.steps);
    assert_eq!(r.steps.max_target_delta_m, 0.0, "{:?}", r.steps);
}

#[test]
fn parameters_recorded_at_start_come_back_in_replay() {
    use reflex_nav::ros::node::bag_log::param_text;
    use reflex_nav::ros::node::params::{ParamValue, SPECS};
    let mut p = NodeParams::default();
    for (name, v) in [
        ("frame_id", ParamValue::String("odom's frame".into())),
        ("units_per_metre", ParamValue::Double(0.1 + 0.2)),
        ("control_rate_hz", ParamValue::Double(12.5)),
        ("drive", ParamValue::String("differential".into())),
        ("learning", ParamValue::Bool(true)),
        ("seed", ParamValue::Integer(123_456_789_012)),
        (
            "room",
            ParamValue::DoubleArray(vec![-1.0, -2.5, 11.0, 1e-3]),
        ),
    ] {
        p.set(name, &v, false).unwrap();
    }
    let custom: std::collections::BTreeMap<String, String> = SPECS
        .iter()
        .filter_map(|s| {
            p.get(s.name)
                .map(|v| (format!("reflex_nav.{}", s.name), param_text(&v)))
        })
        .collect();
    let back = node_replay::recorded_params(&custom, NodeParams::default()).unwrap();
    for s in SPECS.iter().filter(|s| s.name != "log_path") {
        assert_eq!(back.get(s.name), p.get(s.name), "{}", s.name);
    }
    // A recorded value that does not validate is an error naming it.
    let mut bad = custom.clone();
    bad.insert("reflex_nav.control_rate_hz".into(), "-3.0".into());
    let e = node_replay::recorded_params(&bad, NodeParams::default()).unwrap_err();
    assert!(e.to_string().contains("control_rate_hz"), "{e}");
}

#[test]
fn publish_loops_from_the_start_offset_until_sigterm() {
    let bag = root().join("bags/maze_subgoals_from_1_5_5");
    let read = BagReader::open(&bag).unwrap().read_all();
    let first = read.messages.iter().map(|m| m.log_time).min().unwrap();
    let poses: Vec<PoseStamped> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/pose" && m.log_time >= first + 1_000_000_000)
        .map(|m| from_cdr_bytes(&m.data).unwrap())
        .collect();
    assert!(poses.len() >= 5 && poses.len() < 50, "{}", poses.len());
    let domain = "74";
    let want = 2 * poses.len() + 2;
    let mut peer = Command::new(common::pyenv::python())
        .arg(root().join("tests/py/play_peer.py"))
        .args([domain, "--count", &want.to_string(), "--timeout", "60"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut err = BufReader::new(peer.stderr.take().unwrap());
    let mut line = String::new();
    err.read_line(&mut line).unwrap();
    assert_eq!(line.trim(), "ready");
    let play = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .env("ROS_DOMAIN_ID", domain)
        .arg("replay")
        .arg(&bag)
        .args(["--publish", "--loop", "--rate", "5", "--start-offset", "1"])
        .args(["--topics", "/pose", "--delay", "2"])
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let out = peer.wait_with_output().unwrap();
    let st = Command::new("kill")
        .arg("-TERM")
        .arg(play.id().to_string())
        .status()
        .unwrap();
    assert!(st.success());
    let played = play.wait_with_output().unwrap();
    assert!(played.status.success(), "SIGTERM ends playback cleanly");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let got = v["pose"].as_array().unwrap();
    assert!(got.len() >= want, "{} of {want}", got.len());
    let bits = |x: f64| format!("f64:{:016x}", x.to_bits());
    // The bag from 1 s on, again and again.
    for (i, g) in got.iter().enumerate() {
        let p = &poses[i % poses.len()];
        assert_eq!(g["x"], bits(p.pose.position.x), "message {i}");
        assert_eq!(g["sec"], p.header.stamp.sec);
        assert_eq!(g["nanosec"], p.header.stamp.nanosec);
    }
    assert!(String::from_utf8_lossy(&played.stdout).contains("loop(s)"));
}

#[test]
fn a_node_killed_with_sigkill_leaves_a_bag_that_replays() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("killed");
    let log = dir.path().join("node.log");
    let f = std::fs::File::create(&log).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .arg("node")
        .arg("--log")
        .arg(&bag)
        .env("ROS_DOMAIN_ID", "75")
        .env_remove("RMW_IMPLEMENTATION")
        .stdin(Stdio::null())
        .stdout(f.try_clone().unwrap())
        .stderr(f)
        .spawn()
        .unwrap();
    let mut node = common::node_proc::NodeProc {
        child,
        domain: 75,
        log,
    };
    let out = node.peer("drive", &["--steps", "6"]);
    let sent: Vec<[f64; 2]> = out["steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            [
                s["target"][0].as_f64().unwrap(),
                s["target"][1].as_f64().unwrap(),
            ]
        })
        .collect();
    // Chunks older than 250 ms go to disk: wait until the bag (read as after a crash) holds
    // every step the peer got, however slow the machine, then kill.
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while std::time::Instant::now() < deadline && !missing_steps(&bag, &sent).is_empty() {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    node.child.kill().unwrap();
    node.child.wait().unwrap();

    let read = BagReader::open(&bag).unwrap().read_all();
    let steps: Vec<StepCommand> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/step")
        .map(|m| from_cdr_bytes(&m.data).unwrap())
        .collect();
    for [x, y] in sent {
        assert!(
            steps
                .iter()
                .any(|b| (b.target.x - x).abs() < 1e-12 && (b.target.y - y).abs() < 1e-12),
            "a step the peer got is not in the killed node's bag"
        );
    }
    let r = replay_recorded(&bag, &dir.path().join("replayed"), |_| {});
    assert!(r.steps.recorded >= 6);
    assert_eq!(r.steps.max_target_delta_m, 0.0, "{:?}", r.steps);
}

/// The steps' targets in `sent` that `bag` (as a reader sees it now) has no `/step` for.
fn missing_steps(bag: &Path, sent: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let steps: Vec<StepCommand> = match BagReader::open(bag) {
        Ok(reader) => reader
            .read_all()
            .messages
            .iter()
            .filter(|m| m.topic.topic == "/step")
            .filter_map(|m| from_cdr_bytes(&m.data).ok())
            .collect(),
        Err(_) => Vec::new(),
    };
    let near = |a: f64, b: f64| (a - b).abs() < 1e-12;
    sent.iter()
        .filter(|[x, y]| {
            !steps
                .iter()
                .any(|b| near(b.target.x, *x) && near(b.target.y, *y))
        })
        .copied()
        .collect()
}

/// `reflex-nav replay BAG --out OUT --json` run as a user would; its report and stderr.
fn replay_cli(bag: &Path, out: &Path, params: &[&str]) -> (serde_json::Value, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_reflex-nav"));
    cmd.current_dir(root())
        .arg("replay")
        .arg(bag)
        .arg("--out")
        .arg(out);
    for p in params {
        cmd.args(["-p", p]);
    }
    let r = cmd.arg("--json").output().unwrap();
    let stderr = String::from_utf8_lossy(&r.stderr).to_string();
    assert!(r.status.success(), "{stderr}");
    (serde_json::from_slice(&r.stdout).unwrap(), stderr)
}

/// The independent check (tests/py/pair_steps.py, mcap + mcap-ros2-support): recorded and
/// replayed steps paired by the stamp of the pose they answer.
fn pair_steps(recorded: &Path, replayed: &Path) -> serde_json::Value {
    let r = Command::new(common::pyenv::python())
        .arg(root().join("tests/py/pair_steps.py"))
        .arg(recorded)
        .arg(replayed)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    serde_json::from_slice(&r.stdout).unwrap()
}

/// Every recorded step is paired with a new one and identical, by reflex-nav's report and
/// by the independent pairing.
fn assert_all_identical(report: &serde_json::Value, pairs: &serde_json::Value) {
    let s = &report["steps"];
    assert!(s["recorded"].as_u64().unwrap() >= 5, "{report}");
    for k in ["new", "paired", "identical"] {
        assert_eq!(s[k], s["recorded"], "{k}: {report}");
    }
    assert_eq!(pairs["recorded"], s["recorded"], "{pairs}");
    assert_eq!(pairs["new"], s["new"], "{pairs}");
    assert_eq!(pairs["paired"], pairs["recorded"], "{pairs}");
    assert_eq!(pairs["identical"], pairs["recorded"], "{pairs}");
}

#[test]
fn a_live_run_from_3_3_to_the_goal_replays_every_step_byte_for_byte() {
    let dir = tempfile::tempdir().unwrap();
    let bag = dir.path().join("live");
    let log_path = format!("log_path:={}", bag.display());
    let mut node = common::node_proc::NodeProc::start(81, dir.path(), &["-p", &log_path], &[]);
    let out = node.peer("to_goal", &["--steps", "200"]);
    assert_eq!(out["reached"], true, "{out}");
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    assert!(node.log_text().contains("0 dropped"), "{}", node.log_text());

    let replayed = dir.path().join("replayed");
    let (report, stderr) = replay_cli(&bag, &replayed, &[]);
    assert_eq!(report["outcome"], "goal reached", "{report}");
    assert_eq!(report["ticks"], "recorded: the node's processing times");
    assert!(
        report["warnings"].as_array().unwrap().is_empty(),
        "{stderr}"
    );
    let pairs = pair_steps(&bag, &replayed);
    assert_all_identical(&report, &pairs);
    // The holds before the first real step (timer ticks) and the shutdown message too.
    assert_eq!(pairs["first"]["mode"], StepCommand::MODE_STOPPED, "{pairs}");
    assert_eq!(pairs["last"]["reason"], "node shutting down", "{pairs}");
    // Every step the peer received is in the bag.
    let recorded: Vec<StepCommand> = steps_on(&bag, "/step")
        .iter()
        .map(|b| from_cdr_bytes(b).unwrap())
        .collect();
    for s in out["steps"].as_array().unwrap() {
        let stamp = (
            s["stamp"][0].as_i64().unwrap(),
            s["stamp"][1].as_u64().unwrap(),
        );
        assert!(
            recorded
                .iter()
                .any(|r| (r.header.stamp.sec as i64, r.header.stamp.nanosec as u64) == stamp),
            "the step for the pose stamped {stamp:?} is not in the bag"
        );
    }
}

#[test]
fn the_demos_bag_replays_to_the_goal_and_a_mismatched_rate_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let demo = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        // The paper model: the default one stalls from (4.5, 4.5) without the scan (README).
        .args([
            "demo",
            "--model",
            "config/models/paper.yaml",
            "--domain-id",
            "82",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(
        demo.status.success(),
        "{}",
        String::from_utf8_lossy(&demo.stderr)
    );
    let bag = dir.path().join("paper-bag");
    let custom = custom_data(&bag);
    assert_eq!(custom["reflex_nav.control_rate_hz"], "50.0");

    let replayed = dir.path().join("replayed");
    let (report, stderr) = replay_cli(&bag, &replayed, &[]);
    assert_eq!(report["outcome"], "goal reached", "{report}");
    assert!(
        report["warnings"].as_array().unwrap().is_empty(),
        "{stderr}"
    );
    // The demo's bag is the simulator's recording: its times are the simulator's (what it
    // published, when it received a step), not the node's. Where the node took two inputs
    // in another order than the simulator logged them (an episode's first pose and its
    // obstacles, sent on different topics), the replay answers that pose differently (seen
    // under load: 61 of 63 steps paired). Late steps are put back before the next pose
    // (`causal_order`); the input races stay, so here a few steps may differ, and the node's
    // own log below is the exact record. The replay ticks at the simulator's receipt times,
    // and the node's logic ticks at most once in 0.9 control periods: where delivery jitter
    // (a loaded machine) brought two steps closer than that, the second cannot come again;
    // those are counted from the bag itself (none on an idle machine).
    let s = &report["steps"];
    let (recorded, identical) = (
        s["recorded"].as_u64().unwrap(),
        s["identical"].as_u64().unwrap(),
    );
    let rate: f64 = custom["reflex_nav.control_rate_hz"].parse().unwrap();
    let bunched = steps_received_within(&bag, 0.9 / rate);
    assert!(
        recorded >= 40 && identical + 3 + bunched >= recorded,
        "{bunched} steps received within 0.9 periods of the one before: {report}"
    );
    let pairs = pair_steps(&bag, &replayed);
    assert_eq!(pairs["identical"], s["identical"], "{pairs}");

    // The node's own log of the same run replays in full, holds and shutdown included.
    let node_log = dir.path().join("paper-node-log");
    let replayed_log = dir.path().join("replayed-node-log");
    let (report, _) = replay_cli(&node_log, &replayed_log, &[]);
    assert_all_identical(&report, &pair_steps(&node_log, &replayed_log));

    // At 20 Hz the replay cannot follow the bag's 50 Hz steps (measured from the simulator's
    // receipt times: 20 ms apart, more on a loaded machine): it says so, and how to fix it;
    // the rate it suggests (50 on an idle machine, at most the node's 0.9-period gate's
    // 55.6 Hz) takes the bag's steps without the warning.
    let (report, stderr) = replay_cli(&bag, &dir.path().join("at20"), &["control_rate_hz:=20.0"]);
    let w = report["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{report}");
    let warning = w[0].as_str().unwrap();
    assert!(
        warning.starts_with("the bag's steps come every "),
        "{warning}"
    );
    assert!(stderr.contains(&format!("warning: {warning}")), "{stderr}");
    assert!(report["steps"]["identical"].as_u64() < report["steps"]["recorded"].as_u64());
    let suggested: u32 = warning
        .rsplit_once("-p control_rate_hz:=")
        .and_then(|(_, hz)| hz.parse().ok())
        .unwrap_or_else(|| panic!("no rate suggested: {warning}"));
    assert!((21..=56).contains(&suggested), "{warning}");
    let (report, stderr) = replay_cli(
        &bag,
        &dir.path().join("at-suggested"),
        &[&format!("control_rate_hz:={suggested}")],
    );
    assert!(
        report["warnings"].as_array().unwrap().is_empty(),
        "{stderr}"
    );
}

#[test]
fn a_bag_without_the_nodes_parameters_is_reported_as_such() {
    use std::collections::BTreeMap;
    let steps: Vec<(u64, u8)> = (0..10).map(|k| (k * 20_000_000, 0)).collect();
    let w = node_replay::rate_warnings(&BTreeMap::new(), &steps, 20.0);
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(w[0].contains("none of the node's parameters"), "{}", w[0]);
    assert!(
        w[1].contains("every 20.0 ms") && w[1].contains("control_rate_hz:=50"),
        "{}",
        w[1]
    );
    // At a rate that follows the steps, and with the parameters: nothing to say.
    let mut custom = BTreeMap::new();
    custom.insert("reflex_nav.control_rate_hz".to_string(), "50.0".to_string());
    assert!(node_replay::rate_warnings(&custom, &steps, 50.0).is_empty());
    // Holds (stopped, goal reached) do not count as steps of the rate.
    let holds: Vec<(u64, u8)> = (0..10).map(|k| (k * 1_000_000, 2)).collect();
    assert!(node_replay::rate_warnings(&custom, &holds, 50.0).is_empty());
}

/// Regression: `reflex-nav bags` drove the samples with the paper model but recorded the
/// node's default model_path (the general model) in their metadata, so a replay without
/// `--model` ran the other model (2 of 17 steps identical).
#[test]
fn sample_bags_recorded_the_default_models_path_while_the_paper_model_drove() {
    let dir = tempfile::tempdir().unwrap();
    let r = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .args(["bags", "--only", "paper_from_3_3", "--out"])
        .arg(dir.path())
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let bag = dir.path().join("paper_from_3_3");
    let custom = custom_data(&bag);
    assert_eq!(
        custom["reflex_nav.model_path"],
        "'config/models/paper.yaml'"
    );
    let (report, _) = replay_cli(&bag, &dir.path().join("replayed"), &[]);
    let s = &report["steps"];
    assert!(s["recorded"].as_u64().unwrap() >= 8, "{report}");
    assert_eq!(s["identical"], s["recorded"], "{report}");
}

/// Regression: a run driven by the FollowPath action did not replay (the node did not log
/// the goals it took, and a bag without goal_pose or plan was "nothing to replay"). The
/// Cyclone peer's whole action scenario (a path to its end, a canceled goal, a preempted
/// one, an empty path) against a logging node; every recorded step replays identically.
#[test]
fn a_follow_path_run_did_not_replay_because_its_goals_were_not_logged() {
    let dir = tempfile::tempdir().unwrap();
    let model = common::node_proc::trained_model(dir.path());
    let bag = dir.path().join("live");
    let log_path = format!("log_path:={}", bag.display());
    let model_path = format!("model_path:={}", model.display());
    let mut node = common::node_proc::NodeProc::start(
        152,
        dir.path(),
        &["-p", &log_path, "-p", &model_path],
        &[],
    );
    let peer = Command::new(common::pyenv::python())
        .arg(root().join("tests/py/action_peer.py"))
        .arg("follow_path")
        .env("ROS_DOMAIN_ID", "152")
        .output()
        .unwrap();
    assert!(
        peer.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&peer.stderr),
        node.log_text()
    );
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    let goals = steps_on(&bag, "/reflex_nav/follow_path_goal");
    assert!(goals.len() >= 4, "{} FollowPath goals logged", goals.len());
    assert!(!steps_on(&bag, "/reflex_nav/follow_path_cancel").is_empty());

    let replayed = dir.path().join("replayed");
    let (report, stderr) = replay_cli(&bag, &replayed, &[]);
    assert_eq!(report["ticks"], "recorded: the node's processing times");
    let pairs = pair_steps(&bag, &replayed);
    assert_all_identical(&report, &pairs);
    assert!(!stderr.contains("error"), "{stderr}");
}
