//! The Rust message structs of `reflex_nav::ros::wire::messages` match the `.msg` files under
//! `msgs/` field for field: names, order, primitive types, array kinds and nested types.
//!
//! A recording serde `Serializer` walks a sample value of each struct and writes down what
//! serde sees; the parser reads the `.msg` file; the two lists must be equal.

use reflex_nav::ros::wire::messages::*;
use reflex_nav::ros::wire::msg_def::{self, ArrayKind, BaseType};
use serde::Serialize;
use serde::ser::{self, Impossible};

/// What serde reports for one field.
#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Prim(&'static str),
    Struct(&'static str, Vec<(&'static str, Shape)>),
    Fixed(usize, Box<Shape>),
    Seq(Box<Shape>),
}

#[derive(Debug)]
struct RecErr(String);
impl std::fmt::Display for RecErr {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for RecErr {}
impl ser::Error for RecErr {
    fn custom<T: std::fmt::Display>(m: T) -> Self {
        RecErr(m.to_string())
    }
}

struct Rec;

struct StructRec(&'static str, Vec<(&'static str, Shape)>);
struct SeqRec(Option<usize>, Vec<Shape>);

fn shape_of<T: Serialize + ?Sized>(v: &T) -> Shape {
    v.serialize(Rec).expect("record")
}

impl ser::Serializer for Rec {
    type Ok = Shape;
    type Error = RecErr;
    type SerializeSeq = SeqRec;
    type SerializeTuple = SeqRec;
    type SerializeTupleStruct = Impossible<Shape, RecErr>;
    type SerializeTupleVariant = Impossible<Shape, RecErr>;
    type SerializeMap = Impossible<Shape, RecErr>;
    type SerializeStruct = StructRec;
    type SerializeStructVariant = Impossible<Shape, RecErr>;

