# The dc_motor plant of dc_motor_plant.yaml sampled at 100 Hz without noise: the sampled-data R-UIO
# with the deadbeat gain (x_hat = x after n samples where y sees every mode), certified for
# periods within +- 20 % of 10 ms. The noisy companion is dc_motor_sampled_plant.yaml.
A: [[-10.0, 1.0], [-0.02, -2.0]]   # [[-b/J, K/J], [-K/L, -R/L]]
B: [[0.0], [2.0]]                  # [0; 1/L]
C: [[1.0, 0.0]]
D: [[-100.0], [0.0]]               # [-1/J; 0]
sample_rate: 100                   # Hz, the benchmark's rate
noise_sigma: 0                     # noise-free samples
uio:
  domain: discrete
  sample_jitter: 0.2
  Y: [[0.0], [0.0]]                # p = m: Y multiplies I - CD(CD)^+ = 0, any Y gives the same E
  gain: {method: deadbeat}       # noise-free: every eigenvalue of N at 0 that y lets move
monte_carlo:
  initial_state_box: {lower: [-10, -2], upper: [10, 2]}   # |w| <= 10 rad/s, |i| <= 2 A
  half_width: 2                    # the unmeasured current's interval: its true value +- 2 A
  t_end: 20
lmi:
  grid: {lambda_f: [0.05, 0.1, 0.2, 0.4, 0.8], lambda_j: [0.5, 0.8, 0.9, 0.95, 0.99], tau_j: [0.5, 1, 2, 5, 10]}
