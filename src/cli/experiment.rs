//! `reflex-nav experiment NAME`: reproduces a table or figure of the paper (SPEC.md §5), or
//! `evaluate`s beyond it, and writes Markdown, CSV, SVG and JSON. `all` runs every one and
//! writes docs/RESULTS.md.

use anyhow::{Context, Result, bail};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use reflex_nav::experiments::shard::{self, Jobs, PARTIAL_FORMAT, Partial, Shard};
use reflex_nav::experiments::{self as ex, Params, Report, Settings};
use reflex_nav::training::model::{Model, write_atomically};
use reflex_nav::world::workspace::Workspace;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::time::Instant;

/// The experiments, as named in SPEC.md §5 (plus `limits`, `evaluate` and `all`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Name {
    /// Table 3: mean steps to a stable qo-path, 25 versions (§5.1).
    Table3,
    /// Table 4: mean reinitialisations.
    Table4,
    /// Tables 6-7: standard deviations and significance degrees (eq. 41).
    Variance,
    /// D11: the nine best versions with several limit_of_iterations.
    Limits,
    /// Table 5: EH vs MF on a symmetric pair of obstructed starts (§5.2.2).
    Table5,
    /// Fig. 6: the first path-finder (paths and situation-action map).
    Fig6,
    /// Fig. 8: the EH and MF path-finders.
    Fig8,
    /// Fig. 9: the final path-finder (shipped model, or --train).
    Fig9,
    /// Fig. 10: 20% noise on the input signals (A) and on the sensory inputs (B).
    Noise,
    /// Figs. 11-13: new goals, more obstacles, both.
    Generalization,
    /// Fig. 14: obstacles moving north-west; the goal moving north-east.
    Dynamic,
    /// Beyond the paper: random non-maze-like workspaces, the general model vs a potential
    /// field and a sampling (DWA-kind) controller, with and without planner subgoals.
    Evaluate,
    /// Every experiment, and the RESULTS.md report.
    All,
    /// Tunes evaluate's baselines on the training curriculum's workspaces (--curriculum).
    Tune,
    /// Combine the partial results of `--shard K/N` runs (in the DIRs given after it) into
    /// exactly the unsharded run's output (docs/scale-out.md).
    Merge,
}

/// The experiments whose runs can be sharded.
const SHARDABLE: [Name; 12] = [
    Name::Table3,
    Name::Table4,
    Name::Variance,
    Name::Limits,
    Name::Table5,
    Name::Fig6,
    Name::Fig8,
    Name::Fig9,
    Name::Noise,
    Name::Generalization,
    Name::Dynamic,
    Name::Evaluate,
];

#[derive(Args, Debug)]
pub struct ExperimentArgs {
    /// Which experiment.
    #[arg(value_enum)]
    name: Name,
    /// Repetitions [default: 20 for table3, table4, variance, limits, fig6, noise and
    /// generalization; 100 for table5 and fig8 (the paper ran 5: over 5 runs the pair's
    /// share is known to ±18 points; fig8 draws run 0, the same for any count); 1 for fig9;
    /// 50 for dynamic; 200 for evaluate].
    #[arg(long)]
    runs: Option<usize>,
    /// Seed; run i of an experiment uses rng::derive_seed of it.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Directory for the Markdown, CSV, SVG and JSON files.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the result as JSON on stdout (otherwise Markdown).
    #[arg(long)]
    json: bool,
    /// Workspace file (default: the paper's).
    #[arg(long)]
    workspace: Option<PathBuf>,
    /// Constants file (default: the paper's).
    #[arg(long)]
    constants: Option<PathBuf>,
    /// Experiment settings file (default: config/experiments.yaml as shipped).
    #[arg(long)]
    settings: Option<PathBuf>,
    /// Trained path-finder for fig9, noise, generalization, dynamic, evaluate and tune
    /// [default: config/models/paper.yaml, for evaluate config/models/general.yaml, or the
    /// copies built into the binary outside the repository].
    #[arg(long)]
    model: Option<PathBuf>,
    /// fig9: train --runs path-finders (§5.2) instead of loading --model.
    #[arg(long)]
    train: bool,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// tune: the curriculum whose training workspaces the baselines are tuned on.
    #[arg(long, default_value = "config/curriculum/general.yaml")]
    curriculum: PathBuf,
    /// `all`: where to write the report (default: RESULTS.md beside --out's directory).
    #[arg(long)]
    report: Option<PathBuf>,
    /// Compute only shard K of N (0 <= K < N) of the runs (job j of each batch is shard
    /// j mod N's) and write the partial result NAME.shard-K-of-N.yaml to --out. For every
    /// experiment but `all` and `tune`.
    #[arg(long, value_name = "K/N")]
    shard: Option<Shard>,
    /// `merge`: directories (or files) holding the partial results of every shard.
    #[arg(value_name = "DIR")]
    partials: Vec<PathBuf>,
}

