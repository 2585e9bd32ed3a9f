//! ROS 2 `.msg` definitions: the files under `msgs/`, embedded, and a small parser.
//!
//! The parser covers what interface files use: primitive and message fields, fixed
//! (`T[N]`), bounded (`T[<=N]`) and unbounded (`T[]`) arrays, bounded strings, default
//! values and constants. It serves the MCAP schema writer (`ros::wire::schema`) and the tests
//! that check the Rust structs of `ros::wire::messages` field for field.

use thiserror::Error;

/// `(pkg/msg/Type, text)` of every message definition reflex-nav knows.
pub const DEFINITIONS: &[(&str, &str)] = &[
    (
        "reflex_nav_msgs/msg/CircleObstacle",
        include_str!("../../../msgs/reflex_nav_msgs/msg/CircleObstacle.msg"),
    ),
    (
        "reflex_nav_msgs/msg/CircleObstacleArray",
        include_str!("../../../msgs/reflex_nav_msgs/msg/CircleObstacleArray.msg"),
    ),
    (
        "reflex_nav_msgs/msg/SegmentObstacle",
        include_str!("../../../msgs/reflex_nav_msgs/msg/SegmentObstacle.msg"),
    ),
    (
        "reflex_nav_msgs/msg/SegmentObstacleArray",
        include_str!("../../../msgs/reflex_nav_msgs/msg/SegmentObstacleArray.msg"),
    ),
    (
        "reflex_nav_msgs/msg/StepCommand",
        include_str!("../../../msgs/reflex_nav_msgs/msg/StepCommand.msg"),
    ),
    (
        "reflex_nav_msgs/msg/LearningEvent",
        include_str!("../../../msgs/reflex_nav_msgs/msg/LearningEvent.msg"),
    ),
    (
        "reflex_nav_msgs/msg/FollowPathSendGoal",
        include_str!("../../../msgs/reflex_nav_msgs/msg/FollowPathSendGoal.msg"),
    ),
    (
        "reflex_nav_msgs/msg/FollowPathCancelGoal",
        include_str!("../../../msgs/reflex_nav_msgs/msg/FollowPathCancelGoal.msg"),
    ),
    (
        "builtin_interfaces/msg/Time",
        include_str!("../../../msgs/ros2_std/builtin_interfaces/msg/Time.msg"),
    ),
    (
        "std_msgs/msg/Header",
        include_str!("../../../msgs/ros2_std/std_msgs/msg/Header.msg"),
    ),
    (
        "geometry_msgs/msg/Point",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Point.msg"),
    ),
    (
        "geometry_msgs/msg/Vector3",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Vector3.msg"),
    ),
    (
        "geometry_msgs/msg/Quaternion",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Quaternion.msg"),
    ),
    (
        "geometry_msgs/msg/Pose",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Pose.msg"),
    ),
    (
        "geometry_msgs/msg/PoseStamped",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/PoseStamped.msg"),
    ),
    (
        "geometry_msgs/msg/PoseWithCovariance",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/PoseWithCovariance.msg"),
    ),
    (
        "geometry_msgs/msg/Twist",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Twist.msg"),
    ),
    (
        "geometry_msgs/msg/TwistStamped",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/TwistStamped.msg"),
    ),
    (
        "geometry_msgs/msg/TwistWithCovariance",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/TwistWithCovariance.msg"),
    ),
    (
        "nav_msgs/msg/Odometry",
        include_str!("../../../msgs/ros2_std/nav_msgs/msg/Odometry.msg"),
    ),
    (
        "nav_msgs/msg/Path",
        include_str!("../../../msgs/ros2_std/nav_msgs/msg/Path.msg"),
    ),
    (
        "nav2_msgs/msg/SpeedLimit",
        include_str!("../../../msgs/ros2_std/nav2_msgs/msg/SpeedLimit.msg"),
    ),
    (
        "builtin_interfaces/msg/Duration",
        include_str!("../../../msgs/ros2_std/builtin_interfaces/msg/Duration.msg"),
    ),
    (
        "std_msgs/msg/ColorRGBA",
        include_str!("../../../msgs/ros2_std/std_msgs/msg/ColorRGBA.msg"),
    ),
    (
        "geometry_msgs/msg/Transform",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/Transform.msg"),
    ),
    (
        "geometry_msgs/msg/TransformStamped",
        include_str!("../../../msgs/ros2_std/geometry_msgs/msg/TransformStamped.msg"),
    ),
    (
        "tf2_msgs/msg/TFMessage",
        include_str!("../../../msgs/ros2_std/tf2_msgs/msg/TFMessage.msg"),
    ),
    (
        "sensor_msgs/msg/LaserScan",
        include_str!("../../../msgs/ros2_std/sensor_msgs/msg/LaserScan.msg"),
    ),
    (
        "nav_msgs/msg/MapMetaData",
        include_str!("../../../msgs/ros2_std/nav_msgs/msg/MapMetaData.msg"),
    ),
    (
        "nav_msgs/msg/OccupancyGrid",
        include_str!("../../../msgs/ros2_std/nav_msgs/msg/OccupancyGrid.msg"),
    ),
    (
        "sensor_msgs/msg/CompressedImage",
        include_str!("../../../msgs/ros2_std/sensor_msgs/msg/CompressedImage.msg"),
    ),
    (
        "visualization_msgs/msg/UVCoordinate",
        include_str!("../../../msgs/ros2_std/visualization_msgs/msg/UVCoordinate.msg"),
    ),
    (
        "visualization_msgs/msg/MeshFile",
        include_str!("../../../msgs/ros2_std/visualization_msgs/msg/MeshFile.msg"),
    ),
    (
        "visualization_msgs/msg/Marker",
        include_str!("../../../msgs/ros2_std/visualization_msgs/msg/Marker.msg"),
    ),
    (
        "visualization_msgs/msg/MarkerArray",
        include_str!("../../../msgs/ros2_std/visualization_msgs/msg/MarkerArray.msg"),
    ),
    (
        "diagnostic_msgs/msg/KeyValue",
        include_str!("../../../msgs/ros2_std/diagnostic_msgs/msg/KeyValue.msg"),
    ),
    (
        "diagnostic_msgs/msg/DiagnosticStatus",
        include_str!("../../../msgs/ros2_std/diagnostic_msgs/msg/DiagnosticStatus.msg"),
    ),
    (
        "diagnostic_msgs/msg/DiagnosticArray",
        include_str!("../../../msgs/ros2_std/diagnostic_msgs/msg/DiagnosticArray.msg"),
    ),
    (
        "lifecycle_msgs/msg/State",
        include_str!("../../../msgs/ros2_std/lifecycle_msgs/msg/State.msg"),
    ),
    (
        "lifecycle_msgs/msg/Transition",
        include_str!("../../../msgs/ros2_std/lifecycle_msgs/msg/Transition.msg"),
    ),
    (
        "lifecycle_msgs/msg/TransitionDescription",
        include_str!("../../../msgs/ros2_std/lifecycle_msgs/msg/TransitionDescription.msg"),
    ),
    (
        "lifecycle_msgs/msg/TransitionEvent",
        include_str!("../../../msgs/ros2_std/lifecycle_msgs/msg/TransitionEvent.msg"),
    ),
    (
        "bond/msg/Status",
        include_str!("../../../msgs/ros2_std/bond/msg/Status.msg"),
    ),
];

