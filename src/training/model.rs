//! Model files: a trained path-finder (architecture, weights, version, constants, seed,
//! training statistics) as YAML. Saving is atomic (write a temporary file beside the target,
//! sync, rename, sync the directory), so a crash leaves the old file or the new one.

use crate::pathfinder::agent::{Agent, LearningState};
use crate::pathfinder::constants::Constants;
use crate::pathfinder::critic::Critic;
use crate::pathfinder::network::StepGenerator;
use crate::pathfinder::units::MAX_UNITS;
use crate::pathfinder::version::Version;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::{Path, PathBuf};

/// The paper's path-finder (§5.2, one workspace), relative to the crate root: what the
/// paper's experiments and the tests that mean "the paper model" use.
pub const PAPER_MODEL: &str = "config/models/paper.yaml";
/// The path-finder trained over many workspaces (`train --curriculum`), relative to the
/// crate root.
pub const GENERAL_MODEL: &str = "config/models/general.yaml";
/// The model of `reflex-nav node` and `reflex-nav demo` when none is given: the general
/// one, since a robot's workspace is not the paper's.
pub const DEFAULT_MODEL: &str = GENERAL_MODEL;
/// The former name of [`PAPER_MODEL`] (kept so that code written against it still builds;
/// new code says [`PAPER_MODEL`] or [`DEFAULT_MODEL`]).
pub const SHIPPED_MODEL: &str = PAPER_MODEL;
/// The format tag at the top of every model file.
pub const FORMAT: &str = "reflex-nav-model";
/// The model-file format this build reads and writes.
pub const FORMAT_VERSION: u32 = 1;

/// A saved path-finder.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Model {
    pub format: String,
    pub format_version: u32,
    /// The AS-rule version `B,E`.
    pub version: Version,
    /// The seed of the training run.
    pub seed: u64,
    /// How it was made: the command and the workspace.
    pub training: TrainingRecord,
    pub constants: Constants,
    pub generator: StepGenerator,
    pub critic: Critic,
}

/// How a model was trained and what the training measured.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainingRecord {
    pub command: String,
    pub workspace: String,
    /// `single-start` (§5.1) or `incremental` (§5.2).
    pub kind: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub single: Option<crate::training::trainer::RunStats>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub incremental: Option<crate::training::trainer::IncrementalStats>,
    /// `curriculum`: many workspaces (`train --curriculum`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curriculum: Option<crate::training::curriculum::CurriculumStats>,
}

/// Why a model could not be saved or loaded.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("cannot read model {path}: {error}")]
    Read {
        path: PathBuf,
        /// The I/O error, in the message (not a `source()`, so that chains print it once).
        error: std::io::Error,
    },
    #[error("cannot write model {path}: {error}")]
    Write {
        path: PathBuf,
        /// The I/O error, in the message (not a `source()`, so that chains print it once).
        error: std::io::Error,
    },
    #[error("model {path} is not a valid model file (truncated or corrupt?): {message}")]
    Parse { path: PathBuf, message: String },
    #[error("model {path} is incompatible: {message}")]
    Incompatible { path: PathBuf, message: String },
}

impl Model {
    /// Captures a trained agent.
    pub fn from_agent(agent: &Agent, seed: u64, training: TrainingRecord) -> Model {
        let mut critic = agent.critic.clone();
        critic.momentum = None;
        Model {
            format: FORMAT.into(),
            format_version: FORMAT_VERSION,
            version: agent.version,
            seed,
            training,
            constants: agent.constants,
            generator: agent.generator.clone(),
            critic,
        }
    }

    /// The path-finder that the model holds, with a fresh learning state.
    pub fn to_agent(&self) -> Agent {
        Agent {
            generator: self.generator.clone(),
            critic: self.critic.clone(),
            version: self.version,
            constants: self.constants,
            state: LearningState::new(&self.constants.learning),
        }
    }

    /// The model as YAML text.
    pub fn to_yaml(&self) -> Result<String, serde_yaml::Error> {
        serde_yaml::to_string(self)
    }

    /// Parses and checks a model; `path` names it in errors.
    pub fn from_yaml_str(text: &str, path: &Path) -> Result<Model, ModelError> {
        let parse = |message: String| ModelError::Parse {
            path: path.to_path_buf(),
            message,
        };
        let incompatible = |message: String| ModelError::Incompatible {
            path: path.to_path_buf(),
            message,
        };
        // Check the format tag first so that another YAML file gets a clear message.
        let value: serde_yaml::Value =
            serde_yaml::from_str(text).map_err(|e| parse(e.to_string()))?;
        match value.get("format").and_then(|f| f.as_str()) {
            Some(FORMAT) => {}
            Some(other) => {
                return Err(incompatible(format!(
                    "format is `{other}`, expected `{FORMAT}`"
                )));
            }
            None => return Err(parse(format!("no `format: {FORMAT}` key"))),
        }
        match value.get("format_version").and_then(|v| v.as_u64()) {
            Some(v) if v == u64::from(FORMAT_VERSION) => {}
            Some(v) => {
                return Err(incompatible(format!(
                    "format_version {v}; this build reads {FORMAT_VERSION}"
                )));
            }
            None => return Err(parse("no `format_version` key".into())),
        }
        let mut value = value;
        fill_legacy_constants(&mut value);
        let model: Model = serde_yaml::from_value(value).map_err(|e| parse(e.to_string()))?;
        model
            .constants
            .validate(&path.display().to_string())
            .map_err(|e| incompatible(e.to_string()))?;
        model.check_shapes().map_err(incompatible)?;
        Ok(model)
    }

