//! The demo end to end: the node (NodeLogic + its DDS task) and the simulator on one DDS
//! domain per test, talking only through SPEC §4's topics and services. Each test has its
//! own ROS_DOMAIN_ID (138–145) so that tests running at once do not hear each other.

mod common;

use reflex_nav::pathfinder::network::Units;
use reflex_nav::pathfinder::paths::{
    Learning, Outcome, PathOptions, generate_path_with_subgoals, run_path,
};
use reflex_nav::rng::seeded;
use reflex_nav::ros::demo::{DemoOptions, run_demo};
use reflex_nav::training::model::{Model, SHIPPED_MODEL};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::planner::{PlannerParams, Subgoals, plan};
use reflex_nav::world::workspace::Workspace;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn shipped() -> (Model, PathBuf) {
    let p = root().join(SHIPPED_MODEL);
    (Model::load(&p).unwrap_or_else(|e| panic!("{e}")), p)
}

fn workspace(name: &str) -> Workspace {
    Workspace::load(&root().join(format!("config/workspaces/{name}.yaml")))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The paper's training starts that the shipped model solves.
const STARTS: [[f64; 2]; 8] = [
    [3.0, 3.0],
    [1.0, 9.0],
    [9.0, 1.0],
    [2.0, 8.0],
    [8.0, 2.0],
    [4.5, 4.5],
    [1.0, 2.0],
    [2.0, 1.0],
];

#[test]
fn over_dds_the_shipped_model_reaches_the_goal_from_the_paper_starts_as_the_core_does() {
    let (model, path) = shipped();
    let ws = Workspace::paper();
    let starts: Vec<Point> = STARTS.iter().map(|p| Point::new(p[0], p[1])).collect();
    let mut o = DemoOptions::new(ws.clone(), starts.clone(), model.clone(), path);
    o.domain_id = 140;
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.episodes.len(), starts.len());
    let agent = model.to_agent();
    for (e, s) in r.episodes.iter().zip(&starts) {
        assert_eq!(e.start, *s);
        assert_eq!(e.outcome, Outcome::Goal, "from {s:?}: {e:?}");
        assert_eq!(e.collision_at, None);
        assert!(e.min_clearance > 0.0, "from {s:?}: {}", e.min_clearance);
        assert!((e.path.last().copied().unwrap_or(*s) - ws.goal).norm() < 0.05);
        // Messages carry f64 exactly and stale steps are never applied: the path over DDS
        // is the pure simulator's, point for point.
        let core = run_path(&agent, &ws, *s, 500);
        assert_eq!(e.path, core.points, "from {s:?}");
        assert_eq!(e.steps, core.steps);
        assert_eq!(e.length, core.length);
        assert_eq!(e.min_clearance, core.min_clearance);
        assert_eq!(e.straight, core.start_distance);
    }
}

