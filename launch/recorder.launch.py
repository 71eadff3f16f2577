r"""Launch the demonstration recorder with ``config/recorder.yaml`` (needs a full ROS 2 install).

Usage::

    ros2 launch hdrrt_ros recorder.launch.py calibration_file:=/data/subject62.yaml \
        output_dir:=/data/demonstrations
    ros2 service call /recorder/start_recording std_srvs/srv/Trigger
    ros2 service call /recorder/stop_recording std_srvs/srv/Trigger

On Ctrl-C, launch sends SIGINT, then SIGTERM after ``sigterm_timeout``; the
recorder finalises an open bag on either signal.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description() -> LaunchDescription:
    """Return the recorder node with its parameter file and the two required overrides."""
    default_params = PathJoinSubstitution(
        [FindPackageShare('hdrrt_ros'), 'config', 'recorder.yaml'])
    arguments = [
        DeclareLaunchArgument('calibration_file',
                              description='subject calibration YAML (required)'),
        DeclareLaunchArgument('output_dir', default_value='~/hdrrt_ros/demonstrations',
                              description='folder of the recorded bags'),
        DeclareLaunchArgument('role', default_value='demonstration',
                              description='role stored in the bags (demonstration, free, ...)'),
        DeclareLaunchArgument('params_file', default_value=default_params,
                              description='ROS 2 parameter file of the recorder'),
    ]
    recorder = Node(
        package='hdrrt_ros', executable='recorder', name='recorder', output='screen',
        parameters=[LaunchConfiguration('params_file'), {
            'recording.calibration_file': LaunchConfiguration('calibration_file'),
            'recording.output_dir': LaunchConfiguration('output_dir'),
            'recording.role': LaunchConfiguration('role'),
        }],
        sigterm_timeout='10')
    return LaunchDescription(arguments + [recorder])
