//! The paper's path-finder (§3–4): its constants (Tables 1–2), the 25 versions of the AS
//! rule, the five-signal encoding, the step generator and the critic, the output
//! post-processing, the reinforcement, the agent that ties them, and the loop that walks a
//! path (§5); and beyond the paper, the escape from sinks and cycles that the path loop
//! applies when a model asks for it. Depends on [`crate::world`] only.

pub mod agent;
pub mod constants;
pub mod critic;
pub mod encode_line;
pub mod encoding;
pub mod escape;
pub mod lookahead;
pub mod network;
pub mod output;
pub mod paths;
pub mod reinforcement;
pub mod units;
pub mod version;
