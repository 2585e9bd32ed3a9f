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
    phase1_steps: 581138
    total_steps: 137700039
    hidden_units: 8
    candidates: 4
    workspaces:
    - seed: 0
      obstacles: 3
      starts: 14
      obstructed: 6
      learned: 4
      kept: 1
      steps: 494270
      memory:
        starts: 14
        goal: 14
        collision: 0
        spl: 13.101862311489139
    - seed: 1
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 123905
      memory:
        starts: 18
        goal: 18
        collision: 0
        spl: 16.571276836508783
    - seed: 2
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 1
      steps: 594584
      memory:
        starts: 22
        goal: 20
        collision: 2
        spl: 19.15988798269753
    - seed: 3
      obstacles: 6
      starts: 4
      obstructed: 2
      learned: 4
      kept: 3
      steps: 664666
      memory:
        starts: 26
        goal: 25
        collision: 0
        spl: 22.394621649212123
    - seed: 4
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 2
      kept: 1
      steps: 349208
      memory:
        starts: 30
        goal: 29
        collision: 1
        spl: 26.805561838252157
    - seed: 5
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 4
      kept: 1
      steps: 704262
      memory:
        starts: 34
        goal: 31
        collision: 3
        spl: 28.721312346578813
    - seed: 6
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 38
        goal: 35
        collision: 3
        spl: 32.693280859136934
    - seed: 7
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 42
        goal: 39
        collision: 3
        spl: 36.438015213074216
    - seed: 8
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200165
      memory:
        starts: 46
        goal: 42
        collision: 4
        spl: 39.42732907492151
    - seed: 9
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 339750
      memory:
        starts: 50
        goal: 46
        collision: 4
        spl: 43.0390785313251
    - seed: 10
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400018
      memory:
        starts: 54
        goal: 49
        collision: 5
        spl: 45.84372816303589
    - seed: 11
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 1
      steps: 562604
      memory:
        starts: 58
        goal: 50
        collision: 2
        spl: 48.34684249587505
    - seed: 12
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400049
      memory:
        starts: 62
        goal: 54
        collision: 2
        spl: 52.12434253487013
    - seed: 13
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 2
      kept: 1
      steps: 370485
      memory:
        starts: 66
        goal: 60
        collision: 2
        spl: 57.342529653610974
    - seed: 14
      obstacles: 4
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 390716
      memory:
        starts: 70
        goal: 64
        collision: 2
        spl: 60.902498147904424
    - seed: 15
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 74
        goal: 68
        collision: 2
        spl: 64.86289093386935
    - seed: 16
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400397
      memory:
        starts: 78
        goal: 71
        collision: 2
        spl: 67.5407295363807
    - seed: 17
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 296032
      memory:
        starts: 82
        goal: 75
        collision: 2
        spl: 71.49120000807429
    - seed: 18
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200030
      memory:
        starts: 86
        goal: 79
        collision: 2
        spl: 75.39795672855621
    - seed: 19
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200239
      memory:
        starts: 90
        goal: 83
        collision: 2
        spl: 79.38914979463937
    - seed: 20
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600098
      memory:
        starts: 94
        goal: 87
        collision: 2
        spl: 82.66736873584226
    - seed: 21
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600196
      memory:
        starts: 98
        goal: 90
        collision: 3
        spl: 85.54083196928057
    - seed: 22
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800338
      memory:
        starts: 102
        goal: 94
        collision: 3
        spl: 88.89470691504339
    - seed: 23
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 106
        goal: 98
        collision: 3
        spl: 92.81346604311418
    - seed: 24
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 110
        goal: 102
        collision: 3
        spl: 96.81346604311418
    - seed: 25
      obstacles: 5
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400166
      memory:
        starts: 114
        goal: 104
        collision: 3
        spl: 98.78068940964934
    - seed: 26
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 118
        goal: 108
        collision: 3
        spl: 102.750679226646
    - seed: 27
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600336
      memory:
        starts: 122
        goal: 110
        collision: 4
        spl: 104.28024998935427
    - seed: 28
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 126
        goal: 114
        collision: 4
        spl: 108.23685066698263
    - seed: 29
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 130
        goal: 118
        collision: 4
        spl: 112.03008938652374
    - seed: 30
      obstacles: 8
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 134
        goal: 122
        collision: 4
        spl: 116.03008938652374
    - seed: 31
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400082
      memory:
        starts: 138
        goal: 125
        collision: 5
        spl: 118.9968328578629
    - seed: 32
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 142
        goal: 129
        collision: 5
        spl: 122.9968328578629
    - seed: 33
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 146
        goal: 133
        collision: 5
        spl: 126.9968328578629
    - seed: 34
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600055
      memory:
        starts: 150
        goal: 136
        collision: 6
        spl: 129.60361618584696
    - seed: 35
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400119
      memory:
        starts: 154
        goal: 139
        collision: 7
        spl: 132.3591621843474
    - seed: 36
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200004
      memory:
        starts: 158
        goal: 142
        collision: 8
        spl: 135.3442658667002
    - seed: 37
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 394060
      memory:
        starts: 162
        goal: 146
        collision: 8
        spl: 139.29471001722612
    - seed: 38
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600066
      memory:
        starts: 166
        goal: 149
        collision: 9
        spl: 142.1515656264363
    - seed: 39
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 170
        goal: 153
        collision: 9
        spl: 146.1515656264363
    - seed: 40
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 174
        goal: 157
        collision: 9
        spl: 150.12755599727512
    - seed: 41
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600365
      memory:
        starts: 178
        goal: 161
        collision: 9
        spl: 153.45197898759105
    - seed: 42
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 4
      kept: 1
      steps: 799343
      memory:
        starts: 182
        goal: 162
        collision: 9
        spl: 155.52146178250337
    - seed: 43
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 186
        goal: 166
        collision: 9
        spl: 159.4264073509882
    - seed: 44
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800055
      memory:
        starts: 190
        goal: 169
        collision: 9
        spl: 162.3547285293151
    - seed: 45
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 194
        goal: 173
        collision: 9
        spl: 166.25790046334714
    - seed: 46
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 198
        goal: 177
        collision: 9
        spl: 170.16005619389983
    - seed: 47
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400298
      memory:
        starts: 202
        goal: 180
        collision: 10
        spl: 172.99407146241978
    - seed: 48
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600080
      memory:
        starts: 206
        goal: 181
        collision: 11
        spl: 173.99407146241978
    - seed: 49
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 210
        goal: 185
        collision: 11
        spl: 177.5796428573829
    - seed: 50
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400078
      memory:
        starts: 214
        goal: 188
        collision: 12
        spl: 180.35851716054967
    - seed: 51
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200016
      memory:
        starts: 218
        goal: 191
        collision: 12
        spl: 183.25806397638047
    - seed: 52
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600046
      memory:
        starts: 222
        goal: 194
        collision: 12
        spl: 186.10235596216327
    - seed: 53
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400450
      memory:
        starts: 226
        goal: 197
        collision: 13
        spl: 189.10235596216327
    - seed: 54
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600063
      memory:
        starts: 230
        goal: 199
        collision: 13
        spl: 190.97585629435716
    - seed: 55
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200122
      memory:
        starts: 234
        goal: 202
        collision: 14
        spl: 193.97585629435716
    - seed: 56
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400022
      memory:
        starts: 238
        goal: 205
        collision: 15
        spl: 196.85912074141086
    - seed: 57
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400059
      memory:
        starts: 242
        goal: 207
        collision: 15
        spl: 198.85912074141086
    - seed: 58
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 246
        goal: 211
        collision: 15
        spl: 202.81518160010413
    - seed: 59
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200019
      memory:
        starts: 250
        goal: 215
        collision: 15
        spl: 206.74406488889122
    - seed: 60
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400037
      memory:
        starts: 254
        goal: 218
        collision: 16
        spl: 209.74406488889122
    - seed: 61
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 258
        goal: 222
        collision: 16
        spl: 213.7174890451555
    - seed: 62
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 1
      steps: 592286
      memory:
        starts: 262
        goal: 235
        collision: 20
        spl: 220.73751118795036
    - seed: 63
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200008
      memory:
        starts: 266
        goal: 239
        collision: 20
        spl: 224.4237999326389
    - seed: 64
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200018
      memory:
        starts: 270
        goal: 243
        collision: 20
        spl: 228.02254199599955
    - seed: 65
      obstacles: 3
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600126
      memory:
        starts: 274
        goal: 247
        collision: 20
        spl: 231.92395330922514
    - seed: 66
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600467
      memory:
        starts: 278
        goal: 248
        collision: 23
        spl: 232.92395330922514
    - seed: 67
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600157
      memory:
        starts: 282
        goal: 250
        collision: 25
        spl: 234.6161326104695
    - seed: 68
      obstacles: 4
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 286
        goal: 254
        collision: 25
        spl: 238.61308649319204
    - seed: 69
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 800539
      memory:
        starts: 290
        goal: 258
        collision: 25
        spl: 242.17657020846633
    - seed: 70
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400325
      memory:
        starts: 294
        goal: 261
        collision: 26
        spl: 245.0798009667327
    - seed: 71
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 298
        goal: 265
        collision: 26
        spl: 249.06027124878835
    - seed: 72
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200029
      memory:
        starts: 302
        goal: 268
        collision: 27
        spl: 252.05740944024183
    - seed: 73
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200018
      memory:
        starts: 306
        goal: 272
        collision: 27
        spl: 255.85602419936907
    - seed: 74
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200019
      memory:
        starts: 310
        goal: 276
        collision: 27
        spl: 259.6033899204967
    - seed: 75
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400402
      memory:
        starts: 314
        goal: 279
        collision: 28
        spl: 262.31088861209884
    - seed: 76
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 318
        goal: 283
        collision: 28
        spl: 266.2814429396525
    - seed: 77
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200143
      memory:
        starts: 322
        goal: 287
        collision: 28
        spl: 270.25747844906033
    - seed: 78
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800638
      memory:
        starts: 326
        goal: 288
        collision: 31
        spl: 271.1779119270113
    - seed: 79
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400054
      memory:
        starts: 330
        goal: 291
        collision: 32
        spl: 274.1718011304809
    - seed: 80
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600088
      memory:
        starts: 334
        goal: 293
        collision: 33
        spl: 276.1637773667719
    - seed: 81
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200075
      memory:
        starts: 338
        goal: 297
        collision: 33
        spl: 280.1017133079068
    - seed: 82
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800203
      memory:
        starts: 342
        goal: 300
        collision: 33
        spl: 282.57296719708455
    - seed: 83
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200192
      memory:
        starts: 346
        goal: 303
        collision: 33
        spl: 285.4995974681688
    - seed: 84
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600227
      memory:
        starts: 350
        goal: 306
        collision: 34
        spl: 288.2148134987791
    - seed: 85
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 354
        goal: 310
        collision: 34
        spl: 292.12696424764465
    - seed: 86
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400030
      memory:
        starts: 358
        goal: 314
        collision: 34
        spl: 295.7677963896624
    - seed: 87
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800150
      memory:
        starts: 362
        goal: 317
        collision: 34
        spl: 298.55966836091216
    - seed: 88
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 366
        goal: 321
        collision: 34
        spl: 302.55966836091216
    - seed: 89
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200096
      memory:
        starts: 370
        goal: 324
        collision: 35
        spl: 305.46910957066154
    - seed: 90
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600345
      memory:
        starts: 374
        goal: 328
        collision: 35
        spl: 309.24847147185704
    - seed: 91
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 378
        goal: 332
        collision: 35
        spl: 313.24847147185704
    - seed: 92
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 382
        goal: 336
        collision: 35
        spl: 317.2223233170059
    - seed: 93
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 4
      kept: 1
      steps: 800078
      memory:
        starts: 386
        goal: 339
        collision: 21
        spl: 325.4026037556428
    - seed: 94
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 390
        goal: 343
        collision: 21
        spl: 329.22400023488956
    - seed: 95
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800093
      memory:
        starts: 394
        goal: 346
        collision: 22
        spl: 332.15718771093395
    - seed: 96
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200001
      memory:
        starts: 398
        goal: 349
        collision: 23
        spl: 335.15718771093395
    - seed: 97
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 402
        goal: 353
        collision: 23
        spl: 339.10753883424877
    - seed: 98
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600484
      memory:
        starts: 406
        goal: 357
        collision: 23
        spl: 342.97199362645677
    - seed: 99
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400084
      memory:
        starts: 410
        goal: 361
        collision: 23
        spl: 346.62879332483186
    - seed: 100
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400109
      memory:
        starts: 414
        goal: 363
        collision: 23
        spl: 348.62879332483186
    - seed: 101
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400021
      memory:
        starts: 418
        goal: 367
        collision: 23
        spl: 352.5182213558048
    - seed: 102
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 422
        goal: 371
        collision: 23
        spl: 356.48854767558885
    - seed: 103
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 426
        goal: 375
        collision: 23
        spl: 360.4426809194434
    - seed: 104
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 430
        goal: 378
        collision: 24
        spl: 363.43793475122357
    - seed: 105
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200070
      memory:
        starts: 434
        goal: 382
        collision: 24
        spl: 367.31097135460396
    - seed: 106
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200031
      memory:
        starts: 438
        goal: 385
        collision: 24
        spl: 370.2621333004513
    - seed: 107
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200212
      memory:
        starts: 442
        goal: 389
        collision: 24
        spl: 374.2296604511064
    - seed: 108
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400057
      memory:
        starts: 446
        goal: 393
        collision: 24
        spl: 377.8801044823417
    - seed: 109
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400051
      memory:
        starts: 450
        goal: 397
        collision: 24
        spl: 381.433009360943
    - seed: 110
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 454
        goal: 401
        collision: 24
        spl: 385.433009360943
    - seed: 111
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400033
      memory:
        starts: 458
        goal: 404
        collision: 25
        spl: 388.20034035665975
    - seed: 112
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 462
        goal: 408
        collision: 25
        spl: 392.1496938080123
    - seed: 113
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 466
        goal: 412
        collision: 25
        spl: 396.1119221602809
    - seed: 114
      obstacles: 11
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 400084
      memory:
        starts: 470
        goal: 416
        collision: 25
        spl: 400.0158094737798
    - seed: 115
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200080
      memory:
        starts: 474
        goal: 419
        collision: 25
        spl: 403.0158094737798
    - seed: 116
      obstacles: 4
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600447
      memory:
        starts: 478
        goal: 420
        collision: 25
        spl: 403.96686913913834
    - seed: 117
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200015
      memory:
        starts: 482
        goal: 423
        collision: 25
        spl: 406.94397978201215
    - seed: 118
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200041
      memory:
        starts: 486
        goal: 426
        collision: 25
        spl: 409.7761043995563
    - seed: 119
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200055
      memory:
        starts: 490
        goal: 429
        collision: 25
        spl: 412.7761043995563
    - seed: 120
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 494
        goal: 433
        collision: 25
        spl: 416.7410769094776
    passes:
    - pass: 2
      learned: 177
      kept: 1
      steps: 35413139
      memory:
        starts: 494
        goal: 444
        collision: 23
        spl: 424.6229147509446
    - pass: 3
      learned: 161
      kept: 1
      steps: 32210604
      memory:
        starts: 494
        goal: 443
        collision: 23
        spl: 431.6038810555603
    - pass: 4
      learned: 155
      kept: 0
      steps: 31008444
      memory:
        starts: 494
        goal: 443
        collision: 23
        spl: 431.6038810555603
    memory:
      starts: 494
      goal: 485
      collision: 8
      spl: 469.68136415977614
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
    encoding: free_ahead
    step_over_clearance: 0.6
    slide_at_edge: true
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
    escape:
      patience: 8
      min_progress: 0.05
      standoff: 0.25
      step: 0.2
      max_follow: 120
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
  - - 5.928741015961655
    - -3.79796809575632
    - -0.1188555699615476
    - -2.2857148451859826
    - -1.2223032943056564
    - 0.01164137738721642
  - - 1.2653767373356812
    - 0.5987436126869133
    - -1.601204475852649
    - 0.3067650839945554
    - 1.9875514250801207
    - -1.085856403749155
  hidden:
    principle: EH
    inputs: repulsion
    input:
    - - 0.0
      - -1.447807769420945
      - -0.1618942663352647
      - 0.020786492827049696
      - 0.37095902266818065
      - 0.0
    - - 0.0
      - 6.471104381723973
      - 0.019043965966078186
      - -6.185331643554351
      - 3.670010455972375
      - 0.0
    - - 0.0
      - 4.704807180632898
      - -0.5780081152235642
      - -0.6486163538960755
      - -1.257067986230071
      - 0.0
    - - 0.0
      - 4.495594014788699
      - 0.1651644235871634
      - -0.8584329996017543
      - -1.4823043651733097
      - 0.0
    - - 0.0
      - -0.4517268471023894
      - -0.37048604508421096
      - 2.1941593407350197
      - -0.6662782727242594
      - 0.0
    - - 0.0
      - 3.2601452168989042
      - 1.1083122312493412
      - -0.7664734918846842
      - -0.8278401842718114
      - 0.0
    - - 0.0
      - 4.278672300489648
      - -2.7299435021666536
      - 1.0925017280131486
      - 1.203992981005745
      - 0.0
    - - 0.0
      - -1.4007134348428403
      - -1.7933241838001655
      - -1.6903650837636761
      - 5.190852515633974
      - 0.0
    output:
    - - -1.9372422905756257
      - 3.9280102999026454
      - -1.0149881650938726
      - 3.750974601613902
      - 2.6808484176597873
      - -0.6913326479422441
      - -1.1871336296266564
      - -1.648579138092588
    - - -0.02502771179094306
      - -0.5732656682110024
      - 1.023878399930722
      - -1.1253654409033136
      - -1.2143595426603406
      - 2.4812769868969196
      - -2.8989420464382607
      - 1.3768485216646684
critic:
  hidden:
  - - 18.390131019124183
    - -0.6081065974039788
    - -0.03862122620955789
    - -3.8764758519161284
    - 4.354362278709338
    - -5.833231250966832
  - - 2.135973688672661
    - 1.6164431300000595
    - -5.77383398264104
    - -5.499896380821327
    - -3.115255625565072
    - 6.210447594142735
  - - 9.951348223094742
    - 2.1374590781961658
    - 2.820676894282967
    - -4.905240540133972
    - -6.229238387919128
    - -8.755121334834895
  - - -5.759700535022781
    - 1.9982309292332219
    - -4.556868313589509
    - -1.751442519819795
    - -2.6682318090273833
    - -4.533885086694012
  output:
  - -0.1717494258740429
  - 5.344450169986735
  - 4.527545998945609
  - -3.4722288109296686
  - -4.440600997462539
