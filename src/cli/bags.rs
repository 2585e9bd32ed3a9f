//! `reflex-nav bags --out DIR`: regenerates the sample bags of `bags/` (bags/README.md) from
//! simulated runs recorded as the node logs them (`ros::sim::recording`).

use anyhow::{Context, Result};
use clap::Args;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::sim::recording::{self, SimRun};
use reflex_nav::training::model::PAPER_MODEL;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct BagsArgs {
    /// Directory to write the sample bags into (each bag a new subdirectory).
    #[arg(long, default_value = "bags")]
    out: PathBuf,
    /// Only the samples whose name contains this.
    #[arg(long)]
    only: Option<String>,
}

/// The sample bags: (name, run, on-line learning).
pub fn samples(root: &Path) -> Result<Vec<(String, SimRun, bool)>> {
    let paper = Workspace::paper();
    let maze = Workspace::load(&root.join("config/workspaces/maze.yaml"))
        .context("loading config/workspaces/maze.yaml")?;
    let run = |ws: &Workspace, x: f64, y: f64, planner: bool| SimRun {
        workspace: ws.clone(),
        start: Point::new(x, y),
        use_planner: planner,
        max_steps: 400,
    };
    let mut dynamic = paper.clone();
    dynamic.obstacles[0].velocity = Point::new(0.02, -0.01);
    dynamic.obstacles[1].velocity = Point::new(-0.015, 0.0);
    dynamic.obstacles[2].velocity = Point::new(0.0, 0.02);
    Ok(vec![
        ("paper_from_1_2".into(), run(&paper, 1.0, 2.0, false), false),
        ("paper_from_3_3".into(), run(&paper, 3.0, 3.0, false), false),
        ("paper_from_1_9".into(), run(&paper, 1.0, 9.0, false), false),
        ("paper_from_9_1".into(), run(&paper, 9.0, 1.0, false), false),
        (
            "dynamic_from_1_2".into(),
            run(&dynamic, 1.0, 2.0, false),
            false,
        ),
        (
            "maze_subgoals_from_1_5_5".into(),
            run(&maze, 1.5, 5.0, true),
            false,
        ),
        (
            "paper_learning_from_4_5_4_5".into(),
            run(&paper, 4.5, 4.5, false),
            true,
        ),
    ])
}

/// The node's parameters for the samples: 10 Hz, the shipped model; with `learning`, on-line
/// learning from seed 7. The samples show the path-finder's own steps, so the safety shield
/// (on by default in the node) is off: it holds the robot in `dynamic_from_1_2`, where it does
/// not extrapolate the obstacles' velocities.
pub fn sample_params(learning: bool) -> NodeParams {
    NodeParams {
        control_rate_hz: 10.0,
        max_speed: 5.0,
        learning,
        seed: if learning { 7 } else { 0 },
        safety_shield: false,
        // The samples are driven by the paper model: their metadata must say so, or a
        // replay without --model would run the node's default (general) model.
        model_path: PathBuf::from(PAPER_MODEL),
        ..NodeParams::default()
    }
}

pub fn main(a: BagsArgs) -> Result<ExitCode> {
    let root = Path::new(".");
    let model = super::node::load_model(Path::new(PAPER_MODEL))?;
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    for (name, run, learning) in samples(root)? {
        if a.only.as_ref().is_some_and(|o| !name.contains(o.as_str())) {
            continue;
        }
        let dir = a.out.join(&name);
        if dir.exists() {
            std::fs::remove_dir_all(&dir).with_context(|| format!("removing {}", dir.display()))?;
        }
        let s = recording::record(&run, sample_params(learning), model.clone(), &dir)
            .with_context(|| format!("recording {name}"))?;
        println!(
            "{name}: {} steps, {}, {} waypoints, {} messages, {} dropped",
            s.steps, s.outcome, s.waypoints, s.messages, s.dropped
        );
    }
    Ok(ExitCode::SUCCESS)
}
