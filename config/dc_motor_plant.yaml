# A DC motor with an unknown load torque (a plant of the estimator benchmark), the armature-controlled
# motor of "Control Tutorials for MATLAB and Simulink" (CTMS, W. Messner and D. Tilbury,
# University of Michigan / Carnegie Mellon; the "DC Motor Speed: System Modeling" page):
#   J = 0.01 kg m^2 (rotor inertia), b = 0.1 N m s (viscous friction),
#   K = Ke = Kt = 0.01 V s/rad = N m/A, R = 1 Ohm, L = 0.5 H.
#   J w' = K i - b w - T_L,   L i' = -R i - K w + V.
# x = (w [rad/s], i [A]), u = V [V], v = T_L [N m] (the unknown load torque), y = w (a
# tachometer; the current is not measured). Open-loop poles -2.0025 and -9.9975 (the CTMS page: -2 and -10).
# (UIO-Cond): rank(CD) = rank(D) = 1; the invariant zero of (A, D, C) is -R/L = -2, so the
# C-UIO's error in i decays as e^{-2t} whatever K (p = m leaves no freedom there).
A: [[-10.0, 1.0], [-0.02, -2.0]]   # [[-b/J, K/J], [-K/L, -R/L]]
B: [[0.0], [2.0]]                  # [0; 1/L]
C: [[1.0, 0.0]]
D: [[-100.0], [0.0]]               # [-1/J; 0]
sample_rate: 100                   # Hz, the benchmark's rate
noise_sigma: 0.05                  # rad/s: the design's sensor (the benchmark sweeps 0 - 0.2)
uio:
  Y: [[0.0], [0.0]]                # p = m: Y multiplies I - CD(CD)^+ = 0, any Y gives the same E
  gain: {method: lqr, Q: [[1, 0], [0, 1]], R: [[1]]}
monte_carlo:
  initial_state_box: {lower: [-10, -2], upper: [10, 2]}   # |w| <= 10 rad/s, |i| <= 2 A
  half_width: 2                    # the unmeasured current's interval: its true value +- 2 A
  t_end: 20
