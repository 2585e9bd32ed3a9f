//! `reflex-nav run`: a model's deterministic path from a start (SPEC.md §3).

use anyhow::{Context, Result};
use clap::Args;
use reflex_nav::pathfinder::paths::run_path;
use reflex_nav::training::model::Model;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct RunArgs {
    /// Model file (default: the shipped model).
    #[arg(long, default_value = reflex_nav::training::model::PAPER_MODEL)]
    model: PathBuf,
    /// Workspace file (YAML).
    #[arg(long, default_value = "config/workspaces/paper.yaml")]
    workspace: PathBuf,
    /// Start X,Y.
    #[arg(long, value_parser = super::parse_point, allow_hyphen_values = true)]
    start: Point,
    /// Goal X,Y (default: the workspace's).
    #[arg(long, value_parser = super::parse_point, allow_hyphen_values = true)]
    goal: Option<Point>,
    /// Steps before the path is cut off (default: the model's max_path_steps).
    #[arg(long)]
    max_steps: Option<usize>,
    /// Print the path as JSON.
    #[arg(long)]
    json: bool,
}

pub fn main(a: RunArgs) -> Result<ExitCode> {
    let model = Model::load(&a.model)?;
    let mut ws = Workspace::load(&a.workspace).context("loading workspace")?;
    if let Some(g) = a.goal {
        super::check_start(&ws, g, "goal")?;
        ws.goal = g;
    }
    super::check_start(&ws, a.start, "start")?;
    let agent = model.to_agent();
    let max = a
        .max_steps
        .unwrap_or(model.constants.strategy.max_path_steps);
    let p = run_path(&agent, &ws, a.start, max);
    if a.json {
        let v = serde_json::json!({
            "path": p.points.iter().map(|q| [q.x, q.y]).collect::<Vec<_>>(),
            "outcome": p.outcome,
            "length": p.length,
            "min_clearance": p.min_clearance,
        });
        println!("{v}");
    } else {
        let d = p.start_distance;
        let c = &model.constants.criteria;
        println!(
            "outcome {:?}: {} steps, length {:.3} ({:.3} x straight line), min clearance {:.3}, qo {}",
            p.outcome,
            p.steps,
            p.length,
            p.length / d,
            p.min_clearance,
            p.qo(c)
        );
    }
    Ok(ExitCode::SUCCESS)
}
