//! rosbag2-style `ros2msg` schema text for MCAP (SPEC §6).
//!
//! The schema of a type is its `.msg` text followed, for each message type it depends on
//! (recursively, each once, depth first in field order), by a line of 80 `=`, a line
//! `MSG: pkg/Type` (rosbag2 leaves out the `msg/`; both Python readers accept either) and
//! that type's text — what rosbag2 writes and what `rosbags`,
//! `mcap-ros2-support` and Foxglove decode.

use thiserror::Error;

use super::msg_def::{self, MsgParseError};

/// Why no schema can be produced.
#[derive(Debug, Error, PartialEq, Eq)]
pub enum SchemaError {
    #[error("no definition for message type {0}")]
    UnknownType(String),
    #[error("definition of {type_name} does not parse: {source}")]
    Parse {
        type_name: String,
        source: MsgParseError,
    },
}

/// MCAP schema encoding of the text [`ros2msg_schema`] returns.
pub const SCHEMA_ENCODING: &str = "ros2msg";

/// The full `ros2msg` schema text of `type_name` (`pkg/msg/Type`) from the embedded
/// definitions.
pub fn ros2msg_schema(type_name: &str) -> Result<String, SchemaError> {
    let root = msg_def::definition_text(type_name)
        .ok_or_else(|| SchemaError::UnknownType(type_name.to_string()))?;
    let mut out = with_newline(root);
    let mut seen = vec![type_name.to_string()];
    let mut order = Vec::new();
    collect(type_name, &mut seen, &mut order)?;
    for dep in order {
        let text =
            msg_def::definition_text(&dep).ok_or_else(|| SchemaError::UnknownType(dep.clone()))?;
        out.push_str(&"=".repeat(80));
        out.push('\n');
        out.push_str("MSG: ");
        out.push_str(&dep.replacen("/msg/", "/", 1));
        out.push('\n');
        out.push_str(&with_newline(text));
    }
    Ok(out)
}

fn with_newline(text: &str) -> String {
    let mut s = text.to_string();
    if !s.ends_with('\n') {
        s.push('\n');
    }
    s
}

fn collect(
    type_name: &str,
    seen: &mut Vec<String>,
    order: &mut Vec<String>,
) -> Result<(), SchemaError> {
    let text = msg_def::definition_text(type_name)
        .ok_or_else(|| SchemaError::UnknownType(type_name.to_string()))?;
    let def = msg_def::parse(msg_def::package_of(type_name), text).map_err(|source| {
        SchemaError::Parse {
            type_name: type_name.to_string(),
            source,
        }
    })?;
    for dep in def.dependencies() {
        if seen.contains(&dep) {
            continue;
        }
        seen.push(dep.clone());
        order.push(dep.clone());
        collect(&dep, seen, order)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pose_stamped_schema_lists_each_dependency_once() {
        let s = ros2msg_schema("geometry_msgs/msg/PoseStamped").unwrap();
        let msg_lines: Vec<&str> = s.lines().filter(|l| l.starts_with("MSG: ")).collect();
        assert_eq!(
            msg_lines,
            vec![
                "MSG: std_msgs/Header",
                "MSG: builtin_interfaces/Time",
                "MSG: geometry_msgs/Pose",
                "MSG: geometry_msgs/Point",
                "MSG: geometry_msgs/Quaternion",
            ]
        );
        assert!(s.starts_with("std_msgs/Header header\nPose pose\n"));
        // every MSG line is preceded by exactly 80 '='
        let lines: Vec<&str> = s.lines().collect();
        for (i, l) in lines.iter().enumerate() {
            if l.starts_with("MSG: ") {
                assert_eq!(lines[i - 1], "=".repeat(80));
            }
        }
    }

    #[test]
    fn pose_stamped_schema_is_what_rosbag2_writes() {
        let sep = "=".repeat(80);
        let want = format!(
            "std_msgs/Header header\nPose pose\n\
             {sep}\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\
             {sep}\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n\
             {sep}\nMSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n\
             {sep}\nMSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n\
             {sep}\nMSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
        );
        assert_eq!(
            ros2msg_schema("geometry_msgs/msg/PoseStamped").unwrap(),
            want
        );
    }

    #[test]
    fn unknown_type_is_an_error() {
        assert_eq!(
            ros2msg_schema("nope_msgs/msg/Nope"),
            Err(SchemaError::UnknownType("nope_msgs/msg/Nope".into()))
        );
    }
}
