format: reflex-nav-model
format_version: 1
version: 4,5
seed: 1
training:
  command: reflex-nav train --curriculum config/curriculum/general.yaml --out config/models/general.yaml
  workspace: curriculum config/curriculum/general.yaml
  kind: curriculum
  curriculum:
    workspace_seeds:
    - 1
    - 60
    phase1_steps: 1024663
    total_steps: 108573963
    hidden_units: 8
    candidates: 4
    workspaces:
    - seed: 0
      obstacles: 3
      starts: 14
      obstructed: 6
      learned: 5
      kept: 3
      steps: 511667
      memory:
        starts: 14
        goal: 13
        collision: 1
        spl: 12.105381058340196
    - seed: 1
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 3
      kept: 1
      steps: 425724
      memory:
        starts: 18
        goal: 17
        collision: 1
        spl: 15.830801033864049
    - seed: 2
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 1
      steps: 217778
      memory:
        starts: 22
        goal: 21
        collision: 1
        spl: 18.951677219357205
    - seed: 3
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 450671
      memory:
        starts: 26
        goal: 24
        collision: 2
        spl: 21.29825379552606
    - seed: 4
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 112847
      memory:
        starts: 30
        goal: 27
        collision: 3
        spl: 24.29825379552606
    - seed: 5
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 2
      kept: 1
      steps: 321104
      memory:
        starts: 34
        goal: 30
        collision: 4
        spl: 28.15772781623111
    - seed: 6
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 4
      kept: 2
      steps: 748007
      memory:
        starts: 38
        goal: 34
        collision: 4
        spl: 32.18974753240654
    - seed: 7
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 42
        goal: 38
        collision: 4
        spl: 36.18974753240654
    - seed: 8
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 425533
      memory:
        starts: 46
        goal: 41
        collision: 5
        spl: 39.12228482822262
    - seed: 9
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 3
      kept: 1
      steps: 556971
      memory:
        starts: 50
        goal: 46
        collision: 4
        spl: 42.10816737955448
    - seed: 10
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 54
        goal: 50
        collision: 4
        spl: 46.10816737955448
    - seed: 11
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 310426
      memory:
        starts: 58
        goal: 53
        collision: 5
        spl: 49.00299114335458
    - seed: 12
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 610328
      memory:
        starts: 62
        goal: 57
        collision: 5
        spl: 52.10890869427886
    - seed: 13
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 4
      kept: 1
      steps: 735946
      memory:
        starts: 66
        goal: 62
        collision: 4
        spl: 55.461665962385155
    - seed: 14
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 3
      kept: 1
      steps: 369021
      memory:
        starts: 70
        goal: 65
        collision: 5
        spl: 59.288810804305555
    - seed: 15
      obstacles: 6
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 518324
      memory:
        starts: 74
        goal: 69
        collision: 5
        spl: 62.96669896607886
    - seed: 16
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 183889
      memory:
        starts: 78
        goal: 73
        collision: 5
        spl: 66.79525285124437
    - seed: 17
      obstacles: 8
      starts: 4
      obstructed: 0
      learned: 4
      kept: 0
      steps: 578833
      memory:
        starts: 82
        goal: 77
        collision: 5
        spl: 70.45290538976822
    - seed: 18
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 395214
      memory:
        starts: 86
        goal: 80
        collision: 6
        spl: 73.21603891452895
    - seed: 19
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 199945
      memory:
        starts: 90
        goal: 84
        collision: 6
        spl: 77.2074540764646
    - seed: 20
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 1
      kept: 1
      steps: 150029
      memory:
        starts: 94
        goal: 88
        collision: 6
        spl: 81.38176388214752
    - seed: 21
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 571296
      memory:
        starts: 98
        goal: 89
        collision: 9
        spl: 82.37843572681888
    - seed: 22
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 4
      kept: 1
      steps: 619018
      memory:
        starts: 102
        goal: 91
        collision: 11
        spl: 86.14767466137705
    - seed: 23
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 4
      kept: 1
      steps: 700792
      memory:
        starts: 106
        goal: 93
        collision: 13
        spl: 90.30239325804364
    - seed: 24
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 2
      kept: 1
      steps: 144167
      memory:
        starts: 110
        goal: 98
        collision: 12
        spl: 94.42667652637732
    - seed: 25
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 2
      kept: 2
      steps: 303346
      memory:
        starts: 114
        goal: 102
        collision: 12
        spl: 98.79321546554726
    - seed: 26
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 554317
      memory:
        starts: 118
        goal: 106
        collision: 12
        spl: 102.48618725072319
    - seed: 27
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 2
      kept: 1
      steps: 355567
      memory:
        starts: 122
        goal: 109
        collision: 13
        spl: 106.18705443002442
    - seed: 28
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 1
      kept: 1
      steps: 200005
      memory:
        starts: 126
        goal: 113
        collision: 13
        spl: 110.12054906637178
    - seed: 29
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 343536
      memory:
        starts: 130
        goal: 117
        collision: 13
        spl: 114.06957282283409
    - seed: 30
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600208
      memory:
        starts: 134
        goal: 119
        collision: 15
        spl: 116.02853313132418
    - seed: 31
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400030
      memory:
        starts: 138
        goal: 122
        collision: 16
        spl: 119.0272915201894
    - seed: 32
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 791967
      memory:
        starts: 142
        goal: 126
        collision: 16
        spl: 122.80938543505069
    - seed: 33
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 592490
      memory:
        starts: 146
        goal: 129
        collision: 17
        spl: 125.73246018389477
    - seed: 34
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 353343
      memory:
        starts: 150
        goal: 132
        collision: 18
        spl: 128.6901347384299
    - seed: 35
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200026
      memory:
        starts: 154
        goal: 136
        collision: 18
        spl: 132.65281094807156
    - seed: 36
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600023
      memory:
        starts: 158
        goal: 138
        collision: 20
        spl: 134.46581876795727
    - seed: 37
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 591992
      memory:
        starts: 162
        goal: 141
        collision: 21
        spl: 137.11192787008207
    - seed: 38
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400020
      memory:
        starts: 166
        goal: 143
        collision: 23
        spl: 139.07387214060049
    - seed: 39
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 181155
      memory:
        starts: 170
        goal: 147
        collision: 23
        spl: 143.04272302704607
    - seed: 40
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 594016
      memory:
        starts: 174
        goal: 148
        collision: 26
        spl: 144.02797032618219
    - seed: 41
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800078
      memory:
        starts: 178
        goal: 148
        collision: 30
        spl: 144.02797032618219
    - seed: 42
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400023
      memory:
        starts: 182
        goal: 152
        collision: 30
        spl: 147.89189197195523
    - seed: 43
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 797939
      memory:
        starts: 186
        goal: 153
        collision: 33
        spl: 148.67032615058525
    - seed: 44
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400012
      memory:
        starts: 190
        goal: 157
        collision: 33
        spl: 151.60147154581472
    - seed: 45
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 798104
      memory:
        starts: 194
        goal: 161
        collision: 33
        spl: 155.5585804209917
    - seed: 46
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 794936
      memory:
        starts: 198
        goal: 165
        collision: 33
        spl: 159.14204283374997
    - seed: 47
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400014
      memory:
        starts: 202
        goal: 168
        collision: 34
        spl: 162.08713047058092
    - seed: 48
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800031
      memory:
        starts: 206
        goal: 171
        collision: 35
        spl: 165.0399820338951
    - seed: 49
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200006
      memory:
        starts: 210
        goal: 174
        collision: 36
        spl: 168.02130191495712
    - seed: 50
      obstacles: 6
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 366170
      memory:
        starts: 214
        goal: 178
        collision: 36
        spl: 171.95688762937593
    - seed: 51
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 218
        goal: 182
        collision: 36
        spl: 175.95688762937593
    - seed: 52
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 222
        goal: 186
        collision: 36
        spl: 179.95283988075192
    - seed: 53
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 226
        goal: 190
        collision: 36
        spl: 183.92550295551519
    - seed: 54
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 386032
      memory:
        starts: 230
        goal: 194
        collision: 36
        spl: 187.87743192323785
    - seed: 55
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 234
        goal: 197
        collision: 37
        spl: 190.85172588691623
    - seed: 56
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 593426
      memory:
        starts: 238
        goal: 201
        collision: 37
        spl: 194.79605588242885
    - seed: 57
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600015
      memory:
        starts: 242
        goal: 203
        collision: 39
        spl: 196.76798777577184
    - seed: 58
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 192283
      memory:
        starts: 246
        goal: 207
        collision: 39
        spl: 200.65995524642338
    - seed: 59
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200031
      memory:
        starts: 250
        goal: 211
        collision: 39
        spl: 204.59006411033755
    - seed: 60
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 254
        goal: 214
        collision: 40
        spl: 207.59006411033755
    passes:
    - pass: 2
      learned: 135
      kept: 4
      steps: 26044886
      memory:
        starts: 254
        goal: 227
        collision: 27
        spl: 216.04695694621128
    - pass: 3
      learned: 139
      kept: 2
      steps: 27167635
      memory:
        starts: 254
        goal: 228
        collision: 26
        spl: 216.80665044147895
    - pass: 4
      learned: 149
      kept: 2
      steps: 29288087
      memory:
        starts: 254
        goal: 231
        collision: 23
        spl: 217.73480728229887
    memory:
      starts: 254
      goal: 231
      collision: 23
      spl: 217.73480728229887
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
    hidden_units: 8
    hidden_init_range: 0.5
    hidden_inputs: repulsion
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
    limit_of_iterations: 2
    max_recovery_rounds: 10
    recovery_stops_when_stalled: true
    recovery_learns_stochastically: true
    reinit: restore_weights
    start_budget_includes_recovery: true
    revert_on: fewer_starts
    passes: 1
    max_start_steps: 20000
    max_run_steps: 5000000