/// What an experiment is computed from: what a shard records and a merge re-runs with.
#[derive(Clone, Debug, PartialEq)]
struct RunArgs {
    name: Name,
    runs: usize,
    seed: u64,
    workspace: Option<PathBuf>,
    constants: Option<PathBuf>,
    settings: Option<PathBuf>,
    model: Option<PathBuf>,
    train: bool,
}

impl RunArgs {
    fn of(a: &ExperimentArgs) -> RunArgs {
        RunArgs {
            name: a.name,
            runs: a.runs.unwrap_or(default_runs(a.name)),
            seed: a.seed,
            workspace: a.workspace.clone(),
            constants: a.constants.clone(),
            settings: a.settings.clone(),
            model: a.model.clone(),
            train: a.train,
        }
    }

    fn to_map(&self) -> BTreeMap<String, String> {
        let path = |p: &Option<PathBuf>| {
            p.as_ref()
                .map_or(String::new(), |p| p.display().to_string())
        };
        BTreeMap::from([
            ("name".to_string(), name_str(self.name)),
            ("runs".to_string(), self.runs.to_string()),
            ("seed".to_string(), self.seed.to_string()),
            ("workspace".to_string(), path(&self.workspace)),
            ("constants".to_string(), path(&self.constants)),
            ("settings".to_string(), path(&self.settings)),
            ("model".to_string(), path(&self.model)),
            ("train".to_string(), self.train.to_string()),
        ])
    }

    fn from_map(m: &BTreeMap<String, String>) -> Result<RunArgs> {
        let get = |k: &str| {
            m.get(k)
                .with_context(|| format!("partial result lacks argument `{k}`"))
        };
        let path = |k: &str| -> Result<Option<PathBuf>> {
            Ok(Some(get(k)?).filter(|s| !s.is_empty()).map(PathBuf::from))
        };
        let name = Name::from_str(get("name")?, false)
            .map_err(|e| anyhow::anyhow!("partial result: experiment: {e}"))?;
        Ok(RunArgs {
            name,
            runs: get("runs")?.parse().context("partial result: runs")?,
            seed: get("seed")?.parse().context("partial result: seed")?,
            workspace: path("workspace")?,
            constants: path("constants")?,
            settings: path("settings")?,
            model: path("model")?,
            train: get("train")?.parse().context("partial result: train")?,
        })
    }
}

const ORDER: [Name; 12] = [
    Name::Table3,
    Name::Table4,
    Name::Variance,
    Name::Limits,
    Name::Table5,
    Name::Fig6,
    Name::Fig8,
    Name::Fig9,
    Name::Noise,
    Name::Generalization,
    Name::Dynamic,
    Name::Evaluate,
];

fn name_str(n: Name) -> String {
    n.to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default()
}

