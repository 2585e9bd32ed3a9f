//! The command line as users and scripts see it (SPEC.md §3).

use std::io::{ErrorKind, Write};
use std::process::{Command, Stdio};

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_reflex-nav"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// Runs the binary with `args`, `input` on its stdin; returns (stdout, stderr, success).
/// The input is written from a thread while the output is read, so that neither side
/// blocks on a full pipe; a child that exits before reading all its input (e.g. on a bad
/// argument) is a valid outcome, judged by its exit and stderr, not a broken pipe here.
fn run_with_stdin_and_stderr(args: &[&str], input: &str) -> (String, String, bool) {
    let mut child = bin()
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("spawn: {e}"));
    let mut stdin = child.stdin.take().unwrap_or_else(|| panic!("no stdin"));
    let data = input.as_bytes().to_vec();
    let writer = std::thread::spawn(move || stdin.write_all(&data));
    let out = child.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    match writer
        .join()
        .unwrap_or_else(|_| panic!("the stdin writer panicked"))
    {
        Err(e) if e.kind() != ErrorKind::BrokenPipe => panic!("writing stdin: {e}"),
        _ => {}
    }
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.success(),
    )
}

/// [`run_with_stdin_and_stderr`] without stderr.
fn run_with_stdin(args: &[&str], input: &str) -> (String, bool) {
    let (out, _, ok) = run_with_stdin_and_stderr(args, input);
    (out, ok)
}

fn json_lines(s: &str) -> Vec<serde_json::Value> {
    s.lines()
        .map(|l| serde_json::from_str(l).unwrap_or_else(|e| panic!("{l}: {e}")))
        .collect()
}

