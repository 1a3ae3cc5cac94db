<!-- depth_pff_node in place of depthimage_to_laserscan: the same topics
     (image, camera_info beside it, scan) and range_min, range_max, scan_time,
     output_frame_id; scan_height is replaced by min_height..max_height. docs/ros.md. -->
<launch>
  <arg name="image" default="/camera/depth/image_raw"/>
  <arg name="scan" default="/scan"/>
  <arg name="sensor_height" default="0.30"/>
  <node pkg="travkit_ros" type="depth_pff_node" name="depth_pff_node" output="screen">
    <remap from="image" to="$(arg image)"/>
    <remap from="scan" to="$(arg scan)"/>
    <param name="range_min" value="0.45"/>            <!-- [m] -->
    <param name="range_max" value="10.0"/>            <!-- [m] -->
    <param name="scan_time" value="0.033"/>           <!-- [s] -->
    <param name="min_height" value="0.05"/>           <!-- [m] above the floor -->
    <param name="max_height" value="0.40"/>           <!-- [m] above the floor -->
    <param name="sensor_height" value="$(arg sensor_height)"/>  <!-- [m] camera above the floor -->
    <param name="sensor_pitch" value="0.0"/>          <!-- [rad], > 0 looks down -->
    <param name="output_frame_id" value="camera_depth_frame"/>
    <param name="diagnostics_period" value="1.0"/>    <!-- [s] between ~stats messages, 0 every frame -->
  </node>
</launch>
