# ruio_design benchmark config/benchmark.yaml --report=doc/benchmark.md (which estimator for which plant): the
# C-UIO, the R-UIO (design's pick, the auto reset floor of each sigma), the sampled-data
# R-UIO and its C-UIO (the discrete design at the plant's rate: min_variance for noisy cells,
# deadbeat or the optimal fastest start for noise-free ones) and the Kalman
# baselines on the same sampled, noisy runs. Per plant: the plant YAML (its monte_carlo:
# box, the uncertain set and half_width of x_hat0: zero, slab_k), the observer design wrote
# for it, the rate, the run length, the transient window and the unknown inputs v
# (signal_generator.h; a list is the sum of its signals), in the plant's units of v. Paths
# are relative to this file.
trials: 30                       # runs per cell, x(0) drawn from the box (seeded)
seed: 1                          # x(0) of trial k, noise seed seed + k, random walks seed + k
noise_sigmas: [0, 0.01, 0.05, 0.2]   # std of the white noise on every output (units of y)
x_hat0: from_output              # every estimator starts from y(0), as users run it (default);
                                 # zero: x_hat(0) = 0, the paper's protocol; a plant may override
plants:
  - name: paper                  # the paper's example; v enters x1' (D = [-1, 0, 0])
    plant: paper_example_plant.yaml
    observer: paper_benchmark_observer.yaml
    sampled_observer: paper_sampled_observer.yaml     # the sampled-data R-UIO (sigma > 0 cells)
    noise_free_observer: paper_noise_free_observer.yaml   # its noise-free design (sigma = 0 cells)
    sample_rate: 100
    t_end: 60
    transient: 10
    signals:                     # the issue's: 0.5 sin 2t + 0.2, 2 sin 15t, +-3 at 0.5 Hz, steps
      slow_sine: {type: sine, amplitude: 0.5, frequency: 0.3183098861837907, offset: 0.2}
      fast_sine: {type: sine, amplitude: 2, frequency: 2.387324146378430}
      square: {type: square, amplitude: 3, frequency: 0.5}
      steps: [{type: step, initial: 0, final: 5, time: 3}, {type: step, initial: 0, final: -5, time: 20}]
      random_walk: {type: random_walk, sigma: 1, seed: 1}
  - name: dc_motor               # v = load torque, N m (0.1 x the paper's amplitudes)
    plant: dc_motor_plant.yaml
    observer: dc_motor_observer.yaml
    sampled_observer: dc_motor_sampled_observer.yaml     # the sampled-data R-UIO (sigma > 0 cells)
    noise_free_observer: dc_motor_noise_free_observer.yaml   # its noise-free design (sigma = 0 cells)
    sample_rate: 100
    t_end: 30
    transient: 5
    signals:
      slow_sine: {type: sine, amplitude: 0.05, frequency: 0.3183098861837907, offset: 0.02}
      fast_sine: {type: sine, amplitude: 0.2, frequency: 2.387324146378430}
      square: {type: square, amplitude: 0.3, frequency: 0.5}
      steps: [{type: step, initial: 0, final: 0.5, time: 3}, {type: step, initial: 0, final: -0.5, time: 20}]
      random_walk: {type: random_walk, sigma: 0.1, seed: 1}
  - name: vehicle_lateral        # v = crosswind force, kN (0.2 x the paper's amplitudes)
    plant: vehicle_lateral_plant.yaml
    observer: vehicle_lateral_observer.yaml
    sampled_observer: vehicle_lateral_sampled_observer.yaml     # the sampled-data R-UIO (sigma > 0 cells)
    noise_free_observer: vehicle_lateral_noise_free_observer.yaml   # its noise-free design (sigma = 0 cells)
    sample_rate: 100
    t_end: 30
    transient: 5
    signals:
      slow_sine: {type: sine, amplitude: 0.1, frequency: 0.3183098861837907, offset: 0.04}
      fast_sine: {type: sine, amplitude: 0.4, frequency: 2.387324146378430}
      square: {type: square, amplitude: 0.6, frequency: 0.5}
      steps: [{type: step, initial: 0, final: 1, time: 3}, {type: step, initial: 0, final: -1, time: 20}]
      random_walk: {type: random_walk, sigma: 0.2, seed: 1}
