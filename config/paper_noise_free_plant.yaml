# The paper plant of paper_example_plant.yaml sampled at 100 Hz without noise: the sampled-data R-UIO
# certified for periods within +- 0.1 % of 10 ms only (its fast N has no common Lyapunov
# function over +- 1 % jitter; a jittery noise-free stream wants deadbeat). paper_noise_free_observer.yaml is its
# `design --gain=optimal` (Y and K together for the fastest start from y(0), doc/design.md;
# 0.70 against the deadbeat gain's 1.2 in the Monte Carlo). The noisy companion is
# paper_sampled_plant.yaml.
A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]
B: [[0], [0], [1]]
C: [[1, 0, 0], [0, 0, 1]]
D: [[-1], [0], [0]]
sample_rate: 100                   # Hz, the benchmark's rate
noise_sigma: 0                     # noise-free samples
uio:
  domain: discrete
  sample_jitter: 0.001               # the stamps of a clock (µs), not of a scheduler
  Y: [[1, 1], [1, 1], [1, 1]]
  gain: {method: deadbeat}       # noise-free: every eigenvalue of N at 0 that y lets move
lmi:
  grid: {lambda_f: [0.05, 0.1, 0.2, 0.4, 0.8], lambda_j: [0.5, 0.8, 0.9, 0.95, 0.99], tau_j: [0.5, 1, 2, 5, 10]}