    fn serialize_bool(self, _: bool) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("bool"))
    }
    fn serialize_i8(self, _: i8) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("int8"))
    }
    fn serialize_i16(self, _: i16) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("int16"))
    }
    fn serialize_i32(self, _: i32) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("int32"))
    }
    fn serialize_i64(self, _: i64) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("int64"))
    }
    fn serialize_u8(self, _: u8) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("uint8"))
    }
    fn serialize_u16(self, _: u16) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("uint16"))
    }
    fn serialize_u32(self, _: u32) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("uint32"))
    }
    fn serialize_u64(self, _: u64) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("uint64"))
    }
    fn serialize_f32(self, _: f32) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("float32"))
    }
    fn serialize_f64(self, _: f64) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("float64"))
    }
    fn serialize_char(self, _: char) -> Result<Shape, RecErr> {
        Err(RecErr("char".into()))
    }
    fn serialize_str(self, _: &str) -> Result<Shape, RecErr> {
        Ok(Shape::Prim("string"))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<Shape, RecErr> {
        Err(RecErr("bytes".into()))
    }
    fn serialize_none(self) -> Result<Shape, RecErr> {
        Err(RecErr("option".into()))
    }
    fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<Shape, RecErr> {
        Err(RecErr("option".into()))
    }
    fn serialize_unit(self) -> Result<Shape, RecErr> {
        Err(RecErr("unit".into()))
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<Shape, RecErr> {
        Err(RecErr("unit struct".into()))
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<Shape, RecErr> {
        Err(RecErr("enum".into()))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: &T,
    ) -> Result<Shape, RecErr> {
        Err(RecErr("newtype".into()))
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Shape, RecErr> {
        Err(RecErr("enum".into()))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<SeqRec, RecErr> {
        Ok(SeqRec(None, Vec::new()))
    }
    fn serialize_tuple(self, len: usize) -> Result<SeqRec, RecErr> {
        Ok(SeqRec(Some(len), Vec::new()))
    }
    fn serialize_tuple_struct(
        self,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleStruct, RecErr> {
        Err(RecErr("tuple struct".into()))
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, RecErr> {
        Err(RecErr("enum".into()))
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, RecErr> {
        Err(RecErr("map".into()))
    }
    fn serialize_struct(self, name: &'static str, _: usize) -> Result<StructRec, RecErr> {
        Ok(StructRec(name, Vec::new()))
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, RecErr> {
        Err(RecErr("enum".into()))
    }
}

impl ser::SerializeStruct for StructRec {
    type Ok = Shape;
    type Error = RecErr;
    fn serialize_field<T: Serialize + ?Sized>(
        &mut self,
        key: &'static str,
        v: &T,
    ) -> Result<(), RecErr> {
        self.1.push((key, v.serialize(Rec)?));
        Ok(())
    }
    fn end(self) -> Result<Shape, RecErr> {
        Ok(Shape::Struct(self.0, self.1))
    }
}

fn seq_end(s: SeqRec) -> Result<Shape, RecErr> {
    let first =
        s.1.first()
            .cloned()
            .ok_or_else(|| RecErr("empty sequence in sample".into()))?;
    if s.1.iter().any(|e| *e != first) {
        return Err(RecErr("mixed sequence".into()));
    }
    Ok(match s.0 {
        Some(n) => Shape::Fixed(n, Box::new(first)),
        None => Shape::Seq(Box::new(first)),
    })
}

impl ser::SerializeSeq for SeqRec {
    type Ok = Shape;
    type Error = RecErr;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), RecErr> {
        self.1.push(v.serialize(Rec)?);
        Ok(())
    }
    fn end(self) -> Result<Shape, RecErr> {
        seq_end(self)
    }
}

impl ser::SerializeTuple for SeqRec {
    type Ok = Shape;
    type Error = RecErr;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), RecErr> {
        self.1.push(v.serialize(Rec)?);
        Ok(())
    }
    fn end(self) -> Result<Shape, RecErr> {
        seq_end(self)
    }
}

/// Compares a recorded struct with the definition of `type_name`, recursing into nested
/// message fields.
fn check(type_name: &str, shape: &Shape) {
    let Shape::Struct(rust_name, fields) = shape else {
        panic!("{type_name}: not a struct")
    };
    let bare = type_name.rsplit('/').next().unwrap();
    assert_eq!(*rust_name, bare, "Rust struct name for {type_name}");
    let text =
        msg_def::definition_text(type_name).unwrap_or_else(|| panic!("no .msg for {type_name}"));
    let def = msg_def::parse(msg_def::package_of(type_name), text).expect("parse");
    check_fields(type_name, &def, fields);
}

/// Compares recorded fields with a parsed definition (a message, or one half of a service).
fn check_fields(type_name: &str, def: &msg_def::MsgDefinition, fields: &[(&'static str, Shape)]) {
    let names: Vec<&str> = fields.iter().map(|(n, _)| *n).collect();
    let msg_names: Vec<&str> = def.fields.iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, msg_names, "field names and order of {type_name}");
    for ((name, got), want) in fields.iter().zip(&def.fields) {
        let elem = match (&want.array, got) {
            (ArrayKind::Single, s) => s,
            (ArrayKind::Fixed(n), Shape::Fixed(m, e)) => {
                assert_eq!(n, m, "{type_name}.{name}: array length");
                e
            }
            (ArrayKind::Unbounded, Shape::Seq(e)) | (ArrayKind::Bounded(_), Shape::Seq(e)) => e,
            (k, s) => panic!("{type_name}.{name}: .msg has {k:?}, Rust has {s:?}"),
        };
        match (&want.base, elem.as_ref_shape()) {
            // A `byte` is an octet: serde sees the u8 that carries it.
            (BaseType::Primitive(p), Shape::Prim(q)) if p == "byte" => {
                assert_eq!(*q, "uint8", "{type_name}.{name}")
            }
            (BaseType::Primitive(p), Shape::Prim(q)) => assert_eq!(p, q, "{type_name}.{name}"),
            (BaseType::Message(m), s @ Shape::Struct(..)) => check(m, s),
            (b, s) => panic!("{type_name}.{name}: .msg has {b:?}, Rust has {s:?}"),
        }
    }
}

trait AsRefShape {
    fn as_ref_shape(&self) -> &Shape;
}
impl AsRefShape for Shape {
    fn as_ref_shape(&self) -> &Shape {
        self
    }
}
impl AsRefShape for Box<Shape> {
    fn as_ref_shape(&self) -> &Shape {
        self
    }
}

fn check_message<T: RosMessage>(sample: &T) {
    check(&T::type_name(), &shape_of(sample));
}

#[test]
fn standard_messages_match_their_definitions() {
    check_message(&Time::default());
    check_message(&Header::default());
    check_message(&Point::default());
    check_message(&Vector3::default());
    check_message(&Quaternion::default());
    check_message(&Pose::default());
    check_message(&PoseStamped::default());
    check_message(&PoseWithCovariance::default());
    check_message(&Twist::default());
    check_message(&TwistStamped::default());
    check_message(&TwistWithCovariance::default());
    check_message(&Odometry::default());
    check_message(&Path {
        poses: vec![PoseStamped::default()],
        ..Default::default()
    });
    check_message(&SpeedLimit::default());
}

#[test]
fn tf_laser_and_marker_messages_match_their_definitions() {
    use reflex_nav::ros::wire::tf_scan_messages as t;
    check_message(&t::Duration::default());
    check_message(&t::Transform::default());
    check_message(&t::TransformStamped::default());
    check_message(&t::TFMessage {
        transforms: vec![t::TransformStamped::default()],
    });
    check_message(&t::LaserScan {
        ranges: vec![1.0],
        intensities: vec![0.0],
        ..Default::default()
    });
    check_message(&t::MapMetaData::default());
    check_message(&t::OccupancyGrid {
        data: vec![-1],
        ..Default::default()
    });
    check_message(&t::ColorRGBA::default());
    let marker = t::Marker {
        points: vec![Point::default()],
        colors: vec![t::ColorRGBA::default()],
        uv_coordinates: vec![t::UVCoordinate::default()],
        texture: t::CompressedImage {
            data: vec![0],
            ..Default::default()
        },
        mesh_file: t::MeshFile {
            data: vec![0],
            ..Default::default()
        },
        ..Default::default()
    };
    check_message(&marker);
    check_message(&t::MarkerArray {
        markers: vec![marker],
    });
}

#[test]
fn diagnostic_messages_match_their_definitions() {
    use reflex_nav::ros::wire::diagnostic_messages as d;
    check_message(&d::KeyValue::default());
    let status = d::DiagnosticStatus {
        values: vec![d::KeyValue::default()],
        ..Default::default()
    };
    check_message(&status);
    check_message(&d::DiagnosticArray {
        status: vec![status],
        ..Default::default()
    });
    let text = msg_def::definition_text("diagnostic_msgs/msg/DiagnosticStatus").unwrap();
    let def = msg_def::parse("diagnostic_msgs", text).unwrap();
    let consts: Vec<(&str, &str)> = (def.constants.iter())
        .map(|c| (c.name.as_str(), c.value.as_str()))
        .collect();
    let want = [
        ("OK", d::DiagnosticStatus::OK),
        ("WARN", d::DiagnosticStatus::WARN),
        ("ERROR", d::DiagnosticStatus::ERROR),
        ("STALE", d::DiagnosticStatus::STALE),
    ];
    let want: Vec<(&str, String)> = want.iter().map(|(n, v)| (*n, v.to_string())).collect();
    let got: Vec<(&str, String)> = consts.iter().map(|(n, v)| (*n, v.to_string())).collect();
    assert_eq!(got, want);
}

#[test]
fn reflex_nav_messages_match_their_definitions() {
    check_message(&CircleObstacle::default());
    check_message(&CircleObstacleArray {
        obstacles: vec![CircleObstacle::default()],
        ..Default::default()
    });
    check_message(&SegmentObstacle::default());
    check_message(&SegmentObstacleArray {
        segments: vec![SegmentObstacle::default()],
        ..Default::default()
    });
    check_message(&StepCommand::default());
    check_message(&LearningEvent::default());
    check_message(&FollowPathSendGoal {
        path: Path {
            poses: vec![PoseStamped::default()],
            ..Default::default()
        },
        ..Default::default()
    });
    check_message(&FollowPathCancelGoal::default());
}

/// The logged FollowPath records are the action's requests byte for byte (the node logs
/// what it took; replay decodes it as the request).
#[test]
fn follow_path_records_have_the_cdr_of_the_action_requests() {
    use reflex_nav::ros::node::bag_log::cdr_bytes;
    use reflex_nav::ros::wire::action_messages::{
        CancelGoalRequest, FollowPathGoal, GoalInfo, SendGoalRequest,
    };
    let req = SendGoalRequest {
        goal_id: [7; 16],
        goal: FollowPathGoal {
            path: Path {
                poses: vec![PoseStamped::default(); 2],
                ..Default::default()
            },
            controller_id: "FollowPath".into(),
            goal_checker_id: "g".into(),
            progress_checker_id: String::new(),
        },
    };
    let rec = FollowPathSendGoal::from(&req);
    let wire = |m: &SendGoalRequest| {
        let mut v = vec![0, 1, 0, 0];
        v.extend(
            ros2_client::dds::rustdds::serialization::to_vec::<_, byteorder::LittleEndian>(m)
                .unwrap(),
        );
        v
    };
    assert_eq!(cdr_bytes(&rec).unwrap(), wire(&req));
    assert_eq!(SendGoalRequest::from(rec), req);
    let cancel = CancelGoalRequest {
        goal_info: GoalInfo {
            goal_id: [3; 16],
            stamp: Time { sec: 5, nanosec: 6 },
        },
    };
    let rec = FollowPathCancelGoal::from(&cancel);
    assert_eq!(CancelGoalRequest::from(rec), cancel);
}

#[test]
fn step_command_mode_constants_match_the_msg_file() {
    let text = msg_def::definition_text("reflex_nav_msgs/msg/StepCommand").unwrap();
    let def = msg_def::parse("reflex_nav_msgs", text).unwrap();
    let consts: Vec<(String, String)> = def
        .constants
        .iter()
        .map(|c| (c.name.clone(), c.value.clone()))
        .collect();
    let want = [
        ("MODE_DETERMINISTIC", StepCommand::MODE_DETERMINISTIC),
        ("MODE_LEARNING", StepCommand::MODE_LEARNING),
        ("MODE_STOPPED", StepCommand::MODE_STOPPED),
        ("MODE_GOAL_REACHED", StepCommand::MODE_GOAL_REACHED),
        ("MODE_STUCK", StepCommand::MODE_STUCK),
    ];
    assert_eq!(
        consts,
        want.iter()
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect::<Vec<_>>()
    );
}

#[test]
fn a_mismatch_is_detected() {
    // The checker itself must fail on a wrong struct: a Point recorded as a Vector3.
    let r = std::panic::catch_unwind(|| {
        check("geometry_msgs/msg/Point", &shape_of(&Vector3::default()))
    });
    assert!(r.is_err());
}

#[test]
fn service_definitions_match() {
    let text = include_str!("../msgs/ros2_std/std_srvs/srv/SetBool.srv");
    let (req, resp) = text.split_once("---").unwrap();
    let req = msg_def::parse("std_srvs", req).unwrap();
    let resp = msg_def::parse("std_srvs", resp).unwrap();
    let Shape::Struct(_, rf) = shape_of(&SetBoolRequest::default()) else {
        panic!()
    };
    assert_eq!(
        rf.iter().map(|f| f.0).collect::<Vec<_>>(),
        req.fields
            .iter()
            .map(|f| f.name.as_str())
            .collect::<Vec<_>>()
    );
    let Shape::Struct(_, sf) = shape_of(&SuccessResponse::default()) else {
        panic!()
    };
    assert_eq!(
        sf,
        vec![
            ("success", Shape::Prim("bool")),
            ("message", Shape::Prim("string"))
        ]
    );
    assert_eq!(resp.fields.len(), 2);
    let trig = include_str!("../msgs/ros2_std/std_srvs/srv/Trigger.srv");
    let (treq, tresp) = trig.split_once("---").unwrap();
    assert!(msg_def::parse("std_srvs", treq).unwrap().fields.is_empty());
    assert_eq!(msg_def::parse("std_srvs", tresp).unwrap(), resp);
}

/// Checks one half (`---`-separated) of a `.srv` against the recorded struct `shape`.
fn check_srv_half(type_name: &str, text: &str, shape: &Shape) {
    let Shape::Struct(_, fields) = shape else {
        panic!("{type_name}: not a struct")
    };
    let def = msg_def::parse(msg_def::package_of(type_name), text).expect("parse");
    if def.fields.is_empty() {
        // rosidl gives an empty request one placeholder byte.
        let want = vec![("structure_needs_at_least_one_member", Shape::Prim("uint8"))];
        assert_eq!(fields, &want, "{type_name}: empty half");
        return;
    }
    check_fields(type_name, &def, fields);
}

fn check_srv(type_name: &str, text: &str, req: &Shape, resp: &Shape) {
    let (q, r) = text.split_once("---").expect("a .srv has ---");
    check_srv_half(&format!("{type_name}_Request"), q, req);
    check_srv_half(&format!("{type_name}_Response"), r, resp);
}

#[test]
fn lifecycle_and_bond_messages_match_their_definitions() {
    use reflex_nav::ros::wire::lifecycle_messages as lm;
    check_message(&lm::State::default());
    check_message(&lm::Transition::default());
    check_message(&lm::TransitionDescription::default());
    check_message(&lm::TransitionEvent::default());
    check_message(&lm::Status::default());
    let empty = shape_of(&lm::EmptyRequest::default());
    check_srv(
        "lifecycle_msgs/srv/ChangeState",
        include_str!("../msgs/ros2_std/lifecycle_msgs/srv/ChangeState.srv"),
        &shape_of(&lm::ChangeStateRequest::default()),
        &shape_of(&lm::ChangeStateResponse::default()),
    );
    check_srv(
        "lifecycle_msgs/srv/GetState",
        include_str!("../msgs/ros2_std/lifecycle_msgs/srv/GetState.srv"),
        &empty,
        &shape_of(&lm::GetStateResponse::default()),
    );
    check_srv(
        "lifecycle_msgs/srv/GetAvailableStates",
        include_str!("../msgs/ros2_std/lifecycle_msgs/srv/GetAvailableStates.srv"),
        &empty,
        &shape_of(&lm::GetAvailableStatesResponse {
            available_states: vec![lm::State::default()],
        }),
    );
    check_srv(
        "lifecycle_msgs/srv/GetAvailableTransitions",
        include_str!("../msgs/ros2_std/lifecycle_msgs/srv/GetAvailableTransitions.srv"),
        &empty,
        &shape_of(&lm::GetAvailableTransitionsResponse {
            available_transitions: vec![lm::TransitionDescription::default()],
        }),
    );
}

/// The state and transition ids the node uses are the constants of the `.msg` files.
#[test]
fn lifecycle_ids_match_the_msg_constants() {
    use reflex_nav::ros::node::lifecycle::{ALL_STATES, EDGES, transition as t};
    let consts = |name: &str| -> Vec<(String, String)> {
        let text = msg_def::definition_text(name).unwrap();
        let def = msg_def::parse("lifecycle_msgs", text).unwrap();
        def.constants
            .iter()
            .map(|c| (c.name.clone(), c.value.clone()))
            .collect()
    };
    let states = consts("lifecycle_msgs/msg/State");
    for (id, label) in ALL_STATES {
        let hit = states
            .iter()
            .find(|(n, _)| n.ends_with(&format!("_{}", label.to_uppercase())));
        assert_eq!(
            hit.map(|(_, v)| v.clone()),
            Some(id.to_string()),
            "state {label}"
        );
    }
    let transitions = consts("lifecycle_msgs/msg/Transition");
    let value = |n: &str| {
        transitions
            .iter()
            .find(|(k, _)| k == n)
            .map(|(_, v)| v.clone())
    };
    let named = [
        ("TRANSITION_CONFIGURE", t::CONFIGURE),
        ("TRANSITION_CLEANUP", t::CLEANUP),
        ("TRANSITION_ACTIVATE", t::ACTIVATE),
        ("TRANSITION_DEACTIVATE", t::DEACTIVATE),
        ("TRANSITION_UNCONFIGURED_SHUTDOWN", t::UNCONFIGURED_SHUTDOWN),
        ("TRANSITION_INACTIVE_SHUTDOWN", t::INACTIVE_SHUTDOWN),
        ("TRANSITION_ACTIVE_SHUTDOWN", t::ACTIVE_SHUTDOWN),
        ("TRANSITION_ON_CONFIGURE_SUCCESS", t::ON_CONFIGURE_SUCCESS),
        ("TRANSITION_ON_CLEANUP_SUCCESS", t::ON_CLEANUP_SUCCESS),
        ("TRANSITION_ON_ACTIVATE_SUCCESS", t::ON_ACTIVATE_SUCCESS),
        ("TRANSITION_ON_DEACTIVATE_SUCCESS", t::ON_DEACTIVATE_SUCCESS),
        ("TRANSITION_ON_SHUTDOWN_SUCCESS", t::ON_SHUTDOWN_SUCCESS),
    ];
    for (n, id) in named {
        assert_eq!(value(n), Some(id.to_string()), "{n}");
    }
    assert_eq!(EDGES.len(), 7);
}
