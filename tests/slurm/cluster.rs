//! A one-node Slurm cluster on this machine for a test: MUNGE, slurmctld and slurmd run as
//! the test's children with their own key, configuration (tests/slurm/slurm.conf.in), ports
//! and state in a temp dir, and are stopped when the `Cluster` is dropped, also when the
//! test fails.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

/// How long the daemons get to come up, and a job array to end.
const START_SECS: u64 = 30;

fn here() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/slurm")
}

/// Installs Debian's Slurm, MUNGE and GNU parallel (tests/slurm/setup.sh), once per test
/// process (apt takes one lock); a test that needs them fails here, saying why, rather than
/// skipping.
pub fn install() {
    static DONE: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    if let Err(e) = DONE.get_or_init(setup) {
        panic!("{e}");
    }
}

fn setup() -> Result<(), String> {
    let out = Command::new("bash")
        .arg(here().join("setup.sh"))
        .stdin(Stdio::null())
        .output()
        .expect("run tests/slurm/setup.sh (needs bash)");
    match out.status.success() {
        true => Ok(()),
        false => Err(format!(
            "tests/slurm/setup.sh could not install slurmctld, slurmd, slurm-client, munge \
             and parallel from Debian (root or sudo and the Debian archive are needed):\n{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )),
    }
}

/// Runs `cmd`; its output, or a panic naming it when it cannot start.
pub fn run(cmd: &mut Command) -> Output {
    cmd.stdin(Stdio::null())
        .output()
        .unwrap_or_else(|e| panic!("{cmd:?} cannot run: {e}"))
}

/// Two distinct TCP ports free on the loopback when asked (the daemons bind them soon after).
fn free_ports() -> (u16, u16) {
    let bind = || std::net::TcpListener::bind("127.0.0.1:0").expect("bind a loopback port");
    let (a, b) = (bind(), bind());
    let port = |l: &std::net::TcpListener| l.local_addr().expect("local address").port();
    (port(&a), port(&b))
}

fn short_hostname() -> String {
    let out = run(Command::new("hostname").arg("-s"));
    assert!(out.status.success(), "hostname -s failed");
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

pub struct Cluster {
    dir: PathBuf,
    conf: PathBuf,
    daemons: Vec<(&'static str, Child)>,
}

impl Cluster {
    /// Writes the MUNGE key and slurm.conf under `dir`, starts munged, slurmctld and
    /// slurmd, and waits until the node is idle.
    pub fn start(dir: &Path) -> Cluster {
        let conf = write_config(dir);
        let mut c = Cluster {
            dir: dir.to_path_buf(),
            conf,
            daemons: Vec::new(),
        };
        c.spawn("munged", munged_args(dir));
        c.wait_for("munged", |_| dir.join("munge/munge.socket").exists());
        c.spawn("slurmctld", vec!["-D".into(), "-i".into()]);
        c.spawn("slurmd", vec!["-D".into()]);
        c.wait_for("an idle node", |c| c.node_state().contains("idle"));
        c
    }

    fn spawn(&mut self, name: &'static str, args: Vec<String>) {
        let log = std::fs::File::create(self.dir.join(format!("{name}.out"))).expect("log");
        let err = log.try_clone().expect("log");
        let mut cmd = Command::new(name);
        // SAFETY: prctl(2) only, between fork and exec: the daemon gets SIGKILL when the
        // test's thread ends, also when the test process is killed and Drop never runs.
        unsafe {
            std::os::unix::process::CommandExt::pre_exec(&mut cmd, || {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                Ok(())
            })
        };
        let child = cmd
            .args(&args)
            .env("SLURM_CONF", &self.conf)
            .current_dir(&self.dir)
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(err)
            .spawn()
            .unwrap_or_else(|e| panic!("{name} does not start: {e}"));
        self.daemons.push((name, child));
    }

    fn wait_for(&mut self, what: &str, ready: impl Fn(&Cluster) -> bool) {
        let end = Instant::now() + Duration::from_secs(START_SECS);
        while !ready(self) {
            if let Some(gone) = self.ended_daemon() {
                panic!("{gone}:\n{}", self.diagnostics());
            }
            if Instant::now() > end {
                panic!("no {what} within {START_SECS} s:\n{}", self.diagnostics());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// "NAME ended (STATUS)" for a daemon that is no longer running.
    fn ended_daemon(&mut self) -> Option<String> {
        self.daemons
            .iter_mut()
            .find_map(|(name, child)| match child.try_wait() {
                Ok(Some(st)) => Some(format!("{name} ended ({st})")),
                _ => None,
            })
    }

    /// A Slurm client command (`sbatch`, `squeue`, ...) talking to this cluster.
    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    fn node_state(&self) -> String {
        let out = run(self.command("sinfo").args(["-h", "-o", "%T"]));
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    /// `sbatch --parsable --array=ARRAY script` from `cwd` with `env` added to this
    /// process's environment (sbatch passes it all to the job); the job id.
    pub fn submit(&self, cwd: &Path, script: &Path, array: &str, env: &[(&str, &str)]) -> u64 {
        let mut cmd = self.command("sbatch");
        cmd.current_dir(cwd)
            .arg("--parsable")
            .arg(format!("--array={array}"))
            .arg(script);
        for (k, v) in env {
            cmd.env(k, v);
        }
        let out = run(&mut cmd);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "sbatch {array} {}: {text}{}",
            script.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let id = text.trim().split(';').next().unwrap_or("");
        id.parse()
            .unwrap_or_else(|_| panic!("sbatch printed no job id: {text}"))
    }

    /// Waits until every task of array job `id` has ended; each task's final state
    /// (COMPLETED, FAILED, ...) by its index. Panics after `secs` s.
    pub fn wait(&self, id: u64, secs: u64) -> BTreeMap<u64, String> {
        let end = Instant::now() + Duration::from_secs(secs);
        loop {
            let states = self.task_states(id);
            if !states.is_empty() && states.values().all(|s| ended(s)) {
                return states;
            }
            if Instant::now() > end {
                panic!(
                    "job {id} not done in {secs} s ({states:?}):\n{}",
                    self.diagnostics()
                );
            }
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// The state of each task of array job `id` that `scontrol` lists one by one (tasks
    /// still pending together are listed as one record, with a range for an index).
    fn task_states(&self, id: u64) -> BTreeMap<u64, String> {
        let out = run(self
            .command("scontrol")
            .args(["show", "job", "-o", &id.to_string()]));
        let text = String::from_utf8_lossy(&out.stdout);
        let field = |line: &str, key: &str| -> Option<String> {
            line.split_whitespace()
                .find_map(|w| w.strip_prefix(key).map(str::to_string))
        };
        let mut states = BTreeMap::new();
        for line in text.lines() {
            let state = field(line, "JobState=").unwrap_or_default();
            match field(line, "ArrayTaskId=").map(|t| t.parse::<u64>()) {
                Some(Ok(task)) => states.insert(task, state),
                // A range of pending tasks: not ended.
                _ => states.insert(u64::MAX, "PENDING".to_string()),
            };
        }
        states
    }

    /// The daemons' logs and the queue, for a failure's message.
    pub fn diagnostics(&self) -> String {
        let mut s = String::new();
        for name in ["munged", "slurmctld", "slurmd"] {
            let log =
                std::fs::read_to_string(self.dir.join(format!("{name}.out"))).unwrap_or_default();
            let tail: Vec<&str> = log.lines().rev().take(25).collect();
            s += &format!("--- {name} (last lines)\n");
            for l in tail.iter().rev() {
                s += l;
                s.push('\n');
            }
        }
        let q = run(self.command("squeue").arg("-a"));
        s + "--- squeue\n" + &String::from_utf8_lossy(&q.stdout)
    }
}

/// States in which a Slurm job has ended.
fn ended(state: &str) -> bool {
    matches!(
        state,
        "COMPLETED"
            | "FAILED"
            | "CANCELLED"
            | "TIMEOUT"
            | "NODE_FAIL"
            | "OUT_OF_MEMORY"
            | "BOOT_FAIL"
            | "DEADLINE"
            | "PREEMPTED"
    )
}

impl Drop for Cluster {
    /// Cancels what still runs, then stops the daemons: SIGTERM, SIGKILL after 5 s.
    fn drop(&mut self) {
        // SAFETY: getuid(2) has no preconditions.
        let uid = unsafe { libc::getuid() };
        let mut scancel = self.command("scancel");
        let _ = scancel
            .arg(format!("--user={uid}"))
            .stdin(Stdio::null())
            .output();
        for (_, child) in self.daemons.iter().rev() {
            // SAFETY: kill(2) on our own child's pid, which it still is until waited on.
            unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGTERM) };
        }
        let end = Instant::now() + Duration::from_secs(5);
        for (_, child) in self.daemons.iter_mut().rev() {
            while matches!(child.try_wait(), Ok(None)) && Instant::now() < end {
                std::thread::sleep(Duration::from_millis(50));
            }
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

fn munged_args(dir: &Path) -> Vec<String> {
    let m = dir.join("munge");
    let p = |f: &str| m.join(f).display().to_string();
    vec![
        "--foreground".into(),
        format!("--key-file={}", p("munge.key")),
        format!("--socket={}", p("munge.socket")),
        format!("--pid-file={}", p("munged.pid")),
        format!("--log-file={}", p("munged.log")),
        format!("--seed-file={}", p("munged.seed")),
    ]
}

/// A random 1 KiB MUNGE key (mode 0600), the state directories, and slurm.conf from
/// tests/slurm/slurm.conf.in with this machine's hostname, free ports and `dir`; its path.
fn write_config(dir: &Path) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    for d in ["munge", "state", "spool"] {
        std::fs::create_dir_all(dir.join(d)).expect("mkdir");
    }
    // munged wants its socket's directories searchable by all and not writable by others.
    for d in [dir.to_path_buf(), dir.join("munge")] {
        std::fs::set_permissions(&d, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    }
    let mut key = [0u8; 1024];
    let mut urandom = std::fs::File::open("/dev/urandom").expect("/dev/urandom");
    std::io::Read::read_exact(&mut urandom, &mut key).expect("random key");
    let key_path = dir.join("munge/munge.key");
    std::fs::write(&key_path, key).expect("write key");
    std::fs::set_permissions(&key_path, std::fs::Permissions::from_mode(0o600)).expect("chmod");
    let template = std::fs::read_to_string(here().join("slurm.conf.in")).expect("template");
    let (ctld, slurmd) = free_ports();
    let conf = template
        .replace("@DIR@", &dir.display().to_string())
        .replace("@HOST@", &short_hostname())
        .replace("@CTLD_PORT@", &ctld.to_string())
        .replace("@SLURMD_PORT@", &slurmd.to_string());
    let path = dir.join("slurm.conf");
    std::fs::write(&path, conf).expect("write slurm.conf");
    path
}
