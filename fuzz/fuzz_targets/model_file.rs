//! An arbitrary model file: parsed and checked; a model that loads must drive (its
//! deterministic decision from the paper's start is finite, as the node relies on).
#![no_main]
use libfuzzer_sys::fuzz_target;
use reflex_nav::world::geometry::{Circle, Point};
use reflex_nav::training::model::Model;
use reflex_nav_fuzz as _; // its allocation limit

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(model) = Model::from_yaml_str(text, std::path::Path::new("fuzz.yaml")) else {
        return;
    };
    let agent = model.to_agent();
    let obstacles = [Circle::new(6.0, 6.0, 0.75)];
    let d = agent.decide(Point::new(3.0, 3.0), Point::new(8.0, 8.0), &obstacles);
    assert!(
        d.target.x.is_finite() && d.target.y.is_finite(),
        "a model that loads gave a non-finite step: {:?}",
        d.target
    );
    let _ = model.to_yaml();
});
