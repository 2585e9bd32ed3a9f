//! Model and constants files: round trip, atomic save, and clear errors for corrupt,
//! truncated, incompatible and unknown-key input.

use reflex_nav::pathfinder::constants::{ConfigError, Constants, PAPER_CONSTANTS_YAML};
use reflex_nav::pathfinder::network::{Principle, StepGenerator};
use reflex_nav::pathfinder::version::Version;
use reflex_nav::rng::seeded;
use reflex_nav::training::model::{Model, ModelError, TrainingRecord};
use reflex_nav::training::trainer::train_single_start;
use reflex_nav::world::geometry::Point;
use reflex_nav::world::workspace::Workspace;

fn trained() -> Model {
    let ws = Workspace::paper();
    let (mut agent, stats) = train_single_start(
        &ws,
        Point::new(3.0, 3.0),
        Version::BEST,
        Constants::paper(),
        &mut seeded(4),
    );
    assert!(stats.success);
    agent.generator = StepGenerator::with_hidden(
        &agent.generator,
        Principle::ModularFunctionality,
        4,
        0.5,
        &mut seeded(1),
    );
    Model::from_agent(
        &agent,
        4,
        TrainingRecord {
            kind: "single-start".into(),
            single: Some(stats),
            ..Default::default()
        },
    )
}

#[test]
fn save_then_load_gives_identical_weights() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let path = dir.path().join("m.yaml");
    let m = trained();
    m.save(&path).unwrap_or_else(|e| panic!("{e}"));
    let back = Model::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, m, "floats must round-trip bit for bit");
    assert_eq!(
        back.to_agent()
            .decide(Point::new(3.0, 3.0), Point::new(8.0, 8.0), &[]),
        m.to_agent()
            .decide(Point::new(3.0, 3.0), Point::new(8.0, 8.0), &[])
    );
}

#[test]
fn truncated_model_is_a_clear_error_never_a_panic() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let path = dir.path().join("m.yaml");
    let text = trained().to_yaml().unwrap_or_default();
    for cut in [0, 10, text.len() / 3, text.len() / 2, text.len() - 20] {
        std::fs::write(&path, &text[..cut]).unwrap_or_else(|e| panic!("{e}"));
        let err = Model::load(&path).expect_err("a truncated model must not load");
        assert!(
            matches!(
                err,
                ModelError::Parse { .. } | ModelError::Incompatible { .. }
            ),
            "{err}"
        );
        assert!(
            err.to_string().contains("m.yaml"),
            "the error names the file: {err}"
        );
    }
}

#[test]
fn corrupt_and_incompatible_models_are_refused_with_reasons() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let path = dir.path().join("m.yaml");
    let text = trained().to_yaml().unwrap_or_default();
    let cases = [
        (
            text.replace("format_version: 1", "format_version: 99"),
            "format_version 99",
        ),
        (
            text.replace("format: reflex-nav-model", "format: something-else"),
            "something-else",
        ),
        (text.replace("version: 4,5", "version: 4,9"), "bad version"),
        (
            text.replacen("seed: 4", "seed: 4\nsurprise: 1", 1),
            "surprise",
        ),
        (
            text.replacen("alpha: 0.125", "alpha: -1.0", 1),
            "learning.alpha",
        ),
        ("\u{0}\u{1}binary garbage".to_string(), "m.yaml"),
        ("[1, 2, 3]".to_string(), "format"),
    ];
    for (bad, needle) in cases {
        std::fs::write(&path, bad).unwrap_or_else(|e| panic!("{e}"));
        let err = Model::load(&path).expect_err("must be refused");
        assert!(err.to_string().contains(needle), "`{needle}` not in: {err}");
    }
    // A NaN weight.
    let mut m = trained();
    m.generator.direct[0][0] = f64::NAN;
    std::fs::write(&path, m.to_yaml().unwrap_or_default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        Model::load(&path)
            .expect_err("NaN weights")
            .to_string()
            .contains("finite")
    );
}

