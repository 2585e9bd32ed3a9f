//! Short versions of `reflex-nav experiment`: shapes and JSON schemas, determinism whatever
//! the number of threads, and the paper's qualitative findings that any faithful
//! implementation must show. Few runs, so that `cargo test --release` stays quick.

use reflex_nav::experiments::evaluate::draw_episode;
use reflex_nav::experiments::noise::{Noisy, Panel10};
use reflex_nav::experiments::{self as ex, Params, Report, no_ticks};
use reflex_nav::pathfinder::paths::Perception;
use reflex_nav::pathfinder::version::Version;
use reflex_nav::training::model::{Model, PAPER_MODEL};
use reflex_nav::world::geometry::Point;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn model() -> Model {
    Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join(PAPER_MODEL))
        .expect("shipped model loads")
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool")
        .install(f)
}

fn svg_ok(r: &Report, name: &str) {
    let f = r
        .files
        .iter()
        .find(|f| f.name == name)
        .unwrap_or_else(|| panic!("{} has no {name}", r.name));
    assert!(
        f.contents.starts_with("<svg") && f.contents.trim_end().ends_with("</svg>"),
        "{name}"
    );
    assert!(f.contents.contains("<polyline"), "{name} draws no path");
    assert!(
        r.markdown.contains(&format!("{{dir}}/{name}")),
        "{} does not embed {name}",
        r.name
    );
}

/// Table 3 with 3 runs per version: 25 cells in the documented schema, every run reaches a
/// stable qo-path (§5.1: "every version, if given enough time, produces a stable qo-path"),
/// and discrepancy-based eligibilities beat intensity-based ones on average (§5.1.1).
#[test]
fn table3_schema_every_run_succeeds_and_discrepancy_beats_intensity() {
    let p = Params::paper(3, 7);
    let g = ex::table3::run_table3(&p, &no_ticks);
    let r = ex::table3::table3_report(&g);
    let cells = r.json["cells"].as_array().expect("cells");
    assert_eq!(cells.len(), 25);
    let mut seen = std::collections::HashSet::new();
    for c in cells {
        let b = c["baseline"].as_u64().expect("baseline");
        let e = c["eligibility"].as_u64().expect("eligibility");
        assert!((1..=5).contains(&b) && (1..=5).contains(&e));
        assert!(seen.insert((b, e)), "duplicate cell {b},{e}");
        assert_eq!(c["runs"].as_u64(), Some(3));
        for k in ["mean_steps", "std_steps", "mean_reinits"] {
            let v = c[k].as_f64().unwrap_or(-1.0);
            assert!(v.is_finite() && v >= 0.0, "{k} = {v}");
        }
        assert_eq!(
            c["failures"].as_u64(),
            Some(0),
            "cell {b},{e} has failed runs"
        );
        assert!(c["mean_steps"].as_f64().unwrap_or(0.0) > 0.0);
    }
    let f = ex::table3::findings(&g);
    assert!(
        f.discrepancy_over_intensity < 1.0,
        "discrepancy-based eligibilities should need fewer steps: ratio {}",
        f.discrepancy_over_intensity
    );
    // Markdown and CSV carry paper, ours and ratio.
    assert!(r.markdown.contains("34939") && r.markdown.contains("ours / paper"));
    let csv = &r.files[0].contents;
    assert_eq!(csv.lines().count(), 26);
    assert!(csv.starts_with("baseline,eligibility,runs,paper_mean_steps,mean_steps,ratio"));
    // Tables 4, 6, 7 come from the same grid.
    let t4 = ex::table3::table4_report(&g);
    assert_eq!(t4.json["cells"].as_array().map(Vec::len), Some(25));
    let v = ex::table3::variance_report(&g);
    assert_eq!(v.json["table6"].as_array().map(Vec::len), Some(9));
    assert_eq!(v.json["table7"].as_array().map(Vec::len), Some(36));
    for e in v.json["table7"].as_array().into_iter().flatten() {
        let s = e["significance"].as_f64().unwrap_or(-1.0);
        assert!((0.0..=1.0).contains(&s));
    }
}

