# reset_uio_node params for the paper example (Section Simulation): x(0) = (-5, -5, 10) is
# known except x2 ∈ [-5, 5] (Assumption 1), the observer starts at x̂(0) = 0.
# Loaded beside config/paper_example_observer.yaml (the `ruio_design design` output).
# x̂(0) = 0 explicitly: it is the paper's start, behind every number of Table tble-ISE and
# the tests that assert them. Without this key the node takes x̂(0) from the first y
# (x_hat0: from_output, the default for user plants; doc/initialization.md).
x_hat0: [0.0, 0.0, 0.0]
slab_k: 3.0                 # from_output only: vertices of the box cut by |C x - y(0)| <= slab_k noise_sigma
                            # (auto: sigma_hat once valid, the whole box before)
initial_state_box:
  lower: [-5.0, -5.0, 10.0]
  upper: [-5.0, 5.0, 10.0]
reset_law: 1                # (reset-laws) 1..4; only law 1 is proven (Theorem 3)
epsilon: 0.005              # (lyap-trm2)
enable_reset: true
rearm_on_fresh_entry: false
publish_baseline: true      # ~baseline_estimate: the C-UIO on the same samples
kalman: false               # ~kalman_estimate, ~gdm_estimate: the Kalman baselines (doc/kalman.md;
                            # paper_example.launch turns them on)
kalman_q_v: 1.0             # (units of v)^2/s: v's random-walk intensity in the augmented filter
max_gap: 1.0                # s between y samples before the observer reinitialises
noise_sigma: 0.0            # std of the noise on each y (0 = none declared; auto = estimated online)
reset_floor: auto           # reset only while max_i V_i > kappa trace(P Sigma) (0 with noise_sigma 0)
reset_floor_kappa: 1.0
min_reset_interval: 0.0     # s between resets (0 = the paper)
max_future: 0.5             # s a stamp may lead ROS time
input_history: 5.0          # s of u samples kept
sync_timeout: 0.05          # wall s a y waits for the u in force at its t_{k-1} (doc/input_sync.md)
queue_size:                 # roscpp queues: 1 s at 1 kHz (a stalled reader loses nothing)
  input: 1000               # u, y subscribers
  output: 1000              # ~estimate, ~baseline_estimate, ~lyapunov, ~reset_events
# Frames (REP 105, doc/launch_frames.md). NAME: the node's name without the leading '/'
# (reset_uio, obs_a/reset_uio), so instances loading this file do not share a frame.
# frame_id: odom            # header.frame_id of ~estimate etc. (default: tf/parent_frame)
tf:
  enabled: false
  parent_frame: odom
  # child_frame: NAME_estimate (the default)
  position_indices: [0, 1, 2]
markers:
  enabled: true
  # frame_id: NAME_error    # the error space of the vertex markers (rviz/reset_uio.rviz: reset_uio_error)
  indices: [0, 1, 2]        # error coordinates drawn as x, y, z
  history: 10.0             # s of vertex trajectories
  period: 0.1               # s between ~markers messages
  scale: 0.2                # rviz metres per error unit
  cone:                     # jump set boundary eᵀFe = 0 of (R-Obs) in the drawn coordinates
    enabled: true
    radius_factor: 1.5      # radius = radius_factor × largest drawn ‖e_vi‖ ...
    min_radius: 6.0         # ... but at least this (error units; ~ half of ‖e(0)‖)
    segments: 64            # rim points per nappe
