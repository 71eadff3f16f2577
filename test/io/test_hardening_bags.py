"""Bad bags through every reader: a clear error naming the file (and the topic).

Faults, each applied to a copy of a good bag: the MCAP truncated (a killed
writer), bytes of a chunk overwritten (corruption), ``metadata.yaml`` missing,
``metadata.yaml`` not YAML, the demonstration topic recorded with another
message type, a directory that is not a bag, and malformed custom data. The
readers: :mod:`hdrrt_ros.io.bags` (``read_joint_states``, ``read_messages``,
``bag_topics``, ``read_custom_metadata``), ``load_trial``/``load_trials``,
``arm_motion_from_bag`` and the ``map_bag`` tool (exit code 2), the
``hdrrt_replay`` tool (exit code 2) and the planning pipeline
(``PlanningSetupError``). The planner *process* with a bad bag (exit code 1,
one FATAL line) is in ``test/nodes/test_hardening_config.py``.
"""

from __future__ import annotations

import io
import os
from pathlib import Path
import re
import shutil

from mcap.reader import make_reader
import numpy as np
import pytest
import yaml

from hdrrt_ros.core.errors import HdrrtError
from hdrrt_ros.robot.description import ARM_JOINTS, SIDES
from hdrrt_ros.io import (bag_topics, BagCorruptedError, BagError, BagMetadataError,
                          BagNotFoundError, BagTopicError, BagWriter, read_custom_metadata,
                          read_joint_states, read_messages, write_joint_states, write_poses)
from hdrrt_ros.io.demonstrations import DEMONSTRATION_TOPIC, load_trial, load_trials
from hdrrt_ros.capture.trackers import arm_motion_from_bag

ROOT = Path(__file__).resolve().parents[2]
RAW_BAG = ROOT / 'bags' / 'raw' / '62_01'
JOINTS = [f'{s}_{j}' for s in SIDES for j in ARM_JOINTS]
SOURCE = yaml.safe_dump({'role': 'demonstration', 'trial': 'synthetic'})


def _write_demo(path: Path, rng: np.random.Generator, *, wrong_type: bool = False) -> Path:
    t = 1.0 + np.arange(120) / 30.0
    q = np.cumsum(rng.normal(scale=0.01, size=(t.size, 12)), axis=0)
    with BagWriter(path, metadata={'hdrrt_ros/source': SOURCE}) as bag:
        if wrong_type:
            quat = np.tile([0.0, 0.0, 0.0, 1.0], (t.size, 1))
            write_poses(bag, DEMONSTRATION_TOPIC, t, 'torso', q[:, :3], quat)
        else:
            write_joint_states(bag, DEMONSTRATION_TOPIC, t, JOINTS, q, np.zeros_like(q))
    return path


def _mcap(bag: Path) -> Path:
    return next(bag.glob('*.mcap'))


