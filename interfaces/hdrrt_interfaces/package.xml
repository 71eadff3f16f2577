<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hdrrt_interfaces</name>
  <version>0.1.0</version>
  <description>
    Messages, services and actions of hdrrt_ros: joint-space planning requests
    for HD-RRT* and the OMPL baselines (PlanPath), human-likeness evaluation of
    a trajectory (EvaluatePath, HumanLikeness), planning metrics, and a copy of
    MoveIt's MoveItErrorCodes.
  </description>
  <maintainer email="hdrrt-ros@users.noreply.github.com">hdrrt_ros maintainers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>

  <depend>builtin_interfaces</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>action_msgs</depend>

  <exec_depend>rosidl_default_runtime</exec_depend>

  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
