<!-- floor_node: sensor_msgs/FluidPressure on `pressure` -> the current floor
     (`floor`, std_msgs/Int32), its height above the first floor found
     (`floor_height`, std_msgs/Float64) and each change of floor
     (`floor_events`, std_msgs/String). With use_imu, also sensor_msgs/Imu
     on `imu` -> elevator rides (`elevator_rides`, std_msgs/String) from the
     vertical acceleration, cross-checked by the same pressure. The floor
     parameters are fields of travkit::floors::FloorEstimatorParams under
     their own names, the elevator ones fields of
     travkit::floors::ElevatorParams as elevator_<field>; the values below
     are their defaults, listed so they are easy to change. docs/ros.md. -->
<launch>
  <arg name="pressure" default="/pressure"/>
  <arg name="use_imu" default="false"/>
  <arg name="imu" default="/imu"/>
  <node pkg="travkit_ros" type="floor_node" name="floor_node" output="screen">
    <remap from="pressure" to="$(arg pressure)"/>
    <remap from="imu" to="$(arg imu)"/>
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

    <param name="use_imu" value="$(arg use_imu)"/>        <!-- subscribe imu, publish elevator_rides -->
    <param if="$(arg use_imu)" name="imu_up_x" value="0.0"/>               <!-- IMU axis pointing up, for messages without orientation -->
    <param if="$(arg use_imu)" name="imu_up_y" value="0.0"/>
    <param if="$(arg use_imu)" name="imu_up_z" value="1.0"/>               <!-- REP 103 mounting: +z -->
    <param if="$(arg use_imu)" name="imu_wait_s" value="1.0"/>             <!-- [s] stamp time one stream waits for the other -->
    <param if="$(arg use_imu)" name="imu_queue_size" value="1000"/>
    <param if="$(arg use_imu)" name="elevator_pulse_threshold_mps2" value="0.15"/>  <!-- [m/s^2] smoothed |a| of a pulse -->
    <param if="$(arg use_imu)" name="elevator_min_pulse_s" value="0.8"/>   <!-- [s] -->
    <param if="$(arg use_imu)" name="elevator_max_activity_mps2" value="0.35"/>     <!-- [m/s^2] above: walking, no ride -->
    <param if="$(arg use_imu)" name="elevator_min_ride_height_m" value="1.5"/>      <!-- [m] -->
    <param if="$(arg use_imu)" name="elevator_baro_tolerance_m" value="1.0"/>       <!-- [m] plus baro_tolerance_ratio of |height| -->
    <param if="$(arg use_imu)" name="elevator_max_gap_s" value="0.5"/>     <!-- [s] a longer Imu silence drops the ride in progress -->
  </node>
</launch>
