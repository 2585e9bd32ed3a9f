//! `reflex-nav replay BAG`: offline through the node's logic (`--out DIR`, `ros::replay::node_replay`)
//! or over DDS like `ros2 bag play` (`--publish`, `ros::replay::playback`).

use anyhow::{Context, Result, bail};
use clap::Args;
use reflex_nav::bag::BagReader;
use reflex_nav::ros::node::params::{NodeParams, ParamValue};
use reflex_nav::ros::replay::node_replay::{self, ReplayReport};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct ReplayArgs {
    /// Bag directory (rosbag2) or bare .mcap file.
    bag: PathBuf,
    /// Offline: the output bag directory (must not exist).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Offline: print the report as JSON.
    #[arg(long)]
    json: bool,
    /// Offline: model file (default: the recorded `model_path`, else the shipped model).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Offline: override a recorded node parameter, NAME:=VALUE (repeatable).
    #[arg(short = 'p', long = "param", value_name = "NAME:=VALUE")]
    params: Vec<String>,
    /// Publish the bag over DDS instead, like `ros2 bag play`.
    #[arg(long)]
    publish: bool,
    /// Publish: playback rate (1 = recorded speed).
    #[arg(long, default_value_t = 1.0)]
    rate: f64,
    /// Publish: start again at the end, until interrupted.
    #[arg(long = "loop")]
    looping: bool,
    /// Publish: only these topics.
    #[arg(long, num_args = 1..)]
    topics: Vec<String>,
    /// Publish: skip this many seconds from the start of the bag.
    #[arg(long, default_value_t = 0.0)]
    start_offset: f64,
    /// Publish: also publish /clock (rosgraph_msgs/Clock) at HZ (default 40).
    #[arg(long, num_args = 0..=1, default_missing_value = "40", value_name = "HZ")]
    clock: Option<f64>,
    /// Publish: wait this long after creating the publishers, for discovery (s).
    #[arg(long, default_value_t = 1.0)]
    delay: f64,
}

fn print_report(r: &ReplayReport, json: bool) -> Result<()> {
    if json {
        println!("{}", serde_json::to_string_pretty(r)?);
        return Ok(());
    }
    for d in &r.damage {
        eprintln!("warning: damaged bag: {d}");
    }
    if r.partial {
        eprintln!("warning: the bag is damaged; only its readable part was replayed");
    }
    println!(
        "replayed {} ({} messages) into {}",
        r.bag, r.messages_read, r.out
    );
    println!(
        "outcome: {}{}",
        r.outcome,
        if r.partial { " (partial bag)" } else { "" }
    );
    println!(
        "path length {:.3} m, min clearance {:.3} m, collisions {}, final distance to goal {:.3} m",
        r.path_length_m, r.min_clearance_m, r.collisions, r.final_distance_to_goal_m
    );
    let s = &r.steps;
    println!(
        "steps: {} recorded, {} new, {} paired, {} identical, |Δtarget| max {:.3e} m mean {:.3e} m, {} mode changes",
        s.recorded,
        s.new,
        s.paired,
        s.identical,
        s.max_target_delta_m,
        s.mean_target_delta_m,
        s.mode_changes
    );
    if r.learning_events_recorded + r.learning_events_new > 0 {
        println!(
            "learning events: {} recorded, {} new, {} identical",
            r.learning_events_recorded, r.learning_events_new, r.learning_events_identical
        );
    }
    Ok(())
}

pub fn main(a: ReplayArgs) -> Result<ExitCode> {
    if a.publish {
        if a.out.is_some() {
            bail!("--publish and --out exclude each other");
        }
        return super::play::main(super::play::PlayArgs {
            bag: a.bag,
            rate: a.rate,
            looping: a.looping,
            topics: a.topics,
            start_offset: a.start_offset,
            clock: a.clock,
            delay: a.delay,
        });
    }
    let Some(out) = a.out else {
        bail!("give --out DIR (offline replay) or --publish (over DDS)");
    };
    let reader = BagReader::open(&a.bag).context("opening the bag")?;
    let custom = reader
        .metadata()
        .and_then(|m| m.custom_data.clone())
        .unwrap_or_default();
    let mut params = node_replay::recorded_params(&custom, NodeParams::default())?;
    for p in &a.params {
        let (name, value) = p
            .split_once(":=")
            .with_context(|| format!("-p `{p}`: expected NAME:=VALUE"))?;
        let v = ParamValue::from_arg(value).map_err(anyhow::Error::msg)?;
        params
            .set(name, &v, false)
            .with_context(|| format!("-p {name}"))?;
    }
    let model_path = a.model.unwrap_or_else(|| params.model_path.clone());
    let model = super::node::load_model(&model_path)?;
    let report = node_replay::replay(&a.bag, &out, params, model)?;
    print_report(&report, a.json)?;
    Ok(ExitCode::SUCCESS)
}
