//! `reflex-nav train --curriculum FILE --seeds FIRST,COUNT [--shard K/N] --out DIR`: one
//! training of the curriculum per learning seed (a shard trains its share), and
//! `train --curriculum FILE --pick DIR... --out FILE`: the candidate the stated rule picks on
//! held-out validation workspaces (`reflex_nav::experiments::pick`, docs/scale-out.md).

use super::train_progress::{Bar, recorded_command};
use anyhow::{Context, Result, bail};
use reflex_nav::experiments::Params;
use reflex_nav::experiments::pick::{self, Candidate};
use reflex_nav::experiments::shard::Shard;
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::training::curriculum::{Curriculum, train_curriculum};
use reflex_nav::training::model::{Model, TrainingRecord};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The model file of learning seed `seed` in a `--seeds` output directory.
pub fn seed_file(seed: u64) -> String {
    format!("curriculum-seed-{seed}.yaml")
}

/// `--seeds FIRST,COUNT`: seed j (0-based) is shard `j mod N`'s; each is trained exactly as
/// `train --curriculum` trains the file's own seed, and written to `out/curriculum-seed-S.yaml`.
pub fn train_seeds(
    file: &Path,
    out: &Path,
    seeds: [u64; 2],
    shard: Option<Shard>,
    version: Option<Version>,
    constants: Constants,
) -> Result<ExitCode> {
    let cur = Curriculum::load(file).context("loading curriculum")?;
    let version = version
        .or(cur.version)
        .unwrap_or(constants.strategy.version);
    let wss = cur.workspaces()?;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let mine = (0..seeds[1]).filter(|j| shard.is_none_or(|s| s.owns(*j as usize)));
    for j in mine {
        let seed = seeds[0]
            .checked_add(j)
            .context("--seeds: the last seed overflows")?;
        let mut c = cur.clone();
        c.seed = seed;
        let mut progress = Bar::hidden();
        let (agent, stats) = train_curriculum(&c, &wss, version, constants, &mut progress);
        eprintln!(
            "seed {seed}: {} steps; all {} training starts: goal {}, collisions {}",
            stats.total_steps, stats.memory.starts, stats.memory.goal, stats.memory.collision
        );
        let rec = TrainingRecord {
            command: recorded_command(),
            workspace: format!("curriculum {}", file.display()),
            kind: "curriculum".into(),
            single: None,
            incremental: None,
            curriculum: Some(stats),
        };
        let path = out.join(seed_file(seed));
        Model::from_agent(&agent, seed, rec).save(&path)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The candidate model files in `paths` (directories: every `curriculum-seed-*.yaml`).
fn candidate_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    super::files_in(paths, |n| {
        n.starts_with("curriculum-seed-") && n.ends_with(".yaml")
    })
}

/// `--pick DIR...`: validates every candidate on the same held-out episodes, picks one by
/// the rule of `experiments::pick` and copies its model file to `out` byte for byte.
pub fn pick_main(
    paths: &[PathBuf],
    out: &Path,
    validation: [u64; 2],
    json: bool,
) -> Result<ExitCode> {
    let files = candidate_files(paths)?;
    let models: Vec<Model> = files
        .iter()
        .map(|f| Model::load(f).with_context(|| format!("loading {}", f.display())))
        .collect::<Result<_>>()?;
    let Some(first) = models.first() else {
        bail!("--pick: no curriculum-seed-*.yaml model files found");
    };
    let trained_on = |m: &Model| m.training.curriculum.as_ref().map(|c| c.workspace_seeds);
    for (m, f) in models.iter().zip(&files) {
        if m.training.kind != "curriculum"
            || trained_on(m) != trained_on(first)
            || m.constants != first.constants
            || m.version != first.version
        {
            bail!(
                "{}: not a training of the same curriculum as {} (kind, training workspaces, \
                 constants and version must agree)",
                f.display(),
                files[0].display()
            );
        }
    }
    let mut p = Params::paper(0, 0);
    p.constants = first.constants;
    let evaluation = [p.settings.evaluate.first_seed, 200];
    if let Some(Some(t)) = trained_on(first)
        && pick::overlap(validation, t)
    {
        bail!("validation seeds {validation:?} overlap the training workspaces' {t:?}");
    }
    if pick::overlap(validation, evaluation) {
        bail!("validation seeds {validation:?} overlap the evaluation's {evaluation:?}");
    }
    let eps = pick::validation_episodes(&p, validation);
    let candidates: Vec<Candidate> = models
        .iter()
        .map(|m| Candidate {
            seed: m.seed,
            metrics: pick::validate(&p, &m.to_agent(), &eps),
        })
        .collect();
    let Some(best) = pick::pick(&candidates) else {
        bail!("no candidates");
    };
    let bytes = std::fs::read(&files[best])?;
    super::ensure_parent(out)?;
    let tmp = out.with_extension("yaml.tmp");
    std::fs::write(&tmp, bytes).with_context(|| format!("writing {}", tmp.display()))?;
    std::fs::rename(&tmp, out).with_context(|| format!("writing {}", out.display()))?;
    if json {
        let v = serde_json::json!({
            "validation": validation,
            "rule": "success, then SPL, then fewer collisions, then the lower seed",
            "candidates": candidates,
            "picked": candidates[best].seed,
        });
        println!("{v}");
    } else {
        eprintln!(
            "validation: workspace seeds {}..{} (path-finder alone); rule: success, then SPL, \
             then fewer collisions, then the lower seed",
            validation[0],
            validation[0] + validation[1].saturating_sub(1)
        );
        for (c, f) in candidates.iter().zip(&files) {
            let m = &c.metrics;
            eprintln!(
                "  seed {:>6}  success {:.3}  SPL {:.3}  collisions {:.3}  {}",
                c.seed,
                m.success,
                m.spl,
                m.collision,
                f.display()
            );
        }
        eprintln!(
            "picked seed {}: {} copied to {}",
            candidates[best].seed,
            files[best].display(),
            out.display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// `FIRST,COUNT` (COUNT ≥ 1).
pub fn parse_seeds(s: &str) -> Result<[u64; 2], String> {
    let bad = || format!("`{s}`: expected FIRST,COUNT with COUNT >= 1, e.g. 1,8");
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    let first: u64 = a.trim().parse().map_err(|_| bad())?;
    let count: u64 = b.trim().parse().map_err(|_| bad())?;
    if count == 0 || first.checked_add(count).is_none() {
        return Err(bad());
    }
    Ok([first, count])
}
