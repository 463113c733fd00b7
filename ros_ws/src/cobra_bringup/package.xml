<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cobra_bringup</name>
  <version>0.1.0</version>
  <description>The whole stack brought up: run_stack.py's supervisor (the four node processes), its observer node,
    recorder and run folder, the goal choice; the in-process stack that the evaluation runs (the nodes' cores,
    called as the nodes call them), the evaluation's tables, report and figures, and the benchmarks behind bench.py.</description>
  <maintainer email="cobra-nav@example.org">COBRA navigation team</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <!-- the four nodes it starts, and the cores the in-process stack calls -->
  <exec_depend>cobra_common</exec_depend>
  <exec_depend>cobra_sim</exec_depend>
  <exec_depend>cobra_joint_ctrl</exec_depend>
  <exec_depend>cobra_local_nav</exec_depend>
  <exec_depend>cobra_planner</exec_depend>
  <exec_depend>cobra_viz</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- from PyPI, pinned in requirements.txt: matplotlib (run.png, the report's figures), rosbags (the
       recorder), mujoco, gymnasium, torch, ray and stable-baselines3 (the benchmarks) -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-rosbags</exec_depend>
  <exec_depend>python3-mujoco</exec_depend>
  <exec_depend>python3-gymnasium</exec_depend>
  <exec_depend>python3-torch</exec_depend>
  <exec_depend>python3-ray</exec_depend>
  <exec_depend>python3-stable-baselines3</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
