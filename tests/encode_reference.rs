//! `reflex-nav encode` against an independent Python reading of SPEC.md §2
//! (tests/py/encode_reference.py, atan2 quadrants, no shared code) on random scenes: the
//! five signals and z must agree to 1e-12.

use rand::RngExt;
use std::io::{ErrorKind, Write};
use std::process::{Command, Stdio};

/// Runs `cmd` with `input` on its stdin (written from a thread while its output is read, so
/// that neither side blocks on a full pipe); its stdout. A child that exits before reading
/// all its input fails on its exit status, not on the broken pipe.
fn run(cmd: &mut Command, input: &str) -> String {
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("spawn {cmd:?}: {e}"));
    let mut stdin = child.stdin.take().unwrap_or_else(|| panic!("no stdin"));
    let data = input.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(data.as_bytes()));
    let out = child.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{cmd:?} failed: {stderr}");
    match writer
        .join()
        .unwrap_or_else(|_| panic!("the stdin writer panicked"))
    {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => panic!("writing stdin: {e}"),
        _ => {}
    }
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn encode_matches_an_independent_implementation_to_1e_12() {
    let mut rng = reflex_nav::rng::seeded(2024);
    let mut lines = Vec::new();
    for i in 0..3000 {
        let mut p = || [rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)];
        let robot = p();
        let goal = p();
        let n = rng.random_range(0..10usize);
        // Some scenes crowd obstacles around the robot and the line to the goal, so that the
        // penetration (r_c) and inside cases are exercised, not only far obstacles.
        let obstacles: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                let t: f64 = rng.random_range(0.0..1.0);
                let near = [
                    robot[0] + t * (goal[0] - robot[0]),
                    robot[1] + t * (goal[1] - robot[1]),
                ];
                let c = if i % 2 == 0 {
                    [
                        near[0] + rng.random_range(-1.0..1.0),
                        near[1] + rng.random_range(-1.0..1.0),
                    ]
                } else {
                    [rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)]
                };
                [c[0], c[1], rng.random_range(0.1..1.5)]
            })
            .collect();
        let mut scene = serde_json::json!({"robot": robot, "goal": goal, "obstacles": obstacles});
        if i % 3 == 0 {
            // A short step, so that many are collision-free.
            scene["prev"] = serde_json::json!([
                robot[0] + rng.random_range(-0.5..0.5),
                robot[1] + rng.random_range(-0.5..0.5)
            ]);
        }
        lines.push(scene.to_string());
    }
    let input = lines.join("\n") + "\n";
    let ours = run(
        Command::new(env!("CARGO_BIN_EXE_reflex-nav")).arg("encode"),
        &input,
    );
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/py/encode_reference.py");
    let theirs = run(Command::new("python3").arg(script), &input);
    let (ours, theirs): (Vec<&str>, Vec<&str>) = (ours.lines().collect(), theirs.lines().collect());
    assert_eq!(ours.len(), lines.len());
    assert_eq!(theirs.len(), lines.len());
    let (mut inside, mut penetrating, mut with_z) = (0, 0, 0);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let a: serde_json::Value = serde_json::from_str(a).unwrap_or_else(|e| panic!("{e}"));
        let b: serde_json::Value = serde_json::from_str(b).unwrap_or_else(|e| panic!("{e}"));
        for k in 0..5 {
            let (x, y) = (
                a["signals"][k].as_f64().unwrap_or(f64::NAN),
                b["signals"][k].as_f64().unwrap_or(f64::NAN),
            );
            assert!(
                (x - y).abs() <= 1e-12,
                "line {i} signal {k}: {x} vs {y}\n{}",
                lines[i]
            );
            if k > 0 && x == 1.0 {
                inside += 1;
            }
            if k > 0 && x > 0.76 && x < 1.0 {
                penetrating += 1;
            }
        }
        if let Some(z) = b.get("z").and_then(|z| z.as_f64()) {
            with_z += 1;
            let ours_z = a["z"].as_f64().unwrap_or(f64::NAN);
            assert!(
                (ours_z - z).abs() <= 1e-12,
                "line {i} z: {ours_z} vs {z}\n{}",
                lines[i]
            );
        }
    }
    assert!(
        inside > 50 && penetrating > 50 && with_z == 1000,
        "coverage: {inside} inside, {penetrating} penetrating, {with_z} z"
    );
}
