//! `reflex-nav demo`: the node and the simulator on loopback DDS, with no arguments and no
//! ROS install: the shipped model drives the simulated robot in the paper's workspace from
//! several starts; a table and SVG figures say what happened (SPEC §3).

use anyhow::{Context, Result, bail};
use clap::Args;
use reflex_nav::pathfinder::paths::Outcome;
use reflex_nav::ros::demo::{DemoOptions, DemoReport, run_demo};
use reflex_nav::ros::demo_report::PathFinderAlone;
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::planner::PlannerParams;
use reflex_nav::world::workspace::Workspace;
use ros2_client::log::LogLevel;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const PAPER_YAML: &str = include_str!("../../config/workspaces/paper.yaml");
const MAZE_YAML: &str = include_str!("../../config/workspaces/maze.yaml");
const DYNAMIC_YAML: &str = include_str!("../../config/workspaces/dynamic.yaml");
const MOVING_GOAL_YAML: &str = include_str!("../../config/workspaces/moving_goal.yaml");
const DEFAULT_MODEL_YAML: &str = include_str!("../../config/models/general.yaml");

/// The paper's starts the demo shows by default: §5.1's (3, 3) and four of §5.2's.
pub const DEFAULT_STARTS: [[f64; 2]; 5] =
    [[3.0, 3.0], [1.0, 9.0], [9.0, 1.0], [2.0, 8.0], [4.5, 4.5]];

#[derive(Args, Debug)]
pub struct DemoArgs {
    /// The maze-like workspace (config/workspaces/maze.yaml), reached through the global
    /// planner's subgoals (§6 hybrid).
    #[arg(long, conflicts_with = "dynamic")]
    maze: bool,
    /// Moving obstacles (Fig. 14A, config/workspaces/dynamic.yaml).
    #[arg(long, conflicts_with = "moving_goal")]
    dynamic: bool,
    /// A moving goal (Fig. 14B, config/workspaces/moving_goal.yaml).
    #[arg(long, conflicts_with = "maze")]
    moving_goal: bool,
    /// Switch the node to on-line learning (~/set_learning) first: stochastic units and
    /// the AS rule with the critic; a collision stops the robot.
    #[arg(long)]
    learning: bool,
    /// The node on TF and a laser scan (pose_source tf, obstacle_source scan): the
    /// simulator publishes /tf_static, /tf and a LaserScan, no pose and no obstacles.
    #[arg(long)]
    scan: bool,
    /// Run the starts this many times in turn (with --learning: learning goes on).
    #[arg(long, default_value_t = 1)]
    rounds: usize,
    /// With --learning: the node's online_relearn_steps, steps of re-learning from a start
    /// where the best model failed, in its simulation of the obstacles it perceived (0: the
    /// on-line rule alone).
    #[arg(long, default_value_t = 50_000)]
    relearn_steps: u64,
    /// Another workspace file instead.
    #[arg(long, conflicts_with_all = ["maze", "dynamic", "moving_goal"])]
    workspace: Option<PathBuf>,
    /// Starts "X,Y;X,Y;..." (default: the paper's (3,3) (1,9) (9,1) (2,8) (4.5,4.5); the
    /// workspace's training starts with --maze).
    #[arg(long, allow_hyphen_values = true)]
    starts: Option<String>,
    /// Model file (default: config/models/general.yaml, the node's default model; built in when run outside the repository).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Directory for the figures and the JSON summary.
    #[arg(long, default_value = "target/demo")]
    out: PathBuf,
    /// The node's control rate (Hz).
    #[arg(long, default_value_t = 50.0)]
    rate: f64,
    /// Steps before a path counts as a timeout.
    #[arg(long, default_value_t = 500)]
    max_steps: usize,
    /// DDS domain (default: ROS_DOMAIN_ID, else 0).
    #[arg(long)]
    domain_id: Option<u16>,
    /// Record the run as a rosbag2 MCAP bag in this directory (default: OUT/<workspace>-bag,
    /// replaced on every run; a directory given here must not exist yet).
    #[arg(long, conflicts_with = "no_bag")]
    bag: Option<PathBuf>,
    /// Record no bags (neither the simulator's nor the node's log, OUT/<workspace>-node-log).
    #[arg(long)]
    no_bag: bool,
    /// Print the node's and the simulator's info logs.
    #[arg(long)]
    verbose: bool,
    /// Print the report as JSON instead of the table.
    #[arg(long)]
    json: bool,
}

