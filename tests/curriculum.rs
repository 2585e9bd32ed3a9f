//! `train --curriculum` (beyond the paper): determinism over thread counts (D14), refused
//! configurations, and the held-out evaluation: disjoint seeds, the sampling baseline, the
//! report's JSON.

use reflex_nav::experiments::evaluate::{self, Controller};
use reflex_nav::experiments::{Params, no_ticks};
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::robot::safety_shield::{Holonomic, Shield};
use reflex_nav::training::curriculum::Curriculum;
use reflex_nav::training::model::{GENERAL_MODEL, Model, PAPER_MODEL};
use reflex_nav::world::random_workspace::for_seed;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn tmp(name: &str) -> PathBuf {
    let d = root().join("target/test-curriculum");
    let _ = std::fs::create_dir_all(&d);
    d.join(name)
}

/// A curriculum small enough for a test: 3 workspaces of 3 starts, two passes.
const TINY: &str = "seed: 5
version: \"4,5\"
principle: eh
hidden_units: 6
candidates: 3
passes: 2
recovery_rounds: 1
qo_length_over_shortest: 1.1
max_start_steps: 4000
max_total_steps: 60000
generator:
  room: [0.0, 0.0, 10.0, 10.0]
  obstacles: [3, 8]
  radius: [0.3, 1.0]
  min_endpoint_clearance: 0.5
  min_start_goal: 3.0
  starts: 3
  free_margin: 0.05
  grid: 0.1
  max_draws: 1000
  seeds: [11, 3]
";

fn train(file: &Path, out: &Path, threads: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .args(["train", "--curriculum"])
        .arg(file)
        .arg("--out")
        .arg(out)
        .args(["--threads", threads, "--json"])
        .output()
        .expect("reflex-nav runs")
}

#[test]
fn one_or_two_threads_give_the_same_model_bytes() {
    let file = tmp("tiny.yaml");
    std::fs::write(&file, TINY).expect("write curriculum");
    // The same command (the model file records it) on one thread, then on two.
    let a = tmp("tiny-model.yaml");
    let ra = train(&file, &a, "1");
    let ba = std::fs::read(&a);
    let rb = train(&file, &a, "2");
    let bb = std::fs::read(&a);
    assert!(ra.status.code().is_some_and(|c| c == 0 || c == 2), "{ra:?}");
    assert_eq!(ra.stdout, rb.stdout, "the --json statistics differ");
    assert!(
        ba.is_ok() && ba.as_ref().ok() == bb.as_ref().ok(),
        "model bytes differ"
    );
    let m = Model::load(&a).expect("model loads");
    let st = m.training.curriculum.expect("curriculum statistics");
    assert_eq!(st.workspace_seeds, Some([11, 3]));
    assert_eq!(st.workspaces.len(), 3);
    assert_eq!(st.memory.starts, 9);
    assert!(st.total_steps > 0 && st.total_steps <= 60000 + 3 * 4000 * 3);
    assert!(!m.training.command.contains("--threads"));
    // The hidden units are fed as constants.yaml's `learning.hidden_inputs` says (§5.2 reading).
    let hidden = m.generator.hidden.as_ref().expect("a hidden layer");
    assert_eq!(hidden.inputs, m.constants.learning.hidden_inputs);
    assert_eq!(
        hidden.inputs,
        reflex_nav::pathfinder::constants::Constants::paper()
            .learning
            .hidden_inputs
    );
    // Another learning seed gives another path-finder.
    let other = tmp("tiny-seed.yaml");
    std::fs::write(&other, TINY.replacen("seed: 5", "seed: 6", 1)).expect("write");
    let c = tmp("tiny-3.yaml");
    train(&other, &c, "2");
    let m3 = Model::load(&c).expect("model loads");
    assert_ne!(m3.generator, m.generator);
}

