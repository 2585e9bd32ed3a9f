//! Controllers that the path-finder is measured against: a potential field and a sampling
//! (DWA-like) controller. Their steps go through the path-finder's post-processing and
//! reinforcement (eqs. 3–6), so only the decision rule differs.

pub mod drive;
pub mod dwa;
pub mod potential_field;
