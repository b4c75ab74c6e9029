# What the running observer is (latched on ~design, for whoever joins late).
std_msgs/Header header
uint32 n                 # states
uint32 p                 # outputs y
uint32 q                 # known inputs u
uint32 m                 # unknown inputs v
float64 lambda_f         # Theorem 1 grid point (LMI-stab1, LMI-stab2)
float64 lambda_j
float64 tau_j
float64 margin           # SDP margin t of the design (0 if unknown)
float64 spectral_abscissa_N   # max Re eig(N) of the C-UIO error dynamics e' = N e
uint8 law                # current reset law 1..4
string law_description
bool law_proven          # only law 1 has the stability proof (Theorem 3)
float64 epsilon
bool enable_reset
bool rearm_on_fresh_entry
float64 noise_sigma      # declared std of the noise on each y (0 = none)
bool noise_sigma_auto    # sigma estimated online instead (its value: ~lyapunov/noise_sigma)
float64 noise_sigma_window   # s, time constant of the online estimate
float64 reset_floor      # V_floor in force (0 = off)
bool reset_floor_auto    # V_floor = reset_floor_kappa * trace(P Sigma)
float64 reset_floor_kappa
float64 min_reset_interval   # s (0 = off)
uint32 vertex_count      # N_v of the box corners (x_hat0_mode given); 0 with from_output (set by each start's y)
string x_hat0_mode       # "given": x_hat0 below; "from_output": x_hat(0) and the vertices from each start's y
float64[] x_hat0         # empty with from_output
float64[] box_lower
float64[] box_upper
string[] note_keys       # observer.yaml notes: (design report summary)
string[] note_values
