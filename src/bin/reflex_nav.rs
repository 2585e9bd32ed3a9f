//! `reflex_nav`: the ROS 2 node under the name ROS tools expect (`ros2 run reflex_nav
//! reflex_nav`, launch_ros's `Node(package='reflex_nav', executable='reflex_nav')`). It is
//! `reflex-nav node` with the same arguments: it replaces itself (exec, same process id, so
//! signals from `ros2 launch` reach the node) with the `reflex-nav` installed beside it.

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::{Command, ExitCode};

/// The command line's name (the `reflex-nav` binary of this package).
const COMMAND: &str = "reflex-nav";

fn main() -> ExitCode {
    let command = match sibling() {
        Ok(path) => path,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let args: Vec<OsString> = std::env::args_os().skip(1).collect();
    let mut cmd = Command::new(&command);
    cmd.arg("node").args(args);
    run(cmd, &command)
}

/// `reflex-nav` in this executable's directory (cargo's target dir, or lib/reflex_nav/).
fn sibling() -> Result<PathBuf, String> {
    let me = std::env::current_exe().map_err(|e| format!("cannot find this executable: {e}"))?;
    let path = me.with_file_name(format!("{COMMAND}{}", std::env::consts::EXE_SUFFIX));
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "`{}` not found beside `{}`: reflex_nav runs `{COMMAND} node`, installed with it",
            path.display(),
            me.display()
        ))
    }
}

#[cfg(unix)]
fn run(mut cmd: Command, command: &std::path::Path) -> ExitCode {
    use std::os::unix::process::CommandExt;
    let e = cmd.exec();
    eprintln!("error: cannot run {}: {e}", command.display());
    ExitCode::FAILURE
}

#[cfg(not(unix))]
fn run(mut cmd: Command, command: &std::path::Path) -> ExitCode {
    match cmd.status() {
        Ok(s) if s.success() => ExitCode::SUCCESS,
        Ok(s) => ExitCode::from(s.code().map_or(1, |c| c.clamp(1, 255) as u8)),
        Err(e) => {
            eprintln!("error: cannot run {}: {e}", command.display());
            ExitCode::FAILURE
        }
    }
}
