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
    - 120
    phase1_steps: 147668
    total_steps: 181257085
    hidden_units: 8
    candidates: 4
    workspaces:
    - seed: 0
      obstacles: 3
      starts: 14
      obstructed: 6
      learned: 4
      kept: 3
      steps: 579346
      memory:
        starts: 14
        goal: 14
        collision: 0
        spl: 13.126415768907957
    - seed: 1
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 371484
      memory:
        starts: 18
        goal: 18
        collision: 0
        spl: 17.07746076529449
    - seed: 2
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 368391
      memory:
        starts: 22
        goal: 21
        collision: 1
        spl: 19.831437610530635
    - seed: 3
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 133510
      memory:
        starts: 26
        goal: 25
        collision: 1
        spl: 23.672273773926126
    - seed: 4
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 30
        goal: 29
        collision: 1
        spl: 27.616279553721004
    - seed: 5
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200016
      memory:
        starts: 34
        goal: 33
        collision: 1
        spl: 31.54736930270514
    - seed: 6
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 752481
      memory:
        starts: 38
        goal: 36
        collision: 2
        spl: 33.93100513829362
    - seed: 7
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 42
        goal: 40
        collision: 2
        spl: 37.92575807970246
    - seed: 8
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 597737
      memory:
        starts: 46
        goal: 41
        collision: 5
        spl: 38.91536866854543
    - seed: 9
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 50
        goal: 44
        collision: 6
        spl: 41.91348461781585
    - seed: 10
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 527279
      memory:
        starts: 54
        goal: 47
        collision: 7
        spl: 44.80415379566519
    - seed: 11
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 566231
      memory:
        starts: 58
        goal: 49
        collision: 9
        spl: 46.62750672427742
    - seed: 12
      obstacles: 12
      starts: 4
      obstructed: 0
      learned: 4
      kept: 1
      steps: 800276
      memory:
        starts: 62
        goal: 54
        collision: 8
        spl: 48.99235613101283
    - seed: 13
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 3
      kept: 2
      steps: 403055
      memory:
        starts: 66
        goal: 59
        collision: 7
        spl: 57.133936549057466
    - seed: 14
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 2
      kept: 1
      steps: 357860
      memory:
        starts: 70
        goal: 63
        collision: 7
        spl: 61.33199923567946
    - seed: 15
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 74
        goal: 67
        collision: 7
        spl: 65.33199923567946
    - seed: 16
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800203
      memory:
        starts: 78
        goal: 69
        collision: 9
        spl: 67.22019397641805
    - seed: 17
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400026
      memory:
        starts: 82
        goal: 72
        collision: 10
        spl: 70.06972488230187
    - seed: 18
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 589472
      memory:
        starts: 86
        goal: 76
        collision: 10
        spl: 73.9666568724551
    - seed: 19
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 90
        goal: 80
        collision: 10
        spl: 77.96654862097351
    - seed: 20
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 94
        goal: 84
        collision: 10
        spl: 81.96429485180771
    - seed: 21
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400339
      memory:
        starts: 98
        goal: 87
        collision: 11
        spl: 84.88323545578295
    - seed: 22
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600093
      memory:
        starts: 102
        goal: 90
        collision: 12
        spl: 87.62667756127186
    - seed: 23
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200009
      memory:
        starts: 106
        goal: 93
        collision: 13
        spl: 90.60935759530707
    - seed: 24
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200058
      memory:
        starts: 110
        goal: 97
        collision: 13
        spl: 94.56883195124236
    - seed: 25
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 114
        goal: 101
        collision: 13
        spl: 98.37430378701585
    - seed: 26
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600068
      memory:
        starts: 118
        goal: 104
        collision: 14
        spl: 101.14516269847992
    - seed: 27
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200029
      memory:
        starts: 122
        goal: 108
        collision: 14
        spl: 105.14516269847992
    - seed: 28
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200023
      memory:
        starts: 126
        goal: 111
        collision: 15
        spl: 108.14516269847992
    - seed: 29
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400053
      memory:
        starts: 130
        goal: 115
        collision: 15
        spl: 112.02254228641623
    - seed: 30
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 134
        goal: 118
        collision: 16
        spl: 114.9465870219288
    - seed: 31
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400119
      memory:
        starts: 138
        goal: 122
        collision: 16
        spl: 118.80115656847053
    - seed: 32
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800101
      memory:
        starts: 142
        goal: 124
        collision: 18
        spl: 120.72242877250756
    - seed: 33
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600129
      memory:
        starts: 146
        goal: 127
        collision: 18
        spl: 123.70441896341406
    - seed: 34
      obstacles: 6
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600050
      memory:
        starts: 150
        goal: 131
        collision: 18
        spl: 127.63239653271332
    - seed: 35
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800331
      memory:
        starts: 154
        goal: 131
        collision: 22
        spl: 127.63239653271332
    - seed: 36
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 801343
      memory:
        starts: 158
        goal: 134
        collision: 23
        spl: 130.4989907130994
    - seed: 37
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400247
      memory:
        starts: 162
        goal: 137
        collision: 24
        spl: 133.2951183244466
    - seed: 38
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400037
      memory:
        starts: 166
        goal: 141
        collision: 24
        spl: 137.25394708270957
    - seed: 39
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 170
        goal: 145
        collision: 24
        spl: 141.24142631918932
    - seed: 40
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600284
      memory:
        starts: 174
        goal: 148
        collision: 25
        spl: 144.02988896180295
    - seed: 41
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800130
      memory:
        starts: 178
        goal: 149
        collision: 28
        spl: 144.95237826390527
    - seed: 42
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800134
      memory:
        starts: 182
        goal: 151
        collision: 30
        spl: 146.88840570604305
    - seed: 43
      obstacles: 8
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 186
        goal: 155
        collision: 30
        spl: 150.8774996737144
    - seed: 44
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400065
      memory:
        starts: 190
        goal: 159
        collision: 30
        spl: 154.7061408163448
    - seed: 45
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 194
        goal: 163
        collision: 30
        spl: 158.7061408163448
    - seed: 46
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800483
      memory:
        starts: 198
        goal: 165
        collision: 32
        spl: 160.66460282543423
    - seed: 47
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800105
      memory:
        starts: 202
        goal: 169
        collision: 32
        spl: 164.29231969569602
    - seed: 48
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400017
      memory:
        starts: 206
        goal: 172
        collision: 33
        spl: 167.1193346125161
    - seed: 49
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400457
      memory:
        starts: 210
        goal: 175
        collision: 34
        spl: 170.07246637466193
    - seed: 50
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400049
      memory:
        starts: 214
        goal: 179
        collision: 34
        spl: 173.86714271372452
    - seed: 51
      obstacles: 5
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200028
      memory:
        starts: 218
        goal: 182
        collision: 35
        spl: 176.79067604464436
    - seed: 52
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 222
        goal: 186
        collision: 35
        spl: 180.77668503478338
    - seed: 53
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200036
      memory:
        starts: 226
        goal: 189
        collision: 36
        spl: 183.71470603470104
    - seed: 54
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200028
      memory:
        starts: 230
        goal: 192
        collision: 37
        spl: 186.71130099191998
    - seed: 55
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200348
      memory:
        starts: 234
        goal: 195
        collision: 38
        spl: 189.67211817708298
    - seed: 56
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 238
        goal: 199
        collision: 38
        spl: 193.66911682951473
    - seed: 57
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400253
      memory:
        starts: 242
        goal: 202
        collision: 39
        spl: 196.51294523906287
    - seed: 58
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 246
        goal: 206
        collision: 39
        spl: 200.45168478685093
    - seed: 59
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600604
      memory:
        starts: 250
        goal: 210
        collision: 39
        spl: 204.26576754080716
    - seed: 60
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800092
      memory:
        starts: 254
        goal: 210
        collision: 43
        spl: 204.26576754080716
    - seed: 61
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800478
      memory:
        starts: 258
        goal: 210
        collision: 47
        spl: 204.26576754080716
    - seed: 62
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 262
        goal: 214
        collision: 47
        spl: 208.26576754080716
    - seed: 63
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400431
      memory:
        starts: 266
        goal: 218
        collision: 47
        spl: 212.07249967536325
    - seed: 64
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400038
      memory:
        starts: 270
        goal: 220
        collision: 49
        spl: 214.0610007624051
    - seed: 65
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 274
        goal: 224
        collision: 49
        spl: 217.97726659655626
    - seed: 66
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600791
      memory:
        starts: 278
        goal: 228
        collision: 49
        spl: 221.67013552370938
    - seed: 67
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 282
        goal: 232
        collision: 49
        spl: 225.65015524708488
    - seed: 68
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400041
      memory:
        starts: 286
        goal: 235
        collision: 50
        spl: 228.59092727440233
    - seed: 69
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200175
      memory:
        starts: 290
        goal: 239
        collision: 50
        spl: 232.53116888385512
    - seed: 70
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 294
        goal: 243
        collision: 50
        spl: 236.4904418844044
    - seed: 71
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400050
      memory:
        starts: 298
        goal: 246
        collision: 51
        spl: 239.34241011424263
    - seed: 72
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400146
      memory:
        starts: 302
        goal: 249
        collision: 52
        spl: 242.29675906742605
    - seed: 73
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600453
      memory:
        starts: 306
        goal: 252
        collision: 53
        spl: 245.23086178718702
    - seed: 74
      obstacles: 12
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 600110
      memory:
        starts: 310
        goal: 256
        collision: 53
        spl: 249.132800544808
    - seed: 75
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800361
      memory:
        starts: 314
        goal: 257
        collision: 56
        spl: 250.09280089123064
    - seed: 76
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200025
      memory:
        starts: 318
        goal: 261
        collision: 56
        spl: 254.00232347889795
    - seed: 77
      obstacles: 8
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200022
      memory:
        starts: 322
        goal: 265
        collision: 56
        spl: 258.00232347889795
    - seed: 78
      obstacles: 10
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 200197
      memory:
        starts: 326
        goal: 269
        collision: 56
        spl: 261.88095471876983
    - seed: 79
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400178
      memory:
        starts: 330
        goal: 272
        collision: 57
        spl: 264.85046567486444
    - seed: 80
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200050
      memory:
        starts: 334
        goal: 276
        collision: 57
        spl: 268.82366410524213
    - seed: 81
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 338
        goal: 279
        collision: 58
        spl: 271.76119653273673
    - seed: 82
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800256
      memory:
        starts: 342
        goal: 280
        collision: 61
        spl: 272.74829747484006
    - seed: 83
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800197
      memory:
        starts: 346
        goal: 282
        collision: 63
        spl: 274.65224192194864
    - seed: 84
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600072
      memory:
        starts: 350
        goal: 285
        collision: 64
        spl: 277.41885201642083
    - seed: 85
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 1
      steps: 200019
      memory:
        starts: 354
        goal: 297
        collision: 57
        spl: 289.91283051312087
    - seed: 86
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400119
      memory:
        starts: 358
        goal: 301
        collision: 57
        spl: 293.8746261456115
    - seed: 87
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600020
      memory:
        starts: 362
        goal: 304
        collision: 58
        spl: 296.71268603359573
    - seed: 88
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400039
      memory:
        starts: 366
        goal: 306
        collision: 60
        spl: 298.71268603359573
    - seed: 89
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600066
      memory:
        starts: 370
        goal: 308
        collision: 62
        spl: 300.679070366218
    - seed: 90
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 374
        goal: 312
        collision: 62
        spl: 304.3509111598254
    - seed: 91
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 378
        goal: 316
        collision: 62
        spl: 308.1959192985516
    - seed: 92
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200113
      memory:
        starts: 382
        goal: 319
        collision: 63
        spl: 311.1049372211769
    - seed: 93
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200004
      memory:
        starts: 386
        goal: 322
        collision: 64
        spl: 314.072900783005
    - seed: 94
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 200283
      memory:
        starts: 390
        goal: 326
        collision: 64
        spl: 318.04206803182683
    - seed: 95
      obstacles: 12
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 394
        goal: 330
        collision: 64
        spl: 322.04206803182683
    - seed: 96
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400051
      memory:
        starts: 398
        goal: 333
        collision: 65
        spl: 324.9330929506801
    - seed: 97
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400065
      memory:
        starts: 402
        goal: 337
        collision: 65
        spl: 328.76608054692514
    - seed: 98
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 406
        goal: 341
        collision: 65
        spl: 332.76608054692514
    - seed: 99
      obstacles: 9
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 410
        goal: 345
        collision: 65
        spl: 336.75765972569263
    - seed: 100
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 414
        goal: 349
        collision: 65
        spl: 340.5740799917345
    - seed: 101
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 418
        goal: 353
        collision: 65
        spl: 344.5740799917345
    - seed: 102
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600107
      memory:
        starts: 422
        goal: 355
        collision: 67
        spl: 346.4578559166545
    - seed: 103
      obstacles: 7
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400171
      memory:
        starts: 426
        goal: 358
        collision: 68
        spl: 349.2852755955757
    - seed: 104
      obstacles: 7
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 430
        goal: 362
        collision: 68
        spl: 353.25318586502885
    - seed: 105
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200000
      memory:
        starts: 434
        goal: 365
        collision: 69
        spl: 356.18900246599077
    - seed: 106
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 438
        goal: 369
        collision: 69
        spl: 360.1100074963055
    - seed: 107
      obstacles: 10
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200025
      memory:
        starts: 442
        goal: 373
        collision: 69
        spl: 363.9780729903726
    - seed: 108
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600146
      memory:
        starts: 446
        goal: 375
        collision: 71
        spl: 365.8392514079892
    - seed: 109
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800298
      memory:
        starts: 450
        goal: 376
        collision: 74
        spl: 366.7541656376954
    - seed: 110
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 454
        goal: 380
        collision: 74
        spl: 370.7241003393098
    - seed: 111
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200025
      memory:
        starts: 458
        goal: 383
        collision: 75
        spl: 373.7241003393098
    - seed: 112
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400011
      memory:
        starts: 462
        goal: 387
        collision: 75
        spl: 377.564625607101
    - seed: 113
      obstacles: 6
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 466
        goal: 391
        collision: 75
        spl: 381.56146696516873
    - seed: 114
      obstacles: 10
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 600315
      memory:
        starts: 470
        goal: 395
        collision: 75
        spl: 385.3842835043338
    - seed: 115
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600531
      memory:
        starts: 474
        goal: 398
        collision: 76
        spl: 388.2757355310698
    - seed: 116
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800020
      memory:
        starts: 478
        goal: 399
        collision: 79
        spl: 389.2500848447013
    - seed: 117
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400009
      memory:
        starts: 482
        goal: 402
        collision: 80
        spl: 392.14407673881044
    - seed: 118
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600287
      memory:
        starts: 486
        goal: 405
        collision: 81
        spl: 395.06005730230896
    - seed: 119
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400057
      memory:
        starts: 490
        goal: 409
        collision: 81
        spl: 398.94563656502316
    - seed: 120
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200028
      memory:
        starts: 494
        goal: 413
        collision: 81
        spl: 402.90724290983565
    passes:
    - pass: 2
      learned: 218
      kept: 2
      steps: 43613844
      memory:
        starts: 494
        goal: 422
        collision: 72
        spl: 406.40539927662553
    - pass: 3
      learned: 232
      kept: 0
      steps: 46416922
      memory:
        starts: 494
        goal: 422
        collision: 72
        spl: 406.40539927662553
    - pass: 4
      learned: 232
      kept: 0
      steps: 46418139
      memory:
        starts: 494
        goal: 422
        collision: 72
        spl: 406.40539927662553
    memory:
      starts: 494
      goal: 422
      collision: 72
      spl: 406.40539927662553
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
    deterministic_patience: 0
    max_run_steps: 3000000
  incremental:
    k_sigma: 1.0
    k_qo_length_unobstructed: 1.05
    k_qo_length_obstructed: 1.15
    enough_experience: 3
    limit_of_iterations: 2
    deterministic_patience: 20
    max_recovery_rounds: 10
    recovery_stops_when_stalled: true
    recovery_learns_stochastically: true
    reinit: restore_weights
    start_budget_includes_recovery: true
    keep_best_state: true
    revert_on: fewer_starts
    passes: 2
    obstructed_order: nearest_first
    max_start_steps: 20000
    max_run_steps: 5000000
