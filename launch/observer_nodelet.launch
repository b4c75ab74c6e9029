<!-- reset_uio/ResetUioNodelet, the node of observer.launch as a nodelet (doc/launch_frames.md):
     the same args, topics and params (observer.launch with its `manager` arg), in the nodelet
     manager `manager` (in `ns`), started here unless start_manager:=false (then it loads into
     a manager started elsewhere, e.g. a driver's: manager:=/driver_manager).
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
  </group>
  <include file="$(find reset_uio)/launch/observer.launch">
    <arg name="observer" value="$(arg observer)"/>
    <arg name="params" value="$(arg params)"/>
    <arg name="law" value="$(arg law)"/>
    <arg name="epsilon" value="$(arg epsilon)"/>
    <arg name="kalman" value="$(arg kalman)"/>
    <arg name="x_hat0" value="$(arg x_hat0)"/>
    <arg name="tf" value="$(arg tf)"/>
    <arg name="ns" value="$(arg ns)"/>
    <arg name="node_name" value="$(arg node_name)"/>
    <arg name="u" value="$(arg u)"/>
    <arg name="y" value="$(arg y)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