/// The same seed gives the same JSON on 1 and on 2 threads (D14).
#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let p = Params::paper(2, 3);
    let versions: Vec<Version> = ["4,5", "1,3", "5,4"]
        .iter()
        .filter_map(|v| v.parse().ok())
        .collect();
    let run = |t| {
        in_pool(t, || {
            let g = ex::table3::run_grid(&p, &versions, p.constants, &no_ticks);
            let m = model();
            let mut q = p.clone();
            q.runs = 4;
            let e = ex::evaluate::run(&q, &m, &no_ticks);
            let n = ex::noise::run(&q, &m, &no_ticks);
            (
                serde_json::to_string(&g).unwrap_or_default(),
                e.json,
                n.json,
                e.files,
                n.files,
            )
        })
    };
    let a = run(1);
    let b = run(2);
    assert_eq!(a.0, b.0);
    assert_eq!(a.1, b.1);
    assert_eq!(a.2, b.2);
    assert_eq!(a.3, b.3);
    assert_eq!(a.4, b.4);
    // And another seed gives another grid.
    let mut p2 = p.clone();
    p2.seed = 4;
    let c = ex::table3::run_grid(&p2, &versions, p2.constants, &no_ticks);
    assert_ne!(serde_json::to_string(&c).unwrap_or_default(), a.0);
}

/// Table 5 / Fig. 8 with one run per principle; Fig. 6 with two runs.
#[test]
fn principles_and_first_pathfinder_shapes() {
    let p = Params::paper(1, 5);
    let x = ex::principles::run(&p, &no_ticks);
    assert_eq!(x.eh.len(), 1);
    assert_eq!(x.mf.len(), 1);
    // Same seed, same first phase for EH and MF (a paired comparison).
    assert_eq!(x.eh[0].phase1_steps, x.mf[0].phase1_steps);
    let t5 = ex::principles::table5_report(&x);
    let pr = t5.json["principles"].as_array().expect("principles");
    assert_eq!(pr.len(), 2);
    assert_eq!(pr[0]["principle"], "EH");
    assert_eq!(pr[1]["principle"], "MF");
    assert!(pr[0]["mean_steps"].as_f64().is_some_and(f64::is_finite));
    let f8 = ex::principles::fig8_report(&x, &p);
    svg_ok(&f8, "fig8.svg");
    let q = Params::paper(2, 5);
    let f6 = ex::maps::fig6(&q, &no_ticks);
    svg_ok(&f6, "fig6.svg");
    assert_eq!(f6.json["steps"].as_array().map(Vec::len), Some(2));
    // The first path-finder learnt every unobstructed start (§5.2.1).
    for n in f6.json["qo_starts"].as_array().into_iter().flatten() {
        assert_eq!(n.as_f64(), f6.json["unobstructed_starts"].as_f64());
    }
}

/// Figs. 9–14 and the evaluation from the shipped model, few runs.
#[test]
fn model_experiments_shapes() {
    let m = model();
    let p = Params::paper(2, 9);
    let f9 = ex::maps::fig9(&p, Some(&m), &no_ticks);
    svg_ok(&f9, "fig9.svg");
    assert_eq!(
        f9.json["starts"].as_array().map(Vec::len),
        Some(p.workspace.training_starts.len())
    );
    let n = ex::noise::run(&p, &m, &no_ticks);
    svg_ok(&n, "fig10.svg");
    assert_eq!(n.json["variants"].as_array().map(Vec::len), Some(3));
    let g = ex::generalization::run(&Params::paper(1, 9), &m, &no_ticks);
    for f in ["fig11.svg", "fig12.svg", "fig13.svg"] {
        svg_ok(&g, f);
    }
    for fx in g.json["fixed"].as_array().into_iter().flatten() {
        let r = &fx["relearning"];
        // Relearning never makes the path-finder worse on its training starts.
        assert!(r["qo_after"].as_u64() >= r["qo_before"].as_u64());
    }
    let d = ex::dynamic::run(&Params::paper(3, 9), &m, &no_ticks);
    svg_ok(&d, "fig14.svg");
    assert_eq!(d.json["panels"].as_array().map(Vec::len), Some(2));
    let e = ex::evaluate::run(&Params::paper(6, 9), &m, &no_ticks);
    svg_ok(&e, "evaluate.svg");
    for k in ["path_finder", "potential_field"] {
        let x = &e.json[k];
        assert_eq!(x["episodes"].as_u64(), Some(6));
        let total = x["success"].as_f64().unwrap_or(0.0)
            + x["collision"].as_f64().unwrap_or(0.0)
            + x["timeout"].as_f64().unwrap_or(0.0);
        assert!((total - 1.0).abs() < 1e-12, "{k}: outcomes sum to {total}");
        let spl = x["spl"].as_f64().unwrap_or(-1.0);
        assert!((0.0..=1.0).contains(&spl));
    }
}