/// The text of a known definition, by `pkg/msg/Type`.
pub fn definition_text(type_name: &str) -> Option<&'static str> {
    DEFINITIONS
        .iter()
        .find(|(n, _)| *n == type_name)
        .map(|(_, t)| *t)
}

/// How a field repeats.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ArrayKind {
    Single,
    Fixed(usize),
    Bounded(usize),
    Unbounded,
}

/// A field's element type.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum BaseType {
    /// `bool`, `float64`, `string`, ... (bounded strings keep their `<=N`).
    Primitive(String),
    /// Another message, fully qualified as `pkg/msg/Type`.
    Message(String),
}

/// One field of a message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Field {
    pub name: String,
    pub base: BaseType,
    pub array: ArrayKind,
}

/// One constant of a message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Constant {
    pub name: String,
    pub primitive: String,
    pub value: String,
}

/// A parsed `.msg` file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MsgDefinition {
    pub fields: Vec<Field>,
    pub constants: Vec<Constant>,
}

impl MsgDefinition {
    /// Message types this one refers to directly, in field order, without repeats.
    pub fn dependencies(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for f in &self.fields {
            if let BaseType::Message(m) = &f.base
                && !out.contains(m)
            {
                out.push(m.clone());
            }
        }
        out
    }
}

/// Why a `.msg` text does not parse.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum MsgParseError {
    #[error("line {line}: expected `TYPE NAME`, got {text:?}")]
    Malformed { line: usize, text: String },
    #[error("line {line}: bad array bound in {text:?}")]
    BadArray { line: usize, text: String },
    #[error("line {line}: bad field or constant name {name:?}")]
    BadName { line: usize, name: String },
}

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

fn is_primitive(t: &str) -> bool {
    let bare = t.split("<=").next().unwrap_or(t);
    PRIMITIVES.contains(&bare)
}

