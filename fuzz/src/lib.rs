//! Helpers shared by the fuzz targets.

use std::path::PathBuf;

/// A scratch file of this fuzzing process, named `name` (the bag reader reads files: each
/// input is written here first). Under `$TMPDIR`; `TMPDIR=/dev/shm` keeps it in memory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("reflex-nav-fuzz-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    dir.join(name)
}

/// A scratch directory of this fuzzing process, emptied.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = scratch(name);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::create_dir_all(&dir);
    dir
}

/// Reads a whole bag the way `reflex-nav replay` and `play` do; every message and damage
/// report is touched, so that anything lazy is exercised too.
pub fn read_bag(path: &std::path::Path) {
    let Ok(reader) = reflex_nav::bag::BagReader::open(path) else {
        return;
    };
    let _ = reader.message_count_hint();
    let mut out = reader.read_all();
    for d in &out.damage {
        let _ = d.to_string();
    }
    if let Some(meta) = reader.metadata() {
        let _ = out.disagreements_with(meta);
    }
    out.sort_by_log_time();
    let _ = out.messages.iter().map(|m| m.data.len()).sum::<usize>();
}

/// The CDR targets: a subscribed message as the node's DDS reader gets it (CDR with its
/// encapsulation header), decoded as the node decodes it, then given to the node's logic
/// the way its DDS task does, followed by a good pose (unless it was the pose) and a control
/// tick. Whatever the bytes, the node publishes nothing non-finite and never exceeds its
/// speed cap; and what it would log reads back.
pub mod cdr {
    use reflex_nav::training::model::Model;
    use reflex_nav::ros::node::bag_log::{cdr_bytes, from_cdr_bytes};
    use reflex_nav::ros::node::logic::{NodeLogic, Output, Rejection};
    use reflex_nav::ros::node::params::NodeParams;
    use reflex_nav::ros::wire::messages::{
        self as m, CircleObstacle, CircleObstacleArray, Header, PoseStamped, RosMessage,
    };
    use std::sync::OnceLock;

    const SHIPPED: &str = include_str!("../../config/models/paper.yaml");

    /// A pose in `map` facing +x.
    pub fn pose(x: f64, y: f64, sec: i32) -> PoseStamped {
        PoseStamped {
            header: Header {
                stamp: m::Time { sec, nanosec: 0 },
                frame_id: "map".into(),
            },
            pose: m::Pose {
                position: m::Point { x, y, z: 0.0 },
                orientation: m::Quaternion::from_yaw(0.0),
            },
        }
    }