/// The default repetitions of each experiment.
fn default_runs(n: Name) -> usize {
    match n {
        Name::Table3 | Name::Table4 | Name::Variance | Name::Limits => 20,
        Name::Table5 | Name::Fig8 => 100,
        Name::Fig6 => 20,
        Name::Fig9 => 1,
        Name::Noise => 20,
        Name::Generalization => 20,
        Name::Dynamic => 50,
        Name::Evaluate => 200,
        Name::All | Name::Tune | Name::Merge => 0,
    }
}

fn bar(total: u64, what: &str) -> ProgressBar {
    let b = ProgressBar::new(total);
    b.set_style(
        ProgressStyle::with_template("{prefix:>14} [{bar:30}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    b.set_prefix(what.to_string());
    if !std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        b.set_draw_target(ProgressDrawTarget::hidden());
    }
    b
}

/// Everything that the experiments share, computed once when `all` needs it twice.
struct Cache {
    table3: Option<ex::table3::Grid>,
    principles: Option<ex::principles::Principles>,
}

struct Ctx {
    params: Params,
    model: Result<Model, String>,
    /// evaluate's model: --model, else config/models/general.yaml.
    general: Result<Model, String>,
    train: bool,
}

impl Ctx {
    fn model(&self) -> Result<&Model> {
        self.model.as_ref().map_err(|e| anyhow::anyhow!("{e}"))
    }

    fn general(&self) -> Result<&Model> {
        self.general.as_ref().map_err(|e| anyhow::anyhow!("{e}"))
    }
}

fn run_one(n: Name, ctx: &Ctx, runs: usize, cache: &mut Cache) -> Result<Vec<Report>> {
    let mut p = ctx.params.clone();
    p.runs = runs;
    if p.runs == 0 {
        bail!("--runs must be at least 1");
    }
    let label = name_str(n);
    let t3 = |cache: &mut Cache| -> ex::table3::Grid {
        if let Some(g) = cache
            .table3
            .as_ref()
            .filter(|g| g.cells.first().map(|c| c.runs) == Some(p.runs))
        {
            return g.clone();
        }
        let b = bar(25 * p.runs as u64, &label);
        let g = ex::table3::run_table3(&p, &|k| b.inc(k));
        b.finish_and_clear();
        cache.table3 = Some(g.clone());
        g
    };
    let pr = |cache: &mut Cache| -> ex::principles::Principles {
        if let Some(x) = cache.principles.as_ref().filter(|x| x.runs == p.runs) {
            return x.clone();
        }
        let b = bar(2 * p.runs as u64, &label);
        let x = ex::principles::run(&p, &|k| b.inc(k));
        b.finish_and_clear();
        cache.principles = Some(x.clone());
        x
    };
    let with_bar = |total: u64, f: &dyn Fn(ex::Ticker<'_>) -> Report| -> Report {
        let b = bar(total, &label);
        let r = f(&|k| b.inc(k));
        b.finish_and_clear();
        r
    };
    let runs64 = p.runs as u64;
    Ok(match n {
        Name::Table3 => vec![ex::table3::table3_report(&t3(cache))],
        Name::Table4 => vec![ex::table3::table4_report(&t3(cache))],
        Name::Variance => vec![ex::table3::variance_report(&t3(cache))],
        Name::Limits => {
            let b = bar(9 * runs64 * p.settings.limit_sweep.len() as u64, &label);
            let g = ex::table3::run_limit_sweep(&p, &|k| b.inc(k));
            b.finish_and_clear();
            vec![ex::table3::limits_report(&g)]
        }
        Name::Table5 => vec![ex::principles::table5_report(&pr(cache))],
        Name::Fig8 => vec![ex::principles::fig8_report(&pr(cache), &p)],
        Name::Fig6 => vec![with_bar(runs64, &|t| ex::maps::fig6(&p, t))],
        Name::Fig9 => {
            let model = if ctx.train { None } else { Some(ctx.model()?) };
            vec![with_bar(runs64, &|t| ex::maps::fig9(&p, model, t))]
        }
        Name::Noise => {
            let m = ctx.model()?;
            vec![with_bar(3 * runs64, &|t| ex::noise::run(&p, m, t))]
        }
        Name::Generalization => {
            let m = ctx.model()?;
            vec![with_bar(3 * runs64 + 3, &|t| {
                ex::generalization::run(&p, m, t)
            })]
        }
        Name::Dynamic => {
            let m = ctx.model()?;
            vec![with_bar(2 * runs64, &|t| ex::dynamic::run(&p, m, t))]
        }
        Name::Evaluate => {
            let m = ctx.general()?;
            ex::evaluate::check_seeds(&p, m)?;
            // The circles' episodes, then as many of each kind of robot world.
            vec![with_bar(3 * runs64, &|t| ex::evaluate::run(&p, m, t))]
        }
        Name::All | Name::Tune | Name::Merge => bail!("`{label}` is not a single experiment"),
    })
}

/// Writes a line to stdout; a closed pipe (`| head`) ends the output quietly.
fn print_out(text: &str) -> Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r.context("writing to stdout"),
    }
}

