//! `reflex-nav replay BAG --publish`: the bag over DDS (`ros::replay::playback`), with a progress
//! line on the terminal; SIGINT/SIGTERM stop it.

use anyhow::{Context, Result};
use reflex_nav::ros::replay::playback::{self, PlayOptions, Progress};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

pub struct PlayArgs {
    pub bag: PathBuf,
    pub rate: f64,
    pub looping: bool,
    pub topics: Vec<String>,
    pub start_offset: f64,
    pub clock: Option<f64>,
    pub delay: f64,
}

pub fn main(a: PlayArgs) -> Result<ExitCode> {
    let stop = Arc::new(AtomicBool::new(false));
    let s = stop.clone();
    ctrlc::set_handler(move || s.store(true, Ordering::Relaxed))
        .context("installing the SIGINT/SIGTERM handler")?;
    let opts = PlayOptions {
        rate: a.rate,
        looping: a.looping,
        topics: a.topics,
        start_offset_s: a.start_offset,
        clock_hz: a.clock,
        domain_id: super::node::domain_id()?,
        delay_s: a.delay,
    };
    let tty = std::io::stderr().is_terminal();
    let show = |p: Progress| {
        let line = format!(
            "[playing] {:8.3} / {:.3} s  {}/{} messages",
            p.at_s, p.span_s, p.sent, p.total
        );
        if tty {
            eprint!("\r{line}");
        } else if p.sent == p.total {
            eprintln!("{line}");
        }
    };
    let r = playback::play(&a.bag, &opts, &stop, show)?;
    if tty {
        eprintln!();
    }
    for d in &r.damage {
        eprintln!("warning: damaged bag: {d}");
    }
    println!(
        "published {} messages in {} loop(s), {} /clock, {} not sent{}",
        r.published,
        r.loops,
        r.clock_messages,
        r.failed,
        if r.partial {
            " (partial bag: only its readable part was played)"
        } else {
            ""
        }
    );
    Ok(ExitCode::SUCCESS)
}