fn parse_starts(s: &str) -> Result<Vec<Point>> {
    s.split(';')
        .filter(|t| !t.trim().is_empty())
        .map(|t| super::parse_point(t.trim()).map_err(anyhow::Error::msg))
        .collect()
}

/// The demo's model: `--model`, else the node's default (general) one, built in when run
/// from outside the repository.
fn load_model(path: Option<&Path>) -> Result<(Model, PathBuf)> {
    let (default, text) = (DEFAULT_MODEL, DEFAULT_MODEL_YAML);
    let p = path.map_or_else(|| PathBuf::from(default), Path::to_path_buf);
    if path.is_none() && !p.exists() {
        // Run from outside the repository: the default model is built in.
        let m = Model::from_yaml_str(text, &p).context("the built-in model")?;
        return Ok((m, p));
    }
    Ok((Model::load(&p).context("loading the model")?, p))
}

fn outcome_name(o: Outcome) -> &'static str {
    match o {
        Outcome::Goal => "goal",
        Outcome::Collision => "collision",
        Outcome::Timeout => "timeout",
    }
}

pub fn main(a: DemoArgs) -> Result<ExitCode> {
    let (ws, name) = demo_workspace(&a)?;
    let (o, stem) = demo_options(&a, &ws, name)?;
    if !a.json {
        eprintln!(
            "reflex-nav demo: node + simulator on DDS domain {}, workspace {name}, {} start(s){}{} ...",
            o.domain_id,
            o.starts.len(),
            if a.maze { ", planner subgoals" } else { "" },
            if a.learning { ", on-line learning" } else { "" },
        );
        if a.scan {
            eprintln!("  the node on TF (map -> odom -> base_link) and a 720-beam laser scan");
        }
    }
    let r = run_demo(&o)?;
    // What learning left: the saved model's own paths (no shield) beside the first model's.
    let alone = r.path_finder_alone(&o).context("loading the saved model")?;
    let model_name = o.model_path.file_name().map_or_else(
        || o.model_path.display().to_string(),
        |f| f.to_string_lossy().into_owned(),
    );
    let title = format!(
        "demo: {name}, {model_name}{}",
        if a.learning { ", learning" } else { "" }
    );
    let svg_path = a.out.join(format!("{stem}.svg"));
    let fig = r.figure(&title, &ws);
    reflex_nav::training::model::write_atomically(&svg_path, fig.render().as_bytes())
        .with_context(|| format!("writing {}", svg_path.display()))?;
    let json = report_json(&a, name, &o, &r, alone.as_ref(), &svg_path);
    let json_path = a.out.join(format!("{stem}.json"));
    reflex_nav::training::model::write_atomically(&json_path, format!("{json:#}\n").as_bytes())
        .with_context(|| format!("writing {}", json_path.display()))?;
    if a.json {
        println!("{json}");
    } else {
        print_report(&a, &o, &r, alone.as_ref(), [&svg_path, &json_path]);
    }
    Ok(ExitCode::SUCCESS)
}

/// The workspace the flags name, and its name in file names and titles.
fn demo_workspace(a: &DemoArgs) -> Result<(Workspace, &'static str)> {
    Ok(match (&a.workspace, a.maze, a.dynamic) {
        _ if a.moving_goal => (
            Workspace::from_yaml_str(MOVING_GOAL_YAML, "config/workspaces/moving_goal.yaml")?,
            "moving_goal",
        ),
        (Some(p), _, _) => (
            Workspace::load(p).context("loading workspace")?,
            "workspace",
        ),
        (None, true, _) => (
            Workspace::from_yaml_str(MAZE_YAML, "config/workspaces/maze.yaml")?,
            "maze",
        ),
        (None, _, true) => (
            Workspace::from_yaml_str(DYNAMIC_YAML, "config/workspaces/dynamic.yaml")?,
            "dynamic",
        ),
        _ => (
            Workspace::from_yaml_str(PAPER_YAML, "config/workspaces/paper.yaml")?,
            "paper",
        ),
    })
}

