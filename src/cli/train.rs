//! `reflex-nav train`: §5.1's single-start search (`--start`) or §5.2's incremental training.

use super::train_progress::{Bar, recorded_command};
use anyhow::{Context, Result};
use clap::Args;
use reflex_nav::pathfinder::agent::Agent;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::network::Principle;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng::{Rng, seeded};
use reflex_nav::training::model::{Model, TrainingRecord};
use reflex_nav::training::trainer::{
    IncrementalOptions, IncrementalStats, train_incremental, train_single_start,
};
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct TrainArgs {
    /// Workspace file (YAML).
    #[arg(long, default_value = "config/workspaces/paper.yaml")]
    workspace: PathBuf,
    /// AS-rule version B,E (baseline eq. 17, eligibility eq. 24); default: the constants
    /// file's `strategy.version` (4,5).
    #[arg(long)]
    version: Option<Version>,
    /// Seed of the run's generator.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// §5.1: learn a stable qo-path from this start only (two-layer step generator).
    #[arg(long, value_parser = super::parse_point, allow_hyphen_values = true)]
    start: Option<Point>,
    /// §5.2.2: hidden-layer principle, EH or MF.
    #[arg(long, default_value = "eh", value_parser = ["eh", "mf"])]
    principle: String,
    /// §5.2: stop after the two-layer phase (Fig. 6's first path-finder).
    #[arg(long)]
    first_phase_only: bool,
    /// Constants file (default: the paper's).
    #[arg(long)]
    constants: Option<PathBuf>,
    /// Where to write the model.
    #[arg(long)]
    out: PathBuf,
    /// Print the training statistics as JSON.
    #[arg(long)]
    json: bool,
    /// Beyond the paper: train one path-finder over the workspaces of this curriculum file
    /// (config/curriculum/*.yaml); --version overrides the file's.
    #[arg(long, conflicts_with_all = ["start", "first_phase_only", "workspace"])]
    curriculum: Option<PathBuf>,
    /// Worker threads for --curriculum (default: all cores). The model does not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// --curriculum: train every learning seed FIRST..FIRST+COUNT-1 in place of the file's,
    /// each model written to --out (a directory) as curriculum-seed-S.yaml.
    #[arg(long, value_name = "FIRST,COUNT", requires = "curriculum",
          value_parser = super::train_seeds::parse_seeds)]
    seeds: Option<[u64; 2]>,
    /// With --seeds: train only shard K of N (seed j, counted from 0, is shard j mod N's).
    #[arg(long, value_name = "K/N", requires = "seeds")]
    shard: Option<reflex_nav::experiments::shard::Shard>,
    /// --curriculum: of the models in these directories (curriculum-seed-*.yaml, or files),
    /// copy to --out the one with the best success on held-out validation workspaces (then
    /// SPL, fewer collisions, the lower seed); nothing is trained.
    #[arg(long, num_args = 1.., value_name = "DIR", requires = "curriculum",
          conflicts_with = "seeds")]
    pick: Vec<PathBuf>,
    /// With --pick: the validation workspace seeds FIRST,COUNT of `evaluate`'s generator
    /// (disjoint from the training and evaluation seeds).
    #[arg(long, value_name = "FIRST,COUNT", default_value = "500000,200",
          value_parser = super::train_seeds::parse_seeds)]
    validation: [u64; 2],
}

pub fn main(a: TrainArgs) -> Result<ExitCode> {
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("setting up the thread pool")?;
    }
    let constants = super::load_constants(a.constants.as_deref())?;
    if let Some(file) = &a.curriculum {
        if !a.pick.is_empty() {
            return super::train_seeds::pick_main(&a.pick, &a.out, a.validation, a.json);
        }
        if let Some(seeds) = a.seeds {
            return super::train_seeds::train_seeds(
                file, &a.out, seeds, a.shard, a.version, constants,
            );
        }
        return super::train_curriculum::main(file, &a.out, a.version, a.json, constants);
    }
    let ws = Workspace::load(&a.workspace).context("loading workspace")?;
    let version = a.version.unwrap_or(constants.strategy.version);
    let mut rng = seeded(a.seed);
    let (agent, record, ok) = match a.start {
        Some(start) => {
            super::check_start(&ws, start, "start")?;
            single_start(&a, &ws, start, version, constants, &mut rng)?
        }
        None => incremental(&a, &ws, version, constants, &mut rng)?,
    };
    super::ensure_parent(&a.out)?;
    Model::from_agent(&agent, a.seed, record).save(&a.out)?;
    if !a.json {
        eprintln!("model written to {}", a.out.display());
    }
    Ok(if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}

/// A trained path-finder, what the model file records of its training, and whether the
/// training met its aim.
type Trained = (Agent, TrainingRecord, bool);

/// §5.1: a stable qo-path from one start.
fn single_start(
    a: &TrainArgs,
    ws: &Workspace,
    start: Point,
    version: Version,
    constants: Constants,
    rng: &mut Rng,
) -> Result<Trained> {
    let (agent, stats) = train_single_start(ws, start, version, constants, rng);
    if a.json {
        println!("{}", serde_json::to_string(&stats)?);
    } else {
        eprintln!(
            "stable qo-path from ({}, {}): {} after {} steps, {} paths, {} reinitialisations",
            start.x,
            start.y,
            if stats.success { "found" } else { "NOT found" },
            stats.steps,
            stats.paths,
            stats.reinitialisations
        );
    }
    let ok = stats.success;
    let rec = TrainingRecord {
        command: recorded_command(),
        workspace: ws.name.clone(),
        kind: "single-start".into(),
        single: Some(stats),
        incremental: None,
        curriculum: None,
    };
    Ok((agent, rec, ok))
}

/// §5.2: the incremental multi-start training, two-layer then with the hidden layer.
fn incremental(
    a: &TrainArgs,
    ws: &Workspace,
    version: Version,
    constants: Constants,
    rng: &mut Rng,
) -> Result<Trained> {
    let mut progress = Bar::spinner();
    let principle = if a.principle == "mf" {
        Principle::ModularFunctionality
    } else {
        Principle::ExtensionHomogeneity
    };
    let opts = IncrementalOptions {
        principle,
        first_phase_only: a.first_phase_only,
    };
    let (agent, stats) = train_incremental(ws, version, constants, opts, rng, &mut progress);
    progress.finish();
    if a.json {
        println!("{}", serde_json::to_string(&stats)?);
    } else {
        print_incremental(&stats);
    }
    let ok = stats.qo_starts > 0;
    let rec = TrainingRecord {
        command: recorded_command(),
        workspace: ws.name.clone(),
        kind: "incremental".into(),
        single: None,
        incremental: Some(stats),
        curriculum: None,
    };
    Ok((agent, rec, ok))
}

fn print_incremental(stats: &IncrementalStats) {
    eprintln!(
        "incremental training: {} steps (phase 1: {}), qo-paths from {} of {} training starts",
        stats.total_steps,
        stats.phase1_steps,
        stats.qo_starts,
        stats.starts.len()
    );
    for s in &stats.starts {
        eprintln!(
            "  ({:>4.1}, {:>4.1}) phase {} {:<10} {:>7} steps  qo {:<5} length {:.3} clearance {:.3}",
            s.start[0],
            s.start[1],
            s.phase,
            if s.obstructed { "obstructed" } else { "clear" },
            s.steps,
            s.qo,
            s.length,
            s.min_clearance
        );
    }
}
