//! SROS2: joining a secured DDS domain the ROS 2 way (docs/security.md). rcl's variables
//! are read here, since ros2-client reads none of them: `ROS_SECURITY_ENABLE` (`true`
//! turns security on), `ROS_SECURITY_STRATEGY` (`Enforce`; anything else is
//! Permissive, as in rcl), `ROS_SECURITY_KEYSTORE`, and the enclave from
//! `ROS_SECURITY_ENCLAVE_OVERRIDE` or `--ros-args --enclave` (default `/`). The enclave's
//! directory `<keystore>/enclaves/<enclave>` holds SROS2's six files, handed to RustDDS's
//! DDS Security plugins through ros2-client's `ContextOptions::enable_security`.

use std::path::{Path, PathBuf};

/// The files of an SROS2 enclave (rmw_dds_common's names, which RustDDS reads).
pub const ENCLAVE_FILES: [&str; 6] = [
    "identity_ca.cert.pem",
    "cert.pem",
    "key.pem",
    "permissions_ca.cert.pem",
    "governance.p7s",
    "permissions.p7s",
];

/// What to do when security is asked for but the enclave is not usable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// Refuse to start.
    Enforce,
    /// Warn and join the domain unsecured.
    Permissive,
}

/// The security settings of a process, from its environment and `--enclave`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SecuritySettings {
    pub enable: bool,
    pub strategy: Strategy,
    pub keystore: Option<PathBuf>,
    /// Fully qualified enclave name (`/reflex_nav`).
    pub enclave: String,
}

/// How the process joins the domain.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Join {
    /// Unsecured: security not enabled.
    Open,
    /// Unsecured although security was enabled (Permissive): the warning to print.
    OpenWithWarning(String),
    /// Secured with the enclave in this directory.
    Secured(PathBuf),
}

/// Security was enforced and cannot be had.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "SROS2 (ROS_SECURITY_STRATEGY=Enforce): {0}; refusing to start (fix the keystore, or set ROS_SECURITY_STRATEGY=Permissive to run unsecured)"
)]
pub struct EnforceError(pub String);

impl SecuritySettings {
    /// From the variables `var` gives (the environment, or a test's map) and `--enclave`.
    pub fn from_vars(var: impl Fn(&str) -> Option<String>, enclave_arg: Option<&str>) -> Self {
        let enclave = var("ROS_SECURITY_ENCLAVE_OVERRIDE")
            .filter(|s| !s.is_empty())
            .or_else(|| enclave_arg.map(str::to_string))
            .unwrap_or_else(|| "/".into());
        SecuritySettings {
            enable: var("ROS_SECURITY_ENABLE").as_deref() == Some("true"),
            strategy: match var("ROS_SECURITY_STRATEGY").as_deref() {
                Some("Enforce") => Strategy::Enforce,
                _ => Strategy::Permissive,
            },
            keystore: var("ROS_SECURITY_KEYSTORE")
                .filter(|s| !s.is_empty())
                .map(PathBuf::from),
            enclave,
        }
    }

    /// From the process's environment.
    pub fn from_env(enclave_arg: Option<&str>) -> Self {
        Self::from_vars(|k| std::env::var(k).ok(), enclave_arg)
    }

    /// The enclave's directory, or why there is no usable one.
    pub fn enclave_dir(&self) -> Result<PathBuf, String> {
        let Some(ks) = &self.keystore else {
            return Err("ROS_SECURITY_KEYSTORE is not set".into());
        };
        if !self.enclave.starts_with('/') || self.enclave.split('/').any(|c| c == "..") {
            return Err(format!(
                "enclave `{}` is not a fully qualified name like /reflex_nav",
                self.enclave
            ));
        }
        let dir = ks
            .join("enclaves")
            .join(self.enclave.trim_start_matches('/'));
        check_enclave(&dir)?;
        Ok(dir)
    }

    /// How to join: open, open with a warning (Permissive), secured, or an error (Enforce).
    pub fn join(&self) -> Result<Join, EnforceError> {
        if !self.enable {
            return Ok(Join::Open);
        }
        let dir = self.enclave_dir().and_then(|d| {
            if cfg!(feature = "sros2") {
                Ok(d)
            } else {
                Err("this reflex-nav was built without the `sros2` feature".into())
            }
        });
        match (dir, self.strategy) {
            (Ok(d), _) => Ok(Join::Secured(d)),
            (Err(why), Strategy::Enforce) => Err(EnforceError(why)),
            (Err(why), Strategy::Permissive) => Ok(Join::OpenWithWarning(format!(
                "SROS2: {why}; ROS_SECURITY_STRATEGY is Permissive: joining the domain UNSECURED"
            ))),
        }
    }
}

