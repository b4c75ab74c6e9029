# A second plant for the gain optimiser tests: n = 4 states, p = 3 outputs,
# m = 2 unknown inputs, q = 2 known inputs (the paper's example has n = 3, p = 2, m = 1).
# x' = A x + B u + D v, y = C x; x4 is not measured, the unknown inputs act on x1 and x3.
# (UIO-Cond): D full column rank, rank(CD) = rank(D) = 2; (C, MA) detectable.
A: [[-1.0, 2.0, 0.0, 0.0], [-1.0, -0.5, 1.0, 0.0], [0.0, 0.0, -2.0, 1.0], [0.5, 0.0, -1.0, -1.0]]
B: [[0, 0], [1, 0], [0, 0], [0, 1]]
C: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]
D: [[1, 0], [0, 0], [0, 1], [0, 0]]
uio:
  Y: [[0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5], [0.5, 0.5, 0.5]]
  gain:
    method: optimal
    weight: 1.0          # w of J = J0 + w trace(Sigma), seconds
    noise_sigma: 0.05    # sigma of white noise on every output, units of y
    initial_set: uniform # W0 = E[e(0) e(0)^T] over the uniform box (or: vertices)
    initial_state_box: {lower: [-2, 0, -1, -3], upper: [2, 4, 1, 3]}
    x_hat0: [0, 0, 0, 0]