/// A curriculum's `encoding` (beyond the paper: the free run ahead) is the trained model's,
/// written to its constants so that `run`, the node and `evaluate` encode as it learnt; an
/// unknown encoding is refused with the key.
#[test]
fn a_curriculums_encoding_is_written_to_its_model() {
    use reflex_nav::pathfinder::constants::Encoding;
    let file = tmp("tiny-free-ahead.yaml");
    let text = TINY.replace("max_total_steps: 60000", "max_total_steps: 20000");
    std::fs::write(
        &file,
        format!("{text}encoding: free_ahead\nstep_over_clearance: 0.5\nslide_at_edge: true\n"),
    )
    .expect("write curriculum");
    let out = tmp("tiny-free-ahead-model.yaml");
    let r = train(&file, &out, "2");
    assert!(r.status.code().is_some_and(|c| c == 0 || c == 2), "{r:?}");
    let m = Model::load(&out).expect("model loads");
    assert_eq!(m.constants.signals.encoding, Encoding::FreeAhead);
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(text.contains("encoding: free_ahead"), "{text}");
    assert_eq!(m.constants.signals.step_over_clearance, Some(0.5));
    assert!(text.contains("step_over_clearance: 0.5"), "{text}");
    assert!(m.constants.signals.slide_at_edge);
    assert!(text.contains("slide_at_edge: true"), "{text}");
    // The paper's model files name neither, and read as the paper's encoding and eq. 4.
    let paper = Model::load(&root().join(PAPER_MODEL)).expect("shipped model");
    assert_eq!(paper.constants.signals.encoding, Encoding::Paper);
    assert_eq!(paper.constants.signals.step_over_clearance, None);
    assert!(!paper.constants.signals.slide_at_edge);
    let m = refused(&format!("{TINY}slide_at_edge: true\n"));
    assert!(m.contains("slide_at_edge"), "a slide without a bound: {m}");
    let m = refused(&format!("{TINY}encoding: sonar\n"));
    assert!(m.contains("encoding") || m.contains("sonar"), "{m}");
    for share in ["0", "1", "1.5", "-0.2", ".nan"] {
        let m = refused(&format!("{TINY}step_over_clearance: {share}\n"));
        assert!(m.contains("step_over_clearance"), "{share}: {m}");
    }
}

