# A car's lateral dynamics with an unknown crosswind (a plant of the estimator benchmark): the
# single-track (bicycle) model in the lane-error coordinates of R. Rajamani, "Vehicle
# Dynamics and Control", 2nd ed., Springer 2012, Sec. 2.5 (eq. 2.45, straight road), with
# the passenger-car parameters of its Chapter 3 lateral-control simulations as widely
# reproduced (m = 1573 kg, I_z = 2873 kg m^2, l_f = 1.1 m, l_r = 1.58 m, C_af = C_ar =
# 80000 N/rad per tyre; the page number we could not check ourselves), at V_x = 30 m/s.
#   x = (e1 [m] lateral offset, e1' [m/s], e2 [deg] heading error, e2' [deg/s] yaw rate);
#   angles in degrees so that one noise sigma suits every output (0.05 m, 0.05 deg,
#   0.05 deg/s); u = front steering angle [deg]; y = (e1 camera, e2 camera, e2' gyro).
#   v = lateral crosswind force [kN] acting l_w = 0.3 m ahead of the centre of gravity
#   (l_w is our assumption, not a published value): D = [0, 1/m, 0, l_w/I_z] scaled.
# A = S A_r S^-1, B = S B_r pi/180, D = S D_r 1000 with S = diag(1, 1, 180/pi, 180/pi).
# (UIO-Cond): rank(CD) = rank(D) = 1 (the yaw moment of the wind, l_w != 0); no invariant
# zeros (e1 is measured, so e1' is seen through e1' = d e1/dt); the two integrators (e1, e2)
# are measured. The model is open loop: e1 and e2 drift, which the linear errors ignore.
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
  Y: [[1, 0, 0], [0, 0, 0], [0, 1, 0], [0, 0, 0]]   # E = -D(CD)^+ + Y(I - CD(CD)^+) must have
                                                     # full column rank (the reset design's Q = R E^+);
                                                     # Y = ones gives two equal columns
  gain: {method: lqr, Q: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
         R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}
monte_carlo:
  initial_state_box: {lower: [-1, -1, -5, -5], upper: [1, 1, 5, 5]}
  half_width: 1                    # the unmeasured e1' (m/s): its true value +- 1
  t_end: 20
