//! DDS-level fuzz (issue 11 §1): while a good Cyclone DDS peer drives the node, a second
//! participant publishes random and mutated CDR on every topic the node subscribes to
//! (goal_pose, pose, odom, obstacles, plan) at 1 kHz (tests/py/fault_peer.py `fuzz`). The
//! node keeps answering the good peer, never publishes a non-finite command, and counts
//! what it rejected (its shutdown line `rejected inputs: ...`).
//!
//! Sized for CI: 12 s. The longer run of docs/fuzzing.md: `DDS_FUZZ_SECONDS=60 cargo test
//! --release --test dds_fuzz -- --nocapture` (DDS_FUZZ_SEED picks the mutations).

mod common;

use common::node_proc::NodeProc;
use std::collections::BTreeMap;

/// `rejected inputs: goal_pose 3, pose 10, ...` from the node's log.
fn rejected_counts(log: &str) -> BTreeMap<String, u64> {
    let line = log
        .lines()
        .rfind(|l| l.contains("rejected inputs:"))
        .unwrap_or_else(|| panic!("no `rejected inputs:` line in the node's log:\n{log}"));
    let list = line.split("rejected inputs:").nth(1).unwrap_or("");
    list.split(',')
        .filter_map(|item| {
            let mut it = item.split_whitespace();
            Some((it.next()?.to_string(), it.next()?.parse().ok()?))
        })
        .collect()
}

#[test]
fn random_and_mutated_cdr_at_1_khz_the_node_keeps_answering_and_counts_what_it_rejected() {
    let seconds: f64 = std::env::var("DDS_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(12.0);
    let seed = std::env::var("DDS_FUZZ_SEED").unwrap_or_else(|_| "1".into());
    let dir = tempfile::tempdir().unwrap();
    let mut node = NodeProc::start(186, dir.path(), &["-p", "stuck_timeout_s:=0.0"], &[]);
    // `seconds` at 1 kHz: as many messages, at most at 1 kHz, however long a loaded machine
    // takes (at most ten times as long).
    let count = (1000.0 * seconds) as u64;
    let out = node.fault_peer(
        "fuzz",
        &[
            "--seconds",
            &(10.0 * seconds).to_string(),
            "--count",
            &count.to_string(),
            "--rate",
            "1000",
            "--seed",
            &seed,
        ],
    );
    eprintln!("{}", serde_json::to_string_pretty(&out).unwrap());
    assert_eq!(out["write_errors"], serde_json::json!([]));
    let sent: BTreeMap<String, u64> = out["sent"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, v)| (k.clone(), v.as_u64().unwrap()))
        .collect();
    let total: u64 = sent.values().sum();
    // The peer is Python on a shared machine: it must send at least half of them within
    // ten times the time.
    let fuzz_s = out["fuzz_seconds"].as_f64().unwrap();
    assert!(
        total as f64 >= 0.5 * 1000.0 * seconds,
        "{total} messages in {fuzz_s} s"
    );

    // The good peer was answered all along, and nothing non-finite was ever commanded.
    let exchanges = out["exchanges"].as_u64().unwrap();
    let answered = out["answered"].as_u64().unwrap();
    assert!(exchanges > 20, "{out}");
    assert!(
        answered * 100 >= exchanges * 99,
        "answered {answered} of {exchanges} poses"
    );
    assert!(
        out["final"].is_object(),
        "answers after the fuzz: {}",
        out["final"]
    );
    assert_eq!(out["non_finite_steps"], serde_json::json!([]));
    assert_eq!(out["non_finite_twists"], serde_json::json!([]));
    assert!(out["twists_seen"].as_u64() > Some(0));
    assert!(node.alive(), "{}", node.log_text());

    // What it rejected, counted per topic: never more than was sent, and on pose and odom
    // (where the fuzz sends only what must be rejected) some of everything.
    assert_eq!(node.terminate(), Some(0), "{}", node.log_text());
    let rejected = rejected_counts(&node.log_text());
    eprintln!("rejected by the node: {rejected:?}");
    for topic in ["goal_pose", "pose", "odom", "obstacles", "plan"] {
        let r = rejected.get(topic).copied().unwrap_or(0);
        assert!(r > 0, "nothing rejected on {topic}: {rejected:?}");
        assert!(
            r <= sent[topic],
            "{topic}: rejected {r} of {} sent",
            sent[topic]
        );
    }
}