#[test]
fn over_dds_the_hybrid_solves_the_maze_with_the_planners_subgoals() {
    let (model, path) = shipped();
    let ws = workspace("maze");
    let mut o = DemoOptions::new(ws.clone(), ws.training_starts.clone(), model.clone(), path);
    o.domain_id = 141;
    o.planner = Some(PlannerParams::default());
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    let agent = model.to_agent();
    for (e, s) in r.episodes.iter().zip(&ws.training_starts) {
        assert_eq!(e.outcome, Outcome::Goal, "from {s:?}: {e:?}");
        assert!(e.waypoints.len() >= 2, "the cup forces a detour");
        assert_eq!(e.waypoints.last().copied(), Some(ws.goal));
        assert!(e.min_clearance > 0.2, "{}", e.min_clearance);
        // The reflexes alone are trapped from the same start.
        assert_ne!(run_path(&agent, &ws, *s, 500).outcome, Outcome::Goal);
        // And the node's subgoal following is the core's hybrid, step for step.
        let w = plan(
            &ws.room,
            &ws.obstacles,
            *s,
            ws.goal,
            &PlannerParams::default(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(e.waypoints, w);
        let mut sg = Subgoals::new(w, o.subgoal_tolerance);
        let opts = PathOptions {
            units: Units::Deterministic,
            learning: Learning::Off,
            record: true,
            max_steps: 500,
        };
        let (core, _) = generate_path_with_subgoals(
            &mut agent.clone(),
            &ws,
            *s,
            opts,
            &mut seeded(0),
            &mut sg,
            &mut |_| {},
        );
        assert_eq!(e.path, core.points, "from {s:?}");
    }
}

/// Training starts of `ws` from which `model` makes a qo-path (goal within goal_epsilon,
/// length < 1.15·d, clearance > 0.2), as `reflex-nav run` paths are judged.
fn qo_starts(model: &Model, ws: &Workspace) -> usize {
    let agent = model.to_agent();
    ws.training_starts
        .iter()
        .filter(|s| run_path(&agent, ws, **s, 500).qo(&model.constants.criteria))
        .count()
}

/// The paper's model (explicitly: whichever model is the default).
fn paper_model() -> (Model, PathBuf) {
    let p = root().join("config/models/paper.yaml");
    (Model::load(&p).unwrap_or_else(|e| panic!("{e}")), p)
}

#[test]
fn on_line_learning_over_rounds_does_not_degrade_and_saves_the_best_model() {
    let (model, path) = paper_model();
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let saved = dir.path().join("learned.yaml");
    let ws = workspace("changed");
    let starts = ws.training_starts.clone();
    let mut o = DemoOptions::new(ws.clone(), starts.clone(), model.clone(), path);
    o.domain_id = 142;
    o.learning = true;
    o.rounds = 3;
    o.save_model_path = Some(saved.clone());
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    let answer = r.learning_answer.unwrap_or_default();
    assert!(answer.starts_with("learning on"), "{answer}");
    assert_eq!(r.saved_model.as_deref(), Some(saved.to_str().unwrap_or("")));
    assert_eq!(r.episodes.len(), 3 * starts.len());
    // The shield stays on while learning: exploring or not, nothing collides.
    for e in &r.episodes {
        assert_ne!(e.outcome, Outcome::Collision, "{e:?}");
        assert!(
            e.min_clearance >= 0.2 - 1e-9,
            "{:?}: {}",
            e.start,
            e.min_clearance
        );
    }
    let goals: Vec<usize> = r
        .episodes
        .chunks(starts.len())
        .map(|round| round.iter().filter(|e| e.outcome == Outcome::Goal).count())
        .collect();
    assert!(goals.iter().all(|g| *g >= goals[0]), "per round: {goals:?}");
    // Round 1 runs the deterministic units: the paper model's own paths, point for point,
    // wherever the shield did not step in; it steps in wherever they collide by themselves.
    let agent = model.to_agent();
    let own = |s: Point| run_path(&agent, &ws, s, 500);
    let colliding: Vec<Point> = starts
        .iter()
        .copied()
        .filter(|s| own(*s).outcome == Outcome::Collision)
        .collect();
    assert!(
        !colliding.is_empty(),
        "the new obstacle is in some start's way"
    );
    for e in &r.episodes[..starts.len()] {
        assert_eq!(e.exploring_steps, 0);
        if colliding.contains(&e.start) {
            assert!(e.shield_steps > 0, "{:?}", e.start);
        } else if e.shield_steps == 0 && e.shield_holds == 0 {
            assert_eq!(e.path, own(e.start).points, "{:?}", e.start);
        }
    }
    // Later rounds explore where the paper model collides by itself, and only there.
    let later = &r.episodes[starts.len()..];
    assert!(
        later
            .iter()
            .any(|e| e.exploring_steps > 0 && colliding.contains(&e.start))
    );
    for e in later
        .iter()
        .filter(|e| own(e.start).qo(&model.constants.criteria))
    {
        assert_eq!(e.exploring_steps, 0, "{:?}", e.start);
    }
    let learned = Model::load(&saved).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(learned.constants, model.constants);
    let paper = Workspace::paper();
    assert!(qo_starts(&learned, &paper) >= qo_starts(&model, &paper));
    assert!(qo_starts(&learned, &ws) >= qo_starts(&model, &ws));
}

/// Regression: at the step limit the simulator started the next episode before the node had
/// seen the last state, so the node took the new goal as an interruption and learnt nothing
/// from a timeout (the general model times out from (9, 1) in the changed workspace: 4 of 6
/// in every one of 10 rounds, never exploring). Now the simulator waits for the node to see
/// the end, the node ends the episode at its own step limit, and the next round explores.
#[test]
fn a_timeout_at_the_step_limit_is_learnt_from_not_taken_for_an_interruption() {
    let path = root().join(reflex_nav::training::model::DEFAULT_MODEL);
    let model = Model::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let ws = workspace("changed");
    let start = Point::new(9.0, 1.0);
    // A learning node drives without the model's escape (learning judges the path-finder's
    // own steps): the model alone times out there.
    let mut alone = model.to_agent();
    alone.constants.strategy.escape = None;
    let own = run_path(&alone, &ws, start, 500);
    assert_eq!(
        own.outcome,
        Outcome::Timeout,
        "the test needs a timeout: {own:?}"
    );
    let mut o = DemoOptions::new(ws, vec![start], model, path);
    o.domain_id = 223;
    o.learning = true;
    o.rounds = 2;
    // Saved in a scratch directory, not beside the shipped model (it wrote
    // config/models/general.learned.yaml into the source tree).
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    o.save_model_path = Some(dir.path().join("learned.yaml"));
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.episodes.len(), 2);
    assert_eq!(r.episodes[0].steps, 500, "{:?}", r.episodes[0].outcome);
    assert_eq!(r.episodes[0].exploring_steps, 0);
    assert!(
        r.episodes[1].exploring_steps > 0,
        "the timeout taught nothing: {:?}",
        r.episodes[1].outcome
    );
}

#[test]
fn moving_obstacles_move_on_the_topic_and_in_the_figure_data() {
    let (model, path) = shipped();
    let ws = workspace("dynamic");
    let starts = vec![Point::new(1.0, 9.0), Point::new(3.0, 3.0)];
    let mut o = DemoOptions::new(ws.clone(), starts, model, path);
    o.domain_id = 143;
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    for e in &r.episodes {
        assert_eq!(e.outcome, Outcome::Goal, "{e:?}");
        // Each obstacle moved by its velocity once per step (Fig. 14A).
        for (a, b) in e.obstacles_start.iter().zip(&e.obstacles_end) {
            let moved = b.center - a.center;
            let want = a.velocity * e.steps as f64;
            assert!((moved - want).norm() < 1e-9, "{moved:?} vs {want:?}");
        }
        // Every episode starts from the configured workspace.
        assert_eq!(e.obstacles_start, ws.obstacles);
    }
}

#[test]
fn the_demo_command_prints_the_table_and_writes_figures() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let out = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .args(["demo", "--domain-id", "144", "--out"])
        .arg(dir.path())
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // The default starts, each a row of the table, all at the goal.
    for s in ["(3, 3)", "(1, 9)", "(9, 1)", "(2, 8)", "(4.5, 4.5)"] {
        let row = stdout
            .lines()
            .find(|l| l.contains(s))
            .unwrap_or_else(|| panic!("no row for {s}:\n{stdout}"));
        assert!(row.contains(" goal "), "{row}");
    }
    assert!(stdout.contains("5/5 reached the goal"), "{stdout}");
    // The bag of the run, by default beside the figure.
    assert!(stdout.contains("bag: "), "{stdout}");
    assert!(dir.path().join("paper-bag/metadata.yaml").exists());
    // And the node's own log (its log_path), readable whole.
    let log = reflex_nav::bag::BagReader::open(&dir.path().join("paper-node-log"))
        .unwrap_or_else(|e| panic!("{e}"))
        .read_all();
    assert!(!log.is_partial());
    assert!(log.messages.iter().any(|m| m.topic.topic == "/step"));
    let svg =
        std::fs::read_to_string(dir.path().join("paper.svg")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(svg.matches("<polyline").count(), 5, "one path per start");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("paper.json")).unwrap_or_else(|e| panic!("{e}")),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let eps = json["episodes"].as_array().cloned().unwrap_or_default();
    assert_eq!(eps.len(), 5);
    assert!(eps.iter().all(|e| e["outcome"] == "goal"));
}

