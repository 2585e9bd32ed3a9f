//! ROS 2 QoS profiles in the form rosbag2 stores them: the `offered_qos_profiles` string of
//! an MCAP channel's metadata and of a topic in `metadata.yaml`.
//!
//! rosbag2 up to metadata version 8 (Humble..Jazzy) stores a YAML *string* holding a list of
//! profiles with the policies as rmw integers; version 9 stores a YAML list with the policies
//! as lower-case names. We write the version-8 form (what `ros2 bag info` of every current
//! distro and `rosbags` read) and read both.

use serde::{Deserialize, Serialize};

/// `RMW_DURATION_INFINITE` as rosbag2 writes it: `{sec: 9223372036, nsec: 854775807}`.
pub const INFINITE: QosDuration = QosDuration {
    sec: 9_223_372_036,
    nsec: 854_775_807,
};

/// A duration policy value (deadline, lifespan, liveliness lease).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct QosDuration {
    pub sec: i64,
    pub nsec: u32,
}

/// `rmw_qos_history_policy_e`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum History {
    SystemDefault = 0,
    KeepLast = 1,
    KeepAll = 2,
    Unknown = 3,
}

/// `rmw_qos_reliability_policy_e`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reliability {
    SystemDefault = 0,
    Reliable = 1,
    BestEffort = 2,
    Unknown = 3,
    BestAvailable = 4,
}

/// `rmw_qos_durability_policy_e`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    SystemDefault = 0,
    TransientLocal = 1,
    Volatile = 2,
    Unknown = 3,
    BestAvailable = 4,
}

/// `rmw_qos_liveliness_policy_e`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Liveliness {
    SystemDefault = 0,
    Automatic = 1,
    ManualByNode = 2,
    ManualByTopic = 3,
    Unknown = 4,
    BestAvailable = 5,
}

/// One offered QoS profile of a publisher, as recorded by rosbag2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct QosProfile {
    pub history: History,
    pub depth: u32,
    pub reliability: Reliability,
    pub durability: Durability,
    pub deadline: QosDuration,
    pub lifespan: QosDuration,
    pub liveliness: Liveliness,
    pub liveliness_lease_duration: QosDuration,
    pub avoid_ros_namespace_conventions: bool,
}

impl QosProfile {
    /// Keep-last `depth`, reliable, volatile, no deadline/lifespan (what `rclcpp` offers
    /// for `QoS(depth)`).
    pub fn reliable(depth: u32) -> Self {
        QosProfile {
            history: History::KeepLast,
            depth,
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            deadline: INFINITE,
            lifespan: INFINITE,
            liveliness: Liveliness::Automatic,
            liveliness_lease_duration: INFINITE,
            avoid_ros_namespace_conventions: false,
        }
    }

    /// Keep-last `depth`, best effort, volatile (sensor data).
    pub fn best_effort(depth: u32) -> Self {
        QosProfile {
            reliability: Reliability::BestEffort,
            ..Self::reliable(depth)
        }
    }

    /// Same profile, transient local durability (latched topics such as parameters).
    pub fn transient_local(self) -> Self {
        QosProfile {
            durability: Durability::TransientLocal,
            ..self
        }
    }
}

