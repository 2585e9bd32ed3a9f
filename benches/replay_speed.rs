//! Offline replay speed (`reflex-nav replay BAG --out DIR`): a bag of 2,000 poses with
//! obstacles (4,001 input messages) read, fed through the node's logic and written with the
//! new step commands. Throughput is in input messages per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use reflex_nav::bag::{BagDirWriter, BagWriterOptions, QosProfile, TopicSpec};
use reflex_nav::model::Model;
use reflex_nav::ros::node::bag_log::cdr_bytes;
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::replay::node_replay;
use reflex_nav::ros::wire::messages::{self as m, PoseStamped};
use reflex_nav::ros::wire::schema::ros2msg_schema;
use std::path::Path;

const POSES: u64 = 2_000;

fn scene(dir: &Path) {
    let mut w = BagDirWriter::create(dir, BagWriterOptions::default()).unwrap();
    let spec = |topic: &str, ty: &str| TopicSpec {
        topic: topic.into(),
        type_name: ty.into(),
        schema_text: ros2msg_schema(ty).unwrap(),
        offered_qos: vec![QosProfile::reliable(10)],
    };
    let g = w
        .add_topic(spec("/goal_pose", "geometry_msgs/msg/PoseStamped"))
        .unwrap();
    let o = w
        .add_topic(spec(
            "/obstacles",
            "reflex_nav_msgs/msg/CircleObstacleArray",
        ))
        .unwrap();
    let p = w
        .add_topic(spec("/pose", "geometry_msgs/msg/PoseStamped"))
        .unwrap();
    let t0: u64 = 1_700_000_000_000_000_000;
    let hdr = |t: u64| m::Header {
        stamp: m::Time {
            sec: (t / 1_000_000_000) as i32,
            nanosec: (t % 1_000_000_000) as u32,
        },
        frame_id: "map".into(),
    };
    let pose = |t: u64, x: f64, y: f64| {
        let mut ps = PoseStamped {
            header: hdr(t),
            ..Default::default()
        };
        ps.pose.position.x = x;
        ps.pose.position.y = y;
        ps
    };
    w.write(g, t0, t0, &cdr_bytes(&pose(t0, 8.0, 8.0)).unwrap())
        .unwrap();
    for k in 1..=POSES {
        let t = t0 + k * 50_000_000;
        let obs = m::CircleObstacleArray {
            header: hdr(t),
            obstacles: [(3.0, 6.0), (6.0, 6.0), (6.0, 3.0)]
                .iter()
                .map(|&(x, y)| m::CircleObstacle {
                    center: m::Point { x, y, z: 0.0 },
                    radius: 0.75,
                    velocity: m::Vector3::default(),
                })
                .collect(),
        };
        w.write(o, t, t, &cdr_bytes(&obs).unwrap()).unwrap();
        let a = k as f64 * 0.01;
        let ps = pose(t, 1.0 + 0.3 * a.cos(), 2.0 + 0.3 * a.sin());
        w.write(p, t, t, &cdr_bytes(&ps).unwrap()).unwrap();
    }
    w.close().unwrap();
}

fn bench(c: &mut Criterion) {
    let tmp = tempfile::tempdir().unwrap();
    let bag = tmp.path().join("scene");
    scene(&bag);
    let model =
        Model::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("config/models/paper.yaml"))
            .unwrap();
    let mut g = c.benchmark_group("replay");
    g.sample_size(10);
    g.throughput(Throughput::Elements(2 * POSES + 1));
    let mut i = 0;
    g.bench_function("offline_2000_poses", |b| {
        b.iter(|| {
            i += 1;
            let out = tmp.path().join(format!("out{i}"));
            let r = node_replay::replay(&bag, &out, NodeParams::default(), model.clone()).unwrap();
            assert_eq!(r.inputs as u64, 2 * POSES + 1);
            std::fs::remove_dir_all(&out).unwrap();
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