/// The shipped model as built into the binary.
const SHIPPED_MODEL_TEXT: &str = include_str!("../../config/models/paper.yaml");

/// config/models/paper.yaml when run in the repository, else the built-in copy.
fn shipped_model() -> Result<Model, String> {
    let path = Path::new(reflex_nav::training::model::PAPER_MODEL);
    if path.exists() {
        Model::load(path).map_err(|e| e.to_string())
    } else {
        Model::from_yaml_str(SHIPPED_MODEL_TEXT, path).map_err(|e| e.to_string())
    }
}

/// The general model (`train --curriculum`) as built into the binary.
const GENERAL_MODEL_TEXT: &str = include_str!("../../config/models/general.yaml");

/// config/models/general.yaml when run in the repository, else the built-in copy.
fn general_model() -> Result<Model, String> {
    let path = Path::new(reflex_nav::training::model::GENERAL_MODEL);
    if path.exists() {
        Model::load(path).map_err(|e| e.to_string())
    } else {
        Model::from_yaml_str(GENERAL_MODEL_TEXT, path).map_err(|e| e.to_string())
    }
}

fn write_file(dir: &Path, name: &str, contents: &str) -> Result<()> {
    let path = dir.join(name);
    write_atomically(&path, contents.as_bytes())
        .with_context(|| format!("writing {}", path.display()))
}

fn write_report(dir: &Path, r: &Report) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    for f in &r.files {
        write_file(dir, &f.name, &f.contents)?;
    }
    write_file(dir, &format!("{}.json", r.name), &format!("{:#}\n", r.json))?;
    write_file(dir, &format!("{}.md", r.name), &r.markdown_in("."))?;
    Ok(())
}

/// `dir` relative to the directory of `file`, when it lies below it.
fn relative_dir(dir: &Path, file: &Path) -> String {
    let base = file.parent().unwrap_or(Path::new(""));
    match dir.strip_prefix(base) {
        Ok(rel) if !rel.as_os_str().is_empty() => rel.display().to_string(),
        Ok(_) => ".".into(),
        Err(_) => std::fs::canonicalize(dir)
            .unwrap_or_else(|_| dir.to_path_buf())
            .display()
            .to_string(),
    }
}

