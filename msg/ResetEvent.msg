# One jump of the R-UIO (R-Obs) at t_k: x_hat+ = ..., e_vi+ = H e_vi for every vertex.
std_msgs/Header header   # stamp = t_k (the y sample at which the observer jumped)
uint32 index             # k = 1, 2, ... since the last (re)initialisation
uint8 law                # reset law 1..4 of (reset-laws)
float64 epsilon          # epsilon of (lyap-trm2)
float64 t                # t_k - t_0: seconds since the observer was (re)initialised
float64[] V_before       # V_i(t_k^-) per vertex
float64[] V_after        # V_i(t_k^+) = (H e_vi)' P (H e_vi)
float64[] V_tau          # V_i(tau_k): (lyap-trm2) held with V_i(t_k^-) <= (1-eps) V_i(tau_k)
float64[] x_hat_before   # x_hat(t_k^-), n entries
float64[] x_hat_after    # x_hat(t_k^+)
