//! `reflex-nav encode`: JSON Lines in, signals (and z) out (SPEC.md §3).

use anyhow::Result;
use clap::Args;
use reflex_nav::encode_line::answer;
use std::io::{BufRead, Write};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct EncodeArgs {
    /// Constants file (default: the paper's, config/constants.yaml).
    #[arg(long)]
    constants: Option<std::path::PathBuf>,
}

pub fn main(args: EncodeArgs) -> Result<ExitCode> {
    let k = super::load_constants(args.constants.as_deref())?;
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
