"""Parameter declaration and validation from the core dataclasses."""

from __future__ import annotations

from rclpy.node import Node
from rclpy.parameter import Parameter

from hdrrt_ros.core.planners.hdrrt_star import HdrrtStarParams
from hdrrt_ros.nodes.parameters import ParamsBinding


def test_declared_with_ranges_and_validated_by_the_dataclass(ros_context):
    node = Node('param_test', context=ros_context)
    seen = []
    binding = ParamsBinding(node, 'hdrrt_star', HdrrtStarParams(), seen.append)
    desc = node.describe_parameter('hdrrt_star.goal_bias')
    assert desc.floating_point_range[0].to_value == 1.0
    assert 'goal' in desc.description
    ok = node.set_parameters([Parameter('hdrrt_star.step_size', value=0.5)])[0]
    assert ok.successful and binding.value.step_size == 0.5 and seen[-1].step_size == 0.5
    bad = node.set_parameters([Parameter('hdrrt_star.max_rejections', value=0)])[0]
    assert not bad.successful and binding.value.max_rejections == 100
    wrong_type = node.set_parameters([Parameter('hdrrt_star.goal_bias', value='x')])[0]
    assert not wrong_type.successful
    node.destroy_node()
