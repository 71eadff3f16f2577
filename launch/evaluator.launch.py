r"""Launch the human-likeness evaluator with ``config/evaluator.yaml`` (full ROS 2 install).

Usage::

    ros2 launch hdrrt_ros evaluator.launch.py
    ros2 launch hdrrt_ros evaluator.launch.py cells_file:=/data/cells.npz
    ros2 topic echo /evaluator/human_likeness
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description() -> LaunchDescription:
    """Return the evaluator node with its parameter file and an optional cells file."""
    default_params = PathJoinSubstitution(
        [FindPackageShare('hdrrt_ros'), 'config', 'evaluator.yaml'])
    arguments = [
        DeclareLaunchArgument('cells_file', default_value='',
                              description="synergy cells .npz ('' = the shipped "
                                          "config/cells/free_movements.npz)"),
        DeclareLaunchArgument('params_file', default_value=default_params,
                              description='ROS 2 parameter file of the evaluator'),
    ]
    evaluator = Node(
        package='hdrrt_ros', executable='evaluator', name='evaluator', output='screen',
        parameters=[LaunchConfiguration('params_file'),
                    {'evaluation.cells_file': LaunchConfiguration('cells_file')}])
    return LaunchDescription(arguments + [evaluator])
