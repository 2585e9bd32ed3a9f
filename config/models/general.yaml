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
    phase1_steps: 1128345
    total_steps: 59642183
    hidden_units: 8
    candidates: 4
    workspaces:
    - seed: 0
      obstacles: 3
      starts: 14
      obstructed: 6
      learned: 9
      kept: 0
      steps: 964593
      memory:
        starts: 14
        goal: 13
        collision: 1
        spl: 12.00697253340053
    - seed: 1
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 4
      kept: 1
      steps: 560524
      memory:
        starts: 18
        goal: 17
        collision: 1
        spl: 15.71013754562148
    - seed: 2
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 379205
      memory:
        starts: 22
        goal: 21
        collision: 1
        spl: 19.34161502903965
    - seed: 3
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 525625
      memory:
        starts: 26
        goal: 24
        collision: 2
        spl: 21.891009893607784
    - seed: 4
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 1
      kept: 1
      steps: 51435
      memory:
        starts: 30
        goal: 28
        collision: 2
        spl: 26.3359150255646
    - seed: 5
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 61651
      memory:
        starts: 34
        goal: 31
        collision: 3
        spl: 29.178113653770648
    - seed: 6
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 4
      kept: 1
      steps: 590946
      memory:
        starts: 38
        goal: 33
        collision: 5
        spl: 30.34124443763713
    - seed: 7
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 45529
      memory:
        starts: 42
        goal: 37
        collision: 5
        spl: 34.325054209681056
    - seed: 8
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 1
      steps: 281422
      memory:
        starts: 46
        goal: 42
        collision: 4
        spl: 39.4973501341732
    - seed: 9
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 232694
      memory:
        starts: 50
        goal: 45
        collision: 5
        spl: 42.41784625520132
    - seed: 10
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 54
        goal: 49
        collision: 5
        spl: 46.41627234055364
    - seed: 11
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 106415
      memory:
        starts: 58
        goal: 53
        collision: 5
        spl: 50.209587915114774
    - seed: 12
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 204283
      memory:
        starts: 62
        goal: 57
        collision: 5
        spl: 53.837699715167126
    - seed: 13
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 208360
      memory:
        starts: 66
        goal: 61
        collision: 5
        spl: 57.56410834000198
    - seed: 14
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 181010
      memory:
        starts: 70
        goal: 65
        collision: 5
        spl: 61.09990452053437
    - seed: 15
      obstacles: 6
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 39220
      memory:
        starts: 74
        goal: 69
        collision: 5
        spl: 65.04171799284339
    - seed: 16
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 4
      kept: 1
      steps: 312697
      memory:
        starts: 78
        goal: 74
        collision: 4
        spl: 69.26135250421663
    - seed: 17
      obstacles: 8
      starts: 4
      obstructed: 0
      learned: 4
      kept: 0
      steps: 347709
      memory:
        starts: 82
        goal: 78
        collision: 4
        spl: 72.9111435266946
    - seed: 18
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 219292
      memory:
        starts: 86
        goal: 82
        collision: 4
        spl: 76.50553429795514
    - seed: 19
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 4
      kept: 0
      steps: 272501
      memory:
        starts: 90
        goal: 86
        collision: 4
        spl: 79.93881717832582
    - seed: 20
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 137169
      memory:
        starts: 94
        goal: 90
        collision: 4
        spl: 83.80404317400247
    - seed: 21
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 439397
      memory:
        starts: 98
        goal: 92
        collision: 6
        spl: 85.47597110191543
    - seed: 22
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 121419
      memory:
        starts: 102
        goal: 96
        collision: 6
        spl: 89.07464683873513
    - seed: 23
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 513736
      memory:
        starts: 106
        goal: 100
        collision: 6
        spl: 92.83099092626739
    - seed: 24
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 21152
      memory:
        starts: 110
        goal: 104
        collision: 6
        spl: 96.44215780012017
    - seed: 25
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 73540
      memory:
        starts: 114
        goal: 108
        collision: 6
        spl: 100.40417684777795
    - seed: 26
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 211585
      memory:
        starts: 118
        goal: 112
        collision: 6
        spl: 103.98745482973095
    - seed: 27
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 227691
      memory:
        starts: 122
        goal: 116
        collision: 6
        spl: 107.6552144935746
    - seed: 28
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 361615
      memory:
        starts: 126
        goal: 120
        collision: 6
        spl: 111.14581073736845
    - seed: 29
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 53661
      memory:
        starts: 130
        goal: 124
        collision: 6
        spl: 114.7913970756593
    - seed: 30
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 255486
      memory:
        starts: 134
        goal: 126
        collision: 8
        spl: 116.74142038334527
    - seed: 31
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 327752
      memory:
        starts: 138
        goal: 130
        collision: 8
        spl: 120.48360417109257
    - seed: 32
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 662409
      memory:
        starts: 142
        goal: 134
        collision: 8
        spl: 124.12386035179725
    - seed: 33
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 172357
      memory:
        starts: 146
        goal: 137
        collision: 9
        spl: 126.76637017526582
    - seed: 34
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 134265
      memory:
        starts: 150
        goal: 141
        collision: 9
        spl: 130.6518906177216
    - seed: 35
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 86394
      memory:
        starts: 154
        goal: 144
        collision: 10
        spl: 133.6518906177216
    - seed: 36
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 514375
      memory:
        starts: 158
        goal: 147
        collision: 11
        spl: 136.2614578085029
    - seed: 37
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 48379
      memory:
        starts: 162
        goal: 151
        collision: 11
        spl: 139.81074087709158
    - seed: 38
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 122569
      memory:
        starts: 166
        goal: 155
        collision: 11
        spl: 143.58917872142524
    - seed: 39
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 15762
      memory:
        starts: 170
        goal: 159
        collision: 11
        spl: 147.52893883295562
    - seed: 40
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 463382
      memory:
        starts: 174
        goal: 162
        collision: 12
        spl: 150.05403907721694
    - seed: 41
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 781142
      memory:
        starts: 178
        goal: 162
        collision: 16
        spl: 150.05403907721694
    - seed: 42
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 69288
      memory:
        starts: 182
        goal: 166
        collision: 16
        spl: 153.79217814210998
    - seed: 43
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 636716
      memory:
        starts: 186
        goal: 166
        collision: 20
        spl: 153.79217814210998
    - seed: 44
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 1
      kept: 1
      steps: 170077
      memory:
        starts: 190
        goal: 171
        collision: 19
        spl: 160.35927418478838
    - seed: 45
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 148895
      memory:
        starts: 194
        goal: 175
        collision: 19
        spl: 164.29314993952954
    - seed: 46
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 106060
      memory:
        starts: 198
        goal: 178
        collision: 20
        spl: 166.80711036412856
    - seed: 47
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 342309
      memory:
        starts: 202
        goal: 181
        collision: 21
        spl: 169.53108749027064
    - seed: 48
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 543129
      memory:
        starts: 206
        goal: 181
        collision: 25
        spl: 169.53108749027064
    - seed: 49
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 271972
      memory:
        starts: 210
        goal: 185
        collision: 25
        spl: 173.19974063123024
    - seed: 50
      obstacles: 6
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 222358
      memory:
        starts: 214
        goal: 189
        collision: 25
        spl: 177.1282397245738
    - seed: 51
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 83357
      memory:
        starts: 218
        goal: 193
        collision: 25
        spl: 181.07305789757984
    - seed: 52
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 4
      kept: 0
      steps: 417750
      memory:
        starts: 222
        goal: 197
        collision: 25
        spl: 184.67202184910806
    - seed: 53
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 305383
      memory:
        starts: 226
        goal: 201
        collision: 25
        spl: 188.22510927818982
    - seed: 54
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 1
      steps: 343543
      memory:
        starts: 230
        goal: 209
        collision: 21
        spl: 190.56813577329282
    - seed: 55
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 252314
      memory:
        starts: 234
        goal: 213
        collision: 21
        spl: 194.0345816765523
    - seed: 56
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 183554
      memory:
        starts: 238
        goal: 217
        collision: 21
        spl: 197.6789053459775
    - seed: 57
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 210016
      memory:
        starts: 242
        goal: 219
        collision: 23
        spl: 199.443040568161
    - seed: 58
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 180799
      memory:
        starts: 246
        goal: 223
        collision: 23
        spl: 203.13298990010628
    - seed: 59
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 220564
      memory:
        starts: 250
        goal: 227
        collision: 23
        spl: 206.5829684788989
    - seed: 60
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 112306
      memory:
        starts: 254
        goal: 231
        collision: 23
        spl: 210.48963458195288
    passes:
    - pass: 2
      learned: 169
      kept: 4
      steps: 15068021
      memory:
        starts: 254
        goal: 234
        collision: 20
        spl: 215.55784814852268
    - pass: 3
      learned: 170
      kept: 1
      steps: 14274498
      memory:
        starts: 254
        goal: 233
        collision: 21
        spl: 217.69047044908731
    - pass: 4
      learned: 166
      kept: 0
      steps: 13020581
      memory:
        starts: 254
        goal: 233
        collision: 21
        spl: 217.69047044908731
    memory:
      starts: 254
      goal: 233
      collision: 21
      spl: 217.69047044908731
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
  - - 12.703085984208382
    - -0.3829924292080503
    - 7.391434765961827
    - 8.876358965591178
    - 6.932030490796921
    - -1.2027007198041126
  - - 1.8070068638540115
    - -4.590217023245948
    - 1.5952414302624047
    - -0.9354868282695296
    - 4.672016650813954
    - -1.4976076874512367
  hidden:
    principle: EH
    input:
    - - -3.705295755428746
      - 1.2580872143653252
      - -2.162215086256825
      - -3.130767032735207
      - -0.2429427695724138
      - 0.2641496221676535
    - - 4.338981072480473
      - 0.5295618560683941
      - 3.33092688363089
      - 3.279483718392922
      - -1.9470675530837596
      - -3.726249388486599
    - - -7.185087372697979
      - 0.10173336908275507
      - -3.1296205855457764
      - -1.8059943609132176
      - 2.8792337456735697
      - -3.966494288211124
    - - 0.09439795233072411
      - -0.896362361403511
      - 1.220603519062432
      - 0.4682433642129499
      - -0.257650603292785
      - 2.3204260611658545
    - - 4.105241455579958
      - -0.07822015899058603
      - 1.3323560158620642
      - 0.2904595962345944
      - 0.07597609320521652
      - -0.07175503035341922
    - - 8.166035316318492
      - 3.1793428097940506
      - 3.2723465512243384
      - 3.526955752316711
      - -2.9684816814193367
      - -0.5208183081478354
    - - 1.3976262616782018
      - 4.424684328782328
      - 1.6235494914694666
      - 1.871174295684728
      - 0.48791177081530596
      - 5.643482390459644
    - - 7.208116670883192
      - 0.7534827961904382
      - 2.607438068762562
      - 2.4452894448317424
      - 0.024495651050126667
      - 3.229700707618865
    output:
    - - -2.275845322724848
      - -5.143472319687087
      - 0.3321763629418856
      - 5.105512413433304
      - -3.170696628333482
      - -5.059595996877318
      - 0.12359188325353296
      - -1.943953249454189
    - - 1.332613197101661
      - 2.0143488707657773
      - -2.0329580187761978
      - -4.2573928808618735
      - -0.7301490077858955
      - -0.7876527772734613
      - 4.619028135057851
      - -2.37812693113156
critic:
  hidden:
  - - -2.788279248940722
    - -0.485373299849578
    - 1.576565703189453
    - 2.0285388192363687
    - -2.6493324040615525
    - -2.463654655696554
  - - -3.589694096186515
    - 3.8563424118333947
    - 0.3596025119726981
    - -3.2167077093559544
    - -2.3528787780140035
    - -3.9510399093688093
  - - -3.2274264285720378
    - 0.7917335797791343
    - -0.6831822629854828
    - -4.604250529072579
    - 2.352837152146454
    - 1.7935647831474357
  - - 6.916305761713199
    - -5.903877350986397
    - -1.4102969640889538
    - 4.616733548026565
    - -4.733486483797242
    - 2.5136526027150117
  output:
  - -1.9254695747828054
  - -5.623497454824614
  - -1.6386064964523563
  - 5.060490206801802
  - -2.7082926491053962
