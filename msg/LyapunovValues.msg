# The vertex Lyapunov and sector values at a y sample (Theorems 2-3), for rqt_plot:
#   rqt_plot /reset_uio/lyapunov/max /reset_uio/lyapunov/V[0] /reset_uio/lyapunov/law_margin
std_msgs/Header header
float64[] V              # V_i = e_vi' P e_vi per vertex trajectory
float64 max              # max_i V_i
float64[] s              # s_i = e_vi' F e_vi (inside the jump sector when < 0)
float64[] V_tau          # V_i(tau_k); empty while tau_k is not armed
float64 law_lhs          # the law's condition is law_lhs < law_rhs (reset_law.h)
float64 law_rhs
float64 law_margin       # law_rhs - law_lhs: > 0 inside the jump set
bool in_jump_set
float64 floor            # V_floor: a reset needs max > floor (0 = off, the paper)
uint32 suppressed_by_floor  # resets due but blocked by the floor since the (re)start
float64 noise_sigma      # sigma the auto floor uses: declared, or the online estimate (auto; 0 until valid)
bool noise_sigma_estimated  # noise_sigma_auto and the estimate is valid (the transient is over)
uint32 vertex_count      # N_v
float64[] e_v            # the vertex errors e_vi, n entries per vertex, vertex after vertex (N_v * n)
