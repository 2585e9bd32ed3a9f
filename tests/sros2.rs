//! SROS2 (docs/security.md): the node and the simulator on a secured domain, with a keystore
//! made at test time by `tests/sros2/keystore.sh` (openssl, SROS2's layout, strict
//! governance); an unsecured Cyclone DDS participant (tests/py/node_peer.py `intrude`)
//! neither sees the node's topics nor moves it; Enforce without an enclave refuses to start,
//! Permissive runs open (and there the same outsider does move the node: the control).

mod common;

use common::node_proc::{NodeProc, binary};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A keystore with the enclaves /reflex_nav and /reflex_sim.
fn keystore(dir: &Path) -> PathBuf {
    let ks = dir.join("keystore");
    let out = Command::new("bash")
        .arg(root().join("tests/sros2/keystore.sh"))
        .arg(&ks)
        .args(["/reflex_nav", "/reflex_sim"])
        .output()
        .expect("run tests/sros2/keystore.sh (needs openssl)");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    ks
}

fn secured(ks: &Path, strategy: &str) -> Vec<(&'static str, String)> {
    vec![
        ("ROS_SECURITY_ENABLE", "true".into()),
        ("ROS_SECURITY_STRATEGY", strategy.into()),
        ("ROS_SECURITY_KEYSTORE", ks.display().to_string()),
    ]
}