def _truncate(bag: Path) -> None:
    f = _mcap(bag)
    data = f.read_bytes()
    f.write_bytes(data[:len(data) // 2])


def _corrupt(bag: Path) -> None:
    f = _mcap(bag)
    data = bytearray(f.read_bytes())
    chunk = make_reader(io.BytesIO(bytes(data))).get_summary().chunk_indexes[0]
    mid = chunk.chunk_start_offset + chunk.chunk_length // 2
    data[mid:mid + 512] = b'\xff' * 512
    f.write_bytes(bytes(data))


def _bad_metadata(bag: Path) -> None:
    (bag / 'metadata.yaml').write_text('rosbag2_bagfile_information: [version: 9\n  oops: }\n')


def _not_a_bag(bag: Path) -> None:
    shutil.rmtree(bag)
    bag.mkdir()
    (bag / 'notes.txt').write_text('not a bag')


def _bad_custom(bag: Path) -> None:
    meta = bag / 'metadata.yaml'
    doc = yaml.safe_load(meta.read_text())
    doc['rosbag2_bagfile_information']['custom_data']['hdrrt_ros/source'] = 'role: [demo'
    meta.write_text(yaml.safe_dump(doc))


FAULTS = {
    'truncated': (_truncate, BagCorruptedError, 'truncated or corrupted MCAP'),
    'corrupted': (_corrupt, BagCorruptedError, 'corrupted'),
    'no_metadata': (lambda bag: (bag / 'metadata.yaml').unlink(), BagMetadataError,
                    'metadata.yaml: missing.*reindex'),
    'bad_metadata': (_bad_metadata, BagMetadataError, 'metadata.yaml: unreadable.*reindex'),
    'not_a_bag': (_not_a_bag, BagMetadataError, 'metadata.yaml: missing and no .mcap'),
    'bad_custom': (_bad_custom, BagMetadataError, "custom_data 'hdrrt_ros/source': not valid"),
}
#: Faults that only readers of the messages see (metadata-only readers succeed).
DATA_FAULTS = {'truncated', 'corrupted'}


@pytest.fixture()
def bad_bag(tmp_path, rng, request):
    fault = request.param
    bag = _write_demo(tmp_path / 'demo', rng)
    FAULTS[fault][0](bag)
    return fault, bag


def _check(err: BaseException, fault: str, bag: Path) -> None:
    _, cls, match = FAULTS[fault]
    assert isinstance(err, cls), (fault, type(err), err)
    assert isinstance(err, BagError) and isinstance(err, HdrrtError)
    text = str(err)
    assert str(bag) in text, text
    assert re.search(match, text), (match, text)
    assert 'Traceback' not in text


READERS = {
    'read_joint_states': lambda bag: read_joint_states(bag, DEMONSTRATION_TOPIC),
    'read_messages': lambda bag: read_messages(bag, DEMONSTRATION_TOPIC),
    'load_trial': lambda bag: load_trial(bag, joint_names=JOINTS),
    'load_trials': lambda bag: load_trials(bag.parent),
}


@pytest.mark.parametrize('bad_bag', sorted(FAULTS), indirect=True)
@pytest.mark.parametrize('reader', sorted(READERS))
def test_message_readers_name_the_file(bad_bag, reader):
    fault, bag = bad_bag
    if fault == 'bad_custom' and reader.startswith('read_'):
        READERS[reader](bag)            # the custom data is not theirs to parse
        return
    if fault == 'not_a_bag' and reader == 'load_trials':
        # in a folder of bags a sub-folder without .mcap is not a bag: ignored, and then
        # the folder holds none
        with pytest.raises(BagNotFoundError, match=f'{bag.parent}: no bag in this folder'):
            READERS[reader](bag)
        return
    with pytest.raises(BagError) as info:
        READERS[reader](bag)
    _check(info.value, fault, bag)
    if fault in DATA_FAULTS:       # says how to recover, or which topic failed to decode
        assert 'reindex' in str(info.value) or DEMONSTRATION_TOPIC in str(info.value)


@pytest.mark.parametrize('bad_bag', sorted(set(FAULTS) - DATA_FAULTS - {'bad_custom'}),
                         indirect=True)
def test_metadata_readers_name_the_file(bad_bag):
    fault, bag = bad_bag
    for read in (bag_topics, read_custom_metadata):
        with pytest.raises(BagError) as info:
            read(bag)
        _check(info.value, fault, bag)


def test_wrong_message_type_names_the_topic_and_both_types(tmp_path, rng):
    bag = _write_demo(tmp_path / 'demo', rng, wrong_type=True)
    for read in (READERS['read_joint_states'], READERS['load_trial'], READERS['load_trials']):
        with pytest.raises(BagTopicError) as info:
            read(bag)
        text = str(info.value)
        assert str(bag) in text and repr(DEMONSTRATION_TOPIC) in text
        assert 'geometry_msgs/msg/PoseStamped; expected sensor_msgs/msg/JointState' in text


def test_folder_of_bags_does_not_skip_an_unfinished_recording(tmp_path, rng):
    folder = tmp_path / 'demos'
    good = _write_demo(folder / 'a_good', rng)
    assert [t.name for t in load_trials(folder)] == ['a_good']
    killed = _write_demo(folder / 'b_killed', rng)
    (killed / 'metadata.yaml').unlink()
    with pytest.raises(BagMetadataError, match=r'b_killed/metadata.yaml: missing.*reindex'):
        load_trials(folder)
    assert len(load_trials([good])) == 1               # explicit lists are read as given
    empty = tmp_path / 'empty'
    (empty / 'sub').mkdir(parents=True)
    with pytest.raises(BagNotFoundError, match=f'{empty}: no bag in this folder'):
        load_trials(empty)
    with pytest.raises(BagNotFoundError, match='no such folder of bags'):
        load_trials(tmp_path / 'missing')


# -- raw tracker bags: arm_motion_from_bag and map_bag ----------------------------------------

needs_raw = pytest.mark.skipif(not RAW_BAG.is_dir(), reason=f'{RAW_BAG} not in the tree')


def _bad_calibration(bag: Path) -> None:
    meta = bag / 'metadata.yaml'
    doc = yaml.safe_load(meta.read_text())
    doc['rosbag2_bagfile_information']['custom_data']['hdrrt_ros/calibration'] = '[' * 5000
    meta.write_text(yaml.safe_dump(doc))


RAW_FAULTS = {
    'truncated': (_truncate, 'truncated or corrupted MCAP'),
    'no_metadata': (lambda bag: (bag / 'metadata.yaml').unlink(), 'metadata.yaml: missing'),
    'bad_calibration': (_bad_calibration,
                        "custom_data 'hdrrt_ros/calibration': not valid YAML"),
}


@needs_raw
@pytest.mark.parametrize('fault', sorted(RAW_FAULTS))
def test_raw_tracker_bag_faults_in_arm_motion_and_map_bag(tmp_path, fault, capsys):
    from hdrrt_ros.tools.map_bag import main as map_bag
    bag = tmp_path / RAW_BAG.name
    shutil.copytree(RAW_BAG, bag)
    damage, match = RAW_FAULTS[fault]
    damage(bag)
    with pytest.raises(BagError, match=match) as info:
        arm_motion_from_bag(bag)
    assert str(bag) in str(info.value)
    # the trial fails with the reason; the batch exits 1 at the end
    assert map_bag([str(bag), '--out', str(tmp_path / 'out')]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f'[1/1] {bag}: FAILED, no bag written: ') and match in err
    assert 'Traceback' not in err and err.endswith('map_bag: 1 of 1 trial(s) failed: 62_01\n')
    assert not (tmp_path / 'out' / RAW_BAG.name).exists()     # nothing half-written


# -- hdrrt_replay ------------------------------------------------------------------------------

@pytest.mark.parametrize('bad_bag', ['truncated', 'no_metadata', 'bad_metadata', 'not_a_bag'],
                         indirect=True)
def test_replay_exits_2_naming_the_file_before_any_ros_entity(bad_bag, capsys):
    try:
        from hdrrt_ros.nodes.replay_node import EXIT_BAD_INPUT, main as replay
    except ImportError as exc:  # pragma: no cover - depends on the environment
        if 'COLCON' in os.environ:
            raise
        pytest.skip(f'rclpy is not importable ({exc}); source /opt/ros/jazzy/setup.bash')
    fault, bag = bad_bag
    assert replay([str(bag)]) == EXIT_BAD_INPUT == 2
    err = capsys.readouterr().err
    assert err.startswith('hdrrt_replay: error: ') and str(bag) in err, err
    assert len(err.strip().splitlines()) == 1 and 'Traceback' not in err


# -- the planning pipeline --------------------------------------------------------------------

@pytest.mark.parametrize('bad_bag', ['corrupted', 'no_metadata'], indirect=True)
def test_planning_pipeline_names_the_bad_demonstration(bad_bag):
    from hdrrt_ros.pipeline.planning import PlanningConfig, PlanningPipeline, PlanningSetupError
    fault, bag = bad_bag
    with pytest.raises(PlanningSetupError) as info:
        PlanningPipeline(PlanningConfig(demonstrations=(str(bag.parent),)))
    text = str(info.value)
    assert text.startswith('demonstrations: ') and str(bag) in text, text
    assert isinstance(info.value.__cause__, FAULTS[fault][1])
