//! Offline replay speed (`reflex-nav replay BAG --out DIR`): a bag of 2,000 poses with
//! obstacles (4,001 input messages) read, fed through the node's logic and written with the
//! new step commands. Throughput is in input messages per second.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use reflex_nav::ros::node::params::NodeParams;
use reflex_nav::ros::replay::node_replay;
use reflex_nav::training::model::Model;
use std::path::Path;

const POSES: u64 = 2_000;

#[path = "../tests/common/scene_bag.rs"]
mod scene_bag;

/// The goal, then obstacles and a pose every 50 ms, the pose on a small circle.
fn scene(dir: &Path) {
    scene_bag::write_scene(dir, POSES, 50_000_000, |k| {
        let a = k as f64 * 0.01;
        (1.0 + 0.3 * a.cos(), 2.0 + 0.3 * a.sin())
    });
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
