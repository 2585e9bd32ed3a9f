//! `--ros-args` as rcl reads them: `-r/--remap from:=to` (also `node:from:=to`),
//! `-p/--param name:=value`, `--params-file FILE`, `--log-level`, and the special remaps
//! `__node:=` and `__ns:=`; plus ROS 2 name expansion and remapping for the node's relative
//! (`goal_pose`) and private (`~/save_model`) names.

use super::param_value::ParamValue;
use std::path::PathBuf;

/// What `--ros-args` said.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RosArgs {
    pub node_name: Option<String>,
    pub namespace: Option<String>,
    /// (from, to) as given; expanded by [`Names`].
    pub remaps: Vec<(String, String)>,
    /// In the order given; later ones win.
    pub params: Vec<(String, ParamValue)>,
    pub params_files: Vec<PathBuf>,
    pub log_level: Option<String>,
    /// `--enclave` / `-e`: the SROS2 enclave (`ros::wire::security`).
    pub enclave: Option<String>,
}

/// A `--ros-args` mistake.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RosArgsError {
    #[error("`{flag}` needs a value")]
    MissingValue { flag: String },
    #[error("`{0}` is not `from:=to`")]
    BadRule(String),
    #[error("`-p {text}`: {reason}")]
    BadParam { text: String, reason: String },
    #[error("unknown --ros-args flag `{0}`")]
    UnknownFlag(String),
    #[error("arguments outside --ros-args: {0:?}")]
    Stray(Vec<String>),
    #[error("bad name `{name}`: {reason}")]
    BadName { name: String, reason: String },
}

/// Parses the node's arguments: everything after `--ros-args` up to `--` (or the end)
/// is ROS arguments; `--ros-args` may come more than once.
pub fn parse(args: &[String]) -> Result<RosArgs, RosArgsError> {
    let mut out = RosArgs::default();
    let mut stray = Vec::new();
    let mut in_ros = false;
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        i += 1;
        if a == "--ros-args" {
            in_ros = true;
            continue;
        }
        if !in_ros {
            stray.push(a.to_string());
            continue;
        }
        if a == "--" {
            in_ros = false;
            continue;
        }
        let mut value = |flag: &str| -> Result<String, RosArgsError> {
            let v = args
                .get(i)
                .cloned()
                .ok_or_else(|| RosArgsError::MissingValue { flag: flag.into() })?;
            i += 1;
            Ok(v)
        };
        match a {
            "-r" | "--remap" => {
                let rule = value(a)?;
                out.apply_remap(&rule)?;
            }
            "-p" | "--param" => {
                let text = value(a)?;
                let (name, v) = text
                    .split_once(":=")
                    .ok_or_else(|| RosArgsError::BadRule(text.clone()))?;
                let pv = ParamValue::from_arg(v).map_err(|reason| RosArgsError::BadParam {
                    text: text.clone(),
                    reason,
                })?;
                out.params.push((name.to_string(), pv));
            }
            "--params-file" => out.params_files.push(PathBuf::from(value(a)?)),
            "--log-level" => out.log_level = Some(value(a)?),
            "-e" | "--enclave" => out.enclave = Some(value(a)?),
            "--disable-rosout-logs"
            | "--enable-rosout-logs"
            | "--disable-stdout-logs"
            | "--enable-stdout-logs"
            | "--disable-external-lib-logs"
            | "--enable-external-lib-logs" => {}
            other => return Err(RosArgsError::UnknownFlag(other.into())),
        }
    }
    if !stray.is_empty() {
        return Err(RosArgsError::Stray(stray));
    }
    Ok(out)
}