/// Why an `offered_qos_profiles` value could not be read.
#[derive(Debug, thiserror::Error)]
pub enum QosParseError {
    #[error("offered_qos_profiles is not valid YAML: {0}")]
    Yaml(#[from] serde_yaml::Error),
    #[error("offered_qos_profiles profile {index}: key `{key}` is missing or has the wrong type")]
    BadKey { index: usize, key: &'static str },
    #[error("offered_qos_profiles profile {index}: `{key}` has unknown value {value}")]
    BadValue {
        index: usize,
        key: &'static str,
        value: String,
    },
}

/// The version-8 form of rosbag2: a YAML string of a list of profiles, enums as integers.
/// An empty list is the empty string (as rosbag2 and rosbags write it).
pub fn to_rosbag2_string(profiles: &[QosProfile]) -> String {
    let mut out = String::new();
    for p in profiles {
        let dur = |name: &str, d: QosDuration, out: &mut String| {
            out.push_str(&format!(
                "  {name}:\n    sec: {}\n    nsec: {}\n",
                d.sec, d.nsec
            ));
        };
        out.push_str(&format!("- history: {}\n", p.history as u8));
        out.push_str(&format!("  depth: {}\n", p.depth));
        out.push_str(&format!("  reliability: {}\n", p.reliability as u8));
        out.push_str(&format!("  durability: {}\n", p.durability as u8));
        dur("deadline", p.deadline, &mut out);
        dur("lifespan", p.lifespan, &mut out);
        out.push_str(&format!("  liveliness: {}\n", p.liveliness as u8));
        dur(
            "liveliness_lease_duration",
            p.liveliness_lease_duration,
            &mut out,
        );
        out.push_str(&format!(
            "  avoid_ros_namespace_conventions: {}\n",
            p.avoid_ros_namespace_conventions
        ));
    }
    out.trim_end().to_string()
}

/// Parses a string in either rosbag2 form (v8 integer enums, or v9 names) into profiles.
pub fn parse_rosbag2_string(text: &str) -> Result<Vec<QosProfile>, QosParseError> {
    parse_text(text, true)
}

/// Parses an already-loaded YAML value: a list of profiles, or a string holding one.
pub fn parse_rosbag2_value(value: &serde_yaml::Value) -> Result<Vec<QosProfile>, QosParseError> {
    parse_value(value, true)
}

fn parse_text(text: &str, may_nest: bool) -> Result<Vec<QosProfile>, QosParseError> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let value: serde_yaml::Value = serde_yaml::from_str(text)?;
    parse_value(&value, may_nest)
}

/// A string is read as YAML once (metadata.yaml holds the list as a string); a string in
/// that string is an error. (Unbounded, a plain word, which is YAML for itself, recursed
/// until the stack overflowed: found by the `bag_mcap` fuzz target.)
fn parse_value(
    value: &serde_yaml::Value,
    may_nest: bool,
) -> Result<Vec<QosProfile>, QosParseError> {
    use serde_yaml::Value;
    let bad = QosParseError::BadKey {
        index: 0,
        key: "offered_qos_profiles",
    };
    let list = match value {
        Value::Null => return Ok(Vec::new()),
        Value::String(s) if may_nest => return parse_text(s, false),
        Value::Sequence(list) => list,
        _ => return Err(bad),
    };
    list.iter()
        .enumerate()
        .map(|(index, item)| parse_profile(index, item))
        .collect()
}

/// The policies' names in rmw enum order: an integer (v8) is the position, a name (v9) the
/// entry, compared case-insensitively.
const HISTORY: &[(&str, History)] = &[
    ("system_default", History::SystemDefault),
    ("keep_last", History::KeepLast),
    ("keep_all", History::KeepAll),
    ("unknown", History::Unknown),
];
const RELIABILITY: &[(&str, Reliability)] = &[
    ("system_default", Reliability::SystemDefault),
    ("reliable", Reliability::Reliable),
    ("best_effort", Reliability::BestEffort),
    ("unknown", Reliability::Unknown),
    ("best_available", Reliability::BestAvailable),
];
const DURABILITY: &[(&str, Durability)] = &[
    ("system_default", Durability::SystemDefault),
    ("transient_local", Durability::TransientLocal),
    ("volatile", Durability::Volatile),
    ("unknown", Durability::Unknown),
    ("best_available", Durability::BestAvailable),
];
const LIVELINESS: &[(&str, Liveliness)] = &[
    ("system_default", Liveliness::SystemDefault),
    ("automatic", Liveliness::Automatic),
    ("manual_by_node", Liveliness::ManualByNode),
    ("manual_by_topic", Liveliness::ManualByTopic),
    ("unknown", Liveliness::Unknown),
    ("best_available", Liveliness::BestAvailable),
];

/// One entry of the profile list, with the index its errors name.
struct ProfileItem<'a> {
    index: usize,
    item: &'a serde_yaml::Value,
}

