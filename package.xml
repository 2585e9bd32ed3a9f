<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>reflex_nav</name>
  <version>0.1.0</version>
  <description>reflex-nav: the Millán &amp; Torras (1992) reinforcement-learning path-finder as a ROS 2 node, a drop-in for Nav2's controller_server (FollowPath), written in Rust with no ROS client library (built by colcon-ros-cargo).</description>
  <maintainer email="dev@reflex-nav.invalid">reflex-nav developers</maintainer>
  <license>Apache-2.0</license>

  <!-- The messages the node speaks on the wire (msgs/ in the repository has their
       definitions); it links no ROS library, so these are run-time needs only. -->
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>bond</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>nav2_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>reflex_nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>unique_identifier_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>

  <!-- launch/: reflex_nav.launch.py and nav2_controller.launch.py (the standalone local
       costmap, its lifecycle manager, RewrittenYaml as nav2_bringup uses it). -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>nav2_common</exec_depend>
  <exec_depend>nav2_costmap_2d</exec_depend>
  <exec_depend>nav2_lifecycle_manager</exec_depend>

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>
