# The curriculum of config/models/general.yaml (`reflex-nav train --curriculum`): random
# non-maze-like workspaces of `experiment evaluate`'s generator (config/experiments.yaml,
# `evaluate`), after the paper's workspace, with several starts each and workspace seeds 1..=N, disjoint from the
# evaluation's (evaluate.first_seed and up; `experiment evaluate` checks it).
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
# collision_cost: 1.0   # keep-rule score = sum SPL - this x collisions (default 1; 3 tried: validation 90.5 % / 9.5 % vs 91.25 % / 8.75 %)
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
