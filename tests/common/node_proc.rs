//! Runs `reflex-nav node` as a child process for the interop tests, and the Cyclone DDS
//! Python peer (tests/py/node_peer.py) against it.

use super::pyenv;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};

/// The binary under test.
pub fn binary() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_reflex-nav"))
}

/// A model trained by `reflex-nav train` on the paper's §5.1 start (fast: a few ms).
pub fn trained_model(dir: &Path) -> PathBuf {
    let out = dir.join("model.yaml");
    let st = Command::new(binary())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["train", "--start", "3,3", "--seed", "1", "--out"])
        .arg(&out)
        .output()
        .expect("run reflex-nav train");
    assert!(
        st.status.success(),
        "train failed: {}",
        String::from_utf8_lossy(&st.stderr)
    );
    out
}

/// A running node; killed on drop.
pub struct NodeProc {
    pub child: Child,
    pub domain: u16,
    pub log: PathBuf,
}

impl NodeProc {
    /// Starts the node on `domain` with `ros_args` (after `--ros-args`).
    pub fn start(domain: u16, dir: &Path, ros_args: &[&str], env: &[(&str, &str)]) -> NodeProc {
        Self::start_limited(domain, dir, ros_args, env, None)
    }

    /// [`start`](Self::start), with the node's files (its log on stdout/stderr included)
    /// limited to `file_size_limit` bytes (RLIMIT_FSIZE): a disk that fills up.
    pub fn start_limited(
        domain: u16,
        dir: &Path,
        ros_args: &[&str],
        env: &[(&str, &str)],
        file_size_limit: Option<u64>,
    ) -> NodeProc {
        let log = dir.join(format!("node-{domain}.log"));
        let f = std::fs::File::create(&log).expect("node log");
        let mut cmd = Command::new(binary());
        cmd.current_dir(env!("CARGO_MANIFEST_DIR"))
            .arg("node")
            .arg("--ros-args")
            .args(ros_args)
            .env("ROS_DOMAIN_ID", domain.to_string())
            .env_remove("RMW_IMPLEMENTATION")
            .stdin(Stdio::null())
            .stdout(f.try_clone().expect("log"))
            .stderr(f);
        for (k, v) in env {
            cmd.env(k, v);
        }
        if let Some(limit) = file_size_limit {
            use std::os::unix::process::CommandExt;
            // SAFETY: only setrlimit, async-signal-safe, between fork and exec.
            unsafe {
                cmd.pre_exec(move || {
                    let r = libc::rlimit {
                        rlim_cur: limit,
                        rlim_max: limit,
                    };
                    if libc::setrlimit(libc::RLIMIT_FSIZE, &r) == 0 {
                        Ok(())
                    } else {
                        Err(std::io::Error::last_os_error())
                    }
                });
            }
        }
        NodeProc {
            child: cmd.spawn().expect("start reflex-nav node"),
            domain,
            log,
        }
    }

    pub fn log_text(&self) -> String {
        std::fs::read_to_string(&self.log).unwrap_or_default()
    }

    /// Still running?
    pub fn alive(&mut self) -> bool {
        self.child.try_wait().expect("try_wait").is_none()
    }

    /// Sends SIGTERM and waits for the exit code.
    pub fn terminate(&mut self) -> Option<i32> {
        let st = Command::new("kill")
            .arg("-TERM")
            .arg(self.child.id().to_string())
            .status()
            .expect("kill");
        assert!(st.success());
        self.child.wait().expect("wait").code()
    }

    /// Runs a peer scenario on this node's domain; returns its JSON (fails on a peer error).
    pub fn peer(&self, scenario: &str, args: &[&str]) -> serde_json::Value {
        self.peer_script("node_peer.py", scenario, args)
    }

    /// A scenario of tests/py/fault_peer.py (faults and DDS fuzz, issue 11).
    pub fn fault_peer(&self, scenario: &str, args: &[&str]) -> serde_json::Value {
        self.peer_script("fault_peer.py", scenario, args)
    }

    /// Runs `scenario` of the peer script `tests/py/<script>` on this node's domain.
    pub fn peer_script(&self, script: &str, scenario: &str, args: &[&str]) -> serde_json::Value {
        let script = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/py")
            .join(script);
        let out = Command::new(pyenv::python())
            .arg(&script)
            .arg(scenario)
            .args(args)
            .env("ROS_DOMAIN_ID", self.domain.to_string())
            .output()
            .expect("run node_peer.py");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{} {scenario} failed:\n{stdout}\n{}\nnode log:\n{}",
            script.display(),
            String::from_utf8_lossy(&out.stderr),
            self.log_text()
        );
        serde_json::from_str(stdout.trim()).unwrap_or_else(|e| panic!("peer JSON: {e}: {stdout}"))
    }
}

impl Drop for NodeProc {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}
