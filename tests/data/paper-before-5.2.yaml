format: reflex-nav-model
format_version: 1
version: 4,5
seed: 12
training:
  command: reflex-nav train --workspace config/workspaces/paper.yaml --version 4,5 --seed 12 --out config/models/paper.yaml
  workspace: paper
  kind: incremental
  incremental:
    phase1_steps: 35465
    total_steps: 856731
    reinitialisations: 36
    recovery_rounds: 50
    starts:
    - start:
      - 1.0
      - 9.0
      obstructed: false
      phase: 1
      steps: 35450
      qo: true
      length: 7.113177352386689
      min_clearance: 1.0
      outcome: goal
    - start:
      - 9.0
      - 1.0
      obstructed: false
      phase: 1
      steps: 15
      qo: true
      length: 7.2428383695051854
      min_clearance: 1.0
      outcome: goal
    - start:
      - 5.0
      - 9.0
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 3.1727651479256997
      min_clearance: 1.0
      outcome: goal
    - start:
      - 9.0
      - 5.0
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 3.1447008324147667
      min_clearance: 1.0
      outcome: goal
    - start:
      - 8.0
      - 2.0
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 6.1037798856981595
      min_clearance: 0.8205319577219172
      outcome: goal
    - start:
      - 2.0
      - 8.0
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 6.095362473128308
      min_clearance: 1.416686637406284
      outcome: goal
    - start:
      - 9.0
      - 9.5
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 1.7762730389023635
      min_clearance: 0.5
      outcome: goal
    - start:
      - 9.5
      - 9.0
      obstructed: false
      phase: 1
      steps: 0
      qo: true
      length: 1.7762730389023618
      min_clearance: 0.5
      outcome: goal
    - start:
      - 3.0
      - 3.0
      obstructed: true
      phase: 2
      steps: 5024
      qo: true
      length: 7.942266257294186
      min_clearance: 0.6348716962247787
      outcome: goal
    - start:
      - 1.0
      - 5.0
      obstructed: true
      phase: 2
      steps: 490509
      qo: false
      length: 2.8225548177411697
      min_clearance: 0.0
      outcome: collision
    - start:
      - 5.0
      - 1.0
      obstructed: true
      phase: 2
      steps: 236227
      qo: false
      length: 4.671175967432706
      min_clearance: 0.0
      outcome: collision
    - start:
      - 1.0
      - 2.0
      obstructed: true
      phase: 2
      steps: 29506
      qo: true
      length: 9.857954466611597
      min_clearance: 0.5540932511292949
      outcome: goal
    - start:
      - 2.0
      - 1.0
      obstructed: true
      phase: 2
      steps: 30000
      qo: true
      length: 10.037888760408277
      min_clearance: 0.2127536500493803
      outcome: goal
    - start:
      - 4.5
      - 4.5
      obstructed: true
      phase: 2
      steps: 30000
      qo: true
      length: 5.569206758256964
      min_clearance: 0.21346036018699122
      outcome: goal
    qo_starts: 12
    reverted_starts: 2
    budget_exhausted: false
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
    k_sigma: 1.0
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
  - - 2.4380497502618104
    - 0.1507980941389811
    - -2.8806741551482844
    - -1.5452021183720903
    - -1.015465227838526
    - 3.1187769464279564
  - - -0.5438478942898208
    - 0.033808767060265914
    - 1.9319710528925131
    - 1.2585656257181477
    - 1.0386074912612444
    - 0.16420527607649596
  hidden:
    principle: EH
    input:
    - - 0.016342092421736364
      - 1.3934849909776097
      - -0.5010795700641397
      - -0.19243648010381859
      - -1.1018192030812939
      - -0.8793494329616403
    - - -0.7387048008640656
      - -2.9800176905693214
      - 1.071378160221152
      - -0.8975282985146567
      - 3.03218304105217
      - 2.2726488269261527
    - - -0.29869449655458163
      - -0.7840273663691715
      - -0.12163916096562806
      - -0.7753763431285702
      - 0.7275127018169177
      - 0.6582696871465077
    - - -0.36595151297326817
      - -1.4266868848263348
      - -0.2213742250913354
      - -0.11007309382181349
      - 1.2737315647185614
      - 1.0922551523861954
    output:
    - - 0.07429662793974506
      - -1.3388629993501477
      - -0.8880518747872623
      - 0.03402012227683359
    - - -0.12334957890409586
      - 0.38928480337870336
      - 0.5794439975193619
      - 0.3564201293056008
critic:
  hidden:
  - - 9.119902416090737
    - 3.997544756038823
    - 4.917021647351814
    - 2.727315501084462
    - 6.882119790606981
    - -6.785768376717627
  - - -4.249924819676518
    - -3.7077529320600866
    - -1.7998779784435153
    - -3.113863569380176
    - -3.850664599316497
    - 2.4878189649348763
  - - -2.1092962938241073
    - -1.6572952769002114
    - 0.4393791116963057
    - -1.2045924225404558
    - -1.134857512798043
    - 0.01535435122176059
  - - -9.6951868903169
    - -6.5287664699167545
    - -1.6906634520368151
    - -2.0602640332037043
    - 2.441660752294273
    - 8.862177548192088
  output:
  - -7.381761954294932
  - 4.698619751539889
  - 2.237576105582242
  - 8.909110869255233
  - -3.7865322407518476
