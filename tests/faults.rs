//! Injected faults (issue 11 §3), each with what the user sees, against the real binary:
//! the pose publisher vanishes and returns; the disk fills while logging (RLIMIT_FSIZE);
//! `~/save_model` to an unwritable or full place; SIGKILL during `train` and during
//! `~/save_model`; a model file replaced under a running node. Each test has its own
//! ROS_DOMAIN_ID (180–189).

mod common;

use common::node_proc::{NodeProc, binary, trained_model};
use reflex_nav::bag::BagReader;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::{Circle, Point};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn modes(steps: &Value) -> Vec<u64> {
    steps
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["mode"].as_u64().expect("a step answered every pose"))
        .collect()
}

/// Driving (mode 0), then possibly at the goal (mode 3) once it is reached: how many steps a
/// model needs to the goal is the model's, not the fault handling's.
fn drives_until_the_goal(modes: &[u64]) -> bool {
    let driving = modes.iter().take_while(|&&m| m == 0).count();
    driving > 0 && modes[driving..].iter().all(|&m| m == 3)
}

/// The number in `pose is N s old`.
fn stated_age(reason: &str) -> f64 {
    let rest = reason
        .strip_prefix("pose is ")
        .unwrap_or_else(|| panic!("reason {reason:?}"));
    rest.split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("reason {reason:?}"))
}

#[test]
fn pose_publisher_vanishes_the_node_stops_within_the_timeout_says_why_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let mut node = NodeProc::start(
        180,
        dir.path(),
        &["-p", "pose_timeout_s:=0.5", "-p", "stuck_timeout_s:=0.0"],
        &[],
    );
    let out = node.fault_peer("vanish", &[]);
    assert_eq!(modes(&out["before"]), vec![0; 4], "{}", out["before"]);

    // Stopped, with the reason on `step`; the age the node states is its own clock's.
    let stopped = &out["stopped"];
    assert!(stopped.is_object(), "never stopped: {}", out["while_gone"]);
    let reason = stopped["reason"].as_str().unwrap();
    assert!(reason.ends_with("s old (pose_timeout_s 0.5)"), "{reason}");
    let age = stated_age(reason);
    // The watchdog runs at control_rate_hz (20 Hz): within a period or two of the timeout.
    assert!((0.5..0.5 + 0.2).contains(&age), "stopped at age {age}");
    // As the peer saw it (DDS delivery included, on a loaded machine).
    let seen = f(&out["stopped_after_s"]);
    assert!(
        (0.5..1.5).contains(&seen),
        "the peer saw the stop {seen} s after the last pose"
    );
    // Nothing but stops while the pose is gone, and a zero twist.
    for s in out["while_gone"].as_array().unwrap() {
        assert_eq!(s["mode"], 2, "{s}");
    }
    let twists = out["twists_while_gone"].as_array().unwrap();
    let last = twists.last().expect("a twist with the stop");
    assert!(
        last.as_array().unwrap().iter().all(|v| f(v) == 0.0),
        "{twists:?}"
    );

    // A new publisher: the node drives again from where the robot stood, on its own, as
    // soon as the new publisher is matched (a discovery, seconds at most).
    assert_eq!(out["first_after"]["mode"], 0, "{}", out["first_after"]);
    assert!(
        f(&out["resumed_after_s"]) < 10.0,
        "{}",
        out["resumed_after_s"]
    );
    assert!(
        drives_until_the_goal(&modes(&out["after"])),
        "{}",
        out["after"]
    );
    let before = out["before"].as_array().unwrap();
    assert_eq!(
        out["after"][0]["sent"],
        before.last().unwrap()["target"],
        "resumed from the last target"
    );
    assert!(node.alive());
}

/// The `.mcap` files of a bag directory.
fn mcap_files(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mcap"))
        .collect()
}

