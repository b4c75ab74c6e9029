<!-- reset_uio_node on an observer designed by `ruio_design design` (doc/design.md §1.2).
     roslaunch reset_uio observer.launch observer:=/path/observer.yaml params:=/path/node.yaml
     law / epsilon / kalman override the params file when given; topics u, y are in `ns`. -->
<launch>
  <arg name="observer" default="$(find reset_uio)/config/paper_example_observer.yaml"/>
  <arg name="params" default="$(find reset_uio)/config/paper_example_node.yaml"/>
  <arg name="law" default=""/>
  <arg name="epsilon" default=""/>
  <!-- true/false: the Kalman baselines on ~kalman_estimate, ~gdm_estimate (doc/kalman.md);
       empty: the params file's `kalman` (default false) -->
  <arg name="kalman" default=""/>
  <arg name="ns" default="/"/>
  <arg name="node_name" default="reset_uio"/>
  <arg name="output" default="screen"/>

  <group ns="$(arg ns)">
    <node pkg="reset_uio" type="reset_uio_node" name="$(arg node_name)" output="$(arg output)" required="true">
      <rosparam command="load" file="$(arg observer)"/>
      <rosparam command="load" file="$(arg params)"/>
      <param if="$(eval arg('law') != '')" name="reset_law" value="$(arg law)" type="int"/>
      <param if="$(eval arg('epsilon') != '')" name="epsilon" value="$(arg epsilon)" type="double"/>
      <param if="$(eval arg('kalman') != '')" name="kalman" value="$(arg kalman)" type="bool"/>
    </node>
  </group>
</launch>
