<!-- plant_sim_node: the plant of plant.yaml by exact discretisation, publishing u, y
     (and ~true_state, ~unknown_input) in `ns`. -->
<launch>
  <arg name="plant" default="$(find reset_uio)/config/paper_example_plant.yaml"/>
  <arg name="params" default="$(find reset_uio)/config/paper_example_sim.yaml"/>
  <arg name="ns" default="/"/>
  <arg name="output" default="screen"/>
  <!-- start only once this many nodes listen on y (e.g. the observer and a recorder) -->
  <arg name="wait_for_subscribers" default="0"/>
  <arg name="start_delay" default="0.0"/>

  <group ns="$(arg ns)">
    <node pkg="reset_uio" type="plant_sim_node" name="plant_sim" output="$(arg output)">
      <param name="plant_file" value="$(arg plant)"/>
      <rosparam command="load" file="$(arg params)"/>
      <param name="wait_for_subscribers" value="$(arg wait_for_subscribers)" type="int"/>
      <param name="start_delay" value="$(arg start_delay)" type="double"/>
    </node>
  </group>
</launch>
