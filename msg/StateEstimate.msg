# The observer's state estimate x_hat(t) at the instant of the y sample that produced it.
# header.stamp = that y's stamp; header.frame_id = the node's ~frame_id.
std_msgs/Header header
float64[] x_hat          # n entries, the plant's units (plant.yaml)
uint32 reset_count       # resets k since the last (re)initialisation (0 for the C-UIO baseline)
bool in_jump_set         # the reset law's condition holds for the vertex set now
bool tau_armed           # tau_k is set: a reset is possible once V_i <= (1-eps) V_i(tau_k)
float64 max_V            # max_i V_i, V_i = e_vi' P e_vi (the vertex bound of e' P e)
float64 time_since_start # seconds since the observer was (re)initialised
float64[] x_lower       # certified interval x_lower <= x <= x_upper (interval.md): the vertex
float64[] x_upper       # hull x_hat - conv{e_vi}, inflated for sampling and noise; n entries each
