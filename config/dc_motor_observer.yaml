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
    - [0]
  M:
    - [0, 0]
    - [0, 1]
  K:
    - [1]
    - [-0.0066666666666666662]
  N:
    - [-1, 0]
    - [-0.013333333333333334, -2]
  G:
    - [0]
    - [2]
  L:
    - [0]
    - [-0.02]
reset:
  P:
    - [0.98890499106073848, 1.4236961481311182e-06]
    - [1.4236961481311182e-06, 0.011095008939261519]
  F:
    - [-0.10877777171370162, 0.00014919895816584123]
    - [0.00014919895816584123, 0.011192008028286494]
  A_R:
    - [8.3919460819397329e-12, 0]
    - [0.01318687505004194, 0]
  H:
    - [8.3919460819397329e-12, 0]
    - [0.01318687505004194, 1]
  lambda_f: 2.1000000000000001
  lambda_j: 1
  tau_j: 9
  margin: 0.0098873144467346314
sample_rate: 100
noise_sigma: 0.050000000000000003
notes:
  feasible_points: 245 of 1000 (65 with F indefinite)
  lmi_margins: t = 0.009887, LMI-stab1 0.009887, LMI-stab2 0.009887, min eig P 0.011095 (trace P = 1), lambda_min/lambda_max(P) 0.0112
  lmi_stab3: marginal, tau_w = 0.000000, lambda_min = -0.000000
  monte_carlo: "||e||2 improved > 1 %: 92.0 %, T_s improved > 1 %: 0.0 %, both: 0.0 %, avg ||e||2 67.53 %, avg T_s 0.00 %, worse: 0.0 %"
  monte_carlo_sampled: transient ||e||2 (0-5 s) 3.34 -> 0.648 (68.8 %), steady RMS 0.0505 -> 0.0501 (ratio 0.991), resets 1 per run (0.05 /s), C-UIO -> R-UIO
  ranking: criterion steady_rms, law 1, 100 trials, seed 1
  sector_share: 80.6 % of the unit sphere
  source: ruio_design design config/dc_motor_plant.yaml
