r"""Launch the planner node with ``config/planner.yaml`` (needs a full ROS 2 install).

Usage::

    ros2 launch hdrrt_ros planner.launch.py
    ros2 launch hdrrt_ros planner.launch.py params_file:=/data/my_planner.yaml
    ros2 action send_goal --feedback /planner/plan_path hdrrt_interfaces/action/PlanPath \
        "{goal: {name: [...], position: [...]}, allowed_planning_time: 10.0}"

On Ctrl-C, launch sends SIGINT (then SIGTERM after ``sigterm_timeout``); the
node cancels running plans and shuts down.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description() -> LaunchDescription:
    """Return the planner node with its parameter file."""
    default_params = PathJoinSubstitution(
        [FindPackageShare('hdrrt_ros'), 'config', 'planner.yaml'])
    arguments = [
        DeclareLaunchArgument('params_file', default_value=default_params,
                              description='ROS 2 parameter file of the planner'),
    ]
    planner = Node(
        package='hdrrt_ros', executable='planner', name='planner', output='screen',
        parameters=[LaunchConfiguration('params_file')],
        sigterm_timeout='10')
    return LaunchDescription(arguments + [planner])
