//! `train --curriculum --seeds FIRST,COUNT [--shard K/N]` (one training per learning seed, a
//! shard training its share) and `train --curriculum --pick DIR...` (the stated rule on
//! held-out validation workspaces), docs/scale-out.md.

use reflex_nav::training::model::Model;
use std::path::Path;
use std::process::{Command, Output};

/// A curriculum small enough for a test: 3 workspaces of 3 starts (workspace seeds 11–13).
const TINY: &str = include_str!("data/curriculum-tiny.yaml");

fn reflex(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_reflex-nav"))
        .current_dir(dir)
        .args(args)
        .output()
        .expect("reflex-nav runs")
}

fn ok(dir: &Path, args: &[&str]) -> Output {
    let out = reflex(dir, args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn files(d: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(d)
        .expect("dir")
        .map(|e| {
            let e = e.expect("entry");
            let bytes = std::fs::read(e.path()).expect("read");
            (e.file_name().to_string_lossy().into_owned(), bytes)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn seeds_sharded_equal_seeds_whole_and_the_pick_follows_the_rule() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let dir = tmp.path();
    std::fs::write(dir.join("tiny.yaml"), TINY).expect("write curriculum");
    // The same command line (the model file records it, without --shard) in two directories.
    let (a, b) = (dir.join("whole"), dir.join("sharded"));
    std::fs::create_dir_all(&a).expect("mkdir");
    std::fs::create_dir_all(&b).expect("mkdir");
    let base = [
        "train",
        "--curriculum",
        "../tiny.yaml",
        "--seeds",
        "5,3",
        "--out",
        "models",
    ];
    let with = |more: &[&'static str]| -> Vec<&str> { base.iter().chain(more).copied().collect() };
    ok(&a, &with(&[]));
    ok(&b, &with(&["--shard", "0/2"]));
    ok(&b, &with(&["--shard", "1/2"]));
    let whole = files(&a.join("models"));
    let names: Vec<&str> = whole.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "curriculum-seed-5.yaml",
            "curriculum-seed-6.yaml",
            "curriculum-seed-7.yaml"
        ]
    );
    let sharded = files(&b.join("models"));
    assert_eq!(sharded.len(), whole.len());
    for ((n, x), (m, y)) in whole.iter().zip(&sharded) {
        assert!(n == m && x == y, "{n}: the sharded seed's model differs");
    }
    std::fs::rename(b.join("models"), dir.join("parts")).expect("move");
    // Seed 5 is the file's own: the same path-finder as a plain `train --curriculum`.
    ok(
        dir,
        &["train", "--curriculum", "tiny.yaml", "--out", "plain.yaml"],
    );
    let plain = Model::load(&dir.join("plain.yaml")).expect("loads");
    let five = Model::load(&dir.join("parts/curriculum-seed-5.yaml")).expect("loads");
    assert_eq!(
        (plain.generator, plain.critic, plain.seed),
        (five.generator, five.critic, 5)
    );
    assert!(!five.training.command.contains("--shard"));

    // The pick: the copied file is the rule's best of the candidates' validation.
    let pick = ok(
        dir,
        &[
            "train",
            "--curriculum",
            "tiny.yaml",
            "--pick",
            "parts",
            "--validation",
            "500000,12",
            "--out",
            "picked.yaml",
            "--json",
        ],
    );
    let v: serde_json::Value = serde_json::from_slice(&pick.stdout).expect("json");
    let picked = v["picked"].as_u64().expect("picked seed");
    let key = |c: &serde_json::Value| {
        let m = &c["metrics"];
        let f = |k: &str| m[k].as_f64().expect("metric");
        (
            f("success"),
            f("spl"),
            -f("collision"),
            -(c["seed"].as_u64().expect("seed") as f64),
        )
    };
    let cands = v["candidates"].as_array().expect("candidates");
    assert_eq!(cands.len(), 3);
    let best = cands
        .iter()
        .max_by(|a, b| key(a).partial_cmp(&key(b)).expect("finite"))
        .expect("one");
    assert_eq!(best["seed"].as_u64(), Some(picked));
    assert_eq!(
        std::fs::read(dir.join("picked.yaml")).expect("picked"),
        std::fs::read(dir.join(format!("parts/curriculum-seed-{picked}.yaml"))).expect("part")
    );

    // Validation seeds that were trained on (11-13) are refused.
    let bad = reflex(
        dir,
        &[
            "train",
            "--curriculum",
            "tiny.yaml",
            "--pick",
            "parts",
            "--validation",
            "12,5",
            "--out",
            "x.yaml",
        ],
    );
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("overlap"));
}