/// The demo's options from the flags (starts checked, model loaded, the previous run's
/// default bags removed), and the stem of its output files.
fn demo_options(a: &DemoArgs, ws: &Workspace, name: &str) -> Result<(DemoOptions, String)> {
    let starts = match &a.starts {
        Some(s) => parse_starts(s)?,
        None if a.maze || a.workspace.is_some() => ws.training_starts.clone(),
        None => DEFAULT_STARTS
            .iter()
            .map(|p| Point::new(p[0], p[1]))
            .collect(),
    };
    if starts.is_empty() {
        bail!("no starts: give --starts X,Y;X,Y");
    }
    for s in &starts {
        super::check_start(ws, *s, "start")?;
    }
    anyhow::ensure!(a.rate.is_finite() && a.rate > 0.0, "--rate must be > 0");
    let (model, model_path) = load_model(a.model.as_deref())?;
    let domain_id = match a.domain_id {
        Some(d) => d,
        None => super::node::domain_id()?,
    };
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let mut o = DemoOptions::new(ws.clone(), starts, model, model_path);
    o.domain_id = domain_id;
    o.planner = a.maze.then(PlannerParams::default);
    o.learning = a.learning;
    o.relearn_steps = if a.learning { a.relearn_steps } else { 0 };
    o.scan = a.scan;
    o.control_rate_hz = a.rate;
    o.max_steps = a.max_steps;
    o.rounds = a.rounds;
    o.log_level = if a.verbose {
        LogLevel::Info
    } else {
        LogLevel::Warn
    };
    o.save_model_path = Some(a.out.join("learned.yaml"));
    let stem = if a.learning {
        format!("{name}-learning")
    } else if a.scan {
        format!("{name}-scan")
    } else {
        name.to_string()
    };
    // The default bags are the demo's own output: the previous run's go.
    let fresh = |d: PathBuf| -> Result<PathBuf> {
        if d.exists() {
            std::fs::remove_dir_all(&d)
                .with_context(|| format!("removing the previous {}", d.display()))?;
        }
        Ok(d)
    };
    o.bag_dir = match (&a.bag, a.no_bag) {
        (_, true) => None,
        (Some(b), _) => Some(b.clone()),
        (None, false) => Some(fresh(a.out.join(format!("{stem}-bag")))?),
    };
    if !a.no_bag {
        o.node_log = Some(fresh(a.out.join(format!("{stem}-node-log")))?);
    }
    Ok((o, stem))
}

