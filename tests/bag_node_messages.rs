//! The node's own message types in a bag: each written with its generated `ros2msg` schema
//! (`ros::wire::schema`) and its CDR bytes, then decoded by rosbags and mcap-ros2-support to the
//! values that went in, field by field (floats by their bits).

mod common;

use common::{bag_peer, peer_messages};
use reflex_nav::bag::{BagWriter, BagWriterOptions, QosProfile, TopicSpec};
use reflex_nav::ros::wire::messages::*;
use reflex_nav::ros::wire::schema::ros2msg_schema;
use ros2_client::dds::rustdds::serialization;
use serde_json::Value;

/// CDR as it goes on the wire and into a bag: encapsulation header, little-endian body.
fn cdr<M: RosMessage>(m: &M) -> Vec<u8> {
    let mut out = vec![0, 1, 0, 0];
    out.extend(serialization::to_vec::<M, byteorder::LittleEndian>(m).unwrap());
    out
}

/// The peers' plain form: floats as their bits, everything else as JSON.
fn plain(v: Value) -> Value {
    match v {
        Value::Number(n) if n.is_f64() => {
            let f = n.as_f64().unwrap();
            Value::String(format!("f64:{:016x}", f.to_bits()))
        }
        Value::Array(a) => Value::Array(a.into_iter().map(plain).collect()),
        Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, plain(v))).collect()),
        other => other,
    }
}

fn header(i: u32) -> Header {
    Header {
        stamp: Time {
            sec: 1_700_000_000 + i as i32,
            nanosec: i * 1000,
        },
        frame_id: "map".to_string(),
    }
}

fn point(i: u32, k: f64) -> Point {
    Point {
        x: f64::from(i) * 0.25 + k,
        y: -f64::from(i) / 7.0,
        z: 0.0,
    }
}

/// What was logged, in order, to compare with what the peers decode.
struct Logged {
    expected: Vec<(String, String, u64, Value)>,
}

impl Logged {
    fn log<M: RosMessage>(
        &mut self,
        bag: &BagWriter,
        topic: &reflex_nav::bag::TopicHandle,
        t: u64,
        m: &M,
    ) {
        assert!(bag.write(topic, t, t, cdr(m)));
        let value = plain(serde_json::to_value(m).unwrap());
        self.expected
            .push((topic.topic().to_string(), M::type_name(), t, value));
    }
}

fn add<M: RosMessage>(
    bag: &BagWriter,
    topic: &str,
    qos: QosProfile,
) -> reflex_nav::bag::TopicHandle {
    bag.add_topic(TopicSpec {
        topic: topic.to_string(),
        type_name: M::type_name(),
        schema_text: ros2msg_schema(&M::type_name()).unwrap(),
        offered_qos: vec![qos],
    })
    .unwrap()
}

