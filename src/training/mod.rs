//! Learning a path-finder: the strategy of Fig. 5 and the incremental training of §5.2,
//! the curriculum over many workspaces (beyond the paper), on-line learning across a
//! robot's episodes, and model files.

pub mod curriculum;
pub mod model;
pub mod online_learning;
pub mod relearn;
pub mod robot_curriculum;
pub mod trainer;