/// Random evaluation workspaces follow their definition: obstacle count and radii in range,
/// start and goal clear, far enough apart, and a collision-free path exists.
#[test]
fn evaluation_workspaces_are_non_maze_like() {
    let p = Params::paper(1, 11);
    let e = &p.settings.evaluate;
    for i in 0..30 {
        let mut rng = p.rng(99, i);
        let ep = draw_episode(&p, &mut rng);
        let ws = &ep.workspace;
        assert!((e.obstacles[0]..=e.obstacles[1]).contains(&ws.obstacles.len()));
        for o in &ws.obstacles {
            assert!(o.radius >= e.radius[0] && o.radius < e.radius[1]);
            for q in [ep.start, ws.goal] {
                assert!((q - o.center).norm() - o.radius >= e.min_endpoint_clearance);
            }
        }
        let d = (ws.goal - ep.start).norm();
        assert!(d >= e.min_start_goal);
        assert!(
            ep.shortest >= d - 1e-12,
            "shortest {} < straight {d}",
            ep.shortest
        );
        assert!(ep.draws < e.max_draws);
    }
}

/// D13: noise of amplitude a moves every signal by at most a·q and keeps it in [0, 1];
/// amplitude 0 is the true encoding.
#[test]
fn noise_is_multiplicative_bounded_and_clamped() {
    let p = Params::paper(1, 1);
    let ws = &p.workspace;
    let k = p.constants.signals;
    let robot = Point::new(4.5, 4.8);
    let truth = reflex_nav::pathfinder::encoding::encode(robot, ws.goal, &ws.obstacles, &k);
    let mut rng = reflex_nav::rng::seeded(5);
    let mut zero = Noisy {
        panel: Panel10::Sensors,
        amplitude: 0.0,
        k,
        rng: &mut rng,
    };
    assert_eq!(zero.perceive(robot, ws.goal, ws.scene()), truth);
    let mut rng = reflex_nav::rng::seeded(5);
    let mut a = Noisy {
        panel: Panel10::Signals,
        amplitude: 0.2,
        k,
        rng: &mut rng,
    };
    let mut differs = false;
    for _ in 0..100 {
        let s = a.perceive(robot, ws.goal, ws.scene());
        for (x, t) in s.as_array().iter().zip(truth.as_array()) {
            assert!((0.0..=1.0).contains(x));
            assert!((x - t).abs() <= 0.2 * t + 1e-12, "{x} vs {t}");
            differs |= x != &t;
        }
    }
    assert!(differs);
}

/// The CLI: `experiment table3 --json` prints the documented schema; `experiment all` writes
/// RESULTS.md with its figures, the same bytes on 1 and on 2 threads.
#[test]
fn cli_table3_json_and_all_regenerates_identically() {
    let exe = env!("CARGO_BIN_EXE_reflex-nav");
    let out = Command::new(exe)
        .args([
            "experiment",
            "table3",
            "--runs",
            "1",
            "--seed",
            "2",
            "--json",
        ])
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    let cells = v["cells"].as_array().expect("cells");
    assert_eq!(cells.len(), 25);
    for k in [
        "baseline",
        "eligibility",
        "runs",
        "mean_steps",
        "std_steps",
        "mean_reinits",
        "failures",
    ] {
        assert!(cells.iter().all(|c| c.get(k).is_some()), "missing {k}");
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let mut reports = Vec::new();
    for threads in ["1", "2"] {
        let res = dir.path().join(format!("t{threads}"));
        let out = Command::new(exe)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args([
                "experiment",
                "all",
                "--runs",
                "1",
                "--seed",
                "3",
                "--threads",
                threads,
                "--out",
            ])
            .arg(res.join("results"))
            .arg("--report")
            .arg(res.join("RESULTS.md"))
            .output()
            .expect("runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let md = std::fs::read_to_string(res.join("RESULTS.md")).expect("RESULTS.md");
        for svg in [
            "fig6", "fig8", "fig9", "fig10", "fig11", "fig12", "fig13", "fig14", "evaluate",
        ] {
            assert!(
                md.contains(&format!("](results/{svg}.svg)")),
                "{svg} not embedded"
            );
            assert!(res.join("results").join(format!("{svg}.svg")).exists());
        }
        assert!(md.contains("## Where ours differ from the paper"));
        assert!(!md.contains("{dir}"));
        reports.push(md);
    }
    let same = reports[1]
        .replace("--threads 2", "--threads 1")
        .replace("/t2/", "/t1/");
    assert_eq!(reports[0], same);
}

/// Bad arguments are refused with a message, not a panic.
#[test]
fn cli_refuses_bad_arguments() {
    let exe = env!("CARGO_BIN_EXE_reflex-nav");
    let out = Command::new(exe)
        .args(["experiment", "table3", "--runs", "0"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--runs"));
    let out = Command::new(exe)
        .args([
            "experiment",
            "noise",
            "--runs",
            "1",
            "--model",
            "/nonexistent/model.yaml",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/model.yaml"));
    let out = Command::new(exe)
        .args(["experiment", "table8"])
        .output()
        .expect("runs");
    assert!(!out.status.success());
}
