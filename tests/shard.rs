//! Scale-out (docs/scale-out.md): `experiment NAME --shard K/N --out DIR` computes one shard
//! of the runs; `experiment merge DIR...` gives exactly the unsharded run's output.

use std::path::Path;
use std::process::{Command, Output};

fn reflex(dir: &Path, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// config/experiments.yaml with a small Table 3 step budget, so that the test is quick.
fn small_settings(dir: &Path) -> String {
    let shipped = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("config/experiments.yaml"),
    )
    .expect("settings");
    let small: String = shipped
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("max_run_steps:") {
                "  max_run_steps: 20000".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    assert_ne!(
        small.trim_end(),
        shipped.trim_end(),
        "the budget line moved"
    );
    let path = dir.join("small.yaml");
    std::fs::write(&path, small).expect("write settings");
    path.display().to_string()
}

/// Every file of `a` has the same bytes in `b`, and `b` has no other.
fn same_tree(a: &Path, b: &Path) {
    let names = |d: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .expect("dir")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(a), names(b));
    for n in names(a) {
        let (x, y) = (std::fs::read(a.join(&n)), std::fs::read(b.join(&n)));
        assert_eq!(x.expect("read"), y.expect("read"), "{n} differs");
    }
}

/// Runs `experiment` whole and as `shards` shards, merges them, and checks that the merge
/// prints and writes the same bytes as the whole run (Markdown and --json).
fn sharded_equals_whole(experiment: &str, extra: &[&str], shards: usize) {
    let tmp = tempfile::tempdir().expect("tempdir");
    let (whole, merged) = (tmp.path().join("whole"), tmp.path().join("merged"));
    std::fs::create_dir_all(&whole).expect("mkdir");
    std::fs::create_dir_all(&merged).expect("mkdir");
    let with = |more: &[&str]| -> Vec<String> {
        let v: Vec<String> = ["experiment", experiment]
            .iter()
            .chain(extra)
            .chain(more)
            .map(|s| s.to_string())
            .collect();
        v
    };
    let run = |dir: &Path, args: Vec<String>| {
        reflex(dir, &args.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let md_whole = run(&whole, with(&["--out", "out"]));
    let json_whole = run(&whole, with(&["--json"]));
    let parts = tmp.path().join("parts");
    let parts_s = parts.display().to_string();
    for k in 0..shards {
        let s = format!("{k}/{shards}");
        let out = run(tmp.path(), with(&["--shard", &s, "--out", &parts_s]));
        assert!(out.stdout.is_empty(), "a shard prints no report");
    }
    let n = std::fs::read_dir(&parts).expect("parts").count();
    assert_eq!(n, shards, "one partial result per shard");
    let merge = |more: &[&str]| {
        let mut a = vec!["experiment", "merge", &parts_s];
        a.extend(more);
        reflex(&merged, &a)
    };
    let md_merged = merge(&["--out", "out"]);
    let json_merged = merge(&["--json"]);
    assert_eq!(
        String::from_utf8_lossy(&md_merged.stdout),
        String::from_utf8_lossy(&md_whole.stdout)
    );
    assert_eq!(json_merged.stdout, json_whole.stdout);
    assert!(!json_whole.stdout.is_empty());
    same_tree(&whole.join("out"), &merged.join("out"));
}

#[test]
fn table3_in_three_shards_merges_to_the_unsharded_output() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let settings = small_settings(tmp.path());
    sharded_equals_whole(
        "table3",
        &["--runs", "4", "--seed", "5", "--settings", &settings],
        3,
    );
}

#[test]
fn noise_and_dynamic_in_two_shards_merge_to_the_unsharded_output() {
    let repo = env!("CARGO_MANIFEST_DIR");
    let model = format!("{repo}/config/models/paper.yaml");
    sharded_equals_whole("noise", &["--runs", "3", "--model", &model], 2);
    sharded_equals_whole("dynamic", &["--runs", "5", "--model", &model], 2);
}

#[test]
fn trained_path_finders_in_two_shards_merge_to_the_unsharded_output() {
    // fig6, table5 and fig9 --train record the path-finders their runs train.
    sharded_equals_whole("fig6", &["--runs", "3"], 2);
    sharded_equals_whole("table5", &["--runs", "2"], 2);
    sharded_equals_whole("fig9", &["--train", "--runs", "2"], 2);
}

#[test]
fn generalization_and_evaluate_in_shards_merge_to_the_unsharded_output() {
    let repo = env!("CARGO_MANIFEST_DIR");
    let model = format!("{repo}/config/models/paper.yaml");
    // Three relearning jobs and two random variants over two shards (one shard gets two
    // relearnings and one variant); evaluate's episodes over three.
    sharded_equals_whole("generalization", &["--runs", "2", "--model", &model], 2);
    sharded_equals_whole("evaluate", &["--runs", "5"], 3);
}

#[test]
fn merge_refuses_incomplete_or_mixed_partials_and_shard_needs_a_shardable_experiment() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let settings = small_settings(tmp.path());
    let dir = tmp.path();
    let base = [
        "experiment",
        "table3",
        "--runs",
        "2",
        "--settings",
        &settings,
    ];
    let shard = |k: &str, seed: &str, out: &str| {
        let mut a = base.to_vec();
        a.extend(["--seed", seed, "--shard", k, "--out", out]);
        reflex(dir, &a);
    };
    shard("0/2", "1", "a");
    let fails = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
            .current_dir(dir)
            .args(args)
            .output()
            .expect("runs");
        assert!(!out.status.success(), "{args:?} should fail");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    assert!(fails(&["experiment", "merge", "a"]).contains("shard 1/2 is missing"));
    shard("1/2", "2", "b");
    assert!(fails(&["experiment", "merge", "a", "b"]).contains("does not belong"));
    assert!(
        fails(&["experiment", "tune", "--shard", "0/2", "--out", "c"])
            .contains("cannot be sharded")
    );
    assert!(fails(&["experiment", "table3", "--shard", "2/2", "--out", "c"]).contains("K/N"));
}
