#!/usr/bin/env python3
r"""Measure candidate libraries against our code on the shipped data (docs/dependencies.md).

The candidates are not dependencies: install them next to the package first::

    .venv/bin/python -m pip install --target /tmp/cand ur-analytic-ik==0.1.0.post3 \\
        pybvh==0.9.0 bvhio==1.5.4 pyglm==2.8.2 spatial-transform==1.3.3 --no-deps
    .venv/bin/python tools/compare_dependencies.py --site /tmp/cand ik
    .venv/bin/python tools/compare_dependencies.py --site /tmp/cand bvh --mocap DIR

``ik`` compares ``ur_analytic_ik.ur5`` with :mod:`hdrrt_ros.robot.ur_kinematics`
on every sample of ``bags/mapped`` (both arms) and at singular poses; ``bvh``
compares ``pybvh`` and ``bvhio`` with :mod:`hdrrt_ros.capture.bvh` on the BVH
files of the mapped trials and on malformed copies of one of them. Each prints
the differences and the time per call.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
import tempfile
import time
from typing import Any, Callable
import warnings

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _wrap(a: np.ndarray) -> np.ndarray:
    return (a + np.pi) % (2 * np.pi) - np.pi


def _per_call(fn: Callable[[], Any], n: int) -> float:
    t0 = time.perf_counter()
    fn()
    return (time.perf_counter() - t0) / n


def compare_ik() -> None:
    """Print FK/IK differences and times of ur_analytic_ik.ur5 against ours."""
    import ur_analytic_ik as uik

    from hdrrt_ros.io.bags import read_joint_states
    from hdrrt_ros.robot import ur_kinematics as ours

    trials = sorted((ROOT / 'bags' / 'mapped').iterdir())
    q = np.concatenate([read_joint_states(t, '/demonstration/joint_states').positions[:, k:k + 6]
                        for t in trials for k in (0, 6)])
    T = ours.ur_fk(q, ours.UR5)
    T_lib = np.array([uik.ur5.forward_kinematics(*x) for x in q])
    print(f'{len(trials)} trials, {len(q)} arm configurations')
    print(f'FK: max |dp| {np.abs(T[:, :3, 3] - T_lib[:, :3, 3]).max():.2e} m, '
          f'max |dR| {np.abs(T[:, :3, :3] - T_lib[:, :3, :3]).max():.2e}')
    sol = ours.ur_ik(T, ours.UR5)
    n_ours = n_lib = 0
    worst = 0.0
    for k, target in enumerate(T):
        lib = np.array(uik.ur5.inverse_kinematics(np.ascontiguousarray(target)))
        mine = sol.q[k][sol.valid[k]]
        n_ours, n_lib = n_ours + len(mine), n_lib + len(lib)
        for x in lib:
            worst = max(worst, np.abs(_wrap(mine - x)).max(axis=1).min())
    print(f'IK: {n_ours} solutions of ours, {n_lib} of the library; each of the library '
          f'within {worst:.2e} rad of one of ours')
    rng = np.random.default_rng(0)
    q_s = rng.uniform(-np.pi, np.pi, (200, 6))
    q_s[:, 4] = 0.0
    counts = [len(uik.ur5.inverse_kinematics(np.ascontiguousarray(t)))
              for t in ours.ur_fk(q_s)]
    print(f'wrist singular (theta5 = 0, 200 poses): library finds no solution for '
          f'{counts.count(0)}; its solution counts {sorted(set(counts))}')
    q_e = rng.uniform(-np.pi, np.pi, (500, 6))
    q_e[:, 2] = 0.0
    counts = [len(uik.ur5.inverse_kinematics(np.ascontiguousarray(t)))
              for t in ours.ur_fk(q_e)]
    print(f'stretched elbow (theta3 = 0, 500 poses): library solution counts '
          f'{sorted(set(counts))}')
    n = 2000
    poses = [np.ascontiguousarray(t) for t in T[:n]]
    lib_ik = _per_call(lambda: [uik.ur5.inverse_kinematics(t) for t in poses], n)
    ours_batch = _per_call(lambda: ours.ur_ik(T[:n], ours.UR5), n)
    ours_one = _per_call(lambda: [ours.ur_ik(t, ours.UR5) for t in poses[:200]], 200)
    lib_fk = _per_call(lambda: [uik.ur5.forward_kinematics(*x) for x in q[:n]], n)
    ours_fk = _per_call(lambda: ours.ur_fk(q[:n], ours.UR5), n)
    print(f'IK per pose: library {lib_ik * 1e6:.1f} us, ours batched {ours_batch * 1e6:.1f} us, '
          f'ours one pose per call {ours_one * 1e6:.1f} us')
    print(f'FK per configuration: library {lib_fk * 1e6:.1f} us, ours batched '
          f'{ours_fk * 1e6:.2f} us')


def _malformed(text: str) -> dict[str, str]:
    """Return the malformed variants of a BVH text that our reader rejects."""
    lines = text.split('\n')
    m = lines.index('MOTION')
    row = m + 13
    values = lines[row].split()

    def with_value(v: str) -> str:
        bad, vals = list(lines), list(values)
        vals[57] = v
        bad[row] = ' '.join(vals)
        return '\n'.join(bad)
    return {
        'row cut short': '\n'.join(lines[:m + 503] + [' '.join(lines[m + 503].split()[:40])]),
        'rows missing': '\n'.join(lines[:m + 503]) + '\n',
        'hierarchy cut': '\n'.join(lines[:100]),
        'nan value': with_value('nan'),
        'value 1.2.3': with_value('1.2.3'),
        'Frames too many': text.replace('Frames: 1083', 'Frames: 2000000'),
        'Frame Time 0': text.replace('Frame Time: .0083333', 'Frame Time: 0'),
        'channel count': text.replace('CHANNELS 3 Zrotation Yrotation Xrotation',
                                      'CHANNELS 3 Zrotation', 1),
        'Wrotation': text.replace('Xrotation', 'Wrotation', 2),
        'duplicate joint': text.replace('JOINT LeftForeArm', 'JOINT LeftArm'),
        'OFFSET five': text.replace('OFFSET 5.27950', 'OFFSET five', 1),
        'MOTON': text.replace('MOTION', 'MOTON'),
    }


def compare_bvh(mocap: Path) -> None:
    """Print position/rotation differences and times of pybvh and bvhio against ours."""
    import bvhio
    import pybvh

    from hdrrt_ros.capture import bvh as ours

    trials = sorted(p.name for p in (ROOT / 'bags' / 'mapped').iterdir())
    dp = dr = dp_io = 0.0
    t_ours = t_py = t_io = 0.0
    frames = 0
    for trial in trials:
        path = mocap / f'{trial}.bvh'
        t0 = time.perf_counter()
        motion = ours.load_bvh(path)
        poses = ours.forward_kinematics(motion, unit_m=1.0, skip_frames=0)
        t1 = time.perf_counter()
        pb = pybvh.read_bvh_file(path)
        positions = pb.node_positions()
        _, local = pb.to_rotmat()
        t2 = time.perf_counter()
        t_ours, t_py, frames = t_ours + t1 - t0, t_py + t2 - t1, frames + motion.n_frames
        world: dict[str, np.ndarray] = {}   # pybvh has local rotations only: chain them
        for node in pb.nodes:
            if not node.is_end_site():
                r = local[:, pb.joint_index[node.name]]
                world[node.name] = r if node.parent is None else world[node.parent.name] @ r
        for k, name in enumerate(motion.names):
            dp = max(dp, np.abs(positions[:, pb.node_index[name]] - poses.positions[:, k]).max())
            dr = max(dr, np.abs(world[name] - poses.rotations[:, k]).max())
        t0 = time.perf_counter()
        root = bvhio.readAsHierarchy(str(path))
        t_io += time.perf_counter() - t0
        joints = {j.Name: j for j, _, _ in root.layout()}
        for f in range(0, motion.n_frames, max(1, motion.n_frames // 20)):
            root.loadPose(f)
            for k, name in enumerate(motion.names):
                p = np.array(joints[name].PositionWorld, dtype=float)
                dp_io = max(dp_io, np.abs(p - poses.positions[f, k]).max())
    unit = ours.BVH_UNIT_M
    n = len(trials)
    print(f'{n} trials, {frames} frames')
    print(f'pybvh: max |dp| {dp * unit:.2e} m, max |dR| {dr:.2e}; bvhio: max |dp| '
          f'{dp_io * unit:.2e} m (20 frames per trial)')
    print(f'time per trial: ours {t_ours / n * 1e3:.0f} ms, pybvh {t_py / n * 1e3:.0f} ms '
          f'(parse + FK of every frame), bvhio {t_io / n * 1e3:.0f} ms (parse only)')
    text = (mocap / '62_01.bvh').read_bytes().decode().replace('\r', '')
    accepted = []
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter('ignore')
        bad = Path(tmp) / 'bad.bvh'
        cases = _malformed(text)
        for name, variant in cases.items():
            bad.write_text(variant)
            try:
                pybvh.read_bvh_file(bad).node_positions()
            except Exception:  # noqa: BLE001 - any error is a rejection here
                continue
            accepted.append(name)
    print(f'malformed copies of 62_01 accepted by pybvh: {len(accepted)} of {len(cases)} '
          f'({", ".join(accepted)})')


def main(argv: list[str] | None = None) -> int:
    """Run one comparison; return the exit status."""
    parser = argparse.ArgumentParser(prog='compare_dependencies',
                                     description=__doc__.split('\n')[0])
    parser.add_argument('--site', type=Path, required=True,
                        help='directory the candidates were installed into (pip --target)')
    parser.add_argument('what', choices=('ik', 'bvh'))
    parser.add_argument('--mocap', type=Path, default=ROOT.parent / 'shared' / 'data' / 'mocap',
                        help='folder of the CMU BVH files (default: ../shared/data/mocap)')
    args = parser.parse_args(argv)
    sys.path[:0] = [str(args.site), str(ROOT)]
    if args.what == 'ik':
        compare_ik()
    else:
        compare_bvh(args.mocap)
    return 0


if __name__ == '__main__':
    sys.exit(main())