fn f64_hex(v: f64) -> String {
    format!("f64:{:016x}", v.to_bits())
}

#[test]
fn the_demo_records_a_rosbag2_mcap_bag_that_independent_readers_decode() {
    let (model, path) = shipped();
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let bag = dir.path().join("bag");
    let mut o = DemoOptions::new(Workspace::paper(), vec![Point::new(2.0, 8.0)], model, path);
    o.domain_id = 145;
    o.bag_dir = Some(bag.clone());
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    let e = &r.episodes[0];
    let b = r.bag.unwrap_or_else(|| panic!("no bag report"));
    assert!(b.skipped.is_empty(), "{:?}", b.skipped);
    assert!(bag.join("metadata.yaml").exists());
    // Our reader: whole, with the topics of the run.
    let read = reflex_nav::bag::BagReader::open(&bag)
        .unwrap_or_else(|e| panic!("{e}"))
        .read_all();
    assert!(!read.is_partial());
    assert_eq!(read.messages.len() as u64, b.messages);
    // rosbags and mcap-ros2-support decode it from the schemas in the file alone: the
    // applied steps' targets are the path's points, bit for bit.
    let mcap = b
        .dir
        .read_dir()
        .unwrap_or_else(|e| panic!("{e}"))
        .filter_map(|f| f.ok().map(|f| f.path()))
        .find(|p| p.extension().is_some_and(|x| x == "mcap"))
        .unwrap_or_else(|| panic!("no .mcap in the bag"));
    let bag_s = bag.to_str().unwrap_or("");
    let mcap_s = mcap.to_str().unwrap_or("");
    for out in [
        common::bag_peer(&["read-rosbags", bag_s]),
        common::bag_peer(&["read-mcap", mcap_s]),
    ] {
        assert!(out["error"].is_null(), "{}", out["error"]);
        let msgs = common::peer_messages(&out);
        assert_eq!(msgs.len() as u64, b.messages);
        let targets: Vec<(String, String)> = msgs
            .iter()
            .filter(|m| m.0 == "/step" && m.1 == "reflex_nav_msgs/msg/StepCommand")
            .map(|m| {
                (
                    m.3["target"]["x"].as_str().unwrap_or("").to_string(),
                    m.3["target"]["y"].as_str().unwrap_or("").to_string(),
                )
            })
            .collect();
        for q in &e.path[1..] {
            assert!(
                targets.contains(&(f64_hex(q.x), f64_hex(q.y))),
                "no step to {q:?}"
            );
        }
        let poses = msgs.iter().filter(|m| m.0 == "/pose").count();
        assert!(poses > e.steps, "{poses} poses for {} steps", e.steps);
        assert!(
            msgs.iter().any(
                |m| m.0 == "/obstacles" && m.3["obstacles"].as_array().map(Vec::len) == Some(3)
            )
        );
    }
}

