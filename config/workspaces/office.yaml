# A robot's world (issue 22, beyond the paper): a 10 x 10 m office floor. An open-plan area
# with desks and a round table on the left; a partition at x = 6 with two doorways (1.2 m)
# leads to two offices on the right, split by a wall at y = 5 with a doorway by the
# partition. Walls are thin segments, furniture boxes and circles. Every start is at least
# 0.5 m from every obstacle and wall, and a body of radius 0.2 m reaches the goal from each
# (tests/robot_worlds.rs checks both). Run: `reflex-nav demo --scan --workspace
# config/workspaces/office.yaml`.
name: office
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.5, 3.5]
obstacles:
  - {center: [3.0, 8.0], radius: 0.5}    # round table
  - {center: [5.3, 9.3], radius: 0.25}   # plant
  - {center: [8.3, 6.7], radius: 0.2}    # chair by the meeting table
segments:
  # the partition at x = 6: doorways at y 2.8-4.0 and 6.8-8.0
  - {a: [6.0, 0.0], b: [6.0, 2.8]}
  - {a: [6.0, 4.0], b: [6.0, 6.8]}
  - {a: [6.0, 8.0], b: [6.0, 10.0]}
  # between the two offices: a doorway at x 6.0-7.2
  - {a: [7.2, 5.0], b: [10.0, 5.0]}
boxes:
  - {center: [2.0, 2.0], size: [1.6, 0.8]}             # desks of the open-plan area
  - {center: [2.0, 5.0], size: [1.6, 0.8]}
  - {center: [4.2, 3.5], size: [0.8, 1.6]}
  - {center: [0.4, 8.5], size: [0.6, 1.2]}             # cabinet against the wall
  - {center: [8.6, 1.2], size: [1.4, 0.7]}             # desk of the lower office
  - {center: [8.3, 7.8], size: [1.6, 1.0]}             # meeting table of the upper office
  - {center: [9.6, 9.4], size: [0.6, 0.6], yaw_deg: 20} # a crate in the corner
training_starts:
  - [1.0, 3.5]
  - [1.0, 9.5]
  - [4.5, 7.0]
  - [3.5, 0.8]
  - [8.5, 9.3]