#[test]
fn disk_full_while_logging_the_node_drives_on_logging_stops_with_one_error_and_the_bag_reads_back()
{
    let dir = tempfile::tempdir().unwrap();
    let bag_dir = dir.path().join("log");
    // Every file the node writes (its bag, and its terminal log here) is limited to 48 KiB:
    // a small disk. The bag (zstd chunks) grows by some 17 KiB/s here: full after ~3 s, or
    // later on a loaded machine (fewer poses answered per second): the peer streams until the
    // node says logging stopped, then 3 s more (the node drives on), at most 120 s.
    let limit = 48 * 1024;
    let mut node = NodeProc::start_limited(
        181,
        dir.path(),
        &[
            "-p",
            &format!("log_path:={}", bag_dir.display()),
            "-p",
            "stuck_timeout_s:=0.0",
            "-p",
            "control_rate_hz:=100.0",
        ],
        &[],
        Some(limit),
    );
    let log_file = node.log.to_string_lossy().into_owned();
    let out = node.fault_peer(
        "stream",
        &[
            "--seconds",
            "120",
            "--obstacles",
            "200",
            "--until-log",
            &log_file,
            "--until-text",
            "logging stopped",
            "--after",
            "3",
        ],
    );
    assert_eq!(out["until_text_seen"], true, "{}", node.log_text());
    let sent = out["sent"].as_u64().unwrap();
    assert!(sent > 50, "{out}");
    assert_eq!(out["answered"], sent, "every pose answered: {out}");
    assert_eq!(out["non_finite_steps"], serde_json::json!([]));
    assert_eq!(out["non_finite_twists"], serde_json::json!([]));
    assert!(node.alive(), "{}", node.log_text());
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());

    // One clear error at the moment logging stopped (and the summary at the end).
    let log = node.log_text();
    let errors: Vec<&str> = log
        .lines()
        .filter(|l| l.contains("logging stopped"))
        .collect();
    assert_eq!(errors.len(), 1, "{log}");
    assert!(errors[0].contains("[ERROR]"), "{}", errors[0]);
    assert!(errors[0].contains("File too large"), "{}", errors[0]);
    assert!(
        errors[0].contains("the robot is still driven"),
        "{}",
        errors[0]
    );

    // The bag reads back up to the failure: a prefix of what was logged, with the damage
    // (the file never finished) reported.
    let files = mcap_files(&bag_dir);
    assert_eq!(files.len(), 1);
    assert!(std::fs::metadata(&files[0]).unwrap().len() <= limit);
    let read = BagReader::open(&bag_dir).unwrap().read_all();
    assert!(read.is_partial(), "the file was cut short");
    let steps: Vec<_> = read
        .messages
        .iter()
        .filter(|m| m.topic.topic == "/step")
        .collect();
    assert!(steps.len() > 10, "{} steps read back", steps.len());
    assert!(read.messages.iter().any(|m| m.topic.topic == "/obstacles"));
    for m in &steps {
        let s: reflex_nav::ros::wire::messages::StepCommand =
            reflex_nav::ros::node::bag_log::from_cdr_bytes(&m.data).expect("a step decodes");
        assert!(s.target.x.is_finite());
    }
    assert!(
        read.messages
            .windows(2)
            .all(|w| w[0].log_time <= w[1].log_time)
    );
    assert!(
        (steps.len() as u64) < sent,
        "the log stopped before the end"
    );
}

/// A model file's bytes.
fn bytes(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// Files in `dir` whose name starts with `prefix`.
fn named(dir: &Path, prefix: &str) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(prefix))
        .collect()
}

#[test]
fn save_model_to_an_unwritable_place_replies_an_error_and_the_node_keeps_running() {
    let dir = tempfile::tempdir().unwrap();
    let not_a_dir = dir.path().join("a-file");
    std::fs::write(&not_a_dir, "x").unwrap();
    let good = dir.path().join("good.yaml");
    let mut node = NodeProc::start(182, dir.path(), &[], &[]);
    let paths = [
        "/nonexistent-reflex-nav-dir/model.yaml".to_string(),
        not_a_dir.join("model.yaml").display().to_string(),
        "/proc/reflex-nav-model.yaml".to_string(),
        good.display().to_string(),
    ];
    let mut args = Vec::new();
    for p in &paths {
        args.extend(["--save", p.as_str()]);
    }
    let out = node.fault_peer("save", &args);
    let replies = out["replies"].as_array().unwrap();
    for (r, p) in replies.iter().zip(&paths).take(3) {
        assert_eq!(r["set"], true, "{r}");
        assert_eq!(r["success"], false, "{r}");
        let m = r["message"].as_str().unwrap();
        assert!(m.contains("cannot write model") && m.contains(p), "{m}");
    }
    assert_eq!(replies[3]["success"], true, "{}", replies[3]);
    Model::load(&good).expect("the good save loads");
    assert_eq!(modes(&out["steps"]), vec![0, 0]);
    assert!(node.alive());
    assert!(node.log_text().contains("~/save_model failed"));
}