/// `tune`: the baselines' best gains on the curriculum's training workspaces.
fn tune(a: &ExperimentArgs, ctx: &Ctx) -> Result<ExitCode> {
    let cur = reflex_nav::training::curriculum::Curriculum::load(&a.curriculum)?;
    let train = cur.workspaces()?;
    let agent = ctx.model()?.to_agent();
    let (best, md) = ex::evaluate::tune(&ctx.params, &agent, &train);
    if a.json {
        print_out(
            &serde_json::json!({"potential_field": best.potential_field, "dwa": best.dwa})
                .to_string(),
        )?;
    } else {
        print_out(&md)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Loads what `r` names and sets up the experiment's context, its jobs computed as `jobs`.
fn context(r: &RunArgs, jobs: Jobs) -> Result<Ctx> {
    let constants = super::load_constants(r.constants.as_deref())?;
    let workspace = match &r.workspace {
        Some(p) => Workspace::load(p).context("loading workspace")?,
        None => Workspace::paper(),
    };
    let settings = match &r.settings {
        Some(p) => Settings::load(p).context("loading experiment settings")?,
        None => Settings::default_file(),
    };
    let model = match &r.model {
        Some(p) => Model::load(p).map_err(|e| e.to_string()),
        None => shipped_model(),
    };
    let general = match &r.model {
        Some(p) => Model::load(p).map_err(|e| e.to_string()),
        None => general_model(),
    };
    Ok(Ctx {
        params: Params {
            runs: 0,
            seed: r.seed,
            constants,
            workspace,
            settings,
            jobs: Arc::new(jobs),
        },
        model,
        general,
        train: r.train,
    })
}

/// A fingerprint of everything loaded: shards and their merge must agree on it.
fn inputs_fingerprint(ctx: &Ctx) -> String {
    let p = &ctx.params;
    shard::fingerprint(&format!(
        "{:?}\n{:?}\n{:?}\n{:?}",
        p.constants, p.workspace, p.settings, ctx.model
    ))
}

/// Prints (and with --out writes) one experiment's reports, as the unsharded run does.
fn emit(reports: &[Report], out: Option<&Path>, json: bool) -> Result<()> {
    for r in reports {
        if let Some(dir) = out {
            write_report(dir, r)?;
        }
        if json {
            print_out(&r.json.to_string())?;
        } else {
            let dir = out.map_or(".", |d| d.to_str().unwrap_or("."));
            print_out(&r.markdown_in(dir))?;
        }
    }
    Ok(())
}

/// `--shard K/N`: this shard's runs, written as a partial result to `out`.
fn run_shard(a: &ExperimentArgs, s: Shard) -> Result<ExitCode> {
    if !SHARDABLE.contains(&a.name) {
        bail!(
            "`{}` cannot be sharded (shardable: {})",
            name_str(a.name),
            SHARDABLE.map(name_str).join(", ")
        );
    }
    let out = a
        .out
        .as_deref()
        .context("--shard needs --out DIR for the partial result")?;
    let r = RunArgs::of(a);
    let ctx = context(&r, Jobs::shard(s))?;
    let mut cache = Cache {
        table3: None,
        principles: None,
    };
    run_one(r.name, &ctx, r.runs, &mut cache)?;
    ctx.params.jobs.check().map_err(anyhow::Error::msg)?;
    let partial = Partial {
        format: PARTIAL_FORMAT.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        experiment: name_str(r.name),
        shard: s,
        args: r.to_map(),
        inputs: inputs_fingerprint(&ctx),
        results: ctx.params.jobs.results(),
    };
    let text = serde_yaml::to_string(&partial).context("writing the partial result")?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let name = Partial::file_name(&partial.experiment, s);
    write_file(out, &name, &text)?;
    eprintln!(
        "shard {}/{}: {} job(s) written to {}",
        s.index,
        s.count,
        partial.results.len(),
        out.join(&name).display()
    );
    Ok(ExitCode::SUCCESS)
}

/// The partial results in `paths` (directories: every `*.shard-K-of-N.yaml` in them).
fn read_partials(paths: &[PathBuf]) -> Result<Vec<Partial>> {
    let files = super::files_in(paths, |n| n.contains(".shard-") && n.ends_with(".yaml"))?;
    files
        .iter()
        .map(|f| {
            let text =
                std::fs::read_to_string(f).with_context(|| format!("reading {}", f.display()))?;
            serde_yaml::from_str(&text).with_context(|| format!("parsing {}", f.display()))
        })
        .collect()
}

/// `merge DIR...`: the unsharded run's output from the shards' partial results.
fn merge(a: &ExperimentArgs) -> Result<ExitCode> {
    let parts = read_partials(&a.partials)?;
    let results = shard::combine(&parts).map_err(anyhow::Error::msg)?;
    let first = &parts[0];
    if first.version != env!("CARGO_PKG_VERSION") {
        bail!(
            "the partial results were made by reflex-nav {}",
            first.version
        );
    }
    let r = RunArgs::from_map(&first.args)?;
    let ctx = context(&r, Jobs::replay(results))?;
    if inputs_fingerprint(&ctx) != first.inputs {
        bail!("the constants, workspace, settings or model loaded here differ from the shards'");
    }
    let mut cache = Cache {
        table3: None,
        principles: None,
    };
    let reports = run_one(r.name, &ctx, r.runs, &mut cache)?;
    ctx.params.jobs.check().map_err(anyhow::Error::msg)?;
    emit(&reports, a.out.as_deref(), a.json)?;
    Ok(ExitCode::SUCCESS)
}

pub fn main(a: ExperimentArgs) -> Result<ExitCode> {
    if let Some(n) = a.threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("setting up the thread pool")?;
    }
    if a.name == Name::Merge {
        return merge(&a);
    }
    if !a.partials.is_empty() {
        bail!("directories of partial results are for `experiment merge` only");
    }
    if let Some(s) = a.shard {
        return run_shard(&a, s);
    }
    let ctx = context(&RunArgs::of(&a), Jobs::all())?;
    let mut cache = Cache {
        table3: None,
        principles: None,
    };
    if a.name == Name::Tune {
        return tune(&a, &ctx);
    }
    if a.name != Name::All {
        let runs = a.runs.unwrap_or(default_runs(a.name));
        let reports = run_one(a.name, &ctx, runs, &mut cache)?;
        emit(&reports, a.out.as_deref(), a.json)?;
        return Ok(ExitCode::SUCCESS);
    }
    // `all`: every experiment, then the report.
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("docs/results"));
    let report_path = a.report.clone().unwrap_or_else(|| {
        out.parent()
            .map_or_else(|| PathBuf::from("RESULTS.md"), |p| p.join("RESULTS.md"))
    });
    let mut sections = Vec::new();
    let mut timings = Vec::new();
    let mut json = serde_json::Map::new();
    for n in ORDER {
        let runs = a.runs.unwrap_or(default_runs(n));
        let t = Instant::now();
        let reports = run_one(n, &ctx, runs, &mut cache)?;
        let secs = t.elapsed().as_secs_f64();
        for r in reports {
            write_report(&out, &r)?;
            json.insert(r.name.clone(), r.json.clone());
            sections.push((n, runs, r));
        }
        timings.push((n, secs));
        eprintln!("{:>14}: done", name_str(n));
    }
    let rel = relative_dir(&out, &report_path);
    let command = std::iter::once("reflex-nav".to_string())
        .chain(std::env::args().skip(1))
        .collect::<Vec<_>>()
        .join(" ");
    let body: Vec<(String, usize, String)> = sections
        .iter()
        .map(|(n, runs, r)| (name_str(*n), *runs, r.markdown_in(&rel)))
        .collect();
    let md = ex::results::results_markdown(&command, &ctx.params, &body, &json);
    if let Some(d) = report_path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d)?;
    }
    write_atomically(&report_path, md.as_bytes())
        .with_context(|| format!("writing {}", report_path.display()))?;
    // Timings go to stderr only: the report must regenerate to the same bytes.
    for (n, s) in timings {
        eprintln!("{:>14}: {s:.1} s", name_str(n));
    }
    if a.json {
        print_out(&serde_json::Value::Object(json).to_string())?;
    }
    eprintln!("report written to {}", report_path.display());
    Ok(ExitCode::SUCCESS)
}