fn refused(text: &str) -> String {
    match Curriculum::from_yaml_str(text, "c.yaml") {
        Ok(_) => String::new(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_curricula_are_refused_with_the_key() {
    let m = refused(&TINY.replace("passes: 2", "passes: 2\nepochs: 3"));
    assert!(m.contains("c.yaml") && m.contains("epochs"), "{m}");
    let m = refused(&TINY.replace("hidden_units: 6", "hidden_units: 9"));
    assert!(m.contains("hidden_units"), "{m}");
    let m = refused(&TINY.replace("radius: [0.3, 1.0]", "radius: [1.0, 0.3]"));
    assert!(m.contains("generator.radius"), "{m}");
    let m = refused(&TINY.replace("seeds: [11, 3]", "seeds: [11, 0]"));
    assert!(m.contains("generator.seeds"), "{m}");
    let none = TINY.split("generator:").next().unwrap_or("").to_string();
    let m = refused(&none);
    assert!(m.contains("generator"), "{m}");
    let m = refused(&TINY.replace("principle: eh", "principle: xx"));
    assert!(m.contains("principle"), "{m}");
    let m = refused(&format!("{TINY}collision_cost: -1\n"));
    assert!(m.contains("collision_cost"), "{m}");
    let blocked = |share: &str, ahead: &str, offset: &str| {
        format!(
            "{TINY}  blocked_starts:\n    share: {share}\n    ahead: {ahead}\n    offset: {offset}\n"
        )
    };
    assert!(refused(&blocked("0.25", "[0.5, 2.0]", "1.2")).is_empty());
    let m = refused(&blocked("1.5", "[0.5, 2.0]", "1.2"));
    assert!(m.contains("generator.blocked_starts.share"), "{m}");
    let m = refused(&blocked("0.25", "[2.0, 0.5]", "1.2"));
    assert!(m.contains("generator.blocked_starts.ahead"), "{m}");
    let m = refused(&blocked("0.25", "[0.5, 2.0]", "-1"));
    assert!(m.contains("generator.blocked_starts.offset"), "{m}");
    let c = Curriculum::from_yaml_str(&format!("{TINY}collision_cost: 3\n"), "c.yaml");
    assert_eq!(c.map(|c| c.collision_cost).ok(), Some(3.0));
    assert!(refused(TINY).is_empty());
    // A list of workspace files: a missing one is named when the workspaces are read.
    let files = "seed: 1\nhidden_units: 4\ncandidates: 1\npasses: 1\nrecovery_rounds: 0\n\
                 qo_length_over_shortest: 1.1\nmax_start_steps: 10\nmax_total_steps: 10\n\
                 workspaces: [no-such-workspace.yaml]\n";
    let c = Curriculum::from_yaml_str(files, "f.yaml").expect("parses");
    let e = c
        .workspaces()
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("no-such-workspace.yaml"), "{e}");
}

#[test]
fn training_and_evaluation_seeds_are_disjoint_and_overlap_is_refused() {
    let cur = Curriculum::load(&root().join("config/curriculum/general.yaml")).expect("loads");
    let p = Params::paper(200, 1);
    let eval = p.settings.evaluate.first_seed..p.settings.evaluate.first_seed + 200;
    let train = cur.training_seeds();
    assert!(train.end <= eval.start || eval.end <= train.start);
    // Different seeds are different workspaces of the same generator.
    let spec = evaluate::spec(&p);
    let t = for_seed(&spec, train.start).workspace;
    let e = for_seed(&spec, eval.start).workspace;
    assert_ne!(t.obstacles, e.obstacles);
    // A model that claims to be trained on evaluation seeds is refused.
    let mut m = Model::load(&root().join(PAPER_MODEL)).expect("shipped model");
    let mut st = reflex_nav::training::curriculum::CurriculumStats {
        workspace_seeds: Some([eval.start + 150, 100]),
        ..Default::default()
    };
    m.training.curriculum = Some(st.clone());
    assert!(evaluate::check_seeds(&p, &m).is_err());
    st.workspace_seeds = Some([1, 60]);
    m.training.curriculum = Some(st);
    let s = evaluate::check_seeds(&p, &m).expect("disjoint");
    assert!(s.disjoint && s.training == Some([1, 60]));
    let out = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(root())
        .args(["experiment", "evaluate", "--runs", "3", "--model"])
        .arg(tmp_model_with_seeds(
            &m,
            [p.settings.evaluate.first_seed, 5],
        ))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("overlap"));
}

fn tmp_model_with_seeds(m: &Model, seeds: [u64; 2]) -> PathBuf {
    let mut m = m.clone();
    if let Some(c) = m.training.curriculum.as_mut() {
        c.workspace_seeds = Some(seeds);
    }
    let path = tmp("overlap-model.yaml");
    m.save(&path).expect("save");
    path
}

/// The sampling baseline never collides on evaluation-generator workspaces and mostly
/// reaches the goal.
#[test]
fn sampling_baseline_is_safe_on_random_workspaces() {
    let p = Params::paper(40, 1);
    let agent = Model::load(&root().join(PAPER_MODEL))
        .expect("model")
        .to_agent();
    let b = evaluate::Baselines::of(&p);
    let mut goals = 0;
    for i in 0..40 {
        let e = evaluate::episode(&p, i);
        let r = evaluate::run_controller(Controller::Dwa, &agent, &b, &e, None);
        assert_ne!(r.outcome, Outcome::Collision, "seed {}", e.seed);
        goals += usize::from(r.outcome == Outcome::Goal);
    }
    assert!(goals >= 36, "{goals}/40");
}

#[test]
fn evaluate_report_has_every_controller_with_and_without_subgoals() {
    let p = Params::paper(5, 1);
    let m = Model::load(&root().join(PAPER_MODEL)).expect("model");
    let r = evaluate::run(&p, &m, &no_ticks);
    let j = &r.json;
    assert_eq!(j["episodes"].as_u64(), Some(5));
    assert_eq!(
        j["seeds"]["evaluation"][0].as_u64(),
        Some(p.settings.evaluate.first_seed)
    );
    assert!(j["seeds"]["disjoint"].is_boolean());
    let rows = j["rows"].as_array().cloned().unwrap_or_default();
    // Three controllers without and with subgoals, then the path-finder with the node's
    // shield without and with them.
    assert_eq!(rows.len(), 8);
    for (i, row) in rows.iter().enumerate() {
        let with = (3..6).contains(&i) || i == 7;
        assert_eq!(row["subgoals"].as_bool(), Some(with));
        assert_eq!(row["shield"].is_object(), i >= 6, "row {i}");
        let key = row["key"].as_str().unwrap_or("");
        let k = if with {
            format!("{key}_subgoals")
        } else {
            key.to_string()
        };
        let m = &j[k.as_str()];
        assert_eq!(m, &row["metrics"]);
        let total: f64 = ["success", "collision", "timeout"]
            .iter()
            .map(|f| m[*f].as_f64().unwrap_or(-1.0))
            .sum();
        assert!((total - 1.0).abs() < 1e-12, "{k}");
        for f in ["spl", "length_ratio", "min_clearance", "qo", "steps"] {
            assert!(m[f].is_number(), "{k}.{f}");
        }
    }
    for k in [
        "path_finder",
        "potential_field",
        "dwa",
        "path_finder_shield",
    ] {
        assert!(j[k].is_object() && j[format!("{k}_subgoals")].is_object());
    }
    assert!(
        r.files
            .iter()
            .any(|f| f.name == "evaluate.svg" && f.contents.contains("<svg"))
    );
    assert!(r.markdown.contains("| yes |") && r.markdown.contains("seeds"));
}

/// With the node's shield (evaluate's shield rows) the general model never collides where
/// alone it does, a hold ends its episode before the step limit as a failure, and the counts
/// add up. The model's own bound (`signals.step_over_clearance`) is taken off here, so that
/// the shield meets the collisions the learned generator alone would make.
#[test]
fn the_shield_rows_never_collide_and_end_an_episode_at_a_hold() {
    let p = Params::paper(60, 1);
    let shipped = Model::load(&root().join(GENERAL_MODEL))
        .expect("model")
        .to_agent();
    assert!(shipped.constants.signals.step_over_clearance.is_some());
    let agent = shipped.without_step_bound();
    let b = evaluate::Baselines::of(&p);
    let (mut collided_alone, mut held, mut changed) = (0, 0, 0);
    for i in 0..60 {
        let e = evaluate::episode(&p, i);
        let own = evaluate::run_controller(Controller::PathFinder, &agent, &b, &e, None);
        collided_alone += usize::from(own.outcome == Outcome::Collision);
        let (r, n) = evaluate::run_shielded(
            &agent,
            &e,
            None,
            &Shield::NODE_DEFAULT,
            &Holonomic::NODE_DEFAULT,
        );
        assert_ne!(r.outcome, Outcome::Collision, "seed {}", e.seed);
        assert_eq!(n.steps, r.steps + n.held, "seed {}", e.seed);
        assert!(n.held <= 1 && n.shortened + n.slid <= n.steps);
        if n.held == 1 {
            assert_eq!(r.outcome, Outcome::Timeout);
            assert!(r.steps < agent.constants.strategy.max_path_steps);
        }
        held += n.held;
        changed += n.shortened + n.slid;
    }
    // The comparison means something only if the model alone collides in some of these.
    assert!(
        collided_alone > 0 && changed > 0,
        "{collided_alone} {changed}"
    );
    assert!(held < 60, "{held}");
}

/// The general model as shipped drives with its steps bounded by the clearance: in the same
/// episodes where its learned generator alone collides, it collides with nothing (the walls
/// do not bound a step, and it meets none here), and it still reaches most goals.
#[test]
fn the_general_model_with_its_step_bound_collides_in_none_of_the_shield_rows_episodes() {
    let p = Params::paper(60, 1);
    let bounded = Model::load(&root().join(GENERAL_MODEL))
        .expect("model")
        .to_agent();
    let alone = bounded.without_step_bound();
    let b = evaluate::Baselines::of(&p);
    let (mut collided_alone, mut goals) = (0, 0);
    for i in 0..60 {
        let e = evaluate::episode(&p, i);
        let a = evaluate::run_controller(Controller::PathFinder, &alone, &b, &e, None);
        collided_alone += usize::from(a.outcome == Outcome::Collision);
        let r = evaluate::run_controller(Controller::PathFinder, &bounded, &b, &e, None);
        assert_ne!(r.outcome, Outcome::Collision, "seed {}", e.seed);
        goals += usize::from(r.outcome == Outcome::Goal);
    }
    assert!(
        collided_alone > 0,
        "the comparison needs collisions without the bound"
    );
    assert!(goals >= 54, "{goals} of 60");
}

/// A shield that never acts (no margin, no time to collision, no speed limit) leaves the
/// path-finder's own path of every successful episode as it is: the shield rows differ from
/// the path-finder's only by what the shield does.
#[test]
fn a_shield_that_never_acts_gives_the_path_finders_own_paths() {
    let p = Params::paper(30, 1);
    let agent = Model::load(&root().join(GENERAL_MODEL))
        .expect("model")
        .to_agent();
    let b = evaluate::Baselines::of(&p);
    let idle = Shield {
        margin: 0.0,
        ttc_s: 0.0,
    };
    let free = Holonomic {
        period: 1.0,
        max_speed: f64::INFINITY,
    };
    let mut compared = 0;
    for i in 0..30 {
        let e = evaluate::episode(&p, i);
        let own = evaluate::run_controller(Controller::PathFinder, &agent, &b, &e, None);
        if own.outcome != Outcome::Goal {
            continue;
        }
        let (r, n) = evaluate::run_shielded(&agent, &e, None, &idle, &free);
        assert_eq!(r.points, own.points, "seed {}", e.seed);
        assert_eq!((n.shortened, n.slid, n.held), (0, 0, 0));
        compared += 1;
    }
    assert!(compared >= 20, "{compared}");
}

/// A tiny curriculum of robot worlds only (issue 22): 2 clutter and 2 walls worlds.
const TINY_ROBOT: &str = "seed: 3
hidden_units: 4
candidates: 2
passes: 1
recovery_rounds: 0
qo_length_over_shortest: 1.1
max_start_steps: 2000
max_total_steps: 12000
robot_worlds:
  room: [0.0, 0.0, 10.0, 10.0]
  body: 0.2
  endpoint_clearance: 0.3
  min_start_goal: 5.0
  free_margin: 0.05
  max_draws: 200
  kinds:
    - mix: {circles: [3, 8], circle_radius: [0.2, 0.6], boxes: [2, 5], box_side: [0.3, 1.2], walls: [0, 0], wall_length: [1.5, 4.0]}
      seeds: [2100000, 2]
    - mix: {circles: [0, 0], circle_radius: [0.2, 0.5], boxes: [0, 2], box_side: [0.4, 1.2], walls: [3, 6], wall_length: [1.5, 4.0]}
      seeds: [3100000, 2]
";

/// `robot_worlds`: the kinds interleaved, each world in the body's configuration space with
/// its walls as (grown) segments, as `evaluate`'s robot rows see it; the same model bytes on
/// one and two threads; the seeds recorded, and a model trained on the robot rows' seeds
/// refused by `evaluate`.
#[test]
fn a_curriculums_robot_worlds_are_learnt_in_configuration_space_deterministically() {
    use reflex_nav::world::robot_world;
    let cur = Curriculum::from_yaml_str(TINY_ROBOT, "r.yaml").expect("valid");
    let wss = cur.workspaces().expect("workspaces");
    let seeds: Vec<u64> = wss.iter().map(|w| w.seed).collect();
    assert_eq!(seeds, [2100000, 3100000, 2100001, 3100001]);
    let p = Params::paper(200, 1);
    let walls = reflex_nav::experiments::evaluate_robot::spec(&p, "walls");
    let drawn = robot_world::for_seed(&walls, 3100000).workspace;
    assert_eq!(wss[1].workspace, drawn.grown_by(0.2));
    assert!(wss[1].workspace.segments.len() > drawn.solids.len() * 4 + 4);
    assert!(wss[1].workspace.segments.iter().all(|s| s.radius == 0.2));
    let file = tmp("tiny-robot.yaml");
    std::fs::write(&file, TINY_ROBOT).expect("write curriculum");
    let out = tmp("tiny-robot-model.yaml");
    let ra = train(&file, &out, "1");
    let ba = std::fs::read(&out).expect("a model");
    let rb = train(&file, &out, "2");
    assert!(ra.status.code().is_some_and(|c| c == 0 || c == 2), "{ra:?}");
    assert_eq!(ra.stdout, rb.stdout, "the --json statistics differ");
    assert_eq!(Some(ba), std::fs::read(&out).ok(), "model bytes differ");
    let mut m = Model::load(&out).expect("model loads");
    let st = m.training.curriculum.clone().expect("statistics");
    assert_eq!(st.robot_world_seeds, [[2100000, 2], [3100000, 2]]);
    assert_eq!((st.workspace_seeds, st.memory.starts), (None, 4));
    assert!(evaluate::check_seeds(&p, &m).is_ok());
    if let Some(c) = m.training.curriculum.as_mut() {
        c.robot_world_seeds = vec![[2999990, 20]];
    }
    let e = evaluate::check_seeds(&p, &m).err().map(|e| e.to_string());
    assert!(e.is_some_and(|e| e.contains("robot-world seeds")));
    let m = refused(&format!("{TINY_ROBOT}body_radius: 0.3\n"));
    assert!(m.contains("robot_worlds.body"), "two bodies: {m}");
    let m = refused(&TINY_ROBOT.replace("  body: 0.2", "  body: 0.2\n  lidar: 1"));
    assert!(m.contains("lidar"), "{m}");
    let m = refused(&TINY_ROBOT.replace("seeds: [3100000, 2]", "seeds: [3100000, 0]"));
    assert!(m.contains("robot_worlds.kinds.seeds"), "{m}");
    assert!(refused(&format!("{TINY_ROBOT}body_radius: 0.2\n")).is_empty());
    // The shipped robot model was trained on its curriculum's seeds, none of them evaluated.
    let robot = Model::load(&root().join("config/models/robot.yaml")).expect("robot model");
    let cur = Curriculum::load(&root().join("config/curriculum/robot.yaml")).expect("loads");
    let st = robot.training.curriculum.as_ref().expect("statistics");
    let want: Vec<[u64; 2]> = cur.robot_worlds.iter().flat_map(|r| r.seeds()).collect();
    assert_eq!(st.robot_world_seeds, want);
    assert!(evaluate::check_seeds(&p, &robot).is_ok());
}
