//! The Python test peers' virtual environments, each created once from its pinned
//! requirements file (from PyPI), behind a file lock so that parallel test binaries share
//! it, and re-created when the requirements change: `target/py-venv` from
//! `tests/py/requirements.txt`, `target/py-venv-irsim` (IR-SIM's bridge) from
//! `tests/py/requirements-irsim.txt`, `target/py-venv-colcon` (colcon, colcon-ros-cargo,
//! catkin_pkg) from `tests/py/requirements-colcon.txt`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The venv's Python interpreter, creating the venv if needed.
pub fn python() -> PathBuf {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON
        .get_or_init(|| create("py-venv", "requirements.txt"))
        .clone()
}

/// The IR-SIM venv's Python interpreter (tests/py/irsim_bridge.py), creating it if needed.
#[allow(dead_code)] // benches include this file on its own and use only `python`
pub fn irsim_python() -> PathBuf {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON
        .get_or_init(|| create("py-venv-irsim", "requirements-irsim.txt"))
        .clone()
}

/// The colcon venv's Python interpreter (tests/colcon_package.rs), creating it if needed;
/// its `bin/` has `colcon` and `cargo-ament-build`.
#[allow(dead_code)] // only tests/colcon_package.rs uses it
pub fn colcon_python() -> PathBuf {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON
        .get_or_init(|| create("py-venv-colcon", "requirements-colcon.txt"))
        .clone()
}

/// `target/<name>` from `tests/py/<requirements>`, under the lock `target/<name>.lock`.
fn create(name: &str, requirements: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = root.join("target");
    let venv = target.join(name);
    let requirements = root.join("tests/py").join(requirements);
    let wanted = std::fs::read_to_string(&requirements)
        .unwrap_or_else(|e| panic!("{}: {e}", requirements.display()));
    std::fs::create_dir_all(&target).expect("create target/");
    let lock_path = target.join(format!("{name}.lock"));
    let lock = std::fs::File::create(&lock_path).expect("create venv lock file");
    lock.lock()
        .unwrap_or_else(|e| panic!("lock {}: {e}", lock_path.display()));
    let marker = venv.join("installed-requirements.txt");
    let python = venv.join("bin/python");
    if std::fs::read_to_string(&marker).ok().as_deref() != Some(wanted.as_str()) {
        let _ = std::fs::remove_dir_all(&venv);
        let base = std::env::var("REFLEX_NAV_PYTHON").unwrap_or_else(|_| "python3".to_string());
        run(Command::new(&base).args(["-m", "venv"]).arg(&venv));
        run(Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "-r",
            ])
            .arg(&requirements));
        std::fs::write(&marker, &wanted).expect("write venv marker");
    }
    drop(lock);
    python
}

fn run(cmd: &mut Command) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
