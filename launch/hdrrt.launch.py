r"""Launch the recorder, the planner and the evaluator with ``config/*.yaml`` (full ROS 2 install).

Usage::

    ros2 launch hdrrt_ros hdrrt.launch.py calibration_file:=/data/subject62.yaml
    ros2 launch hdrrt_ros hdrrt.launch.py recorder:=false      # planning and scoring only
    ros2 service call /planner/plan hdrrt_interfaces/srv/PlanPath "{...}"

Each node reads its own parameter file (``recorder.yaml``, ``planner.yaml``,
``evaluator.yaml`` in ``share/hdrrt_ros/config``); the evaluator scores what
the planner publishes on ``/planner/planned_trajectory``. The recorder needs a
subject calibration, so it starts only when ``recorder`` is true (default)
and ``calibration_file`` is given. Untested here: this machine has no
``ros2 launch`` (see README); the console scripts are what the tests run.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def _params(name: str) -> PathJoinSubstitution:
    return PathJoinSubstitution([FindPackageShare('hdrrt_ros'), 'config', f'{name}.yaml'])


def generate_launch_description() -> LaunchDescription:
    """Return the three nodes with their parameter files."""
    arguments = [
        DeclareLaunchArgument('recorder', default_value='true',
                              description='start the demonstration recorder'),
        DeclareLaunchArgument('calibration_file', default_value='',
                              description='subject calibration YAML of the recorder'),
        DeclareLaunchArgument('output_dir', default_value='~/hdrrt_ros/demonstrations',
                              description='folder of the recorded bags'),
        DeclareLaunchArgument('planner_params', default_value=_params('planner'),
                              description='parameter file of the planner'),
        DeclareLaunchArgument('evaluator_params', default_value=_params('evaluator'),
                              description='parameter file of the evaluator'),
        DeclareLaunchArgument('recorder_params', default_value=_params('recorder'),
                              description='parameter file of the recorder'),
    ]
    with_recorder = PythonExpression([
        "'", LaunchConfiguration('recorder'), "'.lower() == 'true' and '",
        LaunchConfiguration('calibration_file'), "' != ''"])
    nodes = [
        Node(package='hdrrt_ros', executable='planner', name='planner', output='screen',
             parameters=[LaunchConfiguration('planner_params')], sigterm_timeout='10'),
        Node(package='hdrrt_ros', executable='evaluator', name='evaluator', output='screen',
             parameters=[LaunchConfiguration('evaluator_params')], sigterm_timeout='10'),
        Node(package='hdrrt_ros', executable='recorder', name='recorder', output='screen',
             parameters=[LaunchConfiguration('recorder_params'), {
                 'recording.calibration_file': LaunchConfiguration('calibration_file'),
                 'recording.output_dir': LaunchConfiguration('output_dir')}],
             condition=IfCondition(with_recorder), sigterm_timeout='10'),
    ]
    return LaunchDescription(arguments + nodes)