#[test]
fn a_moving_goal_is_followed_and_reached() {
    let (model, path) = shipped();
    let ws = workspace("moving_goal");
    let starts = vec![Point::new(3.0, 3.0), Point::new(9.0, 1.0)];
    let mut o = DemoOptions::new(ws.clone(), starts, model, path);
    o.domain_id = 139;
    let r = run_demo(&o).unwrap_or_else(|e| panic!("{e}"));
    let eps = o.model.constants.signals.goal_epsilon;
    for e in &r.episodes {
        assert_eq!(e.outcome, Outcome::Goal, "{e:?}");
        assert_eq!(e.goal_start, ws.goal);
        // The goal moved by its velocity once per step (Fig. 14B)...
        let want = ws.goal + ws.goal_velocity * e.steps as f64;
        assert!((e.goal_end - want).norm() < 1e-9, "{:?}", e.goal_end);
        // ...and the robot ended at it: where it was when the last step was decided, or
        // where it is now.
        let end = e.path.last().copied().unwrap_or(e.start);
        let before = e.goal_end - ws.goal_velocity;
        assert!(
            (end - before).norm() < eps || (end - e.goal_end).norm() < eps,
            "{end:?}"
        );
    }
}

/// One recorded message: topic, type, time (ns), CDR bytes.
type Recorded = (String, String, u64, Vec<u8>);