/// The demo's report as JSON (written beside the figure; `--json` prints it).
fn report_json(
    a: &DemoArgs,
    name: &str,
    o: &DemoOptions,
    r: &DemoReport,
    alone: Option<&PathFinderAlone>,
    svg_path: &Path,
) -> serde_json::Value {
    serde_json::json!({
        "workspace": name,
        "learning": a.learning,
        "learning_answer": r.learning_answer,
        "saved_model": r.saved_model,
        "bag": r.bag.as_ref().map(|b| serde_json::json!({
            "dir": b.dir,
            "messages": b.messages,
            "topics": b.topics,
            "skipped": b.skipped,
        })),
        "episodes_s": r.episodes_s,
        "total_s": r.total_s,
        "figure": svg_path,
        "rounds": r.rounds(o.starts.len()).iter().map(|t| serde_json::json!({
            "round": t.round,
            "episodes": t.episodes,
            "goals": t.goals,
            "collisions": t.collisions,
            "exploring_episodes": t.exploring,
            "exploration_collisions": t.exploration_collisions,
            "shield_steps": t.shield_steps,
            "shield_holds": t.shield_holds,
            "shielded_exploring_episodes": t.shielded_exploring,
        })).collect::<Vec<_>>(),
        "path_finder_alone": alone.map(|pf| serde_json::json!({
            "starts": o.starts.len(),
            "start_model": {"goals": pf.start_model.goals, "qo_paths": pf.start_model.qo_paths},
            "saved_model": {"goals": pf.saved_model.goals, "qo_paths": pf.saved_model.qo_paths},
        })),
        "episodes": r.episodes.iter().enumerate().map(|(i, e)| serde_json::json!({
            "round": 1 + i / o.starts.len(),
            "start": [e.start.x, e.start.y],
            "outcome": outcome_name(e.outcome),
            "steps": e.steps,
            "length": e.length,
            "straight": e.straight,
            "length_ratio": e.length_ratio(),
            "min_clearance": e.min_clearance,
            "waypoints": e.waypoints.len(),
            "exploring_steps": e.exploring_steps,
            "shield_steps": e.shield_steps,
            "shield_holds": e.shield_holds,
            "path": e.path.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

/// The episodes' table, the learning rounds and where the outputs went, for a terminal.
fn print_report(
    a: &DemoArgs,
    o: &DemoOptions,
    r: &DemoReport,
    alone: Option<&PathFinderAlone>,
    [svg_path, json_path]: [&Path; 2],
) {
    println!(
        "{:<5} {:<12} {:<10} {:>6} {:>9} {:>10} {:>10}{}",
        "round",
        "start",
        "outcome",
        "steps",
        "length",
        "length/d",
        "min clear",
        if a.learning { "  exploring" } else { "" }
    );
    for (i, e) in r.episodes.iter().enumerate() {
        println!(
            "{:<5} {:<12} {:<10} {:>6} {:>9.3} {:>10.3} {:>10.3}{}",
            1 + i / o.starts.len(),
            format!("({}, {})", e.start.x, e.start.y),
            outcome_name(e.outcome),
            e.steps,
            e.length,
            e.length_ratio(),
            e.min_clearance,
            match (a.learning, e.exploring_steps > 0) {
                (false, _) => "",
                (true, true) => "  yes",
                (true, false) => "  no",
            }
        );
    }
    if a.learning {
        println!(
            "round  goals  collisions  exploring  exploration collisions  \
                 shield: steps  holds  exploring episodes"
        );
        for t in r.rounds(o.starts.len()) {
            println!(
                "{:<6} {:>2}/{:<3} {:>10} {:>10} {:>23} {:>14} {:>6} {:>19}",
                t.round,
                t.goals,
                t.episodes,
                t.collisions,
                t.exploring,
                t.exploration_collisions,
                t.shield_steps,
                t.shield_holds,
                t.shielded_exploring
            );
        }
    }
    if let Some(pf) = alone {
        println!(
            "the path-finder alone (core simulator, no shield) from these {} starts: \
                 the model it started from {} goals, {} qo-paths; the saved model {} goals, {} qo-paths",
            o.starts.len(),
            pf.start_model.goals,
            pf.start_model.qo_paths,
            pf.saved_model.goals,
            pf.saved_model.qo_paths
        );
    }
    let reached = r.reached();
    if let Some(ans) = &r.learning_answer {
        println!("~/set_learning: {ans}");
    }
    if let Some(p) = &r.saved_model {
        println!("~/save_model: wrote {p}");
    }
    if let Some(b) = &r.bag {
        println!(
            "bag: {} ({} messages on {} topics; `ros2 bag info` / Foxglove open it)",
            b.dir.display(),
            b.messages,
            b.topics.len()
        );
        for why in &b.skipped {
            println!("bag: not recorded: {why}");
        }
    }
    if let Some(l) = &o.node_log {
        println!("node log: {} (the node's log_path bag)", l.display());
    }
    println!(
        "{reached}/{} reached the goal; episodes {:.2} s, total {:.2} s; figure {}, data {}",
        r.episodes.len(),
        r.episodes_s,
        r.total_s,
        svg_path.display(),
        json_path.display()
    );
}
