<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cobra_viz</name>
  <version>0.1.0</version>
  <description>The 3D scene of a running stack in Foxglove's schemas (a ROS-free core), and the live Foxglove view that serves it with the contract topics.</description>
  <maintainer email="cobra-nav@example.org">COBRA navigation team</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>cobra_common</exec_depend>
  <exec_depend>cobra_sim</exec_depend>
  <exec_depend>cobra_local_nav</exec_depend>
  <!-- from PyPI, pinned in requirements.txt: foxglove-sdk (the live server), mcap and matplotlib (a bag's
       scene drawn), rosbags (CDR and the message definitions), websockets (the protocol client) -->
  <exec_depend>python3-foxglove-sdk</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-mcap</exec_depend>
  <exec_depend>python3-rosbags</exec_depend>
  <exec_depend>python3-websockets</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>rclpy</test_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>std_msgs</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
