//! tests/py/robot_peer.py against the node binary: the peer writes `/tf_static` first (it
//! prints `static-sent`), then the node is started (a late joiner of the transient-local
//! topic), and the peer's scenario runs to its JSON report.

use super::node_proc::NodeProc;
use super::pyenv;
use serde_json::Value;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;
use std::process::{Child, ChildStdout, Command, Stdio};

/// Starts the Python peer `tests/py/<script>` with `args` on `domain`, waits until it has
/// written `/tf_static` (it prints `static-sent`) and 300 ms more, so that a node started
/// next joins the transient-local topic late; returns the peer and the rest of its stdout.
pub fn start_static_peer(
    script: &str,
    args: &[&str],
    domain: u16,
) -> (Child, BufReader<ChildStdout>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/py")
        .join(script);
    let mut peer = Command::new(pyenv::python())
        .arg(&path)
        .args(args)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("start {script}: {e}"));
    let mut out = BufReader::new(peer.stdout.take().expect("piped stdout"));
    let mut line = String::new();
    out.read_line(&mut line).expect("the peer's first line");
    assert_eq!(line.trim(), "static-sent", "{script} did not start: {line}");
    std::thread::sleep(std::time::Duration::from_millis(300));
    (peer, out)
}

/// Runs `scenario` with the node started by `reflex-nav node --ros-args <ros_args>` after
/// the peer's static transforms, stopped with SIGTERM after it; returns the report and the
/// node's log.
pub fn run(domain: u16, scenario: &str, ros_args: &[&str]) -> (Value, String) {
    let dir = tempfile::tempdir().unwrap();
    let (mut peer, mut out) = start_static_peer("robot_peer.py", &[scenario], domain);
    let mut node = NodeProc::start(domain, dir.path(), ros_args, &[]);
    let mut rest = String::new();
    out.read_to_string(&mut rest).unwrap();
    let st = peer.wait().unwrap();
    // SIGTERM: the node finishes its log_path bag, if it has one.
    let code = node.terminate();
    let mut err = String::new();
    if let Some(mut e) = peer.stderr.take() {
        e.read_to_string(&mut err).unwrap();
    }
    let log = node.log_text();
    assert!(st.success(), "peer failed: {rest}\n{err}\nnode log:\n{log}");
    assert_eq!(code, Some(0), "node exit: {log}");
    let v: Value = serde_json::from_str(rest.trim())
        .unwrap_or_else(|e| panic!("peer JSON: {e}: {rest}\n{err}\nnode log:\n{log}"));
    (v, log)
}

pub fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

pub fn i(v: &Value) -> i64 {
    v.as_i64().unwrap_or_else(|| panic!("not an integer: {v}"))
}
