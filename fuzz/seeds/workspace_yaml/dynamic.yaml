# The paper's workspace with moving obstacles (Fig. 14A): the three obstacles drift toward
# the northwest, towards the goal's side of the room, while the robot travels. Velocities
# are in units per step (one step period of the path-finder).
name: dynamic
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.0, 8.0]
obstacles:
  - {center: [3.0, 6.0], radius: 0.75, velocity: [-0.03, 0.03]}
  - {center: [6.0, 6.0], radius: 0.75, velocity: [-0.03, 0.03]}
  - {center: [6.0, 3.0], radius: 0.75, velocity: [-0.03, 0.03]}
training_starts: [[3.0, 3.0], [1.0, 9.0], [9.0, 1.0], [2.0, 8.0], [4.5, 4.5]]
