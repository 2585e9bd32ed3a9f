//! The Python test peers' virtual environment: `target/py-venv`, created once from the pinned
//! `tests/py/requirements.txt` (from PyPI), behind a file lock so that parallel test binaries
//! share it. Re-created when the requirements change.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The venv's Python interpreter, creating the venv if needed.
pub fn python() -> PathBuf {
    static PYTHON: OnceLock<PathBuf> = OnceLock::new();
    PYTHON.get_or_init(create).clone()
}

fn create() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = root.join("target");
    let venv = target.join("py-venv");
    let requirements = root.join("tests/py/requirements.txt");
    let wanted = std::fs::read_to_string(&requirements)
        .unwrap_or_else(|e| panic!("{}: {e}", requirements.display()));
    std::fs::create_dir_all(&target).expect("create target/");
    let lock = std::fs::File::create(target.join("py-venv.lock")).expect("create venv lock file");
    lock.lock().expect("lock target/py-venv.lock");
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