#[test]
fn save_model_to_a_full_disk_replies_an_error_and_the_old_file_is_intact() {
    let dir = tempfile::tempdir().unwrap();
    let model = trained_model(dir.path());
    let old = dir.path().join("saved.yaml");
    std::fs::copy(&model, &old).unwrap();
    let before = bytes(&old);
    // The model file is ~2.5 KiB: a 1 KiB file-size limit is a disk that is full for it.
    let limit = 1024;
    assert!(before.len() as u64 > limit);
    let mut node = NodeProc::start_limited(
        183,
        dir.path(),
        &["-p", &format!("model_path:={}", model.display())],
        &[],
        Some(limit),
    );
    let out = node.fault_peer("save", &["--save", old.to_str().unwrap()]);
    let r = &out["replies"][0];
    assert_eq!(r["success"], false, "{r}");
    assert!(
        r["message"].as_str().unwrap().contains("File too large"),
        "{r}"
    );
    assert_eq!(bytes(&old), before, "the old file is intact");
    assert_eq!(
        named(dir.path(), ".saved.yaml.tmp"),
        Vec::<String>::new(),
        "no temporary file left"
    );
    assert_eq!(modes(&out["steps"]), vec![0, 0]);
    assert!(node.alive());
}

/// The temporary file `write_atomically` writes beside `target` for process `pid`.
fn tmp_of(target: &Path, pid: u32) -> PathBuf {
    let name = target.file_name().unwrap().to_string_lossy();
    target.with_file_name(format!(".{name}.tmp-{pid}"))
}

fn signal(pid: u32, sig: libc::c_int) {
    // SAFETY: kill(2) on a child we started and have not reaped yet.
    let r = unsafe { libc::kill(pid as libc::pid_t, sig) };
    assert_eq!(r, 0, "kill({pid}, {sig})");
}

/// Watches for `child`'s temporary file beside `target` until `deadline`; when it appears
/// (the child is between creating it and renaming it over `target`), stops the child,
/// checks `target` is still `old` (what a reader sees then), and SIGKILLs it. True if the
/// write was caught; false if the child exited (or the deadline passed) first.
fn kill_mid_write(child: &mut Child, target: &Path, old: &[u8], deadline: Instant) -> bool {
    let tmp = tmp_of(target, child.id());
    while Instant::now() < deadline {
        if tmp.exists() {
            signal(child.id(), libc::SIGSTOP);
            assert_eq!(bytes(target), old, "a reader sees the old file mid-write");
            signal(child.id(), libc::SIGKILL);
            let _ = child.wait();
            return true;
        }
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        std::hint::spin_loop();
    }
    false
}

/// A directory on the disk of the build (not a tmpfs), so that fsync takes real time.
fn disk_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn sigkill_during_train_leaves_the_previous_model_file_intact() {
    let dir = disk_dir("faults-sigkill-train");
    let target = dir.join("model.yaml");
    let old = bytes(&trained_model(&dir));
    let mut caught = 0;
    let mut finished = 0;
    for attempt in 0..200 {
        std::fs::write(&target, &old).unwrap();
        let mut child = Command::new(binary())
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["train", "--start", "3,3", "--seed"])
            .arg((attempt + 2).to_string())
            .arg("--out")
            .arg(&target)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let deadline = Instant::now() + Duration::from_secs(30);
        if kill_mid_write(&mut child, &target, &old, deadline) {
            caught += 1;
            assert_eq!(bytes(&target), old, "killed mid-write: the old file");
            Model::load(&target).expect("and it loads");
            if caught >= 5 {
                break;
            }
        } else {
            let _ = child.wait();
            finished += 1;
            // Finished before we saw its write: the new model, whole.
            Model::load(&target).expect("a finished train wrote a whole model");
        }
    }
    assert!(
        caught >= 1,
        "never caught train between writing and renaming ({finished} runs finished first)"
    );
}

