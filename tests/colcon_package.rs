//! The node packaged and launched as ROS users expect (issue 23 §6): package.xml read by
//! catkin_pkg; `colcon build --packages-select reflex_nav` with colcon-core,
//! colcon-ros-cargo and cargo-ament-build (tests/py/requirements-colcon.txt, a venv made
//! by tests/common/pyenv.rs) where no ROS 2 is installed, into an install tree where
//! `ros2 run reflex_nav reflex_nav` finds the node; the launch files (read with Python's
//! ast: ROS 2's `launch` is not on PyPI) and config/nav2/nav2_params.yaml, used as they
//! are. The node's run: domain 207.

mod common;

use common::pyenv;
use futures::FutureExt;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::wire::lifecycle_messages as lm;
use ros2_client::qos::{Durability, History, QosProfile, WhenFull};
use ros2_client::{
    Context, ContextOptions, Name, NodeName, NodeOptions, ServiceMapping, ServiceTypeName,
};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const DOMAIN: u16 = 207;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The node's executable for ROS (`lib/reflex_nav/reflex_nav` once installed).
fn ros_executable() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_reflex_nav"))
}

fn ok(out: Output, what: &str) -> String {
    assert!(
        out.status.success(),
        "{what} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Runs tests/py/<script> with `args` in `python`; its JSON output.
fn py_json(python: &Path, script: &str, args: &[&Path]) -> Value {
    let out = Command::new(python)
        .arg(root().join("tests/py").join(script))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("run {script}: {e}"));
    let text = ok(out, script);
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{script}: {e}: {text}"))
}

fn strings(v: &Value) -> Vec<String> {
    let a = v.as_array().unwrap_or_else(|| panic!("not an array: {v}"));
    a.iter()
        .map(|s| s.as_str().unwrap_or_else(|| panic!("{s}")).to_string())
        .collect()
}

#[test]
fn package_xml_is_read_by_catkin_pkg_and_agrees_with_cargo_toml() {
    let info = py_json(&pyenv::colcon_python(), "package_info.py", &[root()]);
    assert_eq!(info["warnings"], serde_json::json!([]), "{info}");
    assert_eq!(info["format"], 3);
    assert_eq!(info["name"], "reflex_nav");
    assert_eq!(info["build_type"], "ament_cargo", "colcon-ros-cargo's");
    let cargo = &info["cargo"];
    assert_eq!(
        info["name"], cargo["name"],
        "cargo-ament-build installs by this name"
    );
    assert_eq!(info["version"], cargo["version"]);
    assert_eq!(info["licenses"], serde_json::json!([cargo["license"]]));
    let bins = strings(&cargo["bins"]);
    assert!(bins.contains(&"reflex_nav".into()) && bins.contains(&"reflex-nav".into()));
    assert_eq!(strings(&cargo["install_to_share"]), ["launch", "config"]);
    // Every message package the node speaks (msgs/ has their definitions) is a run
    // dependency.
    let deps = strings(&info["exec_depends"]);
    let mut spoken: Vec<String> = std::fs::read_dir(root().join("msgs/ros2_std"))
        .expect("msgs/ros2_std")
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    spoken.push("reflex_nav_msgs".into());
    for p in &spoken {
        assert!(deps.contains(p), "{p} is not an exec_depend: {deps:?}");
    }
    // And the packages the launch files run or import.
    for p in [
        "launch",
        "launch_ros",
        "nav2_common",
        "nav2_costmap_2d",
        "nav2_lifecycle_manager",
    ] {
        assert!(deps.contains(&p.to_string()), "{p}: {deps:?}");
    }
}

/// The cargo target dir and profile this test binary was built in (colcon reuses them).
fn built_target() -> (PathBuf, String) {
    let exe = ros_executable();
    let profile_dir = exe.parent().expect("profile dir");
    let profile = profile_dir
        .file_name()
        .expect("profile name")
        .to_string_lossy()
        .into_owned();
    (
        profile_dir.parent().expect("target dir").to_path_buf(),
        profile,
    )
}

/// Removes what `cargo test` sets for a test process (CARGO_MANIFEST_DIR, CARGO_PKG_*, ...):
/// a build script that reads one (ring's reads CARGO_MANIFEST_DIR) would otherwise see it
/// change between this build and the plain `cargo build`/`cargo test`, and both would
/// rebuild the crate and all that depends on it.
fn without_cargo_test_env(cmd: &mut Command) {
    for (k, _) in std::env::vars_os() {
        let k = k.to_string_lossy();
        let set_by_cargo_test = k == "CARGO"
            || k == "OUT_DIR"
            || [
                "MANIFEST_",
                "PKG_",
                "CRATE_",
                "BIN_",
                "PRIMARY_PACKAGE",
                "TARGET_TMPDIR",
                "RUSTC_CURRENT_DIR",
            ]
            .iter()
            .any(|p| k.starts_with(&format!("CARGO_{p}")));
        if set_by_cargo_test {
            cmd.env_remove(&*k);
        }
    }
}

/// `WS/shim/cargo`: runs the real cargo (this test's `$CARGO`) with `--target-dir LINK`
/// replaced by `--target-dir TARGET`. Returns the real cargo's path.
fn cargo_shim(ws: &Path, link: &Path, target: &Path) -> PathBuf {
    let real = PathBuf::from(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    let dir = ws.join("shim");
    std::fs::create_dir_all(&dir).unwrap();
    let script = format!(
        "#!/bin/sh\n# colcon_package.rs: cargo with the target dir's own path\nfor a in \"$@\"; do\n  shift\n  if [ \"$a\" = '{link}' ]; then set -- \"$@\" '{target}'; else set -- \"$@\" \"$a\"; fi\ndone\nexec \"$REFLEX_NAV_REAL_CARGO\" \"$@\"\n",
        link = link.display(),
        target = target.display()
    );
    let shim = dir.join("cargo");
    std::fs::write(&shim, script).unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&shim, std::fs::Permissions::from_mode(0o755)).unwrap();
    real
}

/// `colcon build` for this package; the install base.
fn colcon_build(ws: &Path) -> PathBuf {
    let python = pyenv::colcon_python();
    let bin = python.parent().expect("venv bin");
    let path = format!(
        "{}:{}:{}",
        ws.join("shim").display(),
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    // cargo-ament-build builds in colcon's build base of the package: make it the target
    // dir this test was built in, so nothing is built again (only the ROS layout is tested
    // here, not the compiler). A symlink alone is not enough: build scripts' OUT_DIRs would
    // be spelt through it, and cargo would rebuild their crates (ring, then all above it)
    // here and again in the next plain build; so `cargo` on PATH is a shim that gives cargo
    // the target dir's own path, and the symlink is where cargo-ament-build then finds the
    // binaries.
    let (target, profile) = built_target();
    std::fs::create_dir_all(ws.join("build")).unwrap();
    std::os::unix::fs::symlink(&target, ws.join("build/reflex_nav")).unwrap();
    let real_cargo = cargo_shim(ws, &ws.join("build/reflex_nav"), &target);
    let mut cmd = Command::new(bin.join("colcon"));
    without_cargo_test_env(&mut cmd);
    cmd.env("REFLEX_NAV_REAL_CARGO", real_cargo);
    cmd.current_dir(ws)
        .env("PATH", path)
        .env_remove("AMENT_PREFIX_PATH")
        .env_remove("COLCON_PREFIX_PATH")
        .args(["--log-base", "log", "build", "--base-paths"])
        .arg(root())
        .args([
            "--packages-select",
            "reflex_nav",
            "--build-base",
            "build",
            "--install-base",
            "install",
            "--event-handlers",
            "console_direct+",
        ]);
    match profile.as_str() {
        "debug" => {}
        "release" => {
            cmd.args(["--cargo-args", "--release"]);
        }
        other => {
            cmd.args(["--cargo-args", "--profile", other]);
        }
    }
    ok(cmd.output().expect("run colcon"), "colcon build");
    ws.join("install")
}

/// Where `ros2 run PKG EXE` looks: the first prefix of AMENT_PREFIX_PATH (after sourcing
/// the install's setup.sh) whose ament index has PKG, then `lib/PKG/EXE`.
fn ros2_run_path(install: &Path, pkg: &str, exe: &str) -> PathBuf {
    let out = Command::new("sh")
        .arg("-c")
        .arg(". ./setup.sh && printf %s \"$AMENT_PREFIX_PATH\"")
        .current_dir(install)
        .env_remove("AMENT_PREFIX_PATH")
        .output()
        .expect("sh");
    let prefixes = ok(out, "sourcing install/setup.sh");
    let prefix = prefixes
        .split(':')
        .map(PathBuf::from)
        .find(|p| {
            p.join("share/ament_index/resource_index/packages")
                .join(pkg)
                .is_file()
        })
        .unwrap_or_else(|| panic!("no prefix in AMENT_PREFIX_PATH `{prefixes}` indexes {pkg}"));
    prefix.join("lib").join(pkg).join(exe)
}

#[test]
fn colcon_builds_and_installs_the_node_where_ros2_run_finds_it() {
    let started = Instant::now();
    let ws = tempfile::tempdir().unwrap();
    let venv_ready = {
        pyenv::colcon_python();
        started.elapsed()
    };
    let install = colcon_build(ws.path());
    let built = started.elapsed();
    // colcon's default isolated layout: the package's prefix is install/reflex_nav.
    let prefix = install.join("reflex_nav");
    let exe = ros2_run_path(&install, "reflex_nav", "reflex_nav");
    assert_eq!(exe, prefix.join("lib/reflex_nav/reflex_nav"));
    let help = ok(
        Command::new(&exe).arg("--help").output().expect("run it"),
        "reflex_nav --help",
    );
    assert!(
        help.contains("ROS arguments") && help.contains("--ros-args"),
        "`reflex_nav` is `reflex-nav node`: {help}"
    );
    let version = ok(
        Command::new(prefix.join("lib/reflex_nav/reflex-nav"))
            .arg("--version")
            .output()
            .expect("run reflex-nav"),
        "reflex-nav --version",
    );
    assert_eq!(
        version.trim(),
        format!("reflex-nav {}", env!("CARGO_PKG_VERSION"))
    );
    let share = prefix.join("share/reflex_nav");
    assert_eq!(
        std::fs::read(share.join("package.xml")).unwrap(),
        std::fs::read(root().join("package.xml")).unwrap()
    );
    for f in [
        "launch/reflex_nav.launch.py",
        "launch/nav2_controller.launch.py",
        "config/nav2/nav2_params.yaml",
        "config/reflex_nav.yaml",
        "config/models/general.yaml",
    ] {
        assert_eq!(
            std::fs::read(share.join(f)).unwrap_or_else(|e| panic!("{f}: {e}")),
            std::fs::read(root().join(f)).unwrap(),
            "{f}"
        );
    }
    eprintln!(
        "colcon_package: venv {:.1} s, colcon build {:.1} s, all {:.1} s",
        venv_ready.as_secs_f64(),
        (built - venv_ready).as_secs_f64(),
        started.elapsed().as_secs_f64()
    );
}

fn nav2_params() -> PathBuf {
    root().join("config/nav2/nav2_params.yaml")
}

/// The file as nav2_common's RewrittenYaml(root_key=NS) writes it: under the namespace.
fn under_namespace(text: &str, ns: &str) -> String {
    let mut out = format!("{ns}:\n");
    for line in text.lines() {
        out.push_str("  ");
        out.push_str(line);
        out.push('\n');
    }
    out
}

#[test]
fn nav2_params_reflex_nav_section_loads_as_is_and_under_a_namespace() {
    let mut p = NodeParams::default();
    p.apply_file(&nav2_params(), "reflex_nav", "/reflex_nav")
        .unwrap_or_else(|e| panic!("{e}"));
    let s = |name: &str| format!("{:?}", p.get(name).unwrap());
    assert_eq!(s("managed"), "Bool(true)");
    assert_eq!(s("pose_source"), "String(\"tf\")");
    assert_eq!(s("obstacle_source"), "String(\"costmap\")");
    assert_eq!(s("goal_topics_when_managed"), "Bool(false)");
    assert_eq!(s("global_frame"), "String(\"map\")");
    assert_eq!(s("room"), "DoubleArray([])");
    assert!(p.robot_radius > 0.0);
    assert_ne!(p, NodeParams::default());

    let text = std::fs::read_to_string(nav2_params()).unwrap();
    let nested = under_namespace(&text, "robot1");
    let mut q = NodeParams::default();
    q.apply_file_text(
        &nested,
        Path::new("rewritten.yaml"),
        "reflex_nav",
        "/robot1/reflex_nav",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        q, p,
        "the namespaced bringup's file gives the same parameters"
    );
}

#[test]
fn nav2_params_lists_reflex_nav_in_controller_servers_place() {
    let text = std::fs::read_to_string(nav2_params()).unwrap();
    let y: serde_yaml::Value = serde_yaml::from_str(&text).unwrap();
    let names: Vec<String> = serde_yaml::from_value(
        y["lifecycle_manager_navigation"]["ros__parameters"]["node_names"].clone(),
    )
    .unwrap();
    assert_eq!(names.first().map(String::as_str), Some("reflex_nav"));
    assert!(
        !names
            .iter()
            .any(|n| n == "controller_server" || n.contains("costmap"))
    );
    for n in [
        "planner_server",
        "behavior_server",
        "velocity_smoother",
        "collision_monitor",
        "bt_navigator",
    ] {
        assert!(names.iter().any(|m| m == n), "{n}: {names:?}");
    }
    assert!(
        y["local_costmap"]["local_costmap"]["ros__parameters"]["global_frame"].is_string(),
        "the standalone costmap's section, as nav2_bringup writes it"
    );
    assert!(y.get("controller_server").is_none());
}

/// One Node(...) of a launch file, by its executable.
fn node<'a>(info: &'a Value, executable: &str) -> &'a Value {
    info["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["executable"] == executable)
        .unwrap_or_else(|| panic!("no Node {executable}: {info}"))
}

fn remaps(node: &Value) -> Vec<(String, String)> {
    node["remappings"]
        .as_array()
        .unwrap_or_else(|| panic!("remappings not literal: {node}"))
        .iter()
        .map(|r| (r[0].as_str().unwrap().into(), r[1].as_str().unwrap().into()))
        .collect()
}

fn has(list: &[(String, String)], from: &str, to: &str) -> bool {
    list.iter().any(|(f, t)| f == from && t == to)
}

/// The share-relative path of a default `os.path.join(get_package_share_directory(P), ...)`.
fn share_default(v: &Value) -> PathBuf {
    assert_eq!(v["call"], "os.path.join", "{v}");
    let args = v["args"].as_array().unwrap();
    assert_eq!(args[0]["call"], "get_package_share_directory");
    assert_eq!(args[0]["args"][0], "reflex_nav");
    args[1..].iter().map(|a| a.as_str().unwrap()).collect()
}

/// Executables of Nav2 the launch files run, as navigation2 installs them
/// (nav2_costmap_2d/CMakeLists.txt: `nav2_costmap_2d` into lib/nav2_costmap_2d;
/// nav2_lifecycle_manager: `lifecycle_manager`).
const NAV2_EXECUTABLES: &[(&str, &str)] = &[
    ("nav2_costmap_2d", "nav2_costmap_2d"),
    ("nav2_lifecycle_manager", "lifecycle_manager"),
];

fn runs_what_exists(info: &Value) {
    for n in info["nodes"].as_array().unwrap() {
        let (pkg, exe) = (
            n["package"].as_str().unwrap(),
            n["executable"].as_str().unwrap(),
        );
        let ours = pkg == "reflex_nav" && exe == "reflex_nav";
        assert!(
            ours || NAV2_EXECUTABLES.contains(&(pkg, exe)),
            "{pkg}/{exe}"
        );
    }
    assert!(ros_executable().is_file());
}

#[test]
fn launch_files_run_the_executables_and_files_that_exist() {
    let python = PathBuf::from("python3");
    let alone = py_json(
        &python,
        "launch_info.py",
        &[&root().join("launch/reflex_nav.launch.py")],
    );
    assert_eq!(
        strings(&alone["functions"]),
        ["generate_launch_description"]
    );
    runs_what_exists(&alone);
    let n = node(&alone, "reflex_nav");
    assert_eq!(n["name"], "reflex_nav");
    let params_default = share_default(&alone["arguments"]["params_file"]);
    assert!(root().join(&params_default).is_file(), "{params_default:?}");
    assert_eq!(alone["arguments"]["use_sim_time"], "false");
    assert_eq!(alone["arguments"]["managed"], "false");
    let p = &n["parameters"];
    assert_eq!(p[0]["call"], "LaunchConfiguration");
    assert_eq!(p[0]["args"][0], "params_file");
    assert_eq!(p[1]["use_sim_time"]["args"][0], "use_sim_time");
    assert_eq!(p[1]["managed"]["args"][0], "managed");

    let nav2 = py_json(
        &python,
        "launch_info.py",
        &[&root().join("launch/nav2_controller.launch.py")],
    );
    runs_what_exists(&nav2);
    let params_default = share_default(&nav2["arguments"]["params_file"]);
    assert_eq!(params_default, Path::new("config/nav2/nav2_params.yaml"));
    let ours = node(&nav2, "reflex_nav");
    assert_eq!(ours["name"], "reflex_nav");
    assert_eq!(ours["parameters"][1]["managed"], true);
    let rewritten = &ours["parameters"][0]["args"][0];
    assert_eq!(rewritten["call"], "RewrittenYaml");
    assert_eq!(rewritten["kwargs"]["root_key"]["args"][0], "namespace");
    let r = remaps(ours);
    for (from, to) in [
        ("cmd_vel", "cmd_vel_nav"),
        ("/tf", "tf"),
        ("/tf_static", "tf_static"),
        ("costmap", "local_costmap/costmap"),
    ] {
        assert!(has(&r, from, to), "{from} -> {to}: {r:?}");
    }
    let costmap = node(&nav2, "nav2_costmap_2d");
    assert_eq!(
        (&costmap["name"], &costmap["namespace"]),
        (&"local_costmap".into(), &"local_costmap".into())
    );
    let r = remaps(costmap);
    assert!(
        has(&r, "clear_entirely_costmap", "clear_entirely_local_costmap"),
        "{r:?}"
    );
    assert!(has(&r, "/tf", "tf"));
    let manager = node(&nav2, "lifecycle_manager");
    let own = &manager["parameters"][1];
    assert_eq!(strings(&own["node_names"]), ["local_costmap/local_costmap"]);
    assert_eq!(
        own["bond_timeout"], 0.0,
        "nav2_costmap_2d's node has no bond"
    );
}

async fn within<T>(secs: u64, what: &str, fut: impl std::future::Future<Output = T>) -> T {
    futures::select! {
        v = fut.fuse() => v,
        _ = FutureExt::fuse(smol::Timer::after(Duration::from_secs(secs))) => panic!("timed out: {what}"),
    }
}

/// A running child, killed on drop.
struct Killed(std::process::Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

#[test]
fn the_node_starts_managed_from_nav2_params_as_launch_ros_runs_it() {
    let dir = tempfile::tempdir().unwrap();
    // launch_ros writes a dict of parameters to a `/**:` file after the node's own files.
    let dict = dir.path().join("launch_params_managed");
    std::fs::write(&dict, "/**:\n  ros__parameters:\n    managed: true\n").unwrap();
    let log = dir.path().join("node.log");
    let f = std::fs::File::create(&log).unwrap();
    // nav2_controller.launch.py's command line: executable, arguments, then launch_ros's.
    let child = Command::new(ros_executable())
        .current_dir(root())
        .args([
            "--ros-args",
            "--log-level",
            "info",
            "--ros-args",
            "-r",
            "__node:=reflex_nav",
        ])
        .args(["-r", "__ns:=/"])
        .arg("--params-file")
        .arg(nav2_params())
        .arg("--params-file")
        .arg(&dict)
        .args([
            "-r",
            "/tf:=tf",
            "-r",
            "/tf_static:=tf_static",
            "-r",
            "cmd_vel:=cmd_vel_nav",
        ])
        .args(["-r", "costmap:=local_costmap/costmap"])
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .env_remove("RMW_IMPLEMENTATION")
        .stdin(Stdio::null())
        .stdout(f.try_clone().unwrap())
        .stderr(f)
        .spawn()
        .expect("start reflex_nav");
    let mut child = Killed(child);
    let ctx = Context::with_options(ContextOptions::new().domain_id(DOMAIN)).unwrap();
    let mut peer = ctx
        .new_node(
            NodeName::new("/", "lifecycle_manager_navigation").unwrap(),
            NodeOptions::new(),
        )
        .unwrap();
    let qos = QosProfile::subscription_default()
        .reliability_reliable(WhenFull::DEFAULT)
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 });
    let get = peer
        .create_client::<lm::EmptyRequest, lm::GetStateResponse>(
            ServiceMapping::Enhanced,
            &Name::new("/reflex_nav", "get_state").unwrap(),
            &ServiceTypeName::new("lifecycle_msgs", "GetState"),
            qos.clone(),
            qos,
        )
        .unwrap();
    smol::spawn(peer.spinner().unwrap().spin()).detach();
    let state = smol::block_on(async {
        within(30, "get_state service", get.wait_for_service(&peer)).await;
        let r = within(
            30,
            "get_state reply",
            get.async_call_service(lm::EmptyRequest::default()),
        )
        .await;
        r.expect("reply").current_state
    });
    let text = std::fs::read_to_string(&log).unwrap_or_default();
    assert!(
        child.0.try_wait().unwrap().is_none(),
        "the node exited: {text}"
    );
    assert_eq!(
        (state.id, state.label.as_str()),
        (1, "unconfigured"),
        "{text}"
    );
}