impl RosArgs {
    fn apply_remap(&mut self, rule: &str) -> Result<(), RosArgsError> {
        let (from, to) = rule
            .split_once(":=")
            .ok_or_else(|| RosArgsError::BadRule(rule.into()))?;
        if from.is_empty() || to.is_empty() {
            return Err(RosArgsError::BadRule(rule.into()));
        }
        // `node:from` applies only to that node; we keep the node part for Names.
        let bare = from.rsplit(':').next().unwrap_or(from);
        match bare {
            "__node" | "__name" => self.node_name = Some(to.into()),
            "__ns" => self.namespace = Some(to.into()),
            _ => self.remaps.push((from.into(), to.into())),
        }
        Ok(())
    }
}

/// The node's name, namespace and remapping rules, resolved.
#[derive(Debug, Clone, PartialEq)]
pub struct Names {
    pub node: String,
    /// Absolute, no trailing slash except for the root `/`.
    pub namespace: String,
    /// (expanded from, expanded to).
    remaps: Vec<(String, String)>,
    /// `--enclave`, as given.
    pub enclave: Option<String>,
}

fn valid_token(t: &str) -> bool {
    let mut c = t.chars();
    matches!(c.next(), Some(f) if f.is_ascii_alphabetic() || f == '_')
        && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && !t.contains("__")
}

impl Names {
    /// Names from the arguments, with `default_node` as the node name unless `__node` is given.
    pub fn new(args: &RosArgs, default_node: &str) -> Result<Names, RosArgsError> {
        let node = args
            .node_name
            .clone()
            .unwrap_or_else(|| default_node.to_string());
        if !valid_token(&node) {
            return Err(RosArgsError::BadName {
                name: node,
                reason: "node names are [A-Za-z_][A-Za-z0-9_]*".into(),
            });
        }
        let ns = args.namespace.clone().unwrap_or_else(|| "/".into());
        let ns = if ns.starts_with('/') {
            ns
        } else {
            format!("/{ns}")
        };
        // Trailing slashes trimmed (`/a/` is `/a`); a namespace of slashes only is the root.
        let ns = match ns.trim_end_matches('/') {
            "" => "/".to_string(),
            trimmed => trimmed.to_string(),
        };
        if ns != "/" && !ns[1..].split('/').all(valid_token) {
            return Err(RosArgsError::BadName {
                name: ns,
                reason: "namespace tokens are [A-Za-z_][A-Za-z0-9_]*".into(),
            });
        }
        let mut names = Names {
            node,
            namespace: ns,
            remaps: Vec::new(),
            enclave: args.enclave.clone(),
        };
        for (from, to) in &args.remaps {
            let from = match from.rsplit_once(':') {
                Some((node, f)) if node == names.node => f.to_string(),
                Some(_) => continue, // for another node
                None => from.clone(),
            };
            let f = names.expand(&from)?;
            let t = names.expand(to)?;
            names.remaps.push((f, t));
        }
        Ok(names)
    }

    /// `/ns/node`.
    pub fn fully_qualified_node(&self) -> String {
        if self.namespace == "/" {
            format!("/{}", self.node)
        } else {
            format!("{}/{}", self.namespace, self.node)
        }
    }

    /// Expands a name: absolute stays, `~` is the node's private namespace, relative goes
    /// under the namespace.
    pub fn expand(&self, name: &str) -> Result<String, RosArgsError> {
        let full = if let Some(rest) = name.strip_prefix('~') {
            let rest = rest.trim_start_matches('/');
            if rest.is_empty() {
                self.fully_qualified_node()
            } else {
                format!("{}/{rest}", self.fully_qualified_node())
            }
        } else if name.starts_with('/') {
            name.to_string()
        } else if self.namespace == "/" {
            format!("/{name}")
        } else {
            format!("{}/{name}", self.namespace)
        };
        if full.len() < 2 || !full[1..].split('/').all(valid_token) {
            return Err(RosArgsError::BadName {
                name: name.into(),
                reason: "not a valid ROS 2 name".into(),
            });
        }
        Ok(full)
    }

