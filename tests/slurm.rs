//! docs/scale-out.md's scripts (docs/scale-out/) run for real: the sbatch job arrays on a
//! one-node Slurm cluster that the test brings up (Debian's slurmctld, slurmd and MUNGE,
//! tests/slurm/), and the GNU parallel recipes. Each merge and pick gives byte for byte the
//! one-machine result, also after a failed array task is rerun alone.

#[path = "slurm/cluster.rs"]
mod cluster;

use cluster::{Cluster, run};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// How long one job array may take on 2 cores.
const ARRAY_SECS: u64 = 150;
const TINY: &str = include_str!("data/curriculum-tiny.yaml");

fn bin() -> String {
    env!("CARGO_BIN_EXE_reflex-nav").to_string()
}

fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/scale-out")
        .join(name)
}

fn must(what: &str, out: Output) -> Output {
    assert!(
        out.status.success(),
        "{what}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// `reflex-nav ARGS` in `dir`, which must succeed.
fn reflex(dir: &Path, args: &[&str]) -> Output {
    must(
        &format!("{args:?}"),
        run(Command::new(bin()).current_dir(dir).args(args)),
    )
}

/// `bash docs/scale-out/NAME` in `dir` with `env` added; its output, successful or not.
fn bash(dir: &Path, name: &str, env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new("bash");
    cmd.arg(script(name)).current_dir(dir);
    for (k, v) in env {
        cmd.env(k, v);
    }
    run(&mut cmd)
}

fn mkdir(d: PathBuf) -> PathBuf {
    std::fs::create_dir_all(&d).expect("mkdir");
    d
}

/// Every file of directory `a` has the same bytes in `b`, and `b` has no other.
fn same_tree(a: &Path, b: &Path) {
    let files = |d: &Path| {
        let mut v: Vec<(String, Vec<u8>)> = std::fs::read_dir(d)
            .unwrap_or_else(|e| panic!("{}: {e}", d.display()))
            .map(|e| {
                let e = e.expect("entry");
                let bytes = std::fs::read(e.path()).expect("read");
                (e.file_name().to_string_lossy().into_owned(), bytes)
            })
            .collect();
        v.sort();
        v
    };
    let (x, y) = (files(a), files(b));
    let names = |v: &[(String, Vec<u8>)]| v.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&x), names(&y), "{} vs {}", a.display(), b.display());
    assert!(!x.is_empty(), "{} is empty", a.display());
    for ((n, p), (_, q)) in x.iter().zip(&y) {
        assert!(
            p == q,
            "{n} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

/// config/experiments.yaml with a small Table 3 step budget (a quick test), as small.yaml in
/// each of `dirs`.
fn small_settings(dirs: &[&Path]) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let shipped = std::fs::read_to_string(root.join("config/experiments.yaml")).expect("read");
    let small: Vec<String> = shipped
        .lines()
        .map(|l| match l.trim_start().starts_with("max_run_steps:") {
            true => "  max_run_steps: 20000".to_string(),
            false => l.to_string(),
        })
        .collect();
    assert_ne!(
        small.join("\n"),
        shipped.trim_end(),
        "the budget line moved"
    );
    for d in dirs {
        std::fs::write(d.join("small.yaml"), small.join("\n")).expect("write settings");
    }
}

/// Submits `name` as array `array` from `work` and waits for it: each task's final state.
fn array(c: &Cluster, work: &Path, name: &str, array: &str, env: &[(&str, &str)]) -> Vec<String> {
    let id = c.submit(work, &script(name), array, env);
    c.wait(id, ARRAY_SECS).into_values().collect()
}

fn all_completed(c: &Cluster, work: &Path, states: &[String]) {
    if states.iter().any(|s| s != "COMPLETED") {
        let logs = run(Command::new("sh")
            .arg("-c")
            .arg("tail -n 20 logs/*")
            .current_dir(work));
        panic!(
            "tasks {states:?}; their logs:\n{}\n{}",
            String::from_utf8_lossy(&logs.stdout),
            c.diagnostics()
        );
    }
}

/// The table3 scripts' variables for 4 runs in 3 shards with a small step budget.
fn table3_env(reflex_nav: &str) -> [(&'static str, &str); 4] {
    [
        ("REFLEX_NAV", reflex_nav),
        ("RUNS", "4"),
        ("SETTINGS", "small.yaml"),
        ("SHARDS", "3"),
    ]
}

/// Table 3 as a Slurm array of 3 shards (docs/scale-out/table3.sbatch), merged by
/// table3-merge.sh: the one-machine bytes (report on stdout and every file of --out).
fn table3_array(c: &Cluster, tmp: &Path) {
    let (work, whole) = (mkdir(tmp.join("table3")), mkdir(tmp.join("table3-whole")));
    let (work, whole) = (work.as_path(), whole.as_path());
    mkdir(work.join("logs"));
    small_settings(&[work, whole]);
    let one = [
        "experiment",
        "table3",
        "--runs",
        "4",
        "--seed",
        "1",
        "--settings",
        "small.yaml",
        "--out",
        "results/table3",
    ];
    let md = reflex(whole, &one);
    let real = bin();
    let env = table3_env(&real);
    all_completed(c, work, &array(c, work, "table3.sbatch", "0-2", &env));
    let merged = must("merge", bash(work, "table3-merge.sh", &env));
    assert_eq!(
        merged.stdout, md.stdout,
        "the merged report differs from one machine's"
    );
    same_tree(&whole.join("results/table3"), &work.join("results/table3"));
    table3_rerun(c, work, &md, &whole.join("results/table3"));
}

/// The same array with task 1 failing (a wrapper that exits 3 for it and runs the real
/// binary otherwise): the merge refuses until `sbatch --array=1` has rerun it alone, then
/// gives the one-machine bytes (`md`, the files in `whole`).
fn table3_rerun(c: &Cluster, work: &Path, md: &Output, whole: &Path) {
    for d in ["results", "logs"] {
        std::fs::remove_dir_all(work.join(d)).expect("clean");
    }
    mkdir(work.join("logs"));
    let (real, failing) = (bin(), work.join("failing-reflex-nav"));
    let wrapper = format!(
        "#!/bin/sh\n[ \"$SLURM_ARRAY_TASK_ID\" = 1 ] && {{ echo injected >&2; exit 3; }}\n\
         exec {real} \"$@\"\n"
    );
    std::fs::write(&failing, wrapper).expect("write wrapper");
    must("chmod", run(Command::new("chmod").arg("+x").arg(&failing)));
    let failing = failing.display().to_string();
    let states = array(c, work, "table3.sbatch", "0-2", &table3_env(&failing));
    assert_eq!(
        states,
        ["COMPLETED", "FAILED", "COMPLETED"],
        "{}",
        c.diagnostics()
    );
    let env = table3_env(&real);
    let refused = bash(work, "table3-merge.sh", &env);
    assert!(
        !refused.status.success(),
        "a merge of 2 of 3 shards succeeded"
    );
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(err.contains("shard 1/3 is missing"), "{err}");
    all_completed(c, work, &array(c, work, "table3.sbatch", "1", &env));
    let merged = must("merge after the rerun", bash(work, "table3-merge.sh", &env));
    assert_eq!(merged.stdout, md.stdout, "the merge after a rerun differs");
    same_tree(whole, &work.join("results/table3"));
}

/// Four learning seeds of the tiny curriculum as a Slurm array of 2 shards
/// (curriculum.sbatch), then curriculum-pick.sh: the seeds' files, the pick's table and the
/// picked model are the one-machine run's bytes.
fn curriculum_array(c: &Cluster, tmp: &Path) {
    let (work, whole) = (mkdir(tmp.join("seeds")), mkdir(tmp.join("seeds-whole")));
    let (work, whole) = (work.as_path(), whole.as_path());
    mkdir(work.join("logs"));
    for d in [work, whole] {
        std::fs::write(d.join("tiny.yaml"), TINY).expect("write curriculum");
    }
    let real = bin();
    let env = [
        ("REFLEX_NAV", real.as_str()),
        ("CURRICULUM", "tiny.yaml"),
        ("SEEDS", "5,4"),
        ("SHARDS", "2"),
        ("VALIDATION", "500000,12"),
    ];
    let seeds = "results/general-seeds";
    reflex(
        whole,
        &[
            "train",
            "--curriculum",
            "tiny.yaml",
            "--seeds",
            "5,4",
            "--out",
            seeds,
        ],
    );
    let pick_whole = must("pick", bash(whole, "curriculum-pick.sh", &env));
    all_completed(c, work, &array(c, work, "curriculum.sbatch", "0-1", &env));
    same_tree(&whole.join(seeds), &work.join(seeds));
    assert_eq!(
        std::fs::read_dir(work.join(seeds)).expect("seeds").count(),
        4
    );
    let pick = must("pick", bash(work, "curriculum-pick.sh", &env));
    assert_eq!(pick.stdout, pick_whole.stdout, "the pick's table differs");
    let model = |d: &Path| std::fs::read(d.join("results/general.yaml")).expect("picked model");
    assert!(model(work) == model(whole), "the picked model differs");
}

#[test]
fn slurm_arrays_of_the_docs_scripts_merge_and_pick_to_the_one_machine_bytes() {
    cluster::install();
    let tmp = tempfile::tempdir().expect("tempdir");
    let c = Cluster::start(&tmp.path().join("cluster"));
    table3_array(&c, tmp.path());
    curriculum_array(&c, tmp.path());
}

#[test]
fn gnu_parallel_recipes_of_the_docs_give_the_one_machine_bytes() {
    cluster::install();
    let tmp = tempfile::tempdir().expect("tempdir");
    let (work, whole) = (mkdir(tmp.path().join("p")), mkdir(tmp.path().join("whole")));
    let (work, whole) = (work.as_path(), whole.as_path());
    let real = bin();
    // As the docs say: the same bytes as one `experiment table3 --runs 20 --seed 1`.
    let md = reflex(
        whole,
        &[
            "experiment",
            "table3",
            "--runs",
            "20",
            "--seed",
            "1",
            "--out",
            "target/table3",
        ],
    );
    let out = must(
        "table3-parallel.sh",
        bash(work, "table3-parallel.sh", &[("REFLEX_NAV", &real)]),
    );
    assert_eq!(
        out.stdout, md.stdout,
        "the merged report differs from one machine's"
    );
    same_tree(&whole.join("target/table3"), &work.join("target/table3"));
    assert_eq!(
        std::fs::read_dir(work.join("target/table3-parts"))
            .expect("parts")
            .count(),
        8
    );

    for d in [work, whole] {
        std::fs::write(d.join("tiny.yaml"), TINY).expect("write curriculum");
    }
    reflex(
        whole,
        &[
            "train",
            "--curriculum",
            "tiny.yaml",
            "--seeds",
            "1,8",
            "--out",
            "target/seeds",
        ],
    );
    let env = [("REFLEX_NAV", real.as_str()), ("CURRICULUM", "tiny.yaml")];
    must(
        "curriculum-parallel.sh",
        bash(work, "curriculum-parallel.sh", &env),
    );
    same_tree(&whole.join("target/seeds"), &work.join("target/seeds"));
}
