//! `reflex-nav encode`: JSON Lines in, signals (and z) out (SPEC.md §3).

use anyhow::{Context, Result};
use clap::Args;
use reflex_nav::pathfinder::encode_line::answer;
use std::io::{BufRead, Write};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct EncodeArgs {
    /// Constants file (default: the paper's, config/constants.yaml).
    #[arg(long, conflicts_with = "model")]
    constants: Option<std::path::PathBuf>,
    /// Encode as this model does: its constants, its `signals.encoding` included (e.g.
    /// config/models/general.yaml, whose r2 and r3 slots hold the rear quadrants and the
    /// free run ahead).
    #[arg(long)]
    model: Option<std::path::PathBuf>,
}

pub fn main(args: EncodeArgs) -> Result<ExitCode> {
    let k = match &args.model {
        Some(m) => {
            reflex_nav::training::model::Model::load(m)
                .with_context(|| format!("loading model {}", m.display()))?
                .constants
        }
        None => super::load_constants(args.constants.as_deref())?,
    };
    let stdin = std::io::stdin();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    for (n, line) in stdin.lock().lines().enumerate() {
        let line = line?;
        if line.trim().is_empty() {
            continue;
        }
        let v = answer(&line, &k)
            .unwrap_or_else(|e| serde_json::json!({ "error": format!("line {}: {e}", n + 1) }));
        writeln!(out, "{v}")?;
    }
    out.flush()?;
    Ok(ExitCode::SUCCESS)
}
