# The paper's workspace with a moving goal (Fig. 14B): the goal drifts west along y = 8
# while the robot travels. Velocities are in units per step (one step period).
name: moving_goal
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.0, 8.0]
goal_velocity: [-0.1, 0.0]
obstacles:
  - {center: [3.0, 6.0], radius: 0.75}
  - {center: [6.0, 6.0], radius: 0.75}
  - {center: [6.0, 3.0], radius: 0.75}
training_starts: [[3.0, 3.0], [1.0, 9.0], [9.0, 1.0], [2.0, 8.0], [4.5, 4.5]]