    fn check_shapes(&self) -> Result<(), String> {
        if !self.generator.weights().all(f64::is_finite) {
            return Err("step-generator weights must be finite".into());
        }
        if let Some(h) = &self.generator.hidden {
            let n = h.input.len();
            if n == 0 || n > MAX_UNITS {
                return Err(format!("hidden layer of {n} units (1..={MAX_UNITS})"));
            }
            if h.output.iter().any(|o| o.len() != n) {
                return Err(format!("hidden->output rows must have {n} weights"));
            }
            let mask = h.inputs.mask();
            let fed = |w: &[f64; crate::pathfinder::units::INPUTS]| {
                w.iter().zip(mask).all(|(v, m)| m != 0.0 || *v == 0.0)
            };
            if !h.input.iter().all(fed) {
                return Err(format!(
                    "hidden units fed by `{:?}` inputs have weights on others",
                    h.inputs
                ));
            }
        }
        let n = self.critic.hidden.len();
        if n == 0 || n > MAX_UNITS {
            return Err(format!("critic of {n} hidden units (1..={MAX_UNITS})"));
        }
        if self.critic.output.len() != n + 1 {
            return Err(format!("critic output needs {} weights", n + 1));
        }
        let critic_ok = self
            .critic
            .hidden
            .iter()
            .flatten()
            .chain(&self.critic.output)
            .all(|w| w.is_finite());
        if !critic_ok {
            return Err("critic weights must be finite".into());
        }
        Ok(())
    }

    /// Reads and checks a model file.
    pub fn load(path: &Path) -> Result<Model, ModelError> {
        let text = std::fs::read_to_string(path).map_err(|error| ModelError::Read {
            path: path.to_path_buf(),
            error,
        })?;
        Model::from_yaml_str(&text, path)
    }

    /// Writes the model atomically: the file at `path` is either the old one or the new one.
    pub fn save(&self, path: &Path) -> Result<(), ModelError> {
        let text = self.to_yaml().map_err(|e| ModelError::Write {
            path: path.to_path_buf(),
            error: std::io::Error::other(e),
        })?;
        write_atomically(path, text.as_bytes()).map_err(|error| ModelError::Write {
            path: path.to_path_buf(),
            error,
        })
    }
}

/// Constants keys added by the §5.2 readings (README, "How the paper is read") after model
/// files were first written, with the values that reproduce the behaviour before them: hidden
/// units fed by every input, deterministic recovery rounds that run in full, reinitialisation
/// to the full snapshot, a start budget that excludes its recovery, one pass, undo on fewer
/// starts. `incremental.limit_of_iterations` was the strategy's (filled separately).
const LEGACY_KEYS: [(&str, &str, &str); 11] = [
    ("learning", "hidden_inputs", "all"),
    ("incremental", "recovery_stops_when_stalled", "false"),
    ("incremental", "recovery_learns_stochastically", "false"),
    ("incremental", "reinit", "restore"),
    ("incremental", "start_budget_includes_recovery", "false"),
    ("incremental", "revert_on", "fewer_starts"),
    ("incremental", "passes", "1"),
    ("strategy", "deterministic_patience", "0"),
    ("incremental", "deterministic_patience", "0"),
    ("incremental", "keep_best_state", "false"),
    ("incremental", "obstructed_order", "file"),
];

/// A model file written before the §5.2 readings records constants without their keys: fill
/// each missing one with the value of the old behaviour, so that the file still replays what
/// it recorded. Only these keys are filled (any other missing key is still an error), and
/// only in model files: `config/constants.yaml` stays strict.
fn fill_legacy_constants(model: &mut serde_yaml::Value) {
    use serde_yaml::Value;
    let Some(constants) = model.get_mut("constants") else {
        return;
    };
    let strategy_limit = constants
        .get("strategy")
        .and_then(|s| s.get("limit_of_iterations"))
        .cloned();
    let mut fill = |section: &str, key: &str, value: Value| {
        if let Some(Value::Mapping(m)) = constants.get_mut(section) {
            let key = Value::String(key.into());
            if !m.contains_key(&key) {
                m.insert(key, value);
            }
        }
    };
    for (section, key, text) in LEGACY_KEYS {
        if let Ok(value) = serde_yaml::from_str::<Value>(text) {
            fill(section, key, value);
        }
    }
    if let Some(limit) = strategy_limit {
        fill("incremental", "limit_of_iterations", limit);
    }
}

/// Writes `bytes` to `path` through a temporary file in the same directory, synced and
/// renamed over the target; the directory is synced too so that the rename survives a crash.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other("path has no file name"))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(format!(".tmp-{}", std::process::id()));
    let tmp = dir.join(tmp_name);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        drop(f);
        std::fs::rename(&tmp, path)?;
        if let Ok(d) = std::fs::File::open(&dir) {
            let _ = d.sync_all();
        }
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
