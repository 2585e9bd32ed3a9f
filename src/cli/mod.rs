//! Command-line front end: argument parsing and the thin glue from arguments to the core.

mod bags;
mod demo;
mod encode;
mod experiment;
mod node;
mod play;
mod replay;
mod run;
mod sim;
mod train;
mod train_curriculum;
mod train_progress;
mod train_seeds;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::world::geometry::Point;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// reflex-nav: learned reactive navigation (Millán & Torras 1992) for ROS 2.
#[derive(Parser, Debug)]
#[command(name = "reflex-nav", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Encode scenes read as JSON Lines on stdin into the five input signals (and z).
    Encode(encode::EncodeArgs),
    /// Train a path-finder on a workspace and write a model file.
    Train(train::TrainArgs),
    /// Run a model from a start and print its path.
    Run(run::RunArgs),
    /// Reproduce a table or figure of the paper, or evaluate beyond it (SPEC.md §5).
    Experiment(experiment::ExperimentArgs),
    /// The ROS 2 node (SPEC §4): `reflex-nav node --ros-args ...`.
    Node(node::NodeArgs),
    /// Replay a bag: offline through the node's logic (--out), or over DDS (--publish).
    Replay(replay::ReplayArgs),
    /// Regenerate the sample bags (bags/README.md) from simulated runs.
    Bags(bags::BagsArgs),
    /// A simulated robot world on the node's topics: `reflex-nav sim --workspace FILE`.
    Sim(sim::SimArgs),
    /// The node and the simulator on loopback DDS: figures and a table of what happened.
    Demo(demo::DemoArgs),
}

pub fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        Command::Encode(a) => encode::main(a),
        Command::Train(a) => train::main(a),
        Command::Run(a) => run::main(a),
        Command::Experiment(a) => experiment::main(a),
        Command::Node(a) => node::main(a),
        Command::Replay(a) => replay::main(a),
        Command::Bags(a) => bags::main(a),
        Command::Sim(a) => sim::main(a),
        Command::Demo(a) => demo::main(a),
    }
}

/// Parses `X,Y`.
pub fn parse_point(s: &str) -> Result<Point, String> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| format!("`{s}`: expected X,Y"))?;
    let x: f64 = x.trim().parse().map_err(|_| format!("`{s}`: bad X"))?;
    let y: f64 = y.trim().parse().map_err(|_| format!("`{s}`: bad Y"))?;
    if !(x.is_finite() && y.is_finite()) {
        return Err(format!("`{s}`: coordinates must be finite"));
    }
    Ok(Point::new(x, y))
}

/// The constants from `--constants FILE`, or the paper's.
pub fn load_constants(path: Option<&Path>) -> Result<Constants> {
    match path {
        Some(p) => Constants::load(p).context("loading constants"),
        None => Ok(Constants::paper()),
    }
}

/// Checks that a point lies inside the workspace's room and outside its obstacles.
pub fn check_start(
    ws: &reflex_nav::world::workspace::Workspace,
    p: Point,
    what: &str,
) -> Result<()> {
    if !ws.room.contains(p) {
        bail!("{what} ({}, {}) is outside the room", p.x, p.y);
    }
    if let Some(i) = ws.obstacles.iter().position(|o| o.contains(p)) {
        bail!("{what} ({}, {}) is inside obstacle {i}", p.x, p.y);
    }
    Ok(())
}

/// `--out` default directory creation.
/// The files named by `paths`: a file as given, a directory as its files whose names
/// `keep` accepts, sorted by name (the inputs of `experiment merge` and `train --pick`).
pub fn files_in(paths: &[PathBuf], keep: impl Fn(&str) -> bool) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for p in paths {
        if !p.is_dir() {
            files.push(p.clone());
            continue;
        }
        let mut here: Vec<PathBuf> = std::fs::read_dir(p)
            .with_context(|| format!("reading {}", p.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|f| f.file_name().and_then(|n| n.to_str()).is_some_and(&keep))
            .collect();
        here.sort();
        files.extend(here);
    }
    Ok(files)
}

pub fn ensure_parent(path: &Path) -> Result<()> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    Ok(())
}

#[allow(dead_code)]
pub fn default_model() -> PathBuf {
    PathBuf::from(reflex_nav::training::model::PAPER_MODEL)
}
