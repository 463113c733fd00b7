<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cobra_local_nav</name>
  <version>0.1.0</version>
  <description>CPG gait generation, gait library and tactile Adaptors for COBRA local navigation.</description>
  <maintainer email="cobra-nav@example.org">COBRA navigation team</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>cobra_common</exec_depend>
  <exec_depend>cobra_sim</exec_depend>
  <exec_depend>cobra_joint_ctrl</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- from PyPI, pinned in requirements.txt -->
  <exec_depend>python3-gymnasium</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-safetensors</exec_depend>
  <exec_depend>python3-ray</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-cma</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