generator:
  direct:
  - - 20.47810688677598
    - 1.7846653370591286
    - -0.3837616722246726
    - -2.0124288026319914
    - 12.216667335805504
    - 21.23765179408445
  - - 1.0491482875483602
    - -0.5815403626565194
    - -0.24329260978037406
    - -2.2283562809129345
    - 3.2843037621168194
    - -0.7395005296552049
  hidden:
    principle: EH
    inputs: repulsion
    input:
    - - 0.0
      - -0.20449263807448007
      - 0.17218483778273852
      - -1.6419287822699111
      - 1.3694913368536927
      - 0.0
    - - 0.0
      - 1.1711617538363652
      - -0.9860806827107226
      - 0.7332656580898849
      - 3.0590310806535674
      - 0.0
    - - 0.0
      - -0.5782109582981058
      - 2.1543020169745284
      - -2.359815462035243
      - 0.49253700137215906
      - 0.0
    - - 0.0
      - -2.3882345633769475
      - -1.438876797887214
      - 2.2009678706721845
      - 0.2626422799113728
      - 0.0
    - - 0.0
      - -4.158133409835288
      - 0.7426442147309212
      - -1.5877147010573514
      - 0.2908044548895745
      - 0.0
    - - 0.0
      - -1.325736134241988
      - -2.1942311834656874
      - 1.2061200314348535
      - -0.5779732548316455
      - 0.0
    - - 0.0
      - 3.4632139581925854
      - 1.4614272756722648
      - -1.2283013998327887
      - -1.7411231084294476
      - 0.0
    - - 0.0
      - -6.348005252072334
      - 0.22449469981126477
      - 2.110388646215226
      - -3.564208977097385
      - 0.0
    output:
    - - -19.967652162521503
      - -0.5853414533877374
      - -17.98811075500384
      - 12.886201687351381
      - -3.5147290209040722
      - 0.31203563112604094
      - -11.156836572201042
      - 36.294244156816276
    - - -4.037109536036439
      - -5.269143398325782
      - 3.2224744937638015
      - 5.722543075114356
      - -3.0935136466639968
      - -4.221171022619714
      - -7.535290038147199
      - -3.0691438946465395
critic:
  hidden:
  - - -6.237175571499754
    - -1.5079316956197457
    - -2.1538589830601094
    - -3.8296114193308544
    - -4.153792571447455
    - -3.1859807172364922
  - - 6.878259924960247
    - -3.7785569211577954
    - 3.902660696515839
    - 0.877590344099999
    - 7.068196437591675
    - -11.685454864824099
  - - -6.3891141403640015
    - 6.218489132314594
    - 4.970143334590868
    - -0.43731852561533135
    - -3.1548419191269987
    - -7.053378131203619
  - - 16.564258811613943
    - 0.3873193280503846
    - -0.5160084642222404
    - -1.3684838583767411
    - -1.754777276800892
    - -17.31504363401678
  output:
  - 4.756405839246658
  - -5.5104177878515515
  - -6.7221523442183155
  - 9.9008463679707
  - 1.413804406099942
