# The paper plant of paper_example_plant.yaml as the benchmark samples it (100 Hz): the sampled-data R-UIO
# (doc/design.md, "Discrete-time design for sampled data") for noisy samples, certified for
# periods within +- 20 % of 10 ms. Its noise-free companion is paper_noise_free_plant.yaml.
A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]
B: [[0], [0], [1]]
C: [[1, 0, 0], [0, 0, 1]]
D: [[-1], [0], [0]]
sample_rate: 100                   # Hz, the benchmark's rate
noise_sigma: 0.05                  # the design's sensor (the benchmark sweeps 0 - 0.2)
uio:
  domain: discrete
  sample_jitter: 0.2
  Y: [[1, 1], [1, 1], [1, 1]]
  gain: {method: min_variance}   # at the noise_sigma above; Y chosen with K
lmi:
  grid: {lambda_f: [0.05, 0.1, 0.2, 0.4, 0.8], lambda_j: [0.5, 0.8, 0.9, 0.95, 0.99], tau_j: [0.5, 1, 2, 5, 10]}
