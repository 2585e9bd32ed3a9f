//! Helpers shared by the fuzz targets.

use std::path::PathBuf;

/// A scratch file of this fuzzing process, named `name` (the bag reader reads files: each
/// input is written here first). Under `$TMPDIR`; `TMPDIR=/dev/shm` keeps it in memory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("reflex-nav-fuzz-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    dir.join(name)
}

/// A scratch directory of this fuzzing process, emptied.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = scratch(name);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::create_dir_all(&dir);
    dir
}

/// Reads a whole bag the way `reflex-nav replay` and `play` do; every message and damage
/// report is touched, so that anything lazy is exercised too.
pub fn read_bag(path: &std::path::Path) {
    let Ok(reader) = reflex_nav::bag::BagReader::open(path) else {
        return;
    };
    let _ = reader.message_count_hint();
    let mut out = reader.read_all();
    for d in &out.damage {
        let _ = d.to_string();
    }
    if let Some(meta) = reader.metadata() {
        let _ = out.disagreements_with(meta);
    }
    out.sort_by_log_time();
    let _ = out.messages.iter().map(|m| m.data.len()).sum::<usize>();
}
