//! Tiny hand-written ROS 2 messages for bag tests (std_msgs/String, geometry_msgs/PoseStamped,
//! nav_msgs/Path): their ros2msg schema text as rosbag2 writes it, CDR encoding, and a
//! "plain" JSON form identical to what tests/py/bag_peer.py prints (floats as their bits).
#![allow(dead_code)]

use reflex_nav::bag::cdr::{CdrError, CdrReader, CdrWriter};
use serde_json::{Value, json};

const SEP: &str =
    "================================================================================\n";

pub const STRING: &str = "std_msgs/msg/String";
pub const POSE_STAMPED: &str = "geometry_msgs/msg/PoseStamped";
pub const PATH: &str = "nav_msgs/msg/Path";

pub fn string_def() -> String {
    "# This was originally provided as an example message.\nstring data\n".to_string()
}

fn header_deps() -> String {
    format!(
        "{SEP}MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\
         {SEP}MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
    )
}

fn pose_deps() -> String {
    format!(
        "{SEP}MSG: geometry_msgs/Pose\nPoint position\nQuaternion orientation\n\
         {SEP}MSG: geometry_msgs/Point\nfloat64 x\nfloat64 y\nfloat64 z\n\
         {SEP}MSG: geometry_msgs/Quaternion\nfloat64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n"
    )
}

pub fn pose_stamped_def() -> String {
    format!(
        "std_msgs/Header header\nPose pose\n{}{}",
        header_deps(),
        pose_deps()
    )
}

pub fn path_def() -> String {
    format!(
        "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n{}\
         {SEP}MSG: geometry_msgs/PoseStamped\nstd_msgs/Header header\nPose pose\n{}",
        header_deps(),
        pose_deps()
    )
}

pub fn f(v: f64) -> Value {
    Value::String(format!("f64:{:016x}", v.to_bits()))
}

#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    pub sec: i32,
    pub nanosec: u32,
    pub frame_id: String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PoseStamped {
    pub header: Header,
    pub position: [f64; 3],
    pub orientation: [f64; 4],
}

impl Header {
    fn encode(&self, w: &mut CdrWriter) {
        w.i32(self.sec).u32(self.nanosec).string(&self.frame_id);
    }
    fn decode(r: &mut CdrReader) -> Result<Header, CdrError> {
        Ok(Header {
            sec: r.i32()?,
            nanosec: r.u32()?,
            frame_id: r.string()?,
        })
    }
    fn plain(&self) -> Value {
        json!({"stamp": {"sec": self.sec, "nanosec": self.nanosec}, "frame_id": self.frame_id})
    }
}

impl PoseStamped {
    fn encode_into(&self, w: &mut CdrWriter) {
        self.header.encode(w);
        for v in self.position.iter().chain(&self.orientation) {
            w.f64(*v);
        }
    }
    pub fn encode(&self) -> Vec<u8> {
        let mut w = CdrWriter::new();
        self.encode_into(&mut w);
        w.finish()
    }
    fn decode_from(r: &mut CdrReader) -> Result<PoseStamped, CdrError> {
        let header = Header::decode(r)?;
        let mut position = [0.0; 3];
        let mut orientation = [0.0; 4];
        for v in position.iter_mut().chain(orientation.iter_mut()) {
            *v = r.f64()?;
        }
        Ok(PoseStamped {
            header,
            position,
            orientation,
        })
    }
    pub fn plain(&self) -> Value {
        let [x, y, z] = self.position;
        let [qx, qy, qz, qw] = self.orientation;
        json!({
            "header": self.header.plain(),
            "pose": {
                "position": {"x": f(x), "y": f(y), "z": f(z)},
                "orientation": {"x": f(qx), "y": f(qy), "z": f(qz), "w": f(qw)},
            }
        })
    }
}

/// The i-th sample pose (the same formula as bag_peer.py's `sample`).
pub fn sample_pose(i: u32) -> PoseStamped {
    let fi = f64::from(i);
    PoseStamped {
        header: Header {
            sec: 1_700_000_000 + i as i32,
            nanosec: (i * 7919) % 1_000_000_000,
            frame_id: "map".to_string(),
        },
        position: [fi * 0.5, -fi / 3.0, 1e-300 * fi],
        orientation: [0.0, 0.0, f64::from(i % 7) / 7.0, 1.0],
    }
}

pub fn sample_string(i: u32) -> String {
    format!("hello {i} \u{e9}")
}

pub fn encode_string(s: &str) -> Vec<u8> {
    CdrWriter::new().string(s).finish()
}

pub fn encode_path(header: &Header, poses: &[PoseStamped]) -> Vec<u8> {
    let mut w = CdrWriter::new();
    header.encode(&mut w);
    w.sequence_len(poses.len());
    for p in poses {
        p.encode_into(&mut w);
    }
    w.finish()
}

pub fn plain_path(header: &Header, poses: &[PoseStamped]) -> Value {
    json!({"header": header.plain(), "poses": poses.iter().map(PoseStamped::plain).collect::<Vec<_>>()})
}

/// Decodes CDR bytes of one of the three types into the plain form.
pub fn decode_plain(type_name: &str, data: &[u8]) -> Result<Value, CdrError> {
    let mut r = CdrReader::new(data)?;
    Ok(match type_name {
        STRING => json!({"data": r.string()?}),
        POSE_STAMPED => PoseStamped::decode_from(&mut r)?.plain(),
        PATH => {
            let header = Header::decode(&mut r)?;
            let n = r.sequence_len()?;
            let poses = (0..n)
                .map(|_| PoseStamped::decode_from(&mut r))
                .collect::<Result<Vec<_>, _>>()?;
            plain_path(&header, &poses)
        }
        other => panic!("test decoder has no type {other}"),
    })
}
