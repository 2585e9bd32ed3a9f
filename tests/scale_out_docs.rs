//! docs/scale-out.md prints the scripts of docs/scale-out/ and the test cluster's
//! slurm.conf as they are (the files that tests/slurm.rs runs), and the Kubernetes Indexed Job, which cannot run here, is checked
//! for what an Indexed Job needs and for running the Slurm script's command.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Each `<!-- file: PATH -->` marker of the doc with the body of the fenced block after it.
fn marked_blocks(doc: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = doc.lines().collect();
    let mut out = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let Some(path) = l
            .strip_prefix("<!-- file: ")
            .and_then(|r| r.strip_suffix(" -->"))
        else {
            continue;
        };
        let fence = lines.get(i + 1).copied().unwrap_or("");
        assert!(
            fence.starts_with("```"),
            "{path}: no code block after the marker"
        );
        let body: Vec<&str> = lines[i + 2..]
            .iter()
            .take_while(|b| **b != "```")
            .copied()
            .collect();
        out.push((path.to_string(), body.join("\n") + "\n"));
    }
    out
}

#[test]
fn scale_out_md_prints_every_script_of_docs_scale_out_as_it_is() {
    let doc = std::fs::read_to_string(root().join("docs/scale-out.md")).expect("doc");
    let blocks = marked_blocks(&doc);
    for (path, body) in &blocks {
        let file = std::fs::read_to_string(root().join(path)).expect(path);
        assert!(
            *body == file,
            "docs/scale-out.md's block for {path} differs from the file; the file is:\n{file}"
        );
    }
    let mut printed: Vec<&str> = blocks
        .iter()
        .map(|(p, _)| p.as_str())
        .filter(|p| p.starts_with("docs/scale-out/"))
        .collect();
    printed.sort();
    let mut files: Vec<String> = std::fs::read_dir(root().join("docs/scale-out"))
        .expect("docs/scale-out")
        .map(|e| {
            format!(
                "docs/scale-out/{}",
                e.expect("entry").file_name().to_string_lossy()
            )
        })
        .collect();
    files.sort();
    assert_eq!(printed, files, "each file of docs/scale-out/ printed once");
    assert!(blocks.iter().any(|(p, _)| p == "tests/slurm/slurm.conf.in"));
}

fn manifest() -> serde_yaml::Value {
    let text =
        std::fs::read_to_string(root().join("docs/scale-out/table3-job.yaml")).expect("manifest");
    serde_yaml::from_str(&text).expect("the manifest parses as YAML")
}

/// A stand-in `reflex-nav` in `dir` that writes its arguments, one a line, to `dir/argv`.
fn recorder(dir: &Path) -> PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let path = dir.join("reflex-nav");
    let argv = dir.join("argv");
    let body = format!("#!/bin/sh\nprintf '%s\\n' \"$@\" > '{}'\n", argv.display());
    std::fs::write(&path, body).expect("write recorder");
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    path
}

fn recorded(mut cmd: Command, dir: &Path) -> Vec<String> {
    let _ = std::fs::remove_file(dir.join("argv"));
    let st = cmd
        .current_dir(dir)
        .stdin(Stdio::null())
        .status()
        .expect("runs");
    assert!(st.success(), "{cmd:?}");
    let argv = std::fs::read_to_string(dir.join("argv")).expect("the command ran reflex-nav");
    argv.lines().map(str::to_string).collect()
}

/// The value after `flag` in `argv`.
fn value<'a>(argv: &'a [String], flag: &str) -> &'a str {
    let i = argv.iter().position(|a| a == flag).expect(flag);
    argv.get(i + 1).map(String::as_str).expect(flag)
}

#[test]
fn the_kubernetes_indexed_job_runs_the_slurm_scripts_command_for_its_index() {
    let m = manifest();
    let spec = &m["spec"];
    assert_eq!(m["apiVersion"].as_str(), Some("batch/v1"));
    assert_eq!(m["kind"].as_str(), Some("Job"));
    assert_eq!(spec["completionMode"].as_str(), Some("Indexed"));
    let completions = spec["completions"].as_u64().expect("completions");
    let parallelism = spec["parallelism"].as_u64().expect("parallelism");
    assert!(parallelism >= 1 && parallelism <= completions);
    let pod = &spec["template"]["spec"];
    assert_eq!(pod["restartPolicy"].as_str(), Some("Never"));
    let c = &pod["containers"][0];
    let strs = |v: &serde_yaml::Value| -> Vec<String> {
        let seq = v.as_sequence().expect("a list of strings");
        seq.iter()
            .map(|s| s.as_str().expect("a string").to_string())
            .collect()
    };
    let (command, args) = (strs(&c["command"]), strs(&c["args"]));
    assert_eq!(command, ["/bin/sh", "-c"]);
    assert!(args[0].contains("${JOB_COMPLETION_INDEX}"), "{args:?}");

    // The pod's command for index 7, and table3.sbatch's for array task 7, both with the
    // defaults: the same arguments but for the directory written to.
    let tmp = tempfile::tempdir().expect("tempdir");
    let fake = recorder(tmp.path());
    let mut pod_cmd = Command::new(&command[0]);
    pod_cmd.args(&command[1..]).args(&args);
    let path = format!(
        "{}:{}",
        tmp.path().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    pod_cmd.env("JOB_COMPLETION_INDEX", "7").env("PATH", path);
    let pod_argv = recorded(pod_cmd, tmp.path());
    let mut task = Command::new("bash");
    task.arg(root().join("docs/scale-out/table3.sbatch"))
        .env("SLURM_SUBMIT_DIR", tmp.path())
        .env("SLURM_ARRAY_TASK_ID", "7")
        .env(
            "SLURM_CPUS_PER_TASK",
            c["resources"]["requests"]["cpu"].as_str().expect("cpu"),
        )
        .env("REFLEX_NAV", &fake);
    for v in ["RUNS", "SETTINGS", "SHARDS", "OUT"] {
        task.env_remove(v);
    }
    let task_argv = recorded(task, tmp.path());
    assert_eq!(value(&pod_argv, "--shard"), format!("7/{completions}"));
    assert_eq!(value(&pod_argv, "--out"), "/results/table3-parts");
    assert_eq!(value(&task_argv, "--out"), "results/table3-parts");
    let without_out = |a: &[String]| {
        let i = a.iter().position(|x| x == "--out").expect("--out");
        [&a[..i], &a[i + 2..]].concat()
    };
    assert_eq!(without_out(&pod_argv), without_out(&task_argv));
}
