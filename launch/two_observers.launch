<!-- Two R-UIOs on one plant (doc/launch_frames.md): plant_sim_node publishes /u, /y, and the
     observers /obs_law1/reset_uio (law 1) and /obs_law2/reset_uio (law 2) both read them
     (observer.launch's u, y args); each publishes ~estimate and its own tf and marker frames
     (obs_law1/reset_uio_estimate, obs_law1/reset_uio_error, ...).
     roslaunch reset_uio two_observers.launch [law_a:=1] [law_b:=2] [tf:=true] -->
<launch>
  <arg name="observer" default="$(find reset_uio)/config/paper_example_observer.yaml"/>
  <arg name="params" default="$(find reset_uio)/config/paper_example_node.yaml"/>
  <arg name="law_a" default="1"/>
  <arg name="law_b" default="2"/>
  <arg name="ns_a" default="obs_law1"/>
  <arg name="ns_b" default="obs_law2"/>
  <arg name="tf" default="true"/>
  <arg name="x_hat0" default="from_output"/>
  <arg name="output" default="screen"/>

  <include file="$(find reset_uio)/launch/observer.launch">
    <arg name="observer" value="$(arg observer)"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="law" value="$(arg law_a)"/>
    <arg name="x_hat0" value="$(arg x_hat0)"/>
    <arg name="tf" value="$(arg tf)"/>
    <arg name="ns" value="$(arg ns_a)"/>
    <arg name="u" value="/u"/>
    <arg name="y" value="/y"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <include file="$(find reset_uio)/launch/observer.launch">
    <arg name="observer" value="$(arg observer)"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="law" value="$(arg law_b)"/>
    <arg name="x_hat0" value="$(arg x_hat0)"/>
    <arg name="tf" value="$(arg tf)"/>
    <arg name="ns" value="$(arg ns_b)"/>
    <arg name="u" value="/u"/>
    <arg name="y" value="/y"/>
    <arg name="output" value="$(arg output)"/>
  </include>
  <!-- the plant starts when both observers listen on /y, so both see x(0) -->
  <include file="$(find reset_uio)/launch/plant_sim.launch">
    <arg name="wait_for_subscribers" value="2"/>
    <arg name="start_delay" value="1.0"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
