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
    - [0.40471531783163772, -4.4507404105072809e-05]
    - [-4.4507404105072809e-05, 0.59528468216836228]
  F:
    - [1.9305461177011624e-05, 0.007852565001642527]
    - [0.007852565001642527, 1.3621022811793919]
  A_R:
    - [-1.5111348163330667e-12, 0]
    - [0.0050941112475899643, 0]
  H:
    - [-1.5111348163330667e-12, 0]
    - [0.0050941112475899643, 1]
  lambda_f: 1.1000000000000001
  lambda_j: 0.90000000000000002
  tau_j: 1
  margin: 0.36422329354768418
sample_rate: 100
noise_sigma: 0.050000000000000003
notes:
  feasible_points: 245 of 1000 (65 with F indefinite)
  gain: "joint: lqr (declared) of 5 gains; reference C-UIO (lqr (declared)) steady RMS 0.05, this R-UIO 0.05 (ratio 1.000 <= 1.02 of both the reference and its own C-UIO), transient ||e||2 0.558 (reference C-UIO 0.558)"
  gain_candidate_1: "lqr (declared): C-UIO transient ||e||2 0.558, steady RMS 0.05; best R-UIO transient 0.558, steady RMS ratio 1.000"
  gain_candidate_2: "optimal w=1: C-UIO transient ||e||2 0.558, steady RMS 0.05; best R-UIO transient 0.558, steady RMS ratio 1.000"
  gain_candidate_3: "optimal w=10: C-UIO transient ||e||2 0.558, steady RMS 0.05; best R-UIO transient 0.558, steady RMS ratio 1.000"
  gain_candidate_4: "optimal w=100: C-UIO transient ||e||2 0.558, steady RMS 0.05; best R-UIO transient 0.558, steady RMS ratio 1.000"
  gain_candidate_5: "optimal w=1e+03: C-UIO transient ||e||2 0.558, steady RMS 0.05; best R-UIO transient 0.558, steady RMS ratio 1.000"
  lmi_margins: t = 0.364223, LMI-stab1 0.364223, LMI-stab2 0.364223, min eig P 0.404715 (trace P = 1), lambda_min/lambda_max(P) 0.68
  lmi_objective: max_margin
  lmi_stab3: marginal, tau_w = 0.000000, lambda_min = -0.000000
  monte_carlo: "||e||2 improved > 1 %: 0.0 %, T_s improved > 1 %: 0.0 %, both: 0.0 %, avg ||e||2 0.00 %, avg T_s 0.00 %, worse: 0.0 %"
  monte_carlo_sampled: transient ||e||2 (0-5 s) 0.558 -> 0.558 (0.0 %), steady RMS 0.05 -> 0.05 (ratio 1.000), resets 0 per run (0 /s), C-UIO -> R-UIO
  ranking: criterion steady_rms, law 1, 50 trials, seed 1
  sector_share: 0.2 % of the unit sphere
  source: ruio_design design config/dc_motor_plant.yaml
