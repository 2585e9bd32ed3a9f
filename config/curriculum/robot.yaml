# A candidate robot model (issue 22; `reflex-nav train --curriculum config/curriculum/robot.yaml`):
# config/curriculum/general.yaml unchanged, then robot worlds (`robot_worlds`): evaluate's two
# kinds of src/world/robot_world.rs (clutter: circles and boxes; walls: thin walls and boxes)
# for a body of radius 0.2, learnt in its configuration space. World seeds 2100000-2100059 and
# 3100000-3100059, disjoint from the evaluation's (2000000.., 3000000..; `experiment evaluate`
# refuses a model trained on those) and from the validation's (2500000.., 3500000..).
seed: 1                 # seed of the learning (the workspaces have their own)
version: "4,5"          # AS rule: predicted comparison, Williams' eligibility
principle: eh           # hidden layer: extension and homogeneity (§5.2.2)
hidden_units: 8         # D12 (the paper: 4); at most 8
candidates: 4           # independent Fig. 5 runs per new start, two per core; the best is kept
passes: 4               # later passes learn again every training start still without a qo-path
recovery_rounds: 3      # §5.2 recovery of earlier starts a new start broke (with repulsion-fed hidden units: validation 86.5 % vs 83.5 % with 0)
qo_length_over_shortest: 1.1 # obstructed starts: length < max(1.15 d, 1.1 x shortest path)
max_start_steps: 50000 # budget of one Fig. 5 run
max_total_steps: 400000000
step_over_clearance: 0.6 # beyond the paper: the model drives with steps of at most 0.6 x its clearance (trained without: validation 93.75 % / 0 collisions vs 92.5 % / 2.25 %)
slide_at_edge: true     # beyond the paper: where that bound leaves no step, slide along the obstacle's edge instead of holding (validation, learning seeds 1-3: 95.8 % vs 93.75 %)
encoding: free_ahead    # beyond the paper: r3's slot holds the free run along the line to the goal, r2's both rear quadrants (validation, learning seeds 1-3: collisions 4.5 % vs 10.75 % with the paper's)
escape:                 # beyond the paper: after 8 steps without progress, follow the nearest obstacle's boundary until closer than where it got stuck (chosen on validation seeds 500000-500199: 100 % / 0 collisions vs 95.5 % without)
  patience: 8
  min_progress: 0.05
  standoff: 0.25
  step: 0.2
  max_follow: 120
workspaces:             # first the paper's workspace and its 14 training starts (§5.2) ...
  - ../workspaces/paper.yaml
generator:              # ... then random workspaces
  room: [0.0, 0.0, 10.0, 10.0]
  obstacles: [3, 12]
  radius: [0.3, 1.0]
  min_endpoint_clearance: 0.2 # starts nearer obstacles than evaluate's 0.5: the collisions were there (validation 90.5 % vs 86.75 %)
  min_start_goal: 3.0
  starts: 4
  free_margin: 0.05
  grid: 0.1
  max_draws: 1000
  seeds: [1, 120]       # workspace seeds 1..=120 (validation 91.25 % vs 90.5 % with 60)
  blocked_starts:       # a share of starts behind an obstacle on the line to the goal (with the paper's
    share: 0.25         # encoding: validation 88.5 % / 11.5 %, worse; with free_ahead, learning seeds 1-3:
    ahead: [0.5, 2.0]   # 93.25 % / 3.25 % collisions / SPL 0.910 against 90.5 % / 4.5 % / 0.874 without)
    offset: 1.2
robot_worlds:           # beyond the paper: then robot worlds, the kinds interleaved
  room: [0.0, 0.0, 10.0, 10.0]
  body: 0.2             # drawn for this body and learnt in its configuration space
  endpoint_clearance: 0.3
  min_start_goal: 5.0
  free_margin: 0.05
  max_draws: 200
  kinds:
    - mix: {circles: [3, 8], circle_radius: [0.2, 0.6], boxes: [2, 5], box_side: [0.3, 1.2], walls: [0, 0], wall_length: [1.5, 4.0]}
      seeds: [2100000, 60]  # clutter, world seeds 2100000..=2100059
    - mix: {circles: [0, 0], circle_radius: [0.2, 0.5], boxes: [0, 2], box_side: [0.4, 1.2], walls: [3, 6], wall_length: [1.5, 4.0]}
      seeds: [3100000, 60]  # walls, world seeds 3100000..=3100059
