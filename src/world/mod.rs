//! The robot's surroundings, as plain data and geometry: points, circles and segments
//! (walls), the room, scenes of obstacles,
//! workspaces (from YAML or drawn at random), a global planner over them, the simulated
//! world that moves a robot, and a simulated laser. Depends on nothing else of the crate
//! but [`crate::rng`].

pub mod geometry;
pub mod laser;
pub mod planner;
pub mod random_workspace;
pub mod robot_world;
pub mod scene;
pub mod segment;
pub mod simulated_world;
pub mod workspace;
