//! `reflex-nav train --curriculum FILE`: one path-finder over many workspaces (beyond the
//! paper; `reflex_nav::training::curriculum`).

use super::train_progress::{Bar, recorded_command};
use anyhow::{Context, Result};
use reflex_nav::pathfinder::constants::Constants;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::training::curriculum::{Curriculum, CurriculumStats, train_curriculum};
use reflex_nav::training::model::{Model, TrainingRecord};
use std::path::Path;
use std::process::ExitCode;

fn print_table(s: &CurriculumStats, secs: f64) {
    eprintln!(
        "curriculum training: {} steps (phase 1: {}), {} workspaces, {:.1} s",
        s.total_steps,
        s.phase1_steps,
        s.workspaces.len(),
        secs
    );
    eprintln!(
        "  {:>8} {:>9} {:>6} {:>10} {:>7} {:>5} {:>9}   memory: goal collision SPL",
        "seed", "obstacles", "starts", "obstructed", "learned", "kept", "steps"
    );
    for w in &s.workspaces {
        let m = &w.memory;
        eprintln!(
            "  {:>8} {:>9} {:>6} {:>10} {:>7} {:>5} {:>9}   {:>4}/{:<4} {:>4} {:.3}",
            w.seed,
            w.obstacles,
            w.starts,
            w.obstructed,
            w.learned,
            w.kept,
            w.steps,
            m.goal,
            m.starts,
            m.collision,
            m.spl / m.starts.max(1) as f64
        );
    }
    for p in &s.passes {
        let m = &p.memory;
        eprintln!(
            "  pass {}: {} starts learnt again, {} kept, {} steps; all starts: goal {}/{}, collisions {}, SPL {:.3}",
            p.pass,
            p.learned,
            p.kept,
            p.steps,
            m.goal,
            m.starts,
            m.collision,
            m.spl / m.starts.max(1) as f64
        );
    }
    let m = &s.memory;
    eprintln!(
        "final path-finder on all {} training starts: goal {}, collisions {}, mean SPL {:.3}",
        m.starts,
        m.goal,
        m.collision,
        m.spl / m.starts.max(1) as f64
    );
}

pub fn main(
    file: &Path,
    out: &Path,
    version: Option<Version>,
    json: bool,
    constants: Constants,
) -> Result<ExitCode> {
    let cur = Curriculum::load(file).context("loading curriculum")?;
    let version = version
        .or(cur.version)
        .unwrap_or(constants.strategy.version);
    let wss = cur.workspaces()?;
    let t0 = std::time::Instant::now();
    let mut progress = Bar::spinner();
    let (agent, stats) = train_curriculum(&cur, &wss, version, constants, &mut progress);
    progress.finish();
    let secs = t0.elapsed().as_secs_f64();
    if json {
        println!("{}", serde_json::to_string(&stats)?);
    } else {
        print_table(&stats, secs);
    }
    let ok = stats.memory.goal > 0;
    let rec = TrainingRecord {
        command: recorded_command(),
        workspace: format!("curriculum {}", file.display()),
        kind: "curriculum".into(),
        single: None,
        incremental: None,
        curriculum: Some(stats),
    };
    super::ensure_parent(out)?;
    Model::from_agent(&agent, cur.seed, rec).save(out)?;
    if !json {
        eprintln!("model written to {}", out.display());
    }
    Ok(if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(2)
    })
}
