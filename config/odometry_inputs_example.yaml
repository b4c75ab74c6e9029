# reset_uio_node inputs from a wheeled robot's standard topics (doc/input_sources.md): load
# beside an observer with p = 3 outputs and q = 2 known inputs, e.g.
#   <rosparam command="load" file="$(find reset_uio)/config/odometry_inputs_example.yaml"/>
# inside the node tag. Topics resolve in the node's namespace, as y and u do.
#
# y = (forward speed, yaw rate, left wheel speed): the odometry's twist (the trigger: one y
# per /odom message, at its stamp) and the left wheel's joint velocity, the latest
# /joint_states sample stamped at or before each /odom stamp.
y_sources:
  - topic: odom
    type: nav_msgs/Odometry
    fields: [twist.twist.linear.x, twist.twist.angular.z]
    trigger: true
  - topic: joint_states
    type: sensor_msgs/JointState
    fields: [velocity.wheel_left_joint]
# u = the commanded (v, omega): geometry_msgs/Twist has no header, so each /cmd_vel is
# stamped with its arrival ROS time (counted as stamped_on_arrival in /diagnostics) and
# held until the next one (zero-order hold).
u_sources:
  - topic: cmd_vel
    type: geometry_msgs/Twist
    fields: [linear.x, angular.z]
source_timeout: 0.05        # s (wall time) a y sample waits for /joint_states at its stamp
