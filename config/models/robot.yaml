format: reflex-nav-model
format_version: 1
version: 4,5
seed: 1
training:
  command: reflex-nav train --curriculum config/curriculum/robot.yaml --out config/models/robot.yaml
  workspace: curriculum config/curriculum/robot.yaml
  kind: curriculum
  curriculum:
    workspace_seeds:
    - 1
    - 120
    phase1_steps: 939132
    total_steps: 192449125
    hidden_units: 8
    candidates: 4
    workspaces:
    - seed: 0
      obstacles: 3
      starts: 14
      obstructed: 6
      learned: 4
      kept: 2
      steps: 579397
      memory:
        starts: 14
        goal: 14
        collision: 0
        spl: 13.335918699426026
    - seed: 1
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400040
      memory:
        starts: 18
        goal: 17
        collision: 1
        spl: 16.161790854628354
    - seed: 2
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 3
      kept: 1
      steps: 551114
      memory:
        starts: 22
        goal: 20
        collision: 2
        spl: 18.04575541876677
    - seed: 3
      obstacles: 6
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 687443
      memory:
        starts: 26
        goal: 23
        collision: 3
        spl: 20.794177777042822
    - seed: 4
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 624323
      memory:
        starts: 30
        goal: 26
        collision: 4
        spl: 23.094645188958967
    - seed: 5
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 4
      kept: 1
      steps: 792836
      memory:
        starts: 34
        goal: 27
        collision: 4
        spl: 23.502280178768757
    - seed: 6
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 80740
      memory:
        starts: 38
        goal: 31
        collision: 4
        spl: 27.331973735466043
    - seed: 7
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 1
      steps: 127369
      memory:
        starts: 42
        goal: 37
        collision: 5
        spl: 34.01823653068447
    - seed: 8
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 3
      kept: 2
      steps: 572414
      memory:
        starts: 46
        goal: 44
        collision: 2
        spl: 40.19956703151233
    - seed: 9
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 513798
      memory:
        starts: 50
        goal: 48
        collision: 2
        spl: 43.810801965656246
    - seed: 10
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 537837
      memory:
        starts: 54
        goal: 51
        collision: 3
        spl: 46.5759206672682
    - seed: 11
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 4
      kept: 1
      steps: 632394
      memory:
        starts: 58
        goal: 55
        collision: 3
        spl: 51.28558160263135
    - seed: 12
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 62
        goal: 58
        collision: 4
        spl: 54.28558160263135
    - seed: 13
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400533
      memory:
        starts: 66
        goal: 62
        collision: 4
        spl: 57.96333858788545
    - seed: 14
      obstacles: 4
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600175
      memory:
        starts: 70
        goal: 66
        collision: 4
        spl: 61.302384058999415
    - seed: 15
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 74
        goal: 70
        collision: 4
        spl: 65.22602366489883
    - seed: 16
      obstacles: 12
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400185
      memory:
        starts: 78
        goal: 73
        collision: 5
        spl: 67.91299500930552
    - seed: 17
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600155
      memory:
        starts: 82
        goal: 77
        collision: 5
        spl: 71.65997840888797
    - seed: 18
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 171873
      memory:
        starts: 86
        goal: 81
        collision: 5
        spl: 75.39722899984959
    - seed: 19
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 370679
      memory:
        starts: 90
        goal: 85
        collision: 5
        spl: 79.18299456991566
    - seed: 20
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600531
      memory:
        starts: 94
        goal: 88
        collision: 6
        spl: 81.78783744359036
    - seed: 21
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600072
      memory:
        starts: 98
        goal: 92
        collision: 6
        spl: 85.45685740442211
    - seed: 22
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600048
      memory:
        starts: 102
        goal: 95
        collision: 7
        spl: 88.07001290158793
    - seed: 23
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 800092
      memory:
        starts: 106
        goal: 99
        collision: 7
        spl: 91.7181196337822
    - seed: 24
      obstacles: 3
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 110
        goal: 103
        collision: 7
        spl: 95.7181196337822
    - seed: 25
      obstacles: 5
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600033
      memory:
        starts: 114
        goal: 106
        collision: 8
        spl: 98.44876253141678
    - seed: 26
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 1
      steps: 200013
      memory:
        starts: 118
        goal: 109
        collision: 8
        spl: 102.27064243563105
    - seed: 27
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600064
      memory:
        starts: 122
        goal: 111
        collision: 10
        spl: 104.13943485048428
    - seed: 28
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 2
      kept: 1
      steps: 396624
      memory:
        starts: 126
        goal: 112
        collision: 6
        spl: 105.63565696576198
    - seed: 29
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 130
        goal: 116
        collision: 6
        spl: 109.51173670738706
    - seed: 30
      obstacles: 8
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 134
        goal: 120
        collision: 6
        spl: 113.50507465638445
    - seed: 31
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600154
      memory:
        starts: 138
        goal: 124
        collision: 6
        spl: 117.22560338293383
    - seed: 32
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400300
      memory:
        starts: 142
        goal: 128
        collision: 6
        spl: 121.01667652701663
    - seed: 33
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 146
        goal: 132
        collision: 6
        spl: 125.01667652701663
    - seed: 34
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400512
      memory:
        starts: 150
        goal: 135
        collision: 6
        spl: 127.84445731204079
    - seed: 35
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 2
      kept: 1
      steps: 400181
      memory:
        starts: 154
        goal: 144
        collision: 5
        spl: 134.5686798512849
    - seed: 36
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800061
      memory:
        starts: 158
        goal: 148
        collision: 5
        spl: 137.73955666954322
    - seed: 37
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600477
      memory:
        starts: 162
        goal: 152
        collision: 5
        spl: 141.4986361145563
    - seed: 38
      obstacles: 12
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600726
      memory:
        starts: 166
        goal: 155
        collision: 5
        spl: 144.4170229877277
    - seed: 39
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 3
      kept: 0
      steps: 502379
      memory:
        starts: 170
        goal: 159
        collision: 5
        spl: 148.26571877549628
    - seed: 40
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600158
      memory:
        starts: 174
        goal: 163
        collision: 5
        spl: 151.85734447990748
    - seed: 41
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600071
      memory:
        starts: 178
        goal: 165
        collision: 7
        spl: 153.61639122966807
    - seed: 42
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600101
      memory:
        starts: 182
        goal: 169
        collision: 7
        spl: 157.3350005870364
    - seed: 43
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 350499
      memory:
        starts: 186
        goal: 173
        collision: 7
        spl: 161.14420794095216
    - seed: 44
      obstacles: 7
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800136
      memory:
        starts: 190
        goal: 177
        collision: 7
        spl: 164.4446331394858
    - seed: 45
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400380
      memory:
        starts: 194
        goal: 181
        collision: 7
        spl: 168.21754259750045
    - seed: 46
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 198
        goal: 185
        collision: 7
        spl: 172.1698651129038
    - seed: 47
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 2
      kept: 0
      steps: 400419
      memory:
        starts: 202
        goal: 187
        collision: 8
        spl: 174.14289019492338
    - seed: 48
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800211
      memory:
        starts: 206
        goal: 189
        collision: 9
        spl: 175.70936099331647
    - seed: 49
      obstacles: 8
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400116
      memory:
        starts: 210
        goal: 193
        collision: 9
        spl: 179.31409912335292
    - seed: 50
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600060
      memory:
        starts: 214
        goal: 197
        collision: 9
        spl: 182.91120422620273
    - seed: 51
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 218
        goal: 201
        collision: 9
        spl: 186.75862869593362
    - seed: 52
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 800513
      memory:
        starts: 222
        goal: 204
        collision: 9
        spl: 189.55904888092678
    - seed: 53
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400022
      memory:
        starts: 226
        goal: 208
        collision: 9
        spl: 193.29177425801953
    - seed: 54
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600279
      memory:
        starts: 230
        goal: 210
        collision: 11
        spl: 195.05713366782493
    - seed: 55
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 234
        goal: 214
        collision: 11
        spl: 199.00467956882164
    - seed: 56
      obstacles: 7
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400130
      memory:
        starts: 238
        goal: 216
        collision: 13
        spl: 201.00280753261708
    - seed: 57
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600043
      memory:
        starts: 242
        goal: 219
        collision: 14
        spl: 203.7472375148322
    - seed: 58
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200238
      memory:
        starts: 246
        goal: 223
        collision: 14
        spl: 207.53593530225305
    - seed: 59
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 2
      kept: 0
      steps: 400103
      memory:
        starts: 250
        goal: 227
        collision: 14
        spl: 211.32929928271702
    - seed: 60
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200027
      memory:
        starts: 254
        goal: 231
        collision: 14
        spl: 214.9924754656566
    - seed: 61
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 1
      kept: 1
      steps: 200005
      memory:
        starts: 258
        goal: 237
        collision: 11
        spl: 221.9598162905967
    - seed: 62
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600425
      memory:
        starts: 262
        goal: 239
        collision: 13
        spl: 223.90725610234472
    - seed: 63
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400083
      memory:
        starts: 266
        goal: 242
        collision: 13
        spl: 226.79330459869414
    - seed: 64
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200053
      memory:
        starts: 270
        goal: 246
        collision: 13
        spl: 230.51098333104002
    - seed: 65
      obstacles: 3
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200021
      memory:
        starts: 274
        goal: 250
        collision: 13
        spl: 234.35830805309482
    - seed: 66
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800056
      memory:
        starts: 278
        goal: 251
        collision: 14
        spl: 235.25957178957447
    - seed: 67
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800255
      memory:
        starts: 282
        goal: 254
        collision: 14
        spl: 237.83524112940526
    - seed: 68
      obstacles: 4
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 286
        goal: 258
        collision: 14
        spl: 241.6962690842468
    - seed: 69
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 3
      kept: 0
      steps: 600082
      memory:
        starts: 290
        goal: 261
        collision: 14
        spl: 244.5328489498317
    - seed: 70
      obstacles: 5
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 294
        goal: 265
        collision: 14
        spl: 248.3905002440102
    - seed: 71
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 298
        goal: 269
        collision: 14
        spl: 252.35889473879197
    - seed: 72
      obstacles: 11
      starts: 4
      obstructed: 3
      learned: 3
      kept: 1
      steps: 553014
      memory:
        starts: 302
        goal: 273
        collision: 15
        spl: 260.7852407890711
    - seed: 73
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 306
        goal: 276
        collision: 16
        spl: 263.74298464892246
    - seed: 74
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400398
      memory:
        starts: 310
        goal: 280
        collision: 16
        spl: 267.51559773216303
    - seed: 75
      obstacles: 6
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200021
      memory:
        starts: 314
        goal: 283
        collision: 16
        spl: 270.415379908553
    - seed: 76
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 318
        goal: 287
        collision: 16
        spl: 274.3030857412235
    - seed: 77
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200017
      memory:
        starts: 322
        goal: 291
        collision: 16
        spl: 278.2460107470532
    - seed: 78
      obstacles: 9
      starts: 4
      obstructed: 4
      learned: 1
      kept: 0
      steps: 200292
      memory:
        starts: 326
        goal: 295
        collision: 16
        spl: 281.8188616708907
    - seed: 79
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400090
      memory:
        starts: 330
        goal: 299
        collision: 16
        spl: 285.7422777068116
    - seed: 80
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200036
      memory:
        starts: 334
        goal: 303
        collision: 16
        spl: 289.4851470801063
    - seed: 81
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 338
        goal: 307
        collision: 16
        spl: 293.40782145570546
    - seed: 82
      obstacles: 10
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600649
      memory:
        starts: 342
        goal: 308
        collision: 19
        spl: 294.3628201559439
    - seed: 83
      obstacles: 11
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800936
      memory:
        starts: 346
        goal: 312
        collision: 19
        spl: 297.98439777308135
    - seed: 84
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800076
      memory:
        starts: 350
        goal: 316
        collision: 19
        spl: 301.2834729615427
    - seed: 85
      obstacles: 4
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 354
        goal: 320
        collision: 19
        spl: 305.2070133162234
    - seed: 86
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400033
      memory:
        starts: 358
        goal: 324
        collision: 19
        spl: 308.95341933261744
    - seed: 87
      obstacles: 9
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400318
      memory:
        starts: 362
        goal: 327
        collision: 19
        spl: 311.78065088768096
    - seed: 88
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 366
        goal: 331
        collision: 19
        spl: 315.78065088768096
    - seed: 89
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 370
        goal: 335
        collision: 19
        spl: 319.6028807510223
    - seed: 90
      obstacles: 12
      starts: 4
      obstructed: 3
      learned: 4
      kept: 0
      steps: 800221
      memory:
        starts: 374
        goal: 339
        collision: 19
        spl: 323.21940340383685
    - seed: 91
      obstacles: 4
      starts: 4
      obstructed: 0
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 378
        goal: 343
        collision: 19
        spl: 327.1986357450465
    - seed: 92
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400393
      memory:
        starts: 382
        goal: 347
        collision: 19
        spl: 331.1584348283083
    - seed: 93
      obstacles: 11
      starts: 4
      obstructed: 4
      learned: 4
      kept: 0
      steps: 800346
      memory:
        starts: 386
        goal: 349
        collision: 19
        spl: 332.91076457860305
    - seed: 94
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 390
        goal: 353
        collision: 19
        spl: 336.91076457860305
    - seed: 95
      obstacles: 8
      starts: 4
      obstructed: 2
      learned: 2
      kept: 0
      steps: 400053
      memory:
        starts: 394
        goal: 356
        collision: 19
        spl: 339.80188828356427
    - seed: 96
      obstacles: 11
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 398
        goal: 359
        collision: 19
        spl: 342.7666580869345
    - seed: 97
      obstacles: 3
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 402
        goal: 362
        collision: 20
        spl: 345.7666580869345
    - seed: 98
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 4
      kept: 0
      steps: 800802
      memory:
        starts: 406
        goal: 365
        collision: 21
        spl: 348.500407049092
    - seed: 99
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400981
      memory:
        starts: 410
        goal: 368
        collision: 21
        spl: 351.2968246456054
    - seed: 100
      obstacles: 3
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 414
        goal: 372
        collision: 21
        spl: 355.2343403020625
    - seed: 101
      obstacles: 4
      starts: 4
      obstructed: 2
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 418
        goal: 376
        collision: 21
        spl: 359.1674765991584
    - seed: 102
      obstacles: 9
      starts: 4
      obstructed: 2
      learned: 3
      kept: 0
      steps: 600087
      memory:
        starts: 422
        goal: 380
        collision: 21
        spl: 362.81866335670367
    - seed: 103
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 426
        goal: 384
        collision: 21
        spl: 366.68342584366377
    - seed: 104
      obstacles: 7
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200030
      memory:
        starts: 430
        goal: 388
        collision: 21
        spl: 370.60905134160043
    - seed: 105
      obstacles: 9
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 434
        goal: 392
        collision: 21
        spl: 374.53773119128766
    - seed: 106
      obstacles: 6
      starts: 4
      obstructed: 3
      learned: 2
      kept: 0
      steps: 400083
      memory:
        starts: 438
        goal: 396
        collision: 21
        spl: 378.30780185178804
    - seed: 107
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200021
      memory:
        starts: 442
        goal: 400
        collision: 21
        spl: 382.1072935152447
    - seed: 108
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 800089
      memory:
        starts: 446
        goal: 404
        collision: 21
        spl: 385.8556418467076
    - seed: 109
      obstacles: 5
      starts: 4
      obstructed: 3
      learned: 1
      kept: 0
      steps: 200030
      memory:
        starts: 450
        goal: 408
        collision: 21
        spl: 389.57253408517965
    - seed: 110
      obstacles: 5
      starts: 4
      obstructed: 0
      learned: 1
      kept: 0
      steps: 200023
      memory:
        starts: 454
        goal: 412
        collision: 21
        spl: 393.5559286288434
    - seed: 111
      obstacles: 10
      starts: 4
      obstructed: 3
      learned: 3
      kept: 0
      steps: 600460
      memory:
        starts: 458
        goal: 414
        collision: 21
        spl: 395.3194919977505
    - seed: 112
      obstacles: 3
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 462
        goal: 418
        collision: 21
        spl: 399.2040719622362
    - seed: 113
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 466
        goal: 422
        collision: 21
        spl: 403.04118117985627
    - seed: 114
      obstacles: 11
      starts: 4
      obstructed: 0
      learned: 2
      kept: 0
      steps: 400034
      memory:
        starts: 470
        goal: 426
        collision: 21
        spl: 406.85836380229836
    - seed: 115
      obstacles: 12
      starts: 4
      obstructed: 1
      learned: 4
      kept: 0
      steps: 800100
      memory:
        starts: 474
        goal: 430
        collision: 21
        spl: 410.60755645579815
    - seed: 116
      obstacles: 4
      starts: 4
      obstructed: 4
      learned: 3
      kept: 0
      steps: 600078
      memory:
        starts: 478
        goal: 432
        collision: 21
        spl: 412.4200202706049
    - seed: 117
      obstacles: 5
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 482
        goal: 436
        collision: 21
        spl: 416.3532911563103
    - seed: 118
      obstacles: 8
      starts: 4
      obstructed: 4
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 486
        goal: 440
        collision: 21
        spl: 420.25103606060003
    - seed: 119
      obstacles: 10
      starts: 4
      obstructed: 2
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 490
        goal: 444
        collision: 21
        spl: 424.2483906359496
    - seed: 120
      obstacles: 6
      starts: 4
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 494
        goal: 448
        collision: 21
        spl: 428.1704021549612
    - seed: 2100000
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200417
      memory:
        starts: 495
        goal: 449
        collision: 21
        spl: 429.04106066904455
    - seed: 3100000
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200768
      memory:
        starts: 496
        goal: 449
        collision: 22
        spl: 429.04106066904455
    - seed: 2100001
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200026
      memory:
        starts: 497
        goal: 449
        collision: 23
        spl: 429.04106066904455
    - seed: 3100001
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 498
        goal: 450
        collision: 23
        spl: 430.0011799784939
    - seed: 2100002
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200016
      memory:
        starts: 499
        goal: 451
        collision: 23
        spl: 430.83974482919916
    - seed: 3100002
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 500
        goal: 452
        collision: 23
        spl: 431.7817861132193
    - seed: 2100003
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200019
      memory:
        starts: 501
        goal: 453
        collision: 23
        spl: 432.4557489690124
    - seed: 3100003
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 502
        goal: 454
        collision: 23
        spl: 433.3778501360221
    - seed: 2100004
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 503
        goal: 455
        collision: 23
        spl: 434.1939059097943
    - seed: 3100004
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 504
        goal: 455
        collision: 24
        spl: 434.1939059097943
    - seed: 2100005
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200101
      memory:
        starts: 505
        goal: 456
        collision: 24
        spl: 434.95350725135205
    - seed: 3100005
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200497
      memory:
        starts: 506
        goal: 457
        collision: 24
        spl: 435.82207336780004
    - seed: 2100006
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 507
        goal: 458
        collision: 24
        spl: 436.76272203077195
    - seed: 3100006
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200021
      memory:
        starts: 508
        goal: 459
        collision: 24
        spl: 437.6521810199656
    - seed: 2100007
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200232
      memory:
        starts: 509
        goal: 460
        collision: 24
        spl: 438.40706234656454
    - seed: 3100007
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 510
        goal: 461
        collision: 24
        spl: 439.33908295128884
    - seed: 2100008
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 511
        goal: 461
        collision: 25
        spl: 439.33908295128884
    - seed: 3100008
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200421
      memory:
        starts: 512
        goal: 461
        collision: 26
        spl: 439.33908295128884
    - seed: 2100009
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200076
      memory:
        starts: 513
        goal: 462
        collision: 26
        spl: 440.1945956933864
    - seed: 3100009
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200019
      memory:
        starts: 514
        goal: 463
        collision: 26
        spl: 441.0559760040707
    - seed: 2100010
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 515
        goal: 464
        collision: 26
        spl: 441.93648170955015
    - seed: 3100010
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 516
        goal: 465
        collision: 26
        spl: 442.84518906015853
    - seed: 2100011
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200011
      memory:
        starts: 517
        goal: 466
        collision: 26
        spl: 443.63982439963195
    - seed: 3100011
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200029
      memory:
        starts: 518
        goal: 467
        collision: 26
        spl: 444.48963942399905
    - seed: 2100012
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200023
      memory:
        starts: 519
        goal: 467
        collision: 27
        spl: 444.48963942399905
    - seed: 3100012
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 520
        goal: 467
        collision: 28
        spl: 444.48963942399905
    - seed: 2100013
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 521
        goal: 468
        collision: 28
        spl: 445.4010647777203
    - seed: 3100013
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 522
        goal: 469
        collision: 28
        spl: 446.3590099992764
    - seed: 2100014
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 523
        goal: 470
        collision: 28
        spl: 447.31329335725326
    - seed: 3100014
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200026
      memory:
        starts: 524
        goal: 471
        collision: 28
        spl: 448.1857503686234
    - seed: 2100015
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200008
      memory:
        starts: 525
        goal: 471
        collision: 29
        spl: 448.1857503686234
    - seed: 3100015
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 526
        goal: 472
        collision: 29
        spl: 449.1504662120761
    - seed: 2100016
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200007
      memory:
        starts: 527
        goal: 473
        collision: 29
        spl: 449.961708195794
    - seed: 3100016
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 528
        goal: 474
        collision: 29
        spl: 450.88093497221246
    - seed: 2100017
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200379
      memory:
        starts: 529
        goal: 475
        collision: 29
        spl: 451.7183309357476
    - seed: 3100017
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 530
        goal: 476
        collision: 29
        spl: 452.6673555102457
    - seed: 2100018
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 531
        goal: 476
        collision: 30
        spl: 452.6673555102457
    - seed: 3100018
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 532
        goal: 477
        collision: 30
        spl: 453.64044981719655
    - seed: 2100019
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200021
      memory:
        starts: 533
        goal: 478
        collision: 30
        spl: 454.50495242331596
    - seed: 3100019
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200008
      memory:
        starts: 534
        goal: 478
        collision: 31
        spl: 454.50495242331596
    - seed: 2100020
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200003
      memory:
        starts: 535
        goal: 479
        collision: 31
        spl: 455.3209269471437
    - seed: 3100020
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200113
      memory:
        starts: 536
        goal: 479
        collision: 32
        spl: 455.3209269471437
    - seed: 2100021
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 537
        goal: 480
        collision: 32
        spl: 456.0596896360635
    - seed: 3100021
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200138
      memory:
        starts: 538
        goal: 481
        collision: 32
        spl: 457.0059339608022
    - seed: 2100022
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 539
        goal: 482
        collision: 32
        spl: 457.80911202183785
    - seed: 3100022
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200000
      memory:
        starts: 540
        goal: 482
        collision: 33
        spl: 457.80911202183785
    - seed: 2100023
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 541
        goal: 483
        collision: 33
        spl: 458.6920019707321
    - seed: 3100023
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 542
        goal: 484
        collision: 33
        spl: 459.61542540350837
    - seed: 2100024
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200001
      memory:
        starts: 543
        goal: 484
        collision: 33
        spl: 459.61542540350837
    - seed: 3100024
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 544
        goal: 484
        collision: 34
        spl: 459.61542540350837
    - seed: 2100025
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200924
      memory:
        starts: 545
        goal: 485
        collision: 34
        spl: 460.4304294927703
    - seed: 3100025
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 546
        goal: 486
        collision: 34
        spl: 461.35960451221354
    - seed: 2100026
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200015
      memory:
        starts: 547
        goal: 487
        collision: 34
        spl: 462.1088103707477
    - seed: 3100026
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200051
      memory:
        starts: 548
        goal: 488
        collision: 34
        spl: 463.0561654645697
    - seed: 2100027
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 549
        goal: 488
        collision: 35
        spl: 463.0561654645697
    - seed: 3100027
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200277
      memory:
        starts: 550
        goal: 489
        collision: 35
        spl: 463.8916794225934
    - seed: 2100028
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 551
        goal: 490
        collision: 35
        spl: 464.71322634461615
    - seed: 3100028
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 552
        goal: 491
        collision: 35
        spl: 465.627711183353
    - seed: 2100029
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 553
        goal: 492
        collision: 35
        spl: 466.5648540357268
    - seed: 3100029
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200039
      memory:
        starts: 554
        goal: 492
        collision: 36
        spl: 466.5648540357268
    - seed: 2100030
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200106
      memory:
        starts: 555
        goal: 493
        collision: 36
        spl: 467.43274037124513
    - seed: 3100030
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 556
        goal: 494
        collision: 36
        spl: 468.37996489101255
    - seed: 2100031
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 557
        goal: 495
        collision: 36
        spl: 469.3442017172124
    - seed: 3100031
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200038
      memory:
        starts: 558
        goal: 496
        collision: 36
        spl: 470.19490669485526
    - seed: 2100032
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200025
      memory:
        starts: 559
        goal: 496
        collision: 36
        spl: 470.19490669485526
    - seed: 3100032
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200003
      memory:
        starts: 560
        goal: 496
        collision: 36
        spl: 470.19490669485526
    - seed: 2100033
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200251
      memory:
        starts: 561
        goal: 497
        collision: 36
        spl: 471.10914955657256
    - seed: 3100033
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 562
        goal: 497
        collision: 37
        spl: 471.10914955657256
    - seed: 2100034
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200015
      memory:
        starts: 563
        goal: 497
        collision: 37
        spl: 471.10914955657256
    - seed: 3100034
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200022
      memory:
        starts: 564
        goal: 498
        collision: 37
        spl: 471.90971709483324
    - seed: 2100035
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 565
        goal: 499
        collision: 37
        spl: 472.8709727382436
    - seed: 3100035
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 1
      steps: 200021
      memory:
        starts: 566
        goal: 505
        collision: 37
        spl: 482.6637183335534
    - seed: 2100036
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 567
        goal: 506
        collision: 37
        spl: 483.64490150285906
    - seed: 3100036
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200036
      memory:
        starts: 568
        goal: 506
        collision: 37
        spl: 483.64490150285906
    - seed: 2100037
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 569
        goal: 506
        collision: 38
        spl: 483.64490150285906
    - seed: 3100037
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 570
        goal: 507
        collision: 38
        spl: 484.534909440337
    - seed: 2100038
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200016
      memory:
        starts: 571
        goal: 508
        collision: 38
        spl: 485.33020281119536
    - seed: 3100038
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200245
      memory:
        starts: 572
        goal: 508
        collision: 39
        spl: 485.33020281119536
    - seed: 2100039
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200498
      memory:
        starts: 573
        goal: 508
        collision: 40
        spl: 485.33020281119536
    - seed: 3100039
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200003
      memory:
        starts: 574
        goal: 508
        collision: 41
        spl: 485.33020281119536
    - seed: 2100040
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 575
        goal: 508
        collision: 42
        spl: 485.33020281119536
    - seed: 3100040
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 576
        goal: 509
        collision: 42
        spl: 486.2480764239643
    - seed: 2100041
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200197
      memory:
        starts: 577
        goal: 509
        collision: 42
        spl: 486.2480764239643
    - seed: 3100041
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200020
      memory:
        starts: 578
        goal: 510
        collision: 42
        spl: 487.0640348553795
    - seed: 2100042
      obstacles: 7
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 579
        goal: 511
        collision: 42
        spl: 488.0002208034519
    - seed: 3100042
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 580
        goal: 512
        collision: 42
        spl: 488.89686530720707
    - seed: 2100043
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200050
      memory:
        starts: 581
        goal: 512
        collision: 43
        spl: 488.89686530720707
    - seed: 3100043
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200278
      memory:
        starts: 582
        goal: 512
        collision: 43
        spl: 488.89686530720707
    - seed: 2100044
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200003
      memory:
        starts: 583
        goal: 513
        collision: 43
        spl: 489.77177917168336
    - seed: 3100044
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200014
      memory:
        starts: 584
        goal: 513
        collision: 44
        spl: 489.77177917168336
    - seed: 2100045
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200028
      memory:
        starts: 585
        goal: 514
        collision: 44
        spl: 490.6290543383663
    - seed: 3100045
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200089
      memory:
        starts: 586
        goal: 514
        collision: 45
        spl: 490.6290543383663
    - seed: 2100046
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 587
        goal: 515
        collision: 45
        spl: 491.5850670406431
    - seed: 3100046
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200027
      memory:
        starts: 588
        goal: 515
        collision: 46
        spl: 491.5850670406431
    - seed: 2100047
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200034
      memory:
        starts: 589
        goal: 516
        collision: 46
        spl: 492.370375203451
    - seed: 3100047
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200012
      memory:
        starts: 590
        goal: 517
        collision: 46
        spl: 493.20729984807224
    - seed: 2100048
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 591
        goal: 518
        collision: 46
        spl: 494.1186101489171
    - seed: 3100048
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200022
      memory:
        starts: 592
        goal: 518
        collision: 46
        spl: 494.1186101489171
    - seed: 2100049
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200016
      memory:
        starts: 593
        goal: 519
        collision: 46
        spl: 494.9784817225461
    - seed: 3100049
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200002
      memory:
        starts: 594
        goal: 519
        collision: 46
        spl: 494.9784817225461
    - seed: 2100050
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200009
      memory:
        starts: 595
        goal: 519
        collision: 47
        spl: 494.9784817225461
    - seed: 3100050
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 596
        goal: 520
        collision: 47
        spl: 495.91575587638505
    - seed: 2100051
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200044
      memory:
        starts: 597
        goal: 521
        collision: 47
        spl: 496.7411668566278
    - seed: 3100051
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 598
        goal: 522
        collision: 47
        spl: 497.6923966018172
    - seed: 2100052
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 599
        goal: 522
        collision: 48
        spl: 497.6923966018172
    - seed: 3100052
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200013
      memory:
        starts: 600
        goal: 523
        collision: 48
        spl: 498.5671172108675
    - seed: 2100053
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 601
        goal: 524
        collision: 48
        spl: 499.52051988823496
    - seed: 3100053
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 602
        goal: 525
        collision: 48
        spl: 500.48114057608694
    - seed: 2100054
      obstacles: 5
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200033
      memory:
        starts: 603
        goal: 526
        collision: 48
        spl: 501.3233737739879
    - seed: 3100054
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200000
      memory:
        starts: 604
        goal: 526
        collision: 49
        spl: 501.3233737739879
    - seed: 2100055
      obstacles: 8
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200010
      memory:
        starts: 605
        goal: 527
        collision: 49
        spl: 502.2280315513977
    - seed: 3100055
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 606
        goal: 528
        collision: 49
        spl: 503.179078516318
    - seed: 2100056
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200062
      memory:
        starts: 607
        goal: 528
        collision: 50
        spl: 503.179078516318
    - seed: 3100056
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 608
        goal: 529
        collision: 50
        spl: 504.1304364453993
    - seed: 2100057
      obstacles: 3
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 609
        goal: 530
        collision: 50
        spl: 505.0481206272451
    - seed: 3100057
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 610
        goal: 531
        collision: 50
        spl: 506.0183573680924
    - seed: 2100058
      obstacles: 4
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 611
        goal: 532
        collision: 50
        spl: 506.9675867407697
    - seed: 3100058
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 1
      kept: 0
      steps: 200002
      memory:
        starts: 612
        goal: 532
        collision: 51
        spl: 506.9675867407697
    - seed: 2100059
      obstacles: 6
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 613
        goal: 533
        collision: 51
        spl: 507.91200829857553
    - seed: 3100059
      obstacles: 0
      starts: 1
      obstructed: 1
      learned: 0
      kept: 0
      steps: 0
      memory:
        starts: 614
        goal: 534
        collision: 51
        spl: 508.88054176827865
    passes:
    - pass: 2
      learned: 241
      kept: 3
      steps: 48218329
      memory:
        starts: 614
        goal: 525
        collision: 31
        spl: 504.6492609717283
    - pass: 3
      learned: 209
      kept: 1
      steps: 41814332
      memory:
        starts: 614
        goal: 543
        collision: 28
        spl: 531.5309969098878
    - pass: 4
      learned: 199
      kept: 0
      steps: 39810360
      memory:
        starts: 614
        goal: 543
        collision: 28
        spl: 531.5309969098878
    robot_world_seeds:
    - - 2100000
      - 60
    - - 3100000
      - 60
    memory:
      starts: 614
      goal: 607
      collision: 4
      spl: 579.5178647376665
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
  - - 3.8132469381966323
    - -1.5958423701072135
    - 3.347115767600611
    - -3.280749566497035
    - -2.5580874144594894
    - 0.5033981040962379
  - - 0.6441745236664052
    - -1.0962735161086787
    - -1.8576969112006094
    - 1.3066213763130743
    - 2.7944926543683
    - -0.6021860502451019
  hidden:
    principle: EH
    inputs: repulsion
    input:
    - - 0.0
      - 0.07134382278859973
      - -0.3954153651174256
      - 0.7387910595722129
      - 0.15867322790513003
      - 0.0
    - - 0.0
      - -0.1369792737741151
      - 1.1975336800575238
      - -1.0215266861775998
      - -0.7931312892145289
      - 0.0
    - - 0.0
      - 0.6332169141917464
      - -0.06279934945803664
      - -2.297149248638478
      - -0.35157312888960834
      - 0.0
    - - 0.0
      - 1.4785992919592925
      - -3.145713984597586
      - 2.997092378710915
      - 0.8227314379698872
      - 0.0
    - - 0.0
      - -0.8644417105795341
      - 0.11609067060529263
      - -0.17568207590807935
      - 0.5409555759020288
      - 0.0
    - - 0.0
      - -0.01979147856336353
      - 0.4305411409493625
      - 0.5136795308539581
      - -0.3072633158061589
      - 0.0
    - - 0.0
      - 0.2625019327027305
      - 1.3003727066821218
      - -1.0945238355951483
      - -1.054206626269989
      - 0.0
    - - 0.0
      - -1.4390398068270276
      - 1.5444186325613862
      - 1.4331127841003446
      - -0.17980501579758543
      - 0.0
    output:
    - - 0.31483286156773266
      - -1.0447637901630724
      - -0.309999301828359
      - 2.0482105600331866
      - 2.0036837186503402
      - -0.6022552018995765
      - 0.05160925854734326
      - -3.4698518912474974
    - - 0.5668250059133746
      - 1.8137554068544082
      - 0.8162964920487535
      - 0.24876062107365599
      - 1.1564602266901445
      - 3.6854129332560888
      - 4.877671669202178
      - 0.055737728345376845
critic:
  hidden:
  - - -0.09212392829917798
    - -4.628890509755504
    - 0.2764717798055822
    - -0.10562267226813497
    - 0.7931136586636159
    - -5.451634516769668
  - - -3.073958916158168
    - -2.9124282872982845
    - -0.07238251179301294
    - 14.621200573621866
    - -2.078007798641978
    - -12.209415139122653
  - - 15.18500729965093
    - -1.2234902214156012
    - 1.49839952560276
    - 0.31826657001118364
    - -2.9986852586827655
    - -13.142275640448581
  - - -2.4320064998501096
    - -4.176164728075655
    - -3.1778813367839622
    - -0.47329165199398976
    - -4.677215989475469
    - -5.5417687045264845
  output:
  - 0.6292925565661129
  - -6.724970894669231
  - 4.311763016787177
  - -3.5780580122895933
  - -0.6187923310397027
