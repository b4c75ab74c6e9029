<!-- reset_uio/ResetUioNodelet, the node of observer.launch as a nodelet (doc/launch_frames.md):
     the same args, topics and params, in the nodelet manager `manager` (in `ns`), started here
     unless start_manager:=false (then load into a driver's manager, e.g. manager:=/camera_manager).
     roslaunch reset_uio observer_nodelet.launch [manager:=reset_uio_manager] [start_manager:=true] -->
<launch>
  <arg name="observer" default="$(find reset_uio)/config/paper_example_observer.yaml"/>
  <arg name="params" default="$(find reset_uio)/config/paper_example_node.yaml"/>
  <arg name="law" default=""/>
  <arg name="epsilon" default=""/>
  <arg name="kalman" default=""/>
  <arg name="x_hat0" default=""/>
  <arg name="tf" default=""/>
  <arg name="ns" default="/"/>
  <arg name="node_name" default="reset_uio"/>
  <arg name="u" default="u"/>
  <arg name="y" default="y"/>
  <arg name="manager" default="reset_uio_manager"/>
  <arg name="start_manager" default="true"/>
  <arg name="output" default="screen"/>

  <group ns="$(arg ns)">
    <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager"
          output="$(arg output)" required="true"/>
    <!-- the loader: its name is the nodelet's, its private params and remaps go to it -->
    <node pkg="nodelet" type="nodelet" name="$(arg node_name)"
          args="load reset_uio/ResetUioNodelet $(arg manager)" output="$(arg output)" required="true">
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
