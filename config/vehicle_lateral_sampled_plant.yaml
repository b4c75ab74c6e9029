# The vehicle_lateral plant of vehicle_lateral_plant.yaml as the benchmark samples it (100 Hz): the sampled-data R-UIO
# (doc/design.md, "Discrete-time design for sampled data") for noisy samples, certified for
# periods within +- 20 % of 10 ms. Its noise-free companion is vehicle_lateral_noise_free_plant.yaml.
A: [[0.0, 1.0, 0.0, 0.0],
    [0.0, -6.781098, 3.550574, 0.028405],
    [0.0, 0.0, 0.0, 1.0],
    [0.0, 51.053671, -26.731639, -6.880427]]
B: [[0.0], [1.775287], [0.0], [61.260007]]
C: [[1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
D: [[0.0], [0.635728], [0.0], [5.982852]]
sample_rate: 100                   # Hz
noise_sigma: 0.05                  # m, deg, deg/s: the design's sensor (the benchmark sweeps 0 - 0.2)
uio:
  domain: discrete
  sample_jitter: 0.2
  Y: [[1, 0, 0], [0, 0, 0], [0, 1, 0], [0, 0, 0]]   # E = -D(CD)^+ + Y(I - CD(CD)^+) must have
                                                     # full column rank (the reset design's Q = R E^+);
                                                     # Y = ones gives two equal columns
  gain: {method: min_variance}   # at the noise_sigma above; Y chosen with K
monte_carlo:
  initial_state_box: {lower: [-1, -1, -5, -5], upper: [1, 1, 5, 5]}
  half_width: 1                    # the unmeasured e1' (m/s): its true value +- 1
  t_end: 20
lmi:
  grid: {lambda_f: [0.05, 0.1, 0.2, 0.4, 0.8], lambda_j: [0.5, 0.8, 0.9, 0.95, 0.99], tau_j: [0.5, 1, 2, 5, 10]}