#[test]
fn sigkill_during_save_model_leaves_the_previous_model_file_intact() {
    let dir = disk_dir("faults-sigkill-save");
    let model = trained_model(&dir);
    let saved = dir.join("saved.yaml");
    let mut node = NodeProc::start(
        184,
        &dir,
        &[
            "-p",
            &format!("model_path:={}", model.display()),
            "-p",
            &format!("save_model_path:={}", saved.display()),
        ],
        &[],
    );
    // The peer saves once, says so, then asks for saves back to back.
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/py/fault_peer.py");
    let mut peer = Command::new(common::pyenv::python())
        .arg(&script)
        .args(["save_loop", "--seconds", "20"])
        .env("ROS_DOMAIN_ID", "184")
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut first = String::new();
    {
        use std::io::BufRead;
        let out = peer.stdout.as_mut().unwrap();
        std::io::BufReader::new(out).read_line(&mut first).unwrap();
    }
    let first: Value = serde_json::from_str(first.trim())
        .unwrap_or_else(|e| panic!("{e}: {first:?}\n{}", node.log_text()));
    assert_eq!(first["first"]["success"], true, "{first}");
    let previous = bytes(&saved);
    Model::load(&saved).expect("the first save loads");

    let deadline = Instant::now() + Duration::from_secs(20);
    let caught = kill_mid_write(&mut node.child, &saved, &previous, deadline);
    let _ = peer.kill();
    let _ = peer.wait();
    assert!(
        caught,
        "never caught ~/save_model between writing and renaming"
    );
    assert_eq!(bytes(&saved), previous, "the previous model file is intact");
    Model::load(&saved).expect("and it loads");
}

#[test]
fn a_model_file_replaced_under_a_running_node_or_a_reader_is_never_read_half_written() {
    let dir = tempfile::tempdir().unwrap();
    let model_path = trained_model(dir.path());
    let original = Model::load(&model_path).unwrap();

    // Readers (`reflex-nav run`, which loads as the node does) while `train` replaces the
    // file again and again: every read is a whole model, the old or the new.
    let writer = {
        let target = model_path.clone();
        std::thread::spawn(move || {
            for seed in 2..40 {
                let st = Command::new(binary())
                    .current_dir(env!("CARGO_MANIFEST_DIR"))
                    .args([
                        "train",
                        "--start",
                        "3,3",
                        "--seed",
                        &seed.to_string(),
                        "--out",
                    ])
                    .arg(&target)
                    .output()
                    .unwrap();
                assert!(st.status.success());
            }
        })
    };
    let mut reads = 0;
    while !writer.is_finished() {
        let st = Command::new(binary())
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["run", "--start", "3,3", "--model"])
            .arg(&model_path)
            .output()
            .unwrap();
        assert!(
            st.status.success(),
            "run read a broken model: {}",
            String::from_utf8_lossy(&st.stderr)
        );
        reads += 1;
    }
    writer.join().unwrap();
    assert!(reads > 0);

    // The node reads its model once, at start; a file replaced under it (here half-written,
    // as `cp` or an editor might leave it) changes nothing in what it drives.
    std::fs::write(&model_path, original.to_yaml().unwrap()).unwrap();
    let mut node = NodeProc::start(
        185,
        dir.path(),
        &["-p", &format!("model_path:={}", model_path.display())],
        &[],
    );
    let first = node.fault_peer("save", &[]);
    let text = std::fs::read_to_string(&model_path).unwrap();
    std::fs::write(&model_path, &text[..text.len() / 2]).unwrap();
    let second = node.fault_peer("save", &[]);
    let obstacles = [
        Circle::new(3.0, 6.0, 0.75),
        Circle::new(6.0, 6.0, 0.75),
        Circle::new(6.0, 3.0, 0.75),
    ];
    let want = original
        .to_agent()
        .decide(Point::new(3.0, 3.0), Point::new(8.0, 8.0), &obstacles);
    for out in [&first, &second] {
        let s = &out["steps"][0];
        assert_eq!(s["mode"], 0, "{s}");
        assert_eq!(f(&s["output"][0]), want.output[0], "{s}");
        assert_eq!(f(&s["output"][1]), want.output[1], "{s}");
    }
    assert!(node.alive());
    assert!(!node.log_text().contains("ERROR"), "{}", node.log_text());
}
