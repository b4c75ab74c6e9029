plant:
  A:
    - [-1, 1, 0]
    - [-1, 0, 0]
    - [0, -1, -1]
  B:
    - [0]
    - [0]
    - [1]
  C:
    - [1, 0, 0]
    - [0, 0, 1]
  D:
    - [-1]
    - [0]
    - [0]
uio:
  Y:
    - [1, 1]
    - [1, 1]
    - [1, 1]
  E:
    - [-1, 1]
    - [0, 1]
    - [0, 1]
  M:
    - [0, 0, 1]
    - [0, 1, 1]
    - [0, 0, 2]
  K:
    - [1.2926093945658161, 0.36378334899039533]
    - [-0.7653720349516322, -1.0075938036544234]
    - [0.36378334899039533, 0.98295774184198326]
  N:
    - [-1.2926093945658161, -1, -1.3637833489903954]
    - [-0.2346279650483678, -1, 0.0075938036544234144]
    - [-0.36378334899039533, -2, -2.9829577418419833]
  G:
    - [1]
    - [1]
    - [2]
  L:
    - [0, 4.020176092546607]
    - [-1, 0.2194403577395212]
    - [0, 6.329698832674362]
reset:
  P:
    - [0.29517925741550832, -0.11350977366619498, -0.18645479338984056]
    - [-0.11350977366619498, 0.54948555983377334, 0.071567807040928036]
    - [-0.18645479338984056, 0.071567807040928036, 0.15533518275071831]
  F:
    - [-0.048767339031219027, 0.055366355227549943, 0.071077641766071245]
    - [0.055366355227549943, 0.0012323222092199717, 0.099998877227324881]
    - [0.071077641766071245, 0.099998877227324881, 0.087787025233526467]
  A_R:
    - [2.9869294865132403e-09, 0.50000011610493422, 0.50000011610493422]
    - [0.29556439100956694, -0.16496120275479034, -0.16496120275479034]
    - [-2.3603449026101324e-07, 1.0000005037855164, 1.0000005037855164]
  H:
    - [2.9869294865132403e-09, 0, -2.3519679803740701e-07]
    - [0.29556439100956694, 1, 1.0343580145000137]
    - [-2.3603449026101324e-07, 0, -7.7153654265416094e-07]
  lambda_f: 2.1000000000000001
  lambda_j: 1
  tau_j: 5
  margin: 0.0030703979514735552
sample_rate: 100
noise_sigma: 0.050000000000000003
notes:
  feasible_points: 225 of 1000 (79 with F indefinite)
  gain: "joint: lqr (declared) of 5 gains; reference C-UIO (lqr (declared)) steady RMS 0.0997, this R-UIO 0.0997 (ratio 1.000 <= 1.02 of both the reference and its own C-UIO), transient ||e||2 3.95 (reference C-UIO 8.45)"
  gain_candidate_1: "lqr (declared): C-UIO transient ||e||2 8.45, steady RMS 0.0997; best R-UIO transient 3.95, steady RMS ratio 1.000"
  gain_candidate_2: "optimal w=1: C-UIO transient ||e||2 2.73, steady RMS 0.194; best R-UIO transient 2.74, steady RMS ratio 1.942"
  gain_candidate_3: "optimal w=10: C-UIO transient ||e||2 3.46, steady RMS 0.123; best R-UIO transient 3.46, steady RMS ratio 1.233"
  gain_candidate_4: "optimal w=100: C-UIO transient ||e||2 4.52, steady RMS 0.105; best R-UIO transient 4.51, steady RMS ratio 1.050"
  gain_candidate_5: "optimal w=1e+03: C-UIO transient ||e||2 6.1, steady RMS 0.101; best R-UIO transient 6.1, steady RMS ratio 1.012"
  lmi_margins: t = 0.003070, LMI-stab1 0.003070, LMI-stab2 0.003070, min eig P 0.026052 (trace P = 1), lambda_min/lambda_max(P) 0.041
  lmi_objective: max_margin
  lmi_stab3: marginal, tau_w = 0.000000, lambda_min = -0.000000
  monte_carlo: "||e||2 improved > 1 %: 96.0 %, T_s improved > 1 %: 0.0 %, both: 0.0 %, avg ||e||2 48.46 %, avg T_s 0.00 %, worse: 4.0 %"
  monte_carlo_sampled: transient ||e||2 (0-10 s) 8.45 -> 3.95 (48.8 %), steady RMS 0.0997 -> 0.0997 (ratio 1.000), resets 371 per run (18.6 /s), C-UIO -> R-UIO
  ranking: criterion steady_rms, law 1, 50 trials, seed 1
  sector_share: 53.3 % of the unit sphere
  source: ruio_design design config/paper_example_plant.yaml
