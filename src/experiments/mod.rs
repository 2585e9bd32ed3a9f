//! The paper's experiments (§5: Tables 3–7, Figs. 6–14) and an evaluation beyond it, as pure
//! functions from parameters to [`Report`]s (JSON, Markdown, CSV and SVG text). No file I/O:
//! the CLI (`reflex-nav experiment`) writes what they return.
//!
//! Runs go in parallel over rayon's pool; run `i` draws from `rng::seeded(derive_seed(seed,
//! i))` and results are collected in run order, so every report is the same bit for bit
//! whatever the number of threads (D14).

pub mod controllers;
pub mod demo;
pub mod dynamic;
pub mod evaluate;
pub mod evaluate_drive;
pub mod evaluate_robot;
pub mod generalization;
pub mod maps;
pub mod noise;
pub mod pick;
pub mod principles;
pub mod results;
pub mod settings;
pub mod shard;
pub mod stats;
pub mod table3;

use crate::pathfinder::constants::Constants;
use crate::rng::{Rng, derive_seed, seeded};
use crate::world::workspace::Workspace;
use rayon::prelude::*;
pub use settings::Settings;
use std::sync::Arc;

/// A progress callback: called with the number of units of work just finished (from any
/// thread).
pub type Ticker<'a> = &'a (dyn Fn(u64) + Sync);

/// No progress display.
pub fn no_ticks(_: u64) {}

/// What every experiment is given.
#[derive(Clone, Debug)]
pub struct Params {
    /// Repetitions (each its own seed); what a "run" is depends on the experiment.
    pub runs: usize,
    pub seed: u64,
    pub constants: Constants,
    pub workspace: Workspace,
    pub settings: Settings,
    /// Which jobs are computed here (all, one shard's, or none: replayed from partials).
    pub jobs: Arc<shard::Jobs>,
}

impl Params {
    /// The paper's constants and workspace, the shipped settings.
    pub fn paper(runs: usize, seed: u64) -> Params {
        Params {
            runs,
            seed,
            constants: Constants::paper(),
            workspace: Workspace::paper(),
            settings: Settings::default_file(),
            jobs: Arc::new(shard::Jobs::all()),
        }
    }

    /// The generator of run `index` of stream `stream` (streams keep sub-experiments apart).
    pub fn rng(&self, stream: u64, index: usize) -> Rng {
        seeded(derive_seed(derive_seed(self.seed, stream), index as u64))
    }
}

/// A file an experiment produces, by name (relative to the output directory).
#[derive(Clone, Debug, PartialEq)]
pub struct OutFile {
    pub name: String,
    pub contents: String,
}

/// What an experiment returns.
#[derive(Clone, Debug)]
pub struct Report {
    /// The experiment's name (`table3`, `fig6`, ...).
    pub name: String,
    /// The machine-readable result (what `--json` prints).
    pub json: serde_json::Value,
    /// A Markdown section; figures are referenced as `{dir}/NAME.svg`, `{dir}` being
    /// replaced by the directory the files are written to, relative to the Markdown file.
    pub markdown: String,
    /// CSV tables and SVG figures.
    pub files: Vec<OutFile>,
}

impl Report {
    /// The Markdown with `{dir}` replaced.
    pub fn markdown_in(&self, dir: &str) -> String {
        self.markdown.replace("{dir}", dir)
    }
}

/// Runs `f(i, rng_i)` for i in 0..n in parallel and returns the results in run order.
pub fn par_runs<T: Send>(
    p: &Params,
    stream: u64,
    n: usize,
    tick: Ticker<'_>,
    f: impl Fn(usize, &mut Rng) -> T + Sync,
) -> Vec<T> {
    (0..n)
        .into_par_iter()
        .map(|i| {
            let mut rng = p.rng(stream, i);
            let r = f(i, &mut rng);
            tick(1);
            r
        })
        .collect()
}

/// [`par_runs`] for results that can be recorded: shardable (`--shard`, [`shard::run_jobs`];
/// run i is job i of batch `runs{stream}`).
pub fn par_runs_sharded<T>(
    p: &Params,
    stream: u64,
    n: usize,
    tick: Ticker<'_>,
    f: impl Fn(usize, &mut Rng) -> T + Sync,
) -> Vec<T>
where
    T: Send + Clone + serde::Serialize + serde::de::DeserializeOwned,
{
    shard::run_jobs(&p.jobs, &format!("runs{stream}"), n, &|_| 0.0, &|i| {
        let mut rng = p.rng(stream, i);
        let r = f(i, &mut rng);
        tick(1);
        r
    })
}

/// Formats a number for tables: integers without decimals, others with `digits`.
pub fn fmt_num(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        "–".into()
    } else {
        format!("{x:.digits$}")
    }
}

/// ours / paper, or "–" when the paper gives none.
pub fn ratio(ours: f64, paper: Option<f64>) -> String {
    match paper {
        Some(p) if p != 0.0 => format!("{:.2}", ours / p),
        _ => "–".into(),
    }
}
