domain: discrete
plant:
  A:
    - [-10, 1]
    - [-0.02, -2]
  B:
    - [0]
    - [2]
  C:
    - [1, 0]
  D:
    - [-100]
    - [0]
uio:
  Y:
    - [0]
    - [0]
  E:
    - [-1]
    - [0.0001009864397859733]
  M:
    - [0, 0]
    - [0.0001009864397859733, 1]
  K:
    - [-0]
    - [-0]
  N:
    - [0, 0]
    - [-9.7026859812582883e-05, 0.98019867004014427]
  G:
    - [0]
    - [0.019801329959855622]
  L:
    - [0]
    - [-0.00019601363378288304]
reset:
  P:
    - [0.015342226774719026, -3.4292471091324102e-05]
    - [-3.4292471091324102e-05, 0.98465777322528103]
  F:
    - [0.00034985287532488527, 0.0030120280061899469]
    - [0.0030120280061899469, 0.025873093267874757]
  A_R:
    - [-3.4389300533298158e-08, 3.4728530275880315e-12]
    - [0.014924851154651073, -1.5072075824437844e-06]
  H:
    - [-3.4389300884009218e-08, 0]
    - [0.015025837746644575, 1]
  lambda_f: 0.050000000000000003
  lambda_j: 0.90000000000000002
  tau_j: 5
  margin: 0.015328564981003068
sample_rate: 100
sample_jitter: 0.20000000000000001
notes:
  feasible_points: 125 of 125 (33 with F indefinite)
  gain: declared
  lmi_margins: t = 0.015329, LMI-stab1 0.015329, LMI-stab2 0.015329, min eig P 0.015342 (trace P = 1), lambda_min/lambda_max(P) 0.0156
  lmi_objective: max_margin
  lmi_stab3: holds, tau_w = 17.123635, lambda_min = 0.000235
  monte_carlo: "||e||2 improved > 1 %: 0.0 %, T_s improved > 1 %: 0.0 %, both: 0.0 %, avg ||e||2 0.00 %, avg T_s 0.00 %, worse: 0.0 %"
  monte_carlo_sampled: transient ||e||2 (0-10 s) 0.539 -> 0.539 (0.0 %), steady RMS 3.48e-10 -> 3.48e-10 (ratio 1.000), resets 0 per run (0 /s), C-UIO -> R-UIO
  ranking: criterion both, law 1, 50 trials, seed 1
  sdp: csdp
  sector_share: 0.3 % of the unit sphere
  source: ruio_design design config/dc_motor_noise_free_plant.yaml
