format: reflex-nav-model
format_version: 1
version: 4,5
seed: 1
training:
  command: reflex-nav train --start 3,3 --seed 1 --out /tmp/m1.yaml
  workspace: paper
  kind: single-start
  single:
    steps: 3243
    paths: 534
    stochastic_paths: 7
    deterministic_paths: 527
    reinitialisations: 0
    alternations: 2
    failed_stochastic_phases: 0
    success: true
constants:
  signals:
    goal_epsilon: 0.05
    k_att: 0.1
    k_pa: 100.0
    perception_range: 2.0
    k_ra: 0.2
    k_rb: 0.1
    k_rc: 5.0
    k_rep: 1.0
    step_epsilon: 0.01
    k_ar: 0.75
    rep_epsilon: 0.1
  learning:
    beta: 0.4
    alpha: 0.125
    critic_epsilon: 0.5
    critic_eta: 0.5
    lambda: 0.2
    gamma: 0.2
    k_sigma: 2.0
    xi: 0.75
    alpha_hidden: 0.125
    sigma_min: 0.001
    h_hat_initial: 0.5
    critic_hidden_units: 4
    critic_init_range: 0.5
    hidden_units: 4
    hidden_init_range: 0.5
  criteria:
    k_acc_length: 1.5
    k_acc_clear: 0.15
    k_qo_length: 1.15
    k_qo_clear: 0.2
  strategy:
    version: 4,5
    max_path_steps: 500
    max_deterministic_paths: 500
    max_stochastic_paths: 100
    limit_of_iterations: 4
    enough_experience: 1
    max_run_steps: 3000000
  incremental:
    k_sigma: 1.0
    k_qo_length_unobstructed: 1.05
    k_qo_length_obstructed: 1.15
    enough_experience: 3
    max_recovery_rounds: 10
    max_start_steps: 400000
    max_run_steps: 5000000
generator:
  direct:
  - - 0.3283089930716272
    - -0.45095907632726234
    - -0.5241165782230447
    - -1.086960988743595
    - -0.31058048701975843
    - 1.03681453486232
  - - -0.24670771714286052
    - -0.2300103584306415
    - 0.002987703453670934
    - -0.06337900080327565
    - 0.07744481660000159
    - -0.20681502791600898
critic:
  hidden:
  - - -0.10273657147112045
    - -0.8892838807479366
    - 0.2743619559392262
    - -0.23404228366969332
    - -0.5491042839055844
    - -0.3508269238842099
  - - -1.1993269662193218
    - 1.3799771180071994
    - 1.8606800415124183
    - 2.3300878383591352
    - 3.248713129167657
    - -0.7045123729860825
  - - 0.5482543387474411
    - 0.5500529902490027
    - -2.795343159214751
    - -3.229646828850587
    - -0.8715598592438338
    - 3.762442662410155
  - - 0.5084459990065475
    - -0.9588655197649734
    - -0.2327550354583566
    - -0.20680583294274302
    - -0.4728445842706474
    - -0.8242239838938802
  output:
  - 0.6960069293655684
  - -3.7205507971992606
  - 3.92740001746729
  - 0.9143379631700815
  - -0.9630630034440953