    /// The expanded, remapped name of `name` (the first matching rule wins, as in rcl).
    pub fn resolve(&self, name: &str) -> Result<String, RosArgsError> {
        let full = self.expand(name)?;
        Ok(self
            .remaps
            .iter()
            .find(|(f, _)| *f == full)
            .map(|(_, t)| t.clone())
            .unwrap_or(full))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(s: &[&str]) -> Vec<String> {
        s.iter().map(|x| x.to_string()).collect()
    }

    #[test]
    fn parses_remaps_params_files_and_special_names() {
        let a = parse(&v(&[
            "--ros-args",
            "-r",
            "__node:=nav",
            "-r",
            "__ns:=/robot1",
            "-r",
            "cmd_vel:=/base/cmd_vel",
            "-p",
            "max_speed:=0.3",
            "--params-file",
            "p.yaml",
            "--log-level",
            "debug",
            "--",
            "--ros-args",
            "--remap",
            "other:obstacles:=x",
        ]))
        .unwrap();
        assert_eq!(a.node_name.as_deref(), Some("nav"));
        assert_eq!(a.namespace.as_deref(), Some("/robot1"));
        assert_eq!(
            a.remaps,
            vec![
                ("cmd_vel".into(), "/base/cmd_vel".into()),
                ("other:obstacles".into(), "x".into())
            ]
        );
        assert_eq!(
            a.params,
            vec![("max_speed".into(), ParamValue::Double(0.3))]
        );
        assert_eq!(a.params_files, vec![PathBuf::from("p.yaml")]);
        assert_eq!(a.log_level.as_deref(), Some("debug"));
    }

    #[test]
    fn rejects_malformed_arguments() {
        assert_eq!(
            parse(&v(&["--ros-args", "-r"])),
            Err(RosArgsError::MissingValue { flag: "-r".into() })
        );
        assert_eq!(
            parse(&v(&["--ros-args", "-r", "a=b"])),
            Err(RosArgsError::BadRule("a=b".into()))
        );
        assert_eq!(
            parse(&v(&["--ros-args", "--frobnicate"])),
            Err(RosArgsError::UnknownFlag("--frobnicate".into()))
        );
        assert_eq!(
            parse(&v(&["stray"])),
            Err(RosArgsError::Stray(vec!["stray".into()]))
        );
        assert!(matches!(
            parse(&v(&["--ros-args", "-p", "x:=[1, 'a'"])),
            Err(RosArgsError::BadParam { .. })
        ));
    }

    #[test]
    fn names_expand_and_remap_like_rcl() {
        let a = parse(&v(&[
            "--ros-args",
            "-r",
            "__ns:=/robot1",
            "-r",
            "cmd_vel:=/base/cmd_vel",
            "-r",
            "reflex_nav:pose:=amcl_pose",
            "-r",
            "other:odom:=nope",
            "-r",
            "~/save_model:=/save",
        ]))
        .unwrap();
        let n = Names::new(&a, "reflex_nav").unwrap();
        assert_eq!(n.fully_qualified_node(), "/robot1/reflex_nav");
        assert_eq!(n.resolve("goal_pose").unwrap(), "/robot1/goal_pose");
        assert_eq!(n.resolve("cmd_vel").unwrap(), "/base/cmd_vel");
        assert_eq!(n.resolve("pose").unwrap(), "/robot1/amcl_pose");
        assert_eq!(n.resolve("odom").unwrap(), "/robot1/odom");
        assert_eq!(
            n.resolve("~/set_learning").unwrap(),
            "/robot1/reflex_nav/set_learning"
        );
        assert_eq!(n.resolve("~/save_model").unwrap(), "/save");
        let root = Names::new(&RosArgs::default(), "reflex_nav").unwrap();
        assert_eq!(root.resolve("step").unwrap(), "/step");
        assert_eq!(
            root.resolve("~/save_model").unwrap(),
            "/reflex_nav/save_model"
        );
        let bad = RosArgs {
            node_name: Some("9x".into()),
            ..Default::default()
        };
        assert!(Names::new(&bad, "reflex_nav").is_err());
    }
}
