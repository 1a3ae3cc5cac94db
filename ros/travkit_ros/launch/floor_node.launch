<!-- floor_node: sensor_msgs/FluidPressure on `pressure` -> the current floor
     (`floor`, std_msgs/Int32), its height above the first floor found
     (`floor_height`, std_msgs/Float64) and each change of floor
     (`floor_events`, std_msgs/String). Every parameter is a field of
     travkit::floors::FloorEstimatorParams under its own name; the values
     below are its defaults, listed so they are easy to change. docs/ros.md. -->
<launch>
  <arg name="pressure" default="/pressure"/>
  <node pkg="travkit_ros" type="floor_node" name="floor_node" output="screen">
    <remap from="pressure" to="$(arg pressure)"/>
    <param name="low_pass_cutoff_hz" value="0.1"/>       <!-- [Hz] -->
    <param name="window_s" value="10.0"/>                <!-- [s] variance window -->
    <param name="stairs_variance_pa2" value="10.0"/>     <!-- [Pa^2] above the noise: on stairs -->
    <param name="departure_pa" value="12.0"/>            <!-- [Pa] leaving a floor's level, about 1 m -->
    <param name="min_transition_speed_mps" value="0.045"/>  <!-- [m/s] slower is weather, not a floor change -->
    <param name="ride_speed_mps" value="0.7"/>           <!-- [m/s] this fast for ride_share of the height: elevator -->
    <param name="min_floor_sigma_pa" value="6.0"/>       <!-- [Pa] -->
    <param name="temperature_k" value="293.15"/>         <!-- [K] air column, for heights -->
    <param name="max_gap_s" value="120.0"/>              <!-- [s] longer silences restart the estimator -->
    <param name="queue_size" value="100"/>
    <param name="report_period" value="0.0"/>            <!-- [s] statistics log line, 0 off -->
  </node>
</launch>