#[test]
fn node_message_types_decode_in_rosbags_and_mcap_ros2() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("node_types");
    let bag = BagWriter::create(&dir, BagWriterOptions::default()).unwrap();
    let step = add::<StepCommand>(&bag, "/reflex_nav/step", QosProfile::reliable(10));
    let learning = add::<LearningEvent>(&bag, "/reflex_nav/learning", QosProfile::reliable(100));
    let obstacles = add::<CircleObstacleArray>(&bag, "/obstacles", QosProfile::best_effort(5));
    let odom = add::<Odometry>(&bag, "/odom", QosProfile::best_effort(5));
    let goal = add::<PoseStamped>(&bag, "/goal_pose", QosProfile::reliable(5));
    let plan = add::<Path>(&bag, "/plan", QosProfile::reliable(1));
    let cmd = add::<Twist>(&bag, "/cmd_vel", QosProfile::reliable(10));
    let mut log = Logged {
        expected: Vec::new(),
    };
    for i in 0..60u32 {
        let t = 1_700_000_000_000_000_000 + u64::from(i) * 100_000_000;
        let fi = f64::from(i);
        log.log(
            &bag,
            &step,
            t,
            &StepCommand {
                header: header(i),
                target: point(i, 1.0),
                displacement: Vector3 {
                    x: 0.1 * fi,
                    y: -0.2,
                    z: 0.0,
                },
                signals: [0.9, 0.1 * fi, 0.0, 1e-9, 0.5],
                output: [0.25, -0.75],
                subgoal: point(i, 2.0),
                subgoal_index: i % 3,
                subgoal_count: 3,
                reinforcement: -0.125 * fi,
                mode: (i % 5) as u8,
                reason: format!("step {i}"),
            },
        );
        log.log(
            &bag,
            &learning,
            t + 1,
            &LearningEvent {
                header: header(i),
                step_index: u64::from(i) * 1_000_000_007,
                start: point(i, 0.0),
                end: point(i, 0.5),
                signals: [0.5, 0.25, 0.125, 0.0625, fi],
                output: [fi.sin(), fi.cos()],
                reinforcement: 0.5 - fi / 60.0,
                prediction: 0.3,
                heuristic_reinforcement: -0.01 * fi,
                sigma: 0.05 / (1.0 + fi),
                clearance: 1.5,
                collision: i % 7 == 0,
                goal_reached: i == 59,
            },
        );
        log.log(
            &bag,
            &obstacles,
            t + 2,
            &CircleObstacleArray {
                header: header(i),
                obstacles: (0..i % 4)
                    .map(|k| CircleObstacle {
                        center: point(i, f64::from(k)),
                        radius: 0.75,
                        velocity: Vector3 {
                            x: 0.01 * f64::from(k),
                            y: 0.0,
                            z: 0.0,
                        },
                    })
                    .collect(),
            },
        );
        let mut covariance = [0.0; 36];
        covariance[0] = fi;
        covariance[35] = 1.0 / (1.0 + fi);
        log.log(
            &bag,
            &odom,
            t + 3,
            &Odometry {
                header: header(i),
                child_frame_id: "base_link".to_string(),
                pose: PoseWithCovariance {
                    pose: Pose {
                        position: point(i, 0.0),
                        orientation: Quaternion::from_yaw(0.1 * fi),
                    },
                    covariance,
                },
                twist: TwistWithCovariance {
                    twist: Twist::default(),
                    covariance,
                },
            },
        );
        log.log(
            &bag,
            &cmd,
            t + 4,
            &Twist {
                linear: Vector3 {
                    x: 0.2,
                    y: 0.0,
                    z: 0.0,
                },
                angular: Vector3 {
                    x: 0.0,
                    y: 0.0,
                    z: -0.1 * fi,
                },
            },
        );
        if i % 20 == 0 {
            let pose = PoseStamped {
                header: header(i),
                pose: Pose {
                    position: point(i, 8.0),
                    orientation: Quaternion::default(),
                },
            };
            log.log(&bag, &goal, t + 5, &pose);
            let path = Path {
                header: header(i),
                poses: vec![pose.clone(); (i / 20) as usize],
            };
            log.log(&bag, &plan, t + 6, &path);
        }
    }
    let summary = bag.close().unwrap();
    let expected = log.expected;
    assert_eq!(summary.message_count, expected.len() as u64);

    let rb = peer_messages(&bag_peer(&["read-rosbags", dir.to_str().unwrap()]));
    assert_eq!(rb.len(), expected.len());
    for (got, want) in rb.iter().zip(&expected) {
        assert_eq!(got, want, "rosbags on {}", want.0);
    }
    let file = summary.files[0].to_str().unwrap().to_string();
    let mc = peer_messages(&bag_peer(&["read-mcap", &file]));
    assert_eq!(mc.len(), expected.len());
    for (got, want) in mc.iter().zip(&expected) {
        assert_eq!(got, want, "mcap-ros2-support on {}", want.0);
    }
}
