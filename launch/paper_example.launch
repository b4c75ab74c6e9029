<!-- The paper example end to end: plant_sim_node (x(0) = (-5, -5, 10), unknown sine v) and
     reset_uio_node (box x2 in [-5, 5], law 1) with the Kalman baselines (~kalman_estimate,
     ~gdm_estimate; kalman:=false turns them off), the observer starting from the first y
     (x_hat0 from_output; x_hat0:="[0, 0, 0]" is the paper's start, config/paper_example_node.yaml).
     roslaunch reset_uio paper_example.launch [rviz:=true] [record:=true] [law:=2] [epsilon:=0.01]
       [x_hat0:="[0, 0, 0]"] [sampled:=false] -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="record" default="false"/>
  <arg name="bag" default="$(env HOME)/.ros/reset_uio_paper_example.bag"/>
  <arg name="observer" default="$(find reset_uio)/config/paper_example_observer.yaml"/>
  <!-- empty: the params file's value, else the node's own default (law 1, epsilon 0.005) -->
  <arg name="law" default=""/>
  <arg name="epsilon" default=""/>
  <arg name="kalman" default="true"/>
  <arg name="x_hat0" default="from_output"/>
  <!-- a second reset_uio_node, /reset_uio_sampled, on the sampled-data (discrete) design of the
       same plant at its 100 Hz for noise-free samples, as the simulated plant's are
       (config/paper_noise_free_observer.yaml; paper_sampled_observer.yaml is the noisy one),
       fed the same /u, /y -->
  <arg name="sampled" default="true"/>

  <include file="$(find reset_uio)/launch/observer.launch">
    <arg name="observer" value="$(arg observer)"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="epsilon" value="$(arg epsilon)"/>
    <arg name="kalman" value="$(arg kalman)"/>
    <arg name="x_hat0" value="$(arg x_hat0)"/>
  </include>
  <include if="$(arg sampled)" file="$(find reset_uio)/launch/observer.launch">
    <arg name="observer" value="$(find reset_uio)/config/paper_noise_free_observer.yaml"/>
    <arg name="node_name" value="reset_uio_sampled"/>
    <arg name="u" value="/u"/>
    <arg name="y" value="/y"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="epsilon" value="$(arg epsilon)"/>
    <arg name="kalman" value="false"/>
    <arg name="x_hat0" value="$(arg x_hat0)"/>
  </include>
  <!-- the plant starts when the observers (and the recorder) listen, so x(0) is seen by all -->
  <include file="$(find reset_uio)/launch/plant_sim.launch">
    <arg name="wait_for_subscribers" value="$(eval 1 + int(arg('record')) + int(arg('sampled')))"/>
    <arg name="start_delay" value="1.0"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find reset_uio)/rviz/reset_uio.rviz"/>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) /u /y /plant_sim/true_state /plant_sim/unknown_input /reset_uio/estimate /reset_uio/baseline_estimate /reset_uio/kalman_estimate /reset_uio/gdm_estimate /reset_uio/reset_events /reset_uio/lyapunov /reset_uio/design /reset_uio/unknown_input_estimate /reset_uio/residual /reset_uio/fault /plant_sim/fault_active /diagnostics /reset_uio_sampled/estimate /reset_uio_sampled/baseline_estimate"/>
</launch>