generator:
  direct:
  - - 2.820462213106008
    - 0.48975374476636757
    - -0.9414948275707187
    - -1.7053834940592878
    - -0.7503342210506195
    - 1.060856383083441
  - - -0.46661510665921707
    - -0.01935835926288705
    - 0.8449086289781379
    - -0.20667588539484208
    - 0.45969597096561926
    - 0.10887938944441358
  hidden:
    principle: EH
    inputs: repulsion
    input:
    - - 0.0
      - 3.1290235812761096
      - 0.15993817996139248
      - -0.6817602583513488
      - -1.21593456412654
      - 0.0
    - - 0.0
      - -0.2057320590423577
      - -0.14571967021789972
      - -2.0627604034438516
      - 1.0602923813825476
      - 0.0
    - - 0.0
      - 0.15031017331705457
      - 0.8226406516762389
      - -4.16600653944033
      - 1.6939463223925795
      - 0.0
    - - 0.0
      - 3.263621315380711
      - 0.5288848064850153
      - 0.555699221034198
      - -3.031798055202661
      - 0.0
    - - 0.0
      - -2.8976107298239486
      - -0.761592711823129
      - 0.6130979009325208
      - 2.082742368561919
      - 0.0
    - - 0.0
      - -6.597807011293867
      - -0.2798517899602438
      - -3.754220683257263
      - 6.290713340170673
      - 0.0
    - - 0.0
      - -3.5174167366459272
      - -0.4407232590189595
      - -0.5305796509312126
      - 4.877408772852801
      - 0.0
    - - 0.0
      - -0.9933717514070428
      - -0.13715314068823825
      - -2.2058773823551685
      - 2.1485533856701715
      - 0.0
    output:
    - - 0.4894088697997705
      - 1.184516485047587
      - 0.44787660375134764
      - -0.42154922983024296
      - 0.990127452512404
      - 1.5922313256940102
      - -1.6825913851434693
      - -3.0871363753755396
    - - -0.3693036784176967
      - 1.1766629484754227
      - -0.14675197707106338
      - 0.02784523786466184
      - 0.6030651050479567
      - 0.2589768652238456
      - 1.1723912621572767
      - -0.08534569774882275
critic:
  hidden:
  - - 8.292555202448934
    - -5.71797613447718
    - -0.04448495849857516
    - 0.7196606109738117
    - -2.0841534567607733
    - -5.285859229008814
  - - -3.4424744962224034
    - -0.4352510304627123
    - 0.7855202505730515
    - 1.1172439204817586
    - 0.011218602949087695
    - -2.980424402320104
  - - -5.475700533093268
    - -0.3480432191533138
    - 0.12998812993072587
    - 1.1424892952012162
    - 0.8446010261149255
    - -3.7942174415920187
  - - 6.611328010464882
    - -4.641726314347712
    - 3.6842730876257495
    - 2.451718168876243
    - -5.2829760407988156
    - -7.488539406512388
  output:
  - 3.3120449867526425
  - 0.3735788397067265
  - -1.3911845915882277
  - -5.6061734262745935
  - 0.13145463469016574