    /// The node with the shipped model, a goal, the paper's obstacles and a first pose.
    fn primed() -> &'static NodeLogic {
        static LOGIC: OnceLock<NodeLogic> = OnceLock::new();
        LOGIC.get_or_init(|| primed_with(NodeParams::default()))
    }

    /// As [`primed`], with `params` (once per process: the model is parsed here).
    pub fn primed_with(params: NodeParams) -> NodeLogic {
        {
            let model = Model::from_yaml_str(SHIPPED, std::path::Path::new("paper.yaml"))
                .expect("shipped model");
            let mut logic = NodeLogic::new(params, model);
            logic.on_goal(&pose(8.0, 8.0, 0), 0.0).expect("goal");
            let obstacles = CircleObstacleArray {
                header: Header {
                    stamp: m::Time::default(),
                    frame_id: "map".into(),
                },
                obstacles: [(3.0, 6.0), (6.0, 6.0), (6.0, 3.0)]
                    .iter()
                    .map(|&(x, y)| CircleObstacle {
                        center: m::Point { x, y, z: 0.0 },
                        radius: 0.75,
                        velocity: m::Vector3::default(),
                    })
                    .collect(),
            };
            logic.on_obstacles(&obstacles, 0.0).expect("obstacles");
            let _ = logic.on_pose(&pose(3.0, 3.0, 0), 0.0);
            let _ = logic.tick(0.0);
            logic
        }
    }

    /// Nothing non-finite in the step or twist, and the twist within `max_speed`.
    pub fn check(out: &Output, max_speed: f64) {
        let s = &out.step;
        let values = [
            s.target.x,
            s.target.y,
            s.displacement.x,
            s.displacement.y,
            s.displacement.z,
            s.subgoal.x,
            s.subgoal.y,
            s.reinforcement,
        ];
        let all = values.iter().chain(&s.signals).chain(&s.output);
        assert!(all.clone().all(|v| v.is_finite()), "non-finite step {s:?}");
        let t = &out.twist;
        let tw = [
            t.linear.x,
            t.linear.y,
            t.linear.z,
            t.angular.x,
            t.angular.y,
            t.angular.z,
        ];
        assert!(tw.iter().all(|v| v.is_finite()), "non-finite twist {t:?}");
        let speed = t.linear.x.hypot(t.linear.y);
        assert!(
            speed <= max_speed * (1.0 + 1e-9),
            "speed {speed} over {max_speed}"
        );
    }

    /// Runs one input on `topic` through `feed` (a `NodeLogic::on_*`).
    pub fn run<M: RosMessage>(
        data: &[u8],
        topic: &'static str,
        feed: fn(&mut NodeLogic, &M, f64) -> Result<(), Rejection>,
    ) {
        let mut logic = primed().clone();
        let now = 0.05;
        let msg = match from_cdr_bytes::<M>(data) {
            Ok(msg) => msg,
            Err(e) => {
                let _ = logic.on_unreadable(topic, e, now);
                return;
            }
        };
        let accepted = feed(&mut logic, &msg, now).is_ok();
        if accepted {
            let again = cdr_bytes(&msg).expect("an accepted message serialises");
            assert!(
                from_cdr_bytes::<M>(&again).is_ok(),
                "the log copy reads back"
            );
        }
        if topic != "pose" && topic != "odom" {
            let _ = logic.on_pose(&pose(3.2, 3.1, 1), now);
        }
        let max_speed = logic.params().max_speed;
        if let Some(out) = logic.tick(now) {
            check(&out, max_speed);
        }
    }
}

/// TF helpers of the scan and TF targets.
pub mod tf {
    use reflex_nav::ros::wire::messages::{Header, Quaternion, Time, Vector3};
    use reflex_nav::ros::wire::tf_scan_messages::{TFMessage, Transform, TransformStamped};

    /// A one-edge TF message: `child` at (x, y, yaw) in `parent`, stamped `t` s.
    pub fn edge(parent: &str, child: &str, x: f64, y: f64, yaw: f64, t: f64) -> TFMessage {
        TFMessage {
            transforms: vec![TransformStamped {
                header: Header {
                    stamp: Time::from_secs_f64(t),
                    frame_id: parent.into(),
                },
                child_frame_id: child.into(),
                transform: Transform {
                    translation: Vector3 { x, y, z: 0.0 },
                    rotation: Quaternion::from_yaw(yaw),
                },
            }],
        }
    }

    /// /tf_static: the laser at (3, 3) in `map`, turned 0.5 rad.
    pub fn static_laser() -> TFMessage {
        edge("map", "laser", 3.0, 3.0, 0.5, 0.0)
    }
}

/// Issue 11 §1's "no allocation over 256 MiB", checked on every Rust allocation: without a
/// sanitizer (`-s none`) libFuzzer's `-malloc_limit_mb` is inert, and its RSS limit is
/// sampled once a second and blind to memory allocated but not touched. An allocation
/// over the limit aborts, which libFuzzer reports as a crash with the input. (The C in the
/// decoders, SQLite, zstd and lz4, allocates through libc: only the RSS limit sees it.)
pub mod alloc_limit {
    use std::alloc::{GlobalAlloc, Layout, System};

    /// 256 MiB.
    pub const LIMIT: usize = 256 << 20;

    pub struct Capped;

    fn check(size: usize) {
        if size > LIMIT {
            use std::io::Write;
            let _ = std::io::stderr().write_all(b"==reflex-nav-fuzz== allocation over 256 MiB\n");
            std::process::abort();
        }
    }

    // SAFETY: every call is passed on to the system allocator unchanged.
    unsafe impl GlobalAlloc for Capped {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            check(layout.size());
            unsafe { System.alloc(layout) }
        }
        unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
            check(layout.size());
            unsafe { System.alloc_zeroed(layout) }
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            check(new_size);
            unsafe { System.realloc(ptr, layout, new_size) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    #[global_allocator]
    static CAPPED: Capped = Capped;
}