/// Every file of an enclave is there and readable.
pub fn check_enclave(dir: &Path) -> Result<(), String> {
    if !dir.is_dir() {
        return Err(format!(
            "enclave directory {} does not exist",
            dir.display()
        ));
    }
    let missing: Vec<&str> = ENCLAVE_FILES
        .iter()
        .copied()
        .filter(|f| std::fs::File::open(dir.join(f)).is_err())
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "enclave {} lacks (or cannot read) {}",
            dir.display(),
            missing.join(", ")
        ))
    }
}

/// A message serialized with CDR padding to a multiple of 4 bytes (0-3 zero bytes after
/// it, as RTPS pads a submessage). Why: RustDDS 0.15's secure receiver
/// (`decode_serialized_payload`) takes the CryptoFooter from the last 20 bytes of the DATA
/// submessage, padding included; a payload whose length is not a multiple of 4 (a message
/// ending in a string, `u8` or `bool`, like `StepCommand`) is sent padded, its footer is
/// read 1-3 bytes off, and the AES-GCM tag check fails ("ring ... 'Unspecified'"): with
/// SROS2's `data_protection_kind ENCRYPT` such messages never arrive (docs/security.md).
/// CDR readers (RustDDS, Fast-CDR, Cyclone's) ignore trailing padding. Only on a secured
/// domain ([`set_padding`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Padded<M>(pub M);

/// Whether [`Padded`] and [`pad_to_4`] pad: on once the process joined a secured domain
/// (unsecured, the bytes on the wire are as before).
static PADDING: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Turns the padding on (a secured domain) or off.
pub fn set_padding(on: bool) {
    PADDING.store(on, std::sync::atomic::Ordering::Relaxed);
}

/// Whether messages are padded (see [`set_padding`]).
pub fn padding() -> bool {
    PADDING.load(std::sync::atomic::Ordering::Relaxed)
}

impl<M: serde::Serialize> serde::Serialize for Padded<M> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if padding() {
            self.serialize_padded(s)
        } else {
            self.0.serialize(s)
        }
    }
}

impl<M: serde::Serialize> Padded<M> {
    /// The message, then 0-3 zero bytes to a multiple of 4.
    fn serialize_padded<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{Error, SerializeTuple};
        let len =
            ros2_client::dds::rustdds::serialization::to_vec::<M, byteorder::LittleEndian>(&self.0)
                .map_err(S::Error::custom)?
                .len();
        let pad = (4 - len % 4) % 4;
        let mut t = s.serialize_tuple(1 + pad)?;
        t.serialize_element(&self.0)?;
        for _ in 0..pad {
            t.serialize_element(&0u8)?;
        }
        t.end()
    }
}

/// Pads a serialized CDR body (raw writers: service replies) to a multiple of 4 bytes, for
/// the reason given at [`Padded`], when [`padding`] is on.
pub fn pad_to_4(bytes: &mut Vec<u8>) {
    if padding() {
        bytes.resize(bytes.len().div_ceil(4) * 4, 0);
    }
}

/// RustDDS's own log (authentication, access control, crypto) on stderr, as
/// `REFLEX_DDS_LOG` asks: `LEVEL` or `TARGET=LEVEL,...` (`rustdds::security=debug,warn`;
/// the longest matching target prefix wins). Unset: nothing is installed. For finding why
/// secured participants do not talk (docs/security.md).
pub fn install_dds_log_from_env() {
    let Ok(spec) = std::env::var("REFLEX_DDS_LOG") else {
        return;
    };
    let logger = DdsLog::parse(&spec);
    let max = logger.max();
    if log::set_boxed_logger(Box::new(logger)).is_ok() {
        log::set_max_level(max);
    }
}

/// `REFLEX_DDS_LOG`'s filter: (target prefix, level), the empty prefix for the default.
struct DdsLog(Vec<(String, log::LevelFilter)>);

impl DdsLog {
    fn parse(spec: &str) -> Self {
        let rules = spec
            .split(',')
            .filter_map(|part| {
                let (target, level) = part.rsplit_once('=').unwrap_or(("", part));
                let level = level.trim().parse::<log::LevelFilter>().ok()?;
                Some((target.trim().to_string(), level))
            })
            .collect();
        DdsLog(rules)
    }

    fn level(&self, target: &str) -> log::LevelFilter {
        self.0
            .iter()
            .filter(|(t, _)| target.starts_with(t.as_str()))
            .max_by_key(|(t, _)| t.len())
            .map_or(log::LevelFilter::Off, |(_, l)| *l)
    }

    fn max(&self) -> log::LevelFilter {
        self.0
            .iter()
            .map(|(_, l)| *l)
            .max()
            .unwrap_or(log::LevelFilter::Off)
    }
}

