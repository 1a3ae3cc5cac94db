<!-- pff_node in place of pointcloud_to_laserscan: the same topics
     (cloud_in, scan) and parameter names; heights are above the floor. The
     sensor's pose in the base frame is given here (sensor_*); or set
     target_frame to take it from tf (then leave sensor_* out). docs/ros.md. -->
<launch>
  <arg name="cloud" default="/velodyne_points"/>
  <arg name="scan" default="/scan"/>
  <arg name="sensor_height" default="0.40"/>
  <node pkg="travkit_ros" type="pff_node" name="pff_node" output="screen">
    <remap from="cloud_in" to="$(arg cloud)"/>
    <remap from="scan" to="$(arg scan)"/>
    <param name="min_height" value="0.05"/>           <!-- [m] above the floor -->
    <param name="max_height" value="0.40"/>           <!-- [m] above the floor: the robot's height -->
    <param name="angle_min" value="-3.141592653589793"/>  <!-- [rad] -->
    <param name="angle_max" value="3.141592653589793"/>   <!-- [rad] -->
    <param name="angle_increment" value="0.006981317"/>   <!-- [rad], 0.4 deg -->
    <param name="scan_time" value="0.1"/>             <!-- [s] -->
    <param name="range_min" value="0.05"/>            <!-- [m] -->
    <param name="range_max" value="30.0"/>            <!-- [m] -->
    <param name="use_inf" value="true"/>
    <param name="sensor_height" value="$(arg sensor_height)"/>  <!-- [m] sensor above the floor -->
    <param name="detect_stairs" value="true"/>
    <param name="auto_floor" value="false"/>
    <param name="output_frame_id" value="base_scan"/>
    <param name="diagnostics_period" value="1.0"/>    <!-- [s] between ~stats messages, 0 every frame -->
  </node>
</launch>