fn start_node(domain: u16, dir: &Path, env: &[(&'static str, String)]) -> NodeProc {
    let env: Vec<(&str, &str)> = env.iter().map(|(k, v)| (*k, v.as_str())).collect();
    NodeProc::start(domain, dir, &["--enclave", "/reflex_nav"], &env)
}

/// Waits until the node's log contains `what` (or the node ended).
fn wait_log(node: &mut NodeProc, what: &str, secs: u64) -> bool {
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if node.log_text().contains(what) {
            return true;
        }
        if !node.alive() {
            return node.log_text().contains(what);
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    false
}

#[test]
fn enforce_without_a_usable_enclave_refuses_to_start_and_permissive_runs_open() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("no-keystore");
    let mut node = start_node(83, dir.path(), &secured(&missing, "Enforce"));
    let end = Instant::now() + Duration::from_secs(20);
    while node.alive() && Instant::now() < end {
        std::thread::sleep(Duration::from_millis(50));
    }
    assert!(!node.alive(), "Enforce without a keystore must not run");
    let code = node.child.wait().unwrap().code();
    assert_ne!(code, Some(0));
    let log = node.log_text();
    assert!(log.contains("refusing to start"), "{log}");
    assert!(log.contains("enclaves/reflex_nav does not exist"), "{log}");

    // Permissive: a warning, and the node is open: the outsider moves it (the control for
    // the secured test below).
    let mut node = start_node(84, dir.path(), &secured(&missing, "Permissive"));
    assert!(wait_log(&mut node, "UNSECURED", 20), "{}", node.log_text());
    let seen = node.peer("intrude", &["--duration", "6"]);
    assert!(seen["moving_steps"].as_u64().unwrap() > 0, "{seen}");
    let topics = seen["topics_seen"].as_array().unwrap();
    assert!(topics.iter().any(|t| t == "rt/step"), "{seen}");
    assert!(node.alive());
}

/// `reflex-nav sim --once --json` from (3,3) with `env` and `--enclave /reflex_sim`: its
/// episode (JSON), or None if it did not end within `secs` s.
fn secured_sim(
    domain: u16,
    env: &[(&'static str, String)],
    secs: u64,
) -> Option<serde_json::Value> {
    let mut cmd = Command::new(binary());
    cmd.current_dir(root())
        .args(["sim", "--once", "--json", "--start", "3,3"])
        .args(["--ros-args", "--enclave", "/reflex_sim"])
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env_remove("RMW_IMPLEMENTATION")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut child = cmd.spawn().unwrap();
    let end = Instant::now() + Duration::from_secs(secs);
    while Instant::now() < end {
        if child.try_wait().unwrap().is_some() {
            let out = child.wait_with_output().unwrap();
            return serde_json::from_slice(&out.stdout).ok();
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let _ = child.kill();
    let _ = child.wait();
    None
}

#[test]
fn on_a_secured_domain_the_simulator_drives_the_node_to_the_goal_and_an_outsider_cannot() {
    let dir = tempfile::tempdir().unwrap();
    let ks = keystore(dir.path());
    let env = secured(&ks, "Enforce");
    let mut node = start_node(85, dir.path(), &env);
    assert!(
        wait_log(&mut node, "SROS2: secured, enclave", 20),
        "{}",
        node.log_text()
    );

    // The unsecured outsider, for 8 s: no topic of the node discovered, nothing matched, no
    // step, and the node took no goal.
    let seen = node.peer("intrude", &["--duration", "8"]);
    assert_eq!(seen["steps"].as_array().unwrap().len(), 0, "{seen}");
    assert_eq!(seen["goal_readers_matched"], 0, "{seen}");
    assert_eq!(seen["step_writers_matched"], 0, "{seen}");
    let topics = seen["topics_seen"].as_array().unwrap();
    assert!(
        topics
            .iter()
            .all(|t| !t.as_str().unwrap_or("").starts_with("rt/")),
        "{seen}"
    );
    assert!(!node.log_text().contains("new goal"), "{}", node.log_text());

    // The simulator in its own enclave: both ways encrypted, it drives the node from (3,3)
    // to the goal (8,8) through the paper's workspace (the node's steps reach it: before
    // security::Padded they never did).
    let episode = secured_sim(85, &env, 120).expect("the secured simulator's episode");
    assert_eq!(episode["outcome"], "goal", "{episode}");
    let steps = episode["steps"].as_u64().unwrap();
    assert!(steps > 0, "{episode}");
    let path = episode["path"].as_array().unwrap();
    assert_eq!(path.len() as u64, steps + 1, "{episode}");
    assert!(node.log_text().contains("new goal"), "{}", node.log_text());
    assert!(node.alive());
}

/// Installs Debian's Cyclone DDS 0.10 with its security plugins if missing (no-op when
/// present).
fn setup_cyclone() {
    let out = Command::new("bash")
        .arg(root().join("tests/sros2/setup-cyclone.sh"))
        .output()
        .expect("run tests/sros2/setup-cyclone.sh");
    assert!(
        out.status.success(),
        "tests/sros2/setup-cyclone.sh: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A secured Cyclone DDS peer (`tests/sros2/cyclone-peer.sh`) in `enclave` for `secs` s:
/// Cyclone's trace.
fn cyclone_peer(ks: &Path, enclave: &str, domain: u16, secs: u32, optional: bool) -> String {
    let trace = ks.join(format!(
        "{}-{optional}.trace",
        enclave.trim_start_matches('/')
    ));
    let st = Command::new("bash")
        .arg(root().join("tests/sros2/cyclone-peer.sh"))
        .arg(ks)
        .arg(enclave)
        .arg(domain.to_string())
        .arg(secs.to_string())
        .arg(&trace)
        .arg(optional.to_string())
        .status()
        .expect("run tests/sros2/cyclone-peer.sh");
    assert!(st.success(), "tests/sros2/cyclone-peer.sh failed");
    std::fs::read_to_string(&trace).unwrap_or_default()
}

/// Cyclone DDS 0.10 ↔ RustDDS 0.15, both secured with the same keystore: no handshake, in
/// either role, for the reasons docs/security.md gives ("Cyclone DDS 0.10 and RustDDS").
/// This asserts those precise failures (RustDDS's errors, Cyclone's resends): once RustDDS
/// accepts Cyclone's tokens it fails, and should become a test that they talk. Who starts a
/// handshake follows from the GUIDs, whose first 48 bits hash the certificate's subject:
/// CN=/cyclone_peer (8232e541…) is below the node's CN=/reflex_nav (c2b57670…), so Cyclone
/// sends the HandshakeRequest; CN=/cyclone_responder (c4f8fa10…) is above, so the node does.
#[test]
fn a_secured_cyclone_peer_and_the_node_fail_the_handshake_as_documented() {
    setup_cyclone();
    let dir = tempfile::tempdir().unwrap();
    let ks = keystore(dir.path());
    let mut env = secured(&ks, "Enforce");
    env.push((
        "REFLEX_DDS_LOG",
        "rustdds::security::authentication=error,rustdds::discovery::secure_discovery=info".into(),
    ));
    let mut node = start_node(86, dir.path(), &env);
    assert!(
        wait_log(&mut node, "SROS2: secured, enclave", 20),
        "{}",
        node.log_text()
    );
    let authenticated = |log: &str, prefix: &str| {
        log.lines()
            .any(|l| l.contains("Authenticated successfully") && l.contains(prefix))
    };

    // Cyclone initiates: its HandshakeRequest names c.kagree_algo with a terminating NUL
    // (21 octets), which RustDDS compares byte for byte with its 20-octet name.
    let trace = cyclone_peer(&ks, "/cyclone_peer", 86, 6, false);
    assert!(trace.contains("begin_handshake_request"), "{trace}");
    assert!(trace.contains("handshake resend"), "{trace}");
    let log = node.log_text();
    assert!(
        log.contains(r#"Unexpected c_kagree_algo in handshake request: b"ECDH+prime256v1-CEUM\0""#),
        "{log}"
    );
    assert!(!authenticated(&log, "8232e541"), "{log}");

    // The node initiates: Cyclone answers (begin_handshake_reply), and RustDDS rejects the
    // reply: without Cyclone's optional fields for lack of dh1, with them for the NUL in
    // c.dsign_algo ("ECDSA-SHA256\0").
    let trace = cyclone_peer(&ks, "/cyclone_responder", 86, 5, false);
    assert!(trace.contains("begin_handshake_reply"), "{trace}");
    assert!(
        node.log_text().contains("dh1 not found"),
        "{}",
        node.log_text()
    );
    let trace = cyclone_peer(&ks, "/cyclone_responder", 86, 5, true);
    assert!(trace.contains("begin_handshake_reply"), "{trace}");
    let log = node.log_text();
    assert!(log.contains("Unknown signature algorithm name"), "{log}");
    assert!(!authenticated(&log, "c4f8fa10"), "{log}");
    assert!(node.alive());
}
