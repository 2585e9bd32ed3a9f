//! `reflex-nav node`: the ROS 2 node (SPEC §4). Reads `--ros-args`, `ROS_DOMAIN_ID` and
//! `RMW_IMPLEMENTATION`, loads the model, and runs `ros::node::dds_task` until SIGINT or SIGTERM.

use anyhow::{Context, Result, bail};
use clap::Args;
use reflex_nav::ros::node::dds_task::{self, NodeSetup};
use reflex_nav::ros::node::logic::NodeLogic;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::wire::ros_args::{self, Names};
use reflex_nav::training::model::{DEFAULT_MODEL, Model};
use ros2_client::log::LogLevel;
use std::path::Path;
use std::process::ExitCode;

/// Default node name (SPEC §1).
pub const NODE_NAME: &str = "reflex_nav";

#[derive(Args, Debug)]
pub struct NodeArgs {
    /// Write a rosbag2 MCAP log of every input and output to the new directory DIR (the
    /// `log_path` parameter; this option wins over it).
    #[arg(long, value_name = "DIR")]
    pub log: Option<std::path::PathBuf>,
    /// ROS arguments: --ros-args [-r from:=to] [-p name:=value] [--params-file FILE]
    /// [-r __node:=NAME] [-r __ns:=/NS] [--log-level LEVEL]
    #[arg(
        trailing_var_arg = true,
        allow_hyphen_values = true,
        value_name = "ROS_ARGS"
    )]
    pub ros_args: Vec<String>,
}

/// The node's parameters and names from its arguments: defaults, then each params file,
/// then each `-p`, in order.
pub fn configure(args: &[String]) -> Result<(Names, NodeParams, LogLevel)> {
    let ra = ros_args::parse(args).context("reading --ros-args")?;
    let names = Names::new(&ra, NODE_NAME).context("node name")?;
    let mut params = NodeParams::default();
    for f in &ra.params_files {
        params.apply_file(f, &names.node, &names.fully_qualified_node())?;
    }
    for (name, value) in &ra.params {
        params
            .set(name, value, false)
            .with_context(|| format!("-p {name}"))?;
    }
    let level = match &ra.log_level {
        None => LogLevel::Info,
        Some(s) => dds_task::parse_log_level(s).with_context(|| {
            format!("--log-level `{s}`: expected debug, info, warn, error or fatal")
        })?,
    };
    Ok((names, params, level))
}

/// `ROS_DOMAIN_ID`, 0 when unset (as rcl).
pub fn domain_id() -> Result<u16> {
    match std::env::var("ROS_DOMAIN_ID") {
        Err(_) => Ok(0),
        Ok(s) if s.trim().is_empty() => Ok(0),
        Ok(s) => {
            let id: u16 = s
                .trim()
                .parse()
                .with_context(|| format!("ROS_DOMAIN_ID `{s}` is not a number"))?;
            if id > 232 {
                bail!("ROS_DOMAIN_ID {id} is out of range 0..=232");
            }
            Ok(id)
        }
    }
}

/// The default model (config/models/general.yaml), built in, for a `model_path` left at its
/// default when the node runs outside the repository.
const DEFAULT_MODEL_TEXT: &str = include_str!("../../config/models/general.yaml");

pub fn load_model(path: &Path) -> Result<Model> {
    if path == Path::new(DEFAULT_MODEL) && !path.exists() {
        return Model::from_yaml_str(DEFAULT_MODEL_TEXT, path)
            .context("the built-in default model");
    }
    Model::load(path).context("loading model_path")
}

/// glibc's malloc, left to itself, raises its mmap threshold to the size of each large
/// mmapped block freed (up to 32 MiB): after the log's first file rotation freed the
/// file's zstd context (3.5 MiB), every later context, `BufWriter` and chunk-index `Vec`
/// came from the writer thread's arena instead, which keeps freed memory. In the soak
/// (docs/soak.md) that was a +1.3 MiB step of the writer's arena at the rotation. Pinned
/// at glibc's own default (128 KiB), blocks that large are mapped and unmapped whole.
/// Before the DDS threads start, so that it holds for all of them.
fn pin_mmap_threshold() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only sets a parameter of glibc's allocator; M_MMAP_THRESHOLD with
    // a value below its 32 MiB maximum cannot fail.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 128 * 1024);
    }
}

pub fn main(a: NodeArgs) -> Result<ExitCode> {
    pin_mmap_threshold();
    let (names, mut params, log_level) = configure(&a.ros_args)?;
    if let Some(dir) = a.log {
        params.log_path = Some(dir);
    }
    let domain_id = domain_id()?;
    let model = load_model(&params.model_path)?;
    let logic = NodeLogic::new(params, model);
    let (tx, rx) = smol::channel::bounded::<()>(1);
    ctrlc::set_handler(move || {
        let _ = tx.try_send(());
    })
    .context("installing the SIGINT/SIGTERM handler")?;
    dds_task::run(
        NodeSetup {
            names,
            domain_id,
            log_level,
        },
        logic,
        rx,
    )?;
    Ok(ExitCode::SUCCESS)
}
