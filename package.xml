<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hdrrt_ros</name>
  <version>0.1.0</version>
  <description>
    Human-like motion planning by demonstration for anthropomorphic dual-arm
    robots: the HD-RRT* planner and the human-likeness index Q_P, after
    N. García, R. Suárez and J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE Transactions on
    Systems, Man, and Cybernetics: Systems, 2019.
  </description>
  <maintainer email="hdrrt-ros@users.noreply.github.com">hdrrt_ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_python</buildtool_depend>

  <!-- ROS 2 interfaces, used only by the nodes (the core is ROS-free). -->
  <depend>hdrrt_interfaces</depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <!-- Python libraries available as rosdep system keys. -->
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-scipy</exec_depend>

  <!-- Kinematics and collision checking: ros-jazzy-pinocchio, ros-jazzy-coal. -->
  <exec_depend>pinocchio</exec_depend>
  <exec_depend>coal</exec_depend>
  <!-- ros-jazzy-ompl is the C++ library only. The Python bindings this
       package imports (ompl 2.x) come from PyPI: `pip install ompl==2.0.1`. -->
  <exec_depend>ompl</exec_depend>
  <!-- Bag reading (mcap, rosbags) and time parameterisation (toppra) have no rosdep
       key; install from PyPI: `pip install mcap==1.6.0 rosbags==0.11.9 toppra==0.6.10`
       (see README.md). The interfaces come from the nested package hdrrt_interfaces. -->

  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