fn valid_name(n: &str) -> bool {
    let mut chars = n.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic())
        && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Parses the text of a `.msg` file of package `package` (used to qualify relative
/// type names, and `Header` means `std_msgs/msg/Header` as in rosidl).
pub fn parse(package: &str, text: &str) -> Result<MsgDefinition, MsgParseError> {
    let mut fields = Vec::new();
    let mut constants = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line_no = i + 1;
        let line = match raw.find('#') {
            Some(p) => &raw[..p],
            None => raw,
        }
        .trim();
        if line.is_empty() {
            continue;
        }
        let mut parts = line.splitn(2, char::is_whitespace);
        let ty = parts.next().unwrap_or_default();
        let rest = parts.next().unwrap_or_default().trim();
        if rest.is_empty() {
            return Err(MsgParseError::Malformed {
                line: line_no,
                text: raw.to_string(),
            });
        }
        if let Some((name, value)) = rest.split_once('=') {
            let name = name.trim();
            if !valid_name(name) {
                return Err(MsgParseError::BadName {
                    line: line_no,
                    name: name.to_string(),
                });
            }
            constants.push(Constant {
                name: name.to_string(),
                primitive: ty.to_string(),
                value: value.trim().to_string(),
            });
            continue;
        }
        let name = rest.split_whitespace().next().unwrap_or_default();
        if !valid_name(name) {
            return Err(MsgParseError::BadName {
                line: line_no,
                name: name.to_string(),
            });
        }
        let (elem, array) = match ty.find('[') {
            None => (ty, ArrayKind::Single),
            Some(p) => {
                let inner =
                    ty[p + 1..]
                        .strip_suffix(']')
                        .ok_or_else(|| MsgParseError::BadArray {
                            line: line_no,
                            text: raw.to_string(),
                        })?;
                let bad = || MsgParseError::BadArray {
                    line: line_no,
                    text: raw.to_string(),
                };
                let kind = if inner.is_empty() {
                    ArrayKind::Unbounded
                } else if let Some(b) = inner.strip_prefix("<=") {
                    ArrayKind::Bounded(b.parse().map_err(|_| bad())?)
                } else {
                    ArrayKind::Fixed(inner.parse().map_err(|_| bad())?)
                };
                (&ty[..p], kind)
            }
        };
        let base = if is_primitive(elem) {
            BaseType::Primitive(elem.to_string())
        } else {
            BaseType::Message(qualify(package, elem))
        };
        fields.push(Field {
            name: name.to_string(),
            base,
            array,
        });
    }
    Ok(MsgDefinition { fields, constants })
}

/// `Pose` in geometry_msgs -> `geometry_msgs/msg/Pose`; `std_msgs/Header` ->
/// `std_msgs/msg/Header`; `Header` alone -> `std_msgs/msg/Header`.
pub fn qualify(package: &str, ty: &str) -> String {
    let parts: Vec<&str> = ty.split('/').collect();
    match parts.as_slice() {
        [name] if *name == "Header" => "std_msgs/msg/Header".to_string(),
        [name] => format!("{package}/msg/{name}"),
        [pkg, name] => format!("{pkg}/msg/{name}"),
        _ => ty.to_string(),
    }
}

/// The package part of `pkg/msg/Type`.
pub fn package_of(type_name: &str) -> &str {
    type_name.split('/').next().unwrap_or(type_name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_arrays_constants_and_defaults() {
        let d = parse(
            "p",
            "uint8 A=3 # c\nfloat64[5] s\nPose[] poses\nstd_msgs/Header header\nstring<=8 name\nint32[<=4] b\nfloat64 w 1\n",
        )
        .unwrap();
        assert_eq!(
            d.constants,
            vec![Constant {
                name: "A".into(),
                primitive: "uint8".into(),
                value: "3".into()
            }]
        );
        assert_eq!(d.fields[0].array, ArrayKind::Fixed(5));
        assert_eq!(d.fields[1].base, BaseType::Message("p/msg/Pose".into()));
        assert_eq!(d.fields[1].array, ArrayKind::Unbounded);
        assert_eq!(
            d.fields[2].base,
            BaseType::Message("std_msgs/msg/Header".into())
        );
        assert_eq!(d.fields[3].base, BaseType::Primitive("string<=8".into()));
        assert_eq!(d.fields[4].array, ArrayKind::Bounded(4));
        assert_eq!(d.fields[5].name, "w");
        assert_eq!(
            d.dependencies(),
            vec!["p/msg/Pose".to_string(), "std_msgs/msg/Header".to_string()]
        );
    }

    #[test]
    fn rejects_malformed_lines() {
        assert!(matches!(
            parse("p", "float64\n"),
            Err(MsgParseError::Malformed { line: 1, .. })
        ));
        assert!(matches!(
            parse("p", "\nfloat64[x] a\n"),
            Err(MsgParseError::BadArray { line: 2, .. })
        ));
        assert!(matches!(
            parse("p", "float64 9a\n"),
            Err(MsgParseError::BadName { line: 1, .. })
        ));
    }

    #[test]
    fn every_embedded_definition_parses_and_its_dependencies_are_known() {
        for (name, text) in DEFINITIONS {
            let def = parse(package_of(name), text).unwrap_or_else(|e| panic!("{name}: {e}"));
            for dep in def.dependencies() {
                assert!(definition_text(&dep).is_some(), "{name} needs {dep}");
            }
        }
    }
}