/// Keeps what the simulator hands to its recorder.
#[derive(Clone, Default)]
struct Tape(std::sync::Arc<std::sync::Mutex<Vec<Recorded>>>);

impl reflex_nav::ros::sim::dds_task::Recorder for Tape {
    fn record(&mut self, topic: &str, type_name: &str, _depth: u32, time_ns: u64, cdr: &[u8]) {
        if let Ok(mut v) = self.0.lock() {
            v.push((topic.into(), type_name.into(), time_ns, cdr.to_vec()));
        }
    }
}

fn decode<T: serde::de::DeserializeOwned>(cdr: &[u8]) -> T {
    use ros2_client::dds::rustdds::{RepresentationIdentifier, serialization};
    assert_eq!(&cdr[..4], &[0, 1, 0, 0], "CDR little endian header");
    serialization::deserialize_from_cdr_with_rep_id::<T>(
        &cdr[4..],
        RepresentationIdentifier::CDR_LE,
    )
    .unwrap_or_else(|e| panic!("{e}"))
    .0
}

#[test]
fn the_recorder_hook_sees_every_message_as_it_is_on_the_wire() {
    use reflex_nav::ros::wire::messages::{CircleObstacleArray, PoseStamped, StepCommand};
    let (model, path) = shipped();
    let mut o = DemoOptions::new(Workspace::paper(), vec![Point::new(1.0, 9.0)], model, path);
    o.domain_id = 138;
    let tape = Tape::default();
    let r = reflex_nav::ros::demo::run_demo_recorded(&o, Some(Box::new(tape.clone())))
        .unwrap_or_else(|e| panic!("{e}"));
    let e = &r.episodes[0];
    let msgs = tape.0.lock().map(|v| v.clone()).unwrap_or_default();
    let on = |t: &str| msgs.iter().filter(|m| m.0 == t).collect::<Vec<_>>();
    let types: std::collections::BTreeSet<(String, String)> =
        msgs.iter().map(|m| (m.0.clone(), m.1.clone())).collect();
    for (t, ty) in [
        ("/pose", "geometry_msgs/msg/PoseStamped"),
        ("/obstacles", "reflex_nav_msgs/msg/CircleObstacleArray"),
        ("/goal_pose", "geometry_msgs/msg/PoseStamped"),
        ("/step", "reflex_nav_msgs/msg/StepCommand"),
    ] {
        assert!(
            types.contains(&(t.into(), ty.into())),
            "{t} {ty}: {types:?}"
        );
    }
    // Times in order; every pose of the path is on the tape, the last one at the goal.
    assert!(msgs.windows(2).all(|w| w[0].2 <= w[1].2));
    let poses: Vec<Point> = on("/pose")
        .iter()
        .map(|m| {
            let p: PoseStamped = decode(&m.3);
            assert_eq!(p.header.frame_id, "map");
            Point::new(p.pose.position.x, p.pose.position.y)
        })
        .collect();
    for q in &e.path {
        assert!(poses.contains(q), "{q:?} not recorded");
    }
    let obstacles: CircleObstacleArray = decode(&on("/obstacles")[0].3);
    assert_eq!(obstacles.obstacles.len(), 3);
    // The node's steps as received: the applied ones have the path's points as targets.
    let steps: Vec<StepCommand> = on("/step").iter().map(|m| decode(&m.3)).collect();
    for q in &e.path[1..] {
        assert!(
            steps
                .iter()
                .any(|s| Point::new(s.target.x, s.target.y) == *q),
            "no step to {q:?}"
        );
    }
}
