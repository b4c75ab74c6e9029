<!-- The nodelets of reset_uio (src/ros/reset_uio_nodelet.cpp; doc/launch_frames.md). -->
<library path="lib/libreset_uio_nodelet">
  <class name="reset_uio/ResetUioNodelet" type="reset_uio::ResetUioNodelet" base_class_type="nodelet::Nodelet">
    <description>
      The R-UIO estimator of reset_uio_node (the same ResetUioNode class) as a nodelet: the
      same topics, params and services under the nodelet's name.
    </description>
  </class>
</library>