#[test]
fn encode_answers_every_line_and_reports_bad_ones() {
    let input = [
        r#"{"robot":[0,0],"goal":[4,0],"obstacles":[[1,-0.5,0.75],[2,1.5,0.5],[3,0.8,0.5]]}"#,
        r#"{"robot":[0,0],"goal":[4,0],"obstacles":[[1,-0.5,-0.75]]}"#,
        "not json at all",
        r#"{"robot":[1,0],"goal":[4,0],"obstacles":[],"prev":[0,0],"room":[-10,-10,10,10]}"#,
        r#"{"robot":[0,0],"goal":[4,0],"obstacles":[],"extra":1}"#,
    ]
    .join("\n");
    let (out, ok) = run_with_stdin(&["encode"], &input);
    assert!(ok);
    let v = json_lines(&out);
    assert_eq!(v.len(), 5, "one answer per line");
    let s: Vec<f64> = v[0]["signals"]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(|x| x.as_f64())
        .collect();
    let expected = [
        0.6703200460356393,
        0.32314963831996013,
        0.0,
        0.0,
        0.5490915983326621,
    ];
    assert_eq!(s.len(), 5);
    for (a, b) in s.iter().zip(expected) {
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
    assert!(v[0].get("z").is_none(), "z only with prev");
    assert!(
        v[1]["error"].as_str().unwrap_or("").contains("radius"),
        "{}",
        v[1]
    );
    assert!(v[1]["error"].as_str().unwrap_or("").contains("line 2"));
    assert!(v[2]["error"].as_str().unwrap_or("").contains("line 3"));
    assert!((v[3]["z"].as_f64().unwrap_or(f64::NAN) - 0.7408182206817179).abs() < 1e-12);
    assert!(v[4]["error"].as_str().unwrap_or("").contains("extra"));
}

/// An independent check of a printed path: inside the room, no obstacle touched, length
/// < 1.15·d, minimum clearance > 0.2 (obstacles and walls), computed here from the points.
fn check_qo_path(v: &serde_json::Value, start: [f64; 2]) {
    let goal = [8.0, 8.0];
    let obstacles = [[3.0, 6.0], [6.0, 6.0], [6.0, 3.0]];
    assert_eq!(v["outcome"], "goal", "{v}");
    let pts: Vec<[f64; 2]> = v["path"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|p| {
            [
                p[0].as_f64().unwrap_or(f64::NAN),
                p[1].as_f64().unwrap_or(f64::NAN),
            ]
        })
        .collect();
    assert_eq!(pts[0], start);
    let last = pts[pts.len() - 1];
    assert!(((last[0] - goal[0]).powi(2) + (last[1] - goal[1]).powi(2)).sqrt() < 0.05);
    let mut length = 0.0;
    let mut clear = f64::INFINITY;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        length += ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        for p in [a, b] {
            assert!((0.0..=10.0).contains(&p[0]) && (0.0..=10.0).contains(&p[1]));
            clear = clear.min(p[0]).min(p[1]).min(10.0 - p[0]).min(10.0 - p[1]);
        }
        for o in obstacles {
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let t =
                (((o[0] - a[0]) * dx + (o[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            let d = ((a[0] + t * dx - o[0]).powi(2) + (a[1] + t * dy - o[1]).powi(2)).sqrt() - 0.75;
            assert!(d > 0.0, "touches obstacle {o:?}");
            clear = clear.min(d);
        }
    }
    let d = ((goal[0] - start[0]).powi(2) + (goal[1] - start[1]).powi(2)).sqrt();
    assert!(length < 1.15 * d, "length {length} vs d {d}");
    assert!(clear > 0.2, "clearance {clear}");
    assert!((v["length"].as_f64().unwrap_or(0.0) - length).abs() < 1e-9);
    assert!((v["min_clearance"].as_f64().unwrap_or(0.0) - clear).abs() < 1e-9);
}

#[test]
fn train_45_from_3_3_then_run_prints_a_qo_path_for_several_seeds() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    for seed in ["1", "2", "3", "4"] {
        let model = dir.path().join(format!("m{seed}.yaml"));
        let m = model.to_string_lossy().into_owned();
        let st = bin()
            .args([
                "train",
                "--workspace",
                "config/workspaces/paper.yaml",
                "--version",
                "4,5",
                "--seed",
                seed,
                "--start",
                "3,3",
                "--out",
                &m,
            ])
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            st.status.success(),
            "{}",
            String::from_utf8_lossy(&st.stderr)
        );
        let out = bin()
            .args([
                "run",
                "--model",
                &m,
                "--workspace",
                "config/workspaces/paper.yaml",
                "--start",
                "3,3",
                "--json",
            ])
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(out.status.success());
        let v: serde_json::Value =
            serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{e}"));
        check_qo_path(&v, [3.0, 3.0]);
    }
}

#[test]
fn bad_arguments_and_files_fail_with_a_message() {
    let out = bin()
        .args(["train", "--version", "6,1", "--out", "/tmp/x.yaml"])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad version"));
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let bad = dir.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "format: reflex-nav-model\nformat_version: 1\nversion: 4,",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let out = bin()
        .args(["run", "--model", &bad.to_string_lossy(), "--start", "3,3"])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("bad.yaml"));
    let out = bin()
        .args(["run", "--start", "6,6"])
        .output()
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(String::from_utf8_lossy(&out.stderr).contains("inside obstacle"));
    for sub in ["encode", "train", "run"] {
        let out = bin()
            .args([sub, "--help"])
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(out.status.success() && !out.stdout.is_empty());
    }
}

/// `encode --model` encodes as the model does: the general model's `free_ahead` puts in r³'s
/// slot 1 − min(free, 2)/2, `free` being where the line to the goal enters the first obstacle
/// it cuts; the paper's encoding has r³ = 0 in this scene. A missing model is an error.
#[test]
fn encode_with_a_model_uses_its_encoding() {
    let scene =
        r#"{"robot":[0,0],"goal":[4,0],"obstacles":[[1,-0.5,0.75],[2,1.5,0.5],[3,0.8,0.5]]}"#;
    let general = env!("CARGO_MANIFEST_DIR").to_string() + "/config/models/general.yaml";
    let (out, ok) = run_with_stdin(&["encode", "--model", &general], scene);
    assert!(ok, "{out}");
    let v = json_lines(&out);
    let slot = |i: usize| v[0]["signals"][i].as_f64().unwrap_or(f64::NAN);
    // The x axis enters the circle at (1, −0.5), r 0.75 at x = 1 − √(0.75² − 0.5²).
    let free = 1.0 - (0.75f64 * 0.75 - 0.25).sqrt();
    assert!((slot(3) - (1.0 - free / 2.0)).abs() < 1e-12, "{out}");
    let (paper, ok) = run_with_stdin(&["encode"], scene);
    assert!(ok);
    assert_eq!(json_lines(&paper)[0]["signals"][3].as_f64(), Some(0.0));
    let (_, err, ok) =
        run_with_stdin_and_stderr(&["encode", "--model", "/nonexistent/model.yaml"], scene);
    assert!(!ok, "a missing model is an error");
    assert!(err.contains("/nonexistent/model.yaml"), "{err}");
}

/// The bug: `encode --model /nonexistent/model.yaml` exits before reading its stdin, and the
/// test helper panicked on the write's EPIPE instead of judging the exit. More input than a
/// pipe holds makes the early exit certain to break the pipe.
#[test]
fn a_child_exiting_before_reading_its_stdin_is_judged_by_its_exit_not_a_broken_pipe() {
    let scene = r#"{"robot":[0,0],"goal":[4,0],"obstacles":[[1,-0.5,0.75]]}"#.to_string() + "\n";
    let input = scene.repeat(1 << 15);
    assert!(input.len() > 1 << 20, "more than a pipe buffer");
    let (out, err, ok) =
        run_with_stdin_and_stderr(&["encode", "--model", "/nonexistent/model.yaml"], &input);
    assert!(!ok, "a missing model is an error");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains("loading model /nonexistent/model.yaml"),
        "{err}"
    );
}
