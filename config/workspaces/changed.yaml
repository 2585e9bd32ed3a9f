# The paper's workspace changed after training (Fig. 12's kind of change, on line): a new
# obstacle of radius 0.5 at (8.5, 6) stands in the way of the start in the south-east.
# `reflex-nav demo --learning --rounds 10 --workspace config/workspaces/changed.yaml`
# shows on-line learning there. The paper model's (config/models/paper.yaml, §5.2)
# deterministic path from (9, 1) collides with it (at its 7th step); the other five reach the
# goal (the path from (8, 2) passes 0.02 from the new obstacle).
name: changed
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.0, 8.0]
obstacles:
  - {center: [3.0, 6.0], radius: 0.75}
  - {center: [6.0, 6.0], radius: 0.75}
  - {center: [6.0, 3.0], radius: 0.75}
  - {center: [8.5, 6.0], radius: 0.5}
training_starts:
  - [3.0, 3.0]
  - [1.0, 9.0]
  - [9.0, 1.0]
  - [2.0, 8.0]
  - [4.5, 4.5]
  - [8.0, 2.0]