impl ProfileItem<'_> {
    fn bad_key(&self, key: &'static str) -> QosParseError {
        QosParseError::BadKey {
            index: self.index,
            key,
        }
    }

    fn get(&self, key: &'static str) -> Result<&serde_yaml::Value, QosParseError> {
        self.item.get(key).ok_or_else(|| self.bad_key(key))
    }

    fn depth(&self) -> Result<u32, QosParseError> {
        let n = self
            .get("depth")?
            .as_u64()
            .ok_or_else(|| self.bad_key("depth"))?;
        u32::try_from(n).map_err(|_| QosParseError::BadValue {
            index: self.index,
            key: "depth",
            value: "out of range".into(),
        })
    }

    fn duration(&self, key: &'static str) -> Result<QosDuration, QosParseError> {
        let d = self.get(key)?;
        let sec = d.get("sec").and_then(|v| v.as_i64());
        let nsec = d
            .get("nsec")
            .and_then(|v| v.as_u64())
            .and_then(|v| u32::try_from(v).ok());
        match (sec, nsec) {
            (Some(sec), Some(nsec)) => Ok(QosDuration { sec, nsec }),
            _ => Err(self.bad_key(key)),
        }
    }

    /// An enum policy: an integer (v8) or a lower/upper-case name (v9).
    fn policy<T: Copy>(&self, key: &'static str, table: &[(&str, T)]) -> Result<T, QosParseError> {
        let v = self.get(key)?;
        let bad = || QosParseError::BadValue {
            index: self.index,
            key,
            value: format!("{v:?}"),
        };
        let found = match (v.as_u64(), v.as_str()) {
            (Some(n), _) => usize::try_from(n).ok().and_then(|n| table.get(n)),
            (None, Some(s)) => table.iter().find(|(name, _)| name.eq_ignore_ascii_case(s)),
            (None, None) => None,
        };
        found.map(|&(_, policy)| policy).ok_or_else(bad)
    }
}

fn parse_profile(index: usize, item: &serde_yaml::Value) -> Result<QosProfile, QosParseError> {
    let p = ProfileItem { index, item };
    // Checked in the order the fields were always checked, so errors name the same key.
    let history = p.policy("history", HISTORY)?;
    let reliability = p.policy("reliability", RELIABILITY)?;
    let durability = p.policy("durability", DURABILITY)?;
    let liveliness = p.policy("liveliness", LIVELINESS)?;
    let depth = p.depth()?;
    let avoid = item
        .get("avoid_ros_namespace_conventions")
        .and_then(|v| v.as_bool())
        .unwrap_or(false);
    Ok(QosProfile {
        history,
        depth,
        reliability,
        durability,
        deadline: p.duration("deadline")?,
        lifespan: p.duration("lifespan")?,
        liveliness,
        liveliness_lease_duration: p.duration("liveliness_lease_duration")?,
        avoid_ros_namespace_conventions: avoid,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn v8_string_round_trips() {
        let profiles = [
            QosProfile::reliable(10),
            QosProfile::best_effort(5).transient_local(),
        ];
        let text = to_rosbag2_string(&profiles);
        assert!(text.starts_with("- history: 1\n  depth: 10\n  reliability: 1\n"));
        assert_eq!(parse_rosbag2_string(&text).unwrap(), profiles);
        assert_eq!(to_rosbag2_string(&[]), "");
        assert!(parse_rosbag2_string("").unwrap().is_empty());
    }

    #[test]
    fn v9_named_list_is_read() {
        let text = "- history: keep_last\n  depth: 5\n  reliability: best_effort\n  durability: volatile\n  deadline: {sec: 0, nsec: 0}\n  lifespan: {sec: 0, nsec: 0}\n  liveliness: automatic\n  liveliness_lease_duration: {sec: 0, nsec: 0}\n  avoid_ros_namespace_conventions: false\n";
        let p = parse_rosbag2_string(text).unwrap();
        assert_eq!(p.len(), 1);
        assert_eq!(p[0].reliability, Reliability::BestEffort);
        assert_eq!(p[0].depth, 5);
        assert_eq!(p[0].deadline, QosDuration { sec: 0, nsec: 0 });
    }

    #[test]
    fn bad_profile_names_the_key() {
        let err = parse_rosbag2_string("- history: 1\n  depth: 1\n  reliability: 9\n").unwrap_err();
        assert!(err.to_string().contains("reliability"), "{err}");
    }
}