#[test]
fn failed_save_leaves_the_old_file_whole() {
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let path = dir.path().join("m.yaml");
    let m = trained();
    m.save(&path).unwrap_or_else(|e| panic!("{e}"));
    let before = std::fs::read(&path).unwrap_or_default();
    // Saving into a missing directory fails; saving over a directory fails.
    assert!(m.save(&dir.path().join("missing/m.yaml")).is_err());
    let as_dir = dir.path().join("d.yaml");
    std::fs::create_dir(&as_dir).unwrap_or_else(|e| panic!("{e}"));
    assert!(m.save(&as_dir).is_err());
    assert_eq!(std::fs::read(&path).unwrap_or_default(), before);
    // No temporary files are left behind.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

#[test]
fn constants_unknown_key_names_key_and_file() {
    let bad = PAPER_CONSTANTS_YAML.replace("k_att: 0.1", "k_att: 0.1\n  k_attt: 0.2");
    let err = Constants::from_yaml_str(&bad, "my.yaml").expect_err("unknown key");
    let msg = err.to_string();
    assert!(msg.contains("my.yaml") && msg.contains("k_attt"), "{msg}");
}

#[test]
fn constants_out_of_range_values_name_the_key() {
    for (from, to, key) in [
        ("k_att: 0.1", "k_att: -0.1", "signals.k_att"),
        ("beta: 0.4", "beta: 1.5", "learning.beta"),
        ("xi: 0.75", "xi: .nan", "learning.xi"),
        (
            "limit_of_iterations: 4",
            "limit_of_iterations: 0",
            "strategy.limit_of_iterations",
        ),
        ("k_qo_clear: 0.2", "k_qo_clear: 0.1", "criteria.k_qo_clear"),
        (
            "encoding: paper",
            "encoding: paper\n  step_over_clearance: 1.0",
            "signals.step_over_clearance",
        ),
        (
            "encoding: paper",
            "encoding: paper\n  slide_at_edge: true",
            "signals.slide_at_edge",
        ),
    ] {
        let bad = PAPER_CONSTANTS_YAML.replace(from, to);
        match Constants::from_yaml_str(&bad, "c.yaml") {
            Err(ConfigError::Invalid { key: k, origin, .. }) => {
                assert_eq!(k, key);
                assert_eq!(origin, "c.yaml");
            }
            other => panic!("{to}: {other:?}"),
        }
    }
    let missing = PAPER_CONSTANTS_YAML.replace("  k_rep: 1.0", "");
    assert!(
        Constants::from_yaml_str(&missing, "c.yaml")
            .expect_err("missing")
            .to_string()
            .contains("k_rep")
    );
}

#[test]
fn shipped_constants_are_tables_1_and_2() {
    let c = Constants::paper();
    let s = c.signals;
    assert_eq!(
        [
            s.goal_epsilon,
            s.k_att,
            s.k_pa,
            s.perception_range,
            s.k_ra,
            s.k_rb,
            s.k_rc,
            s.k_rep,
            s.step_epsilon,
            s.k_ar,
            s.rep_epsilon
        ],
        [0.05, 0.1, 100.0, 2.0, 0.2, 0.1, 5.0, 1.0, 0.01, 0.75, 0.1]
    );
    let l = c.learning;
    assert_eq!(
        [
            l.beta,
            l.alpha,
            l.critic_epsilon,
            l.critic_eta,
            l.lambda,
            l.gamma,
            l.k_sigma,
            l.xi
        ],
        [0.4, 0.125, 0.5, 0.5, 0.2, 0.2, 2.0, 0.75]
    );
    let k = c.criteria;
    assert_eq!(
        [k.k_acc_length, k.k_acc_clear, k.k_qo_length, k.k_qo_clear],
        [1.5, 0.15, 1.15, 0.2]
    );
    assert_eq!(
        (
            c.strategy.max_path_steps,
            c.strategy.max_deterministic_paths
        ),
        (500, 500)
    );
}

#[test]
fn workspace_errors_name_the_key() {
    let ok = Workspace::paper();
    assert_eq!(ok.obstacles.len(), 3);
    for (yaml, needle) in [
        (
            "room: [0, 0, 10, 10]\ngoal: [8, 8]\nobstacles:\n  - {center: [3, 6], radius: -0.75}\n",
            "obstacles[0].radius",
        ),
        ("room: [0, 0, 10, 10]\ngoal: [18, 8]\n", "goal"),
        (
            "room: [0, 0, 10, 10]\ngoal: [8, 8]\ncolour: red\n",
            "colour",
        ),
        (
            "room: [0, 0, 10, 10]\ngoal: [8, 8]\nobstacles:\n  - {center: [3, 6], radius: 1}\ntraining_starts: [[3, 6]]\n",
            "training_starts[0]",
        ),
        ("room: [0, 0, .nan, 10]\ngoal: [8, 8]\n", "room"),
    ] {
        let err = Workspace::from_yaml_str(yaml, "w.yaml").expect_err(needle);
        assert!(
            err.to_string().contains(needle) && err.to_string().contains("w.yaml"),
            "{err}"
        );
    }
}
