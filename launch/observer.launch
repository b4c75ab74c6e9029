<!-- reset_uio_node on an observer designed by `ruio_design design` (doc/design.md §1.2).
     roslaunch reset_uio observer.launch observer:=/path/observer.yaml params:=/path/node.yaml
     law / epsilon / kalman / x_hat0 / tf override the params file when given (x_hat0:
     from_output or a YAML list, e.g. x_hat0:="[0, 0, 0]"); the node is `ns`/`node_name`, its
     inputs the topics `u`, `y` (relative: in `ns`; u:=/u y:=/y feeds several namespaces
     from one plant). manager:=NAME loads it as the nodelet reset_uio/ResetUioNodelet into
     that nodelet manager instead (observer_nodelet.launch). Frames: doc/launch_frames.md. -->
<launch>
  <arg name="observer" default="$(find reset_uio)/config/paper_example_observer.yaml"/>
  <arg name="params" default="$(find reset_uio)/config/paper_example_node.yaml"/>
  <arg name="law" default=""/>
  <arg name="epsilon" default=""/>
  <!-- true/false: the Kalman baselines on ~kalman_estimate, ~gdm_estimate (doc/kalman.md);
       empty: the params file's `kalman` (default false) -->
  <arg name="kalman" default=""/>
  <arg name="x_hat0" default=""/>
  <!-- true/false: publish the tf tf/parent_frame -> tf/child_frame; empty: the params file's -->
  <arg name="tf" default=""/>
  <arg name="ns" default="/"/>
  <arg name="node_name" default="reset_uio"/>
  <!-- the input topics (reset_uio/Signal), resolved in `ns` unless absolute -->
  <arg name="u" default="u"/>
  <arg name="y" default="y"/>
  <!-- empty: the node reset_uio_node; else the nodelet manager to load the nodelet into -->
  <arg name="manager" default=""/>
  <arg name="output" default="screen"/>

  <group ns="$(arg ns)">
    <!-- as a nodelet: this is the loader, its name, private params and remaps are the nodelet's -->
    <node pkg="$(eval 'nodelet' if manager else 'reset_uio')" type="$(eval 'nodelet' if manager else 'reset_uio_node')"
          args="$(eval 'load reset_uio/ResetUioNodelet ' + manager if manager else '')"
          name="$(arg node_name)" output="$(arg output)" required="true">
      <remap from="u" to="$(arg u)"/>
      <remap from="y" to="$(arg y)"/>
      <rosparam command="load" file="$(arg observer)"/>
      <rosparam command="load" file="$(arg params)"/>
      <param if="$(eval arg('law') != '')" name="reset_law" value="$(arg law)" type="int"/>
      <param if="$(eval arg('epsilon') != '')" name="epsilon" value="$(arg epsilon)" type="double"/>
      <param if="$(eval arg('kalman') != '')" name="kalman" value="$(arg kalman)" type="bool"/>
      <rosparam if="$(eval arg('x_hat0') != '')" param="x_hat0" subst_value="true">$(arg x_hat0)</rosparam>
      <param if="$(eval arg('tf') != '')" name="tf/enabled" value="$(arg tf)" type="bool"/>
    </node>
  </group>
</launch>