impl log::Log for DdsLog {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= self.level(m.target())
    }

    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            let t = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap_or_default();
            eprintln!(
                "[{}.{:06}] DDS {} {}: {}",
                t.as_secs(),
                t.subsec_micros(),
                r.level(),
                r.target(),
                r.args()
            );
        }
    }

    fn flush(&self) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    fn settings(vars: &[(&str, &str)], arg: Option<&str>) -> SecuritySettings {
        let m: HashMap<String, String> = vars
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect();
        SecuritySettings::from_vars(|k| m.get(k).cloned(), arg)
    }

    #[test]
    fn the_variables_are_read_as_rcl_reads_them() {
        let s = settings(&[], None);
        assert!(!s.enable);
        assert_eq!(s.strategy, Strategy::Permissive);
        assert_eq!(s.enclave, "/");
        assert_eq!(s.join(), Ok(Join::Open));
        let s = settings(
            &[
                ("ROS_SECURITY_ENABLE", "true"),
                ("ROS_SECURITY_STRATEGY", "Enforce"),
                ("ROS_SECURITY_KEYSTORE", "/ks"),
            ],
            Some("/reflex_nav"),
        );
        assert!(s.enable);
        assert_eq!(s.strategy, Strategy::Enforce);
        assert_eq!(s.enclave, "/reflex_nav");
        // Only `true` enables, only `Enforce` enforces (rcl's reading).
        assert!(!settings(&[("ROS_SECURITY_ENABLE", "1")], None).enable);
        let p = settings(&[("ROS_SECURITY_STRATEGY", "enforce")], None);
        assert_eq!(p.strategy, Strategy::Permissive);
        // The override wins over --enclave.
        let o = settings(
            &[("ROS_SECURITY_ENCLAVE_OVERRIDE", "/other")],
            Some("/reflex_nav"),
        );
        assert_eq!(o.enclave, "/other");
    }

    #[test]
    fn enforce_without_an_enclave_refuses_and_permissive_warns() {
        let dir = std::env::temp_dir().join(format!("reflex_sros2_{}", std::process::id()));
        let ks = dir.to_string_lossy().to_string();
        let on = |strategy: &str| {
            settings(
                &[
                    ("ROS_SECURITY_ENABLE", "true"),
                    ("ROS_SECURITY_STRATEGY", strategy),
                    ("ROS_SECURITY_KEYSTORE", &ks),
                ],
                Some("/reflex_nav"),
            )
        };
        let e = on("Enforce").join().unwrap_err();
        assert!(e.to_string().contains("does not exist"), "{e}");
        assert!(e.to_string().contains("refusing to start"), "{e}");
        match on("Permissive").join() {
            Ok(Join::OpenWithWarning(w)) => assert!(w.contains("UNSECURED"), "{w}"),
            other => panic!("{other:?}"),
        }
        // An enclave missing one file names it.
        let enclave = dir.join("enclaves/reflex_nav");
        std::fs::create_dir_all(&enclave).unwrap();
        for f in ENCLAVE_FILES.iter().filter(|f| **f != "permissions.p7s") {
            std::fs::write(enclave.join(f), "x").unwrap();
        }
        let e = on("Enforce").join().unwrap_err();
        assert!(e.to_string().contains("permissions.p7s"), "{e}");
        std::fs::write(enclave.join("permissions.p7s"), "x").unwrap();
        assert_eq!(on("Enforce").join(), Ok(Join::Secured(enclave)));
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// `Padded` as it serializes on a secured domain (no global switch: tests run at once).
    struct AlwaysPadded<M>(Padded<M>);
    impl<M: serde::Serialize> serde::Serialize for AlwaysPadded<M> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            self.0.serialize_padded(s)
        }
    }

    #[test]
    fn padded_messages_are_a_multiple_of_4_bytes_and_read_back() {
        use byteorder::LittleEndian;
        use ros2_client::dds::rustdds::RepresentationIdentifier;
        use ros2_client::dds::rustdds::serialization::{deserialize_from_cdr_with_rep_id, to_vec};
        for text in ["", "a", "ab", "abc", "abcd", "no obstacle message yet"] {
            let msg = (7u8, text.to_string());
            let plain = to_vec::<_, LittleEndian>(&msg).unwrap();
            let padded = to_vec::<_, LittleEndian>(&AlwaysPadded(Padded(msg.clone()))).unwrap();
            assert_eq!(padded.len() % 4, 0, "{text:?}");
            assert!(padded.len() - plain.len() < 4);
            assert_eq!(padded[..plain.len()], plain[..]);
            assert!(padded[plain.len()..].iter().all(|b| *b == 0));
            let (back, _) = deserialize_from_cdr_with_rep_id::<(u8, String)>(
                &padded,
                RepresentationIdentifier::CDR_LE,
            )
            .unwrap();
            assert_eq!(back, msg);
        }
    }
}
