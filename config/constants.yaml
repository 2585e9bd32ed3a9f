# Constants of the path-finder: Millán & Torras (1992), Tables 1 and 2, plus the
# values the paper leaves open (SPEC.md §2, D8, D11). Every key is required.
signals:                 # Table 1: factors and thresholds used for computing the signals
  goal_epsilon: 0.05     # eq. 1: the goal is reached below this distance
  k_att: 0.1             # eq. 2: attraction intensity ia = exp(-k_att * d)
  k_pa: 100.0            # eq. 38: factor of `limit` beyond the perception range
  perception_range: 2.0  # eqs. 4, 38: a fifth of the room's side
  k_ra: 0.2              # eq. 39
  k_rb: 0.1              # eq. 39
  k_rc: 5.0              # eq. 39
  k_rep: 1.0             # eq. 40
  step_epsilon: 0.01     # eq. 3: minimum step length
  k_ar: 0.75             # eq. 6
  rep_epsilon: 0.1       # eq. 6
  encoding: paper        # the inputs: paper (ia, r1..r4) or free_ahead (beyond the paper: ia, r1, rear, free run ahead, r4)
  # step_over_clearance: 0.5 # beyond the paper: a step is at most this share of the distance to the nearest obstacle's edge, in (0, 1); absent: eq. 4 only
learning:                # Table 2: factors used in the learning rules
  beta: 0.4              # eq. 10: output gain
  alpha: 0.125           # eq. 11: step-generator learning rate
  critic_epsilon: 0.5    # eq. 15: critic learning rate
  critic_eta: 0.5        # eq. 15: critic momentum
  lambda: 0.2            # eq. 18: long-term baseline trace
  gamma: 0.2             # eq. 25: eligibility trace
  k_sigma: 2.0           # eqs. 19, 19'
  xi: 0.75               # eq. 20: trace of |h|
  alpha_hidden: 0.125    # eq. 26: MF hidden-layer learning rate (§5.2.2)
  sigma_min: 1.0e-3      # D8: floor of sigma
  h_hat_initial: 0.5     # D8: h-hat(0)
  critic_hidden_units: 4 # D10
  critic_init_range: 0.5 # D10: critic weights drawn from U(-r, r)
  hidden_units: 4        # D12: hidden layer of the second step generator
  hidden_init_range: 0.5 # input->hidden weights drawn from U(-r, r); hidden->output start at 0
  hidden_inputs: repulsion # D12 reading: hidden units fed by r1..r4 only (silent with no obstacle perceived); or all
criteria:                # eqs. 12-13 (D7)
  k_acc_length: 1.5
  k_acc_clear: 0.15
  k_qo_length: 1.15
  k_qo_clear: 0.2
strategy:                # Fig. 5 (D11)
  version: "4,5"               # AS-rule version B,E (eqs. 17, 24) unless --version says otherwise
  max_path_steps: 500          # a path ends after this many steps
  max_deterministic_paths: 500 # deterministic phase: paths without a qo-path
  max_stochastic_paths: 100    # stochastic phase: paths without an acceptable one => failed alternation
  limit_of_iterations: 4       # phase alternations before both networks are reinitialised
  enough_experience: 1         # acceptable paths that end the stochastic phase (§5.1)
  deterministic_patience: 0    # paths in a row no closer to a qo-path that end the deterministic phase (0: never)
  max_run_steps: 3000000       # budget of one run; a run that exceeds it is reported as a failure
incremental:             # §5.2: overrides for the incremental multi-start training
  k_sigma: 1.0
  k_qo_length_unobstructed: 1.05
  k_qo_length_obstructed: 1.15
  enough_experience: 3
  deterministic_patience: 20   # §5.2: the deterministic phase also ends after 20 paths in a row no closer to a qo-path
  limit_of_iterations: 2       # Fig. 5 in §5.2: alternations before a reinitialisation (D11, not given)
  max_recovery_rounds: 10      # rounds of "recover the previous starts" per new start
  recovery_stops_when_stalled: true # a repeated deterministic path / a round without progress ends recovery
  recovery_learns_stochastically: true # recover a lost start by Fig. 5 in full, not deterministic units only
  reinit: restore_weights           # restore (weights and learning state) or restore_weights (fresh h-hat, traces)
  start_budget_includes_recovery: true # max_start_steps also bounds the recovery after a new start
  keep_best_state: true        # keep the best path-finder seen while a start is learnt and the others recovered
  revert_on: fewer_starts      # undo a new start when it leaves fewer starts mastered (fewer_starts) or loses any (any_loss)
  passes: 2                    # §5.2 "repeated until ... all": a second pass retries the starts still without a qo-path
  obstructed_order: nearest_first # hidden-layer phase: obstructed starts nearest the goal first (or file: the file's order)
  max_start_steps: 20000       # budget of one new start (its Fig. 5 and the recovery after it)
  max_run_steps: 5000000       # budget of the whole incremental training
