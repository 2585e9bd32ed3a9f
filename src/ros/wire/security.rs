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
}
