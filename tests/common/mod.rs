//! Shared test helpers.
#![allow(dead_code)]

pub mod node_proc;
pub mod pyenv;
