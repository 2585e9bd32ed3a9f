//! Messages of a robot's TF, laser and maps: tf2_msgs/TFMessage (and the geometry_msgs
//! transforms in it), sensor_msgs/LaserScan, nav_msgs/OccupancyGrid (Nav2's costmaps, a
//! map), and visualization_msgs/MarkerArray (Jazzy layout) for showing the obstacles built
//! from a scan in RViz. Plain serde structs, field
//! for field as the `.msg` files under `msgs/ros2_std` (checked by
//! `tests/msg_definitions.rs`).

use super::messages::{Header, Point, Pose, Quaternion, RosMessage, Time, Vector3};
use serde::{Deserialize, Serialize};

macro_rules! ros_message {
    ($ty:ident, $pkg:literal) => {
        impl RosMessage for $ty {
            const PACKAGE: &'static str = $pkg;
            const NAME: &'static str = stringify!($ty);
        }
    };
}

/// builtin_interfaces/msg/Duration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Duration {
    pub sec: i32,
    pub nanosec: u32,
}
ros_message!(Duration, "builtin_interfaces");

/// geometry_msgs/msg/Transform: where a child frame is in its parent.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Transform {
    pub translation: Vector3,
    pub rotation: Quaternion,
}
ros_message!(Transform, "geometry_msgs");

/// geometry_msgs/msg/TransformStamped: `header.frame_id` is the parent.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TransformStamped {
    pub header: Header,
    pub child_frame_id: String,
    pub transform: Transform,
}
ros_message!(TransformStamped, "geometry_msgs");

/// tf2_msgs/msg/TFMessage: what `/tf` and `/tf_static` carry.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TFMessage {
    pub transforms: Vec<TransformStamped>,
}
ros_message!(TFMessage, "tf2_msgs");

/// sensor_msgs/msg/LaserScan (REP-117: no return is +inf).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LaserScan {
    pub header: Header,
    pub angle_min: f32,
    pub angle_max: f32,
    pub angle_increment: f32,
    pub time_increment: f32,
    pub scan_time: f32,
    pub range_min: f32,
    pub range_max: f32,
    pub ranges: Vec<f32>,
    pub intensities: Vec<f32>,
}
ros_message!(LaserScan, "sensor_msgs");

/// nav_msgs/msg/MapMetaData: an occupancy grid's size and place.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct MapMetaData {
    pub map_load_time: Time,
    /// Cell size (m).
    pub resolution: f32,
    pub width: u32,
    pub height: u32,
    /// Cell (0, 0)'s outer corner in the header's frame.
    pub origin: Pose,
}
ros_message!(MapMetaData, "nav_msgs");

/// nav_msgs/msg/OccupancyGrid: row-major cells from the origin, 0–100 occupancy, −1
/// unknown.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct OccupancyGrid {
    pub header: Header,
    pub info: MapMetaData,
    pub data: Vec<i8>,
}
ros_message!(OccupancyGrid, "nav_msgs");

/// std_msgs/msg/ColorRGBA.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ColorRGBA {
    pub r: f32,
    pub g: f32,
    pub b: f32,
    pub a: f32,
}
ros_message!(ColorRGBA, "std_msgs");

/// sensor_msgs/msg/CompressedImage (a Marker's texture; empty here).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CompressedImage {
    pub header: Header,
    pub format: String,
    pub data: Vec<u8>,
}
ros_message!(CompressedImage, "sensor_msgs");

/// visualization_msgs/msg/UVCoordinate.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct UVCoordinate {
    pub u: f32,
    pub v: f32,
}
ros_message!(UVCoordinate, "visualization_msgs");

/// visualization_msgs/msg/MeshFile.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MeshFile {
    pub filename: String,
    pub data: Vec<u8>,
}
ros_message!(MeshFile, "visualization_msgs");

/// visualization_msgs/msg/Marker (Humble and later).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Marker {
    pub header: Header,
    pub ns: String,
    pub id: i32,
    #[serde(rename = "type")]
    pub type_: i32,
    pub action: i32,
    pub pose: Pose,
    pub scale: Vector3,
    pub color: ColorRGBA,
    pub lifetime: Duration,
    pub frame_locked: bool,
    pub points: Vec<Point>,
    pub colors: Vec<ColorRGBA>,
    pub texture_resource: String,
    pub texture: CompressedImage,
    pub uv_coordinates: Vec<UVCoordinate>,
    pub text: String,
    pub mesh_resource: String,
    pub mesh_file: MeshFile,
    pub mesh_use_embedded_materials: bool,
}
ros_message!(Marker, "visualization_msgs");

impl Marker {
    pub const ARROW: i32 = 0;
    pub const CYLINDER: i32 = 3;
    pub const LINE_LIST: i32 = 5;
    pub const TEXT_VIEW_FACING: i32 = 9;
    pub const ADD: i32 = 0;
    pub const DELETE: i32 = 2;
    pub const DELETEALL: i32 = 3;
}

/// visualization_msgs/msg/MarkerArray.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct MarkerArray {
    pub markers: Vec<Marker>,
}
ros_message!(MarkerArray, "visualization_msgs");
