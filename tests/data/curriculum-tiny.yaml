# A curriculum small enough for a test: 3 workspaces of 3 starts (workspace seeds 11-13).
seed: 5
version: "4,5"
principle: eh
hidden_units: 6
candidates: 2
passes: 1
recovery_rounds: 1
qo_length_over_shortest: 1.1
max_start_steps: 3000
max_total_steps: 30000
generator:
  room: [0.0, 0.0, 10.0, 10.0]
  obstacles: [3, 8]
  radius: [0.3, 1.0]
  min_endpoint_clearance: 0.5
  min_start_goal: 3.0
  starts: 3
  free_margin: 0.05
  grid: 0.1
  max_draws: 1000
  seeds: [11, 3]
