# The workspace of Millán & Torras (1992), §5 and Fig. 6: a 10 × 10 room, three obstacles
# of radius 0.75 and the goal at (8, 8). The paper lists no training starts for §5.2; these
# are pairs symmetric about y = x (the workspace's axis of symmetry), covering the room.
# Which of them are "obstructed" (the straight line to the goal passes within k_qo_clear =
# 0.2 of an obstacle) is computed, not declared: see `reflex-nav train` and docs/RESULTS.md.
name: paper
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.0, 8.0]
obstacles:
  - {center: [3.0, 6.0], radius: 0.75}
  - {center: [6.0, 6.0], radius: 0.75}
  - {center: [6.0, 3.0], radius: 0.75}
training_starts:
  # unobstructed pairs
  - [1.0, 9.0]
  - [9.0, 1.0]
  - [5.0, 9.0]
  - [9.0, 5.0]
  - [8.0, 2.0]
  - [2.0, 8.0]
  - [9.0, 9.5]
  - [9.5, 9.0]
  # obstructed pairs
  - [3.0, 3.0]
  - [1.0, 5.0]
  - [5.0, 1.0]
  - [1.0, 2.0]
  - [2.0, 1.0]
  - [4.5, 4.5]
