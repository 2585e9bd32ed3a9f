# Settings of `reflex-nav experiment` that the paper does not give (its figures show them
# without numbers). The path-finder's own constants are in constants.yaml. Every key is required.
map:
  grid_step: 0.5            # situation-action arrows every grid_step units (Figs. 6B, 8, 9)
  arrow_length: 0.45        # drawn length of a full-length step (perception range)
  sample_step: 1.0          # grid of starts used for rates (goal / qo / collision), every 1 unit
  min_start_clearance: 0.3  # starts closer than this to an obstacle's edge are skipped
  min_goal_distance: 1.0    # starts closer than this to the goal are skipped
table3:
  # Step budget of one §5.1 run (Tables 3, 4, 6, 7 and the limit sweep). The paper lets every
  # run go on until it finds a stable qo-path; this only stops a run that never would.
  max_run_steps: 30000000
table5:
  # The symmetric pair of obstructed starts of §5.2.2. The paper does not say which; it calls
  # its task "not sufficiently difficult", so not the hardest pair (1, 5)/(5, 1), whose straight
  # lines graze obstacles right in front of the start, but (1, 2)/(2, 1).
  pair: [[1.0, 2.0], [2.0, 1.0]]
limit_sweep: [2, 4, 8]      # limit_of_iterations values tried on the paper's nine best cells (D11)
noise:
  amplitude: 0.2            # D13: q -> q (1 + nu), nu ~ U(-0.2, 0.2)
generalization:
  new_goal: [2.0, 8.5]                      # Fig. 11
  extra_obstacles:                          # Fig. 12
    - [8.0, 5.0, 0.5]
    - [5.0, 8.2, 0.5]
    - [1.8, 4.0, 0.5]
    - [4.0, 1.8, 0.5]
  both_goal: [8.5, 2.5]                     # Fig. 13: new goal ...
  both_obstacles:                           # ... and more obstacles
    - [8.0, 5.0, 0.5]
    - [3.5, 8.0, 0.6]
    - [2.0, 3.0, 0.5]
  random_obstacles: [2, 4]   # --runs variants: this many extra obstacles (inclusive range)
  random_radius: [0.4, 0.8]
  relearn_steps: 100000      # budget of the "light additional learning phase" per workspace
dynamic:
  obstacle_velocity: [-0.05, 0.05]   # Fig. 14A: obstacles move north-west (units per step)
  goal_start: [8.0, 8.0]             # Fig. 14B: the goal starts here ...
  goal_velocity: [0.02, 0.02]        # ... and moves north-east, slower than goal_epsilon per step
  random_speed: [0.01, 0.1]          # --runs variants: obstacle speed drawn from this range
  random_goal_speed: [0.005, 0.045]  # --runs variants: goal speed (below goal_epsilon = 0.05)
evaluate:
  obstacles: [3, 12]         # obstacles per random workspace (inclusive)
  radius: [0.3, 1.0]         # mixed radii
  min_endpoint_clearance: 0.5 # start and goal at least this far from every obstacle's edge
  min_start_goal: 3.0        # start-goal distance at least this
  free_margin: 0.05          # non-maze-like: a path with this clearance must exist on the grid
  grid: 0.1                  # resolution of the feasibility / shortest-path grid
  max_draws: 1000            # draws per workspace before giving up
  # Workspace seeds of the evaluation: first_seed .. first_seed + runs - 1 (src/random_workspace.rs).
  # Training curricula use other seeds (config/curriculum/general.yaml: 1..=120); `evaluate`
  # refuses a model whose training seeds overlap these.
  first_seed: 1000000
  planner_margins: [0.5, 0.3, 0.15]  # §6 hybrid: planner clearance margins, tried in order
  planner_max_segment: 1.0   # longest segment between subgoals
  subgoal_tolerance: 0.5     # a subgoal is passed within this distance
robot_worlds:                # issue 22: evaluate's robot worlds (src/world/robot_world.rs), runs of each kind
  body_radius: 0.2           # the robot's radius (units are metres: the room is 10 x 10 m)
  endpoint_clearance: 0.3    # start and goal at least this far beyond the body from every obstacle and wall
  min_start_goal: 5.0        # start-goal distance at least this; the straight line is blocked for the body
  free_margin: 0.05          # solvable: the planner joins start and goal this far beyond the body
  max_draws: 200             # draws per world before giving up
  clutter:                   # circles and boxes
    first_seed: 2000000
    mix: {circles: [3, 8], circle_radius: [0.2, 0.6], boxes: [2, 5], box_side: [0.3, 1.2], walls: [0, 0], wall_length: [1.5, 4.0]}
  walls:                     # thin interior walls of 1.5-4 m, and a few boxes
    first_seed: 3000000
    mix: {circles: [0, 0], circle_radius: [0.2, 0.5], boxes: [0, 2], box_side: [0.4, 1.2], walls: [3, 6], wall_length: [1.5, 4.0]}
  drive:                     # the differential-drive rows (src/experiments/evaluate_drive.rs): issue 22's robot
    period: 0.1              # a command every 0.1 s
    limits: {max_speed: 0.5, max_angular: 1.5, max_accel: 1.0, max_angular_accel: 3.0}
    heading_time_constant: 0.25 # the node's tracking law (src/robot/motion.rs): omega = heading error / 0.25 s, within max_angular
    rotate_in_place_angle: 0.785 # and no forward speed from 45 deg of heading error on (turn in place first)
    goal_tolerance: 0.1      # reached within this distance of the goal
    time_limit: 90.0         # simulated seconds before a timeout
    node:                    # the rows "as the node drives": the node's shield and escape, its defaults
      safety_margin: 0.2     # safety_margin (m beyond the body)
      safety_ttc_s: 1.0      # safety_ttc_s
      max_decel: 1.0         # the base's deceleration (m/s^2): the shield's stopping distance v^2 / 2a
      escape_patience_s: 3.0 # escape_patience_s
potential_field:             # Khatib (1986) artificial potential field baseline
  attraction: 1.0            # conic well: unit force towards the goal
  # repulsion and influence: tuned on the training curriculum's workspaces (the paper's and
  # seeds 1..=60 then: 254 starts) by `reflex-nav experiment tune`, never on the evaluation's
  # (was 0.25 / 1.5); docs/results/evaluate-tuning.md lists what was tried
  repulsion: 0.1             # eta of F = eta (1/rho - 1/rho0) / rho^2
  influence: 3.0             # rho0: obstacles farther than this (edge distance) do not repel
dwa:                         # sampling controller of the DWA/DWB kind (src/dwa.rs)
  # rollout, w_clearance, w_heading, safety: tuned like the potential field's gains
  directions: 36             # directions sampled around the SPV
  lengths: 4                 # step lengths sampled: k/4 of the longest step (eq. 4's)
  rollout: 0                 # straight steps simulated beyond the first
  w_goal: 1.0                # goal progress
  w_clearance: 0.3           # clearance of the simulated trajectory, capped at clearance_cap
  w_heading: 0.0             # alignment with the straight line to the goal
  clearance_cap: 1.0
  safety: 0.05               # a step closer than this to an obstacle or wall is never taken
