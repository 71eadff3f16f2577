"""Check and time the primitive scene backend against pinocchio + coal, in one process.

Usage (console script ``hdrrt_scene_bench``)::

    python -m hdrrt_ros.tools.scene_backend_bench                  # the full check
    python -m hdrrt_ros.tools.scene_backend_bench --configurations 20000 --motions 200

On the assembly task (``config/assembly_task.yaml``, the pipeline's field and
task region) it prints:

1. **Lower bounds.** For ``--configurations`` random configurations (half in
   the task region, half in the joint-limit box), every group distance of
   :class:`~hdrrt_ros.robot.primitives.PrimitiveScene` against
   ``DualArmScene.group_distances``: the largest excess of the lower bound
   over the exact distance (≤ coal's own GJK tolerance, 1e-9 m, expected),
   the largest error of the estimate on free groups, and how often validity
   differs or needed the exact fallback.
2. **Time per configuration** of ``query`` (collision and clearance
   together) at the batch sizes of ``--batches``, both backends
   alternating in this process, and the kernel alone; the ratio
   exact / primitives.
3. **Motions.** ``--motions`` random motions of length ``--step`` from the
   task region: the motion cost of Eq. (1) of [1] from each backend's
   distances (median and largest relative difference over motions valid in
   both), validity agreement, and every motion the primitive backend
   certifies free checked by the exact scene at ``--dense`` rad.
4. **Gradients.** On the free ones of ``--gradients`` random configurations,
   the kernel's group distance gradients against coal's and against central
   differences of the kernel's own estimates, ∇V of both backends, and the
   time per configuration of both backends' gradients (see
   :func:`gradient_check`, :func:`time_gradients`).

Times are medians over ``--repeats`` alternating rounds of CPU time of this
thread; quote the ratios, which hold on a loaded machine better than the
absolute figures.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from typing import Sequence

import numpy as np

from ..core.cost import MotionCost
from ..core.errors import HdrrtError
from ..core.field import PotentialField
from ..pipeline.planning import PlanningConfig, PlanningPipeline
from ..robot.primitives import PrimitiveScene

__all__ = ['lower_bound_check', 'time_queries', 'motion_check', 'gradient_check',
           'time_gradients', 'main']

#: coal's GJK/EPA tolerance in DualArmScene [m]: the exact distances' own error.
EXACT_TOLERANCE = 1e-9
#: Gradient norm [m/rad] below which gradient errors are measured absolutely: a group
#: whose distance hardly changes with q (two bodies moved by the same joints only).
GRADIENT_FLOOR = 1e-3


def _region_samples(pipeline: PlanningPipeline, n: int, rng: np.random.Generator
                    ) -> np.ndarray:
    """Draw n configurations: half uniform in the task region, half in the joint-limit box."""
    task = pipeline.task
    region = pipeline.task_region(task.q_start, task.q_goal)
    full = pipeline.configuration_space
    half = n // 2
    return np.vstack([rng.uniform(region.lower, region.upper, (half, 12)),
                      rng.uniform(full.lower, full.upper, (n - half, 12))])


def lower_bound_check(prim: PrimitiveScene, q: np.ndarray, chunk: int = 4096) -> dict:
    """Compare every group distance with the exact scene on configurations q (m, 12)."""
    exact = prim.exact
    excess, err_free, contact_low = -np.inf, 0.0, 0.0
    n_free = n_valid_diff = n_unsure = 0
    for s in range(0, len(q), chunk):
        qc = q[s:s + chunk]
        d = exact.group_distances(qc)
        est, low = prim.group_bounds(qc)
        free = d > 0.0
        if free.any():
            excess = max(excess, float((low - d)[free].max()))
            err_free = max(err_free, float(np.abs(est - d)[free].max()))
        # a group in contact must have a lower bound of 0
        if (~free).any():
            contact_low = max(contact_low, float(low[~free].max()))
        valid_exact = d.min(axis=1) > 0.0
        valid_low = low.min(axis=1) > 0.0
        unsure = ~valid_low & (est.min(axis=1) > 0.0)
        n_unsure += int(unsure.sum())
        n_valid_diff += int((valid_exact != (valid_low | (unsure & valid_exact))).sum())
        n_free += int(valid_exact.sum())
    return {'configurations': int(len(q)), 'free': n_free,
            'max_lower_bound_excess_m': excess, 'max_estimate_error_m': err_free,
            'max_lower_bound_in_contact_m': contact_low,
            'validity_differences': n_valid_diff, 'exact_fallbacks': n_unsure}


def _cpu_per_call(fn, q: np.ndarray, calls: int) -> float:
    t0 = time.thread_time()
    for _ in range(calls):
        fn(q)
    return (time.thread_time() - t0) / calls


def time_queries(prim: PrimitiveScene, pool: np.ndarray, batches: Sequence[int],
                 repeats: int = 5, budget_s: float = 0.05) -> list[dict]:
    """µs per configuration of both backends' ``query`` at each batch size (medians)."""
    exact = prim.exact
    rows = []
    for m in batches:
        q = np.ascontiguousarray(pool[:m])
        calls_e = max(1, int(budget_s / (6e-5 * m)))
        calls_p = max(1, int(budget_s / (4e-6 * m)))
        te, tp, tk = [], [], []
        for _ in range(repeats):
            te.append(_cpu_per_call(exact.query, q, calls_e))
            tp.append(_cpu_per_call(prim.query, q, calls_p))
            tk.append(_cpu_per_call(prim.group_bounds, q, calls_p))
        e, p, k = (float(np.median(t)) / m * 1e6 for t in (te, tp, tk))
        rows.append({'batch': int(m), 'exact_us': e, 'primitives_us': p, 'kernel_us': k,
                     'ratio': e / p})
    return rows


def motion_check(pipeline: PlanningPipeline, prim: PrimitiveScene, n: int, step: float,
                 dense: float, rng: np.random.Generator) -> dict:
    """Cost agreement and certification of n random motions of length ``step``."""
    task = pipeline.task
    region = pipeline.task_region(task.q_start, task.q_goal)
    exact = prim.exact
    costs = {}
    for name, scene in (('exact', exact), ('primitives', prim)):
        pf = PotentialField(pipeline.demonstrations, task.q_goal, scene,
                            pipeline.field_params)
        costs[name] = MotionCost.with_straight_motion_weights(
            pf, region, task.q_start, task.q_goal,
            resolution=pipeline.config.cost_resolution)
    q_a = rng.uniform(region.lower, region.upper, (n, 12))
    u = rng.normal(size=(n, 12))
    q_b = np.clip(q_a + step * u / np.linalg.norm(u, axis=1, keepdims=True),
                  region.lower, region.upper)
    batch = {k: c.motions(q_a, q_b) for k, c in costs.items()}
    ve, vp = batch['exact'].valid, batch['primitives'].valid
    both = ve & vp
    rel = np.abs(batch['primitives'].cost - batch['exact'].cost)[both] / np.abs(
        batch['exact'].cost[both])
    # every motion certified free by the primitive backend, densely in the exact model
    collisions = 0
    for i in np.flatnonzero(vp):
        p = max(2, int(np.ceil(np.linalg.norm(q_b[i] - q_a[i]) / dense)) + 1)
        pts = q_a[i] + np.linspace(0.0, 1.0, p)[:, None] * (q_b[i] - q_a[i])
        collisions += int(not exact.query(pts).valid.all())
    return {'motions': int(n), 'valid_exact': int(ve.sum()), 'valid_primitives': int(vp.sum()),
            'validity_differences': int((ve != vp).sum()),
            'cost_rel_diff_median': float(np.median(rel)) if rel.size else float('nan'),
            'cost_rel_diff_max': float(rel.max()) if rel.size else float('nan'),
            'certified_then_colliding': collisions, 'dense_step_rad': dense}


def _relative(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Return ‖a − b‖ / max(‖b‖, GRADIENT_FLOOR) over the last axis."""
    return np.linalg.norm(a - b, axis=-1) / np.maximum(np.linalg.norm(b, axis=-1),
                                                       GRADIENT_FLOOR)


def _median_max(x: np.ndarray) -> tuple[float, float]:
    return (float(np.median(x)), float(x.max())) if x.size else (float('nan'), float('nan'))


def gradient_check(pipeline: PlanningPipeline, prim: PrimitiveScene, q: np.ndarray,
                   step: float = 1e-6) -> dict:
    """Kernel group gradients against coal's and central differences; ∇V of both backends.

    On the free configurations of q (m, 12) (free in the exact scene):
    per group, the relative error (:data:`GRADIENT_FLOOR`) of
    ``PrimitiveScene.group_gradients`` against ``DualArmScene.group_gradients``
    (coal's witness points), and against central differences of the kernel's
    own estimates with ``step`` [rad] where the minimising pair is the same
    at q ± step e_k for every k, split by how the witness points were found
    (closed form; GJK, whose estimates carry GJK's 1e-7 m tolerance, so their
    differences are noisy at this step); then ∇V (Eqs. 2–6 of [1], the
    pipeline's demonstrations and field parameters) of each backend, whole
    and its repulsive part (Eqs. 5–6).
    """
    exact = prim.exact
    q = q[exact.query(q).valid]
    m, n = q.shape
    gg = prim.group_gradients(q)
    ng = gg.distance.shape[1]
    coal = np.array([exact.group_gradients(x) for x in q])
    eye = step * np.eye(n)
    plus = prim.group_gradients((q[:, None] + eye).reshape(-1, n))
    minus = prim.group_gradients((q[:, None] - eye).reshape(-1, n))
    fd = (plus.distance - minus.distance).reshape(m, n, ng).transpose(0, 2, 1) / (2 * step)
    same = ((plus.pair.reshape(m, n, ng) == gg.pair[:, None])
            & (minus.pair.reshape(m, n, ng) == gg.pair[:, None])).all(axis=1)
    err_fd = _relative(gg.gradient, fd)
    err_coal = _relative(gg.gradient, coal)
    groups = []
    for g, name in enumerate(prim.group_names):
        st = gg.status[:, g]
        closed, gjk = (st == 0) & same[:, g], (st == 1) & same[:, g]
        groups.append({
            'group': name, 'closed_form': int((st == 0).sum()), 'gjk': int((st == 1).sum()),
            'unresolved': int((st == 3).sum()), 'pair_switches': int((~same[:, g]).sum()),
            'fd_closed_form': _median_max(err_fd[closed, g]),
            'fd_gjk': _median_max(err_fd[gjk, g]),
            'coal': _median_max(err_coal[:, g]),
            'coal_gjk': _median_max(err_coal[st == 1, g])})
    fields = {}
    zero = dataclasses.replace(pipeline.field_params, goal_strength=0.0, path_strength=0.0)
    for part, params in (('whole', pipeline.field_params), ('repulsive', zero)):
        grads = []
        for scene in (exact, prim):
            pf = PotentialField(pipeline.demonstrations, pipeline.task.q_goal, scene, params)
            grads.append(np.array([pf.gradient(x) for x in q]))
        fields[part] = _median_max(_relative(grads[1], grads[0]))
    return {'configurations': int(m), 'step_rad': step, 'floor_m_per_rad': GRADIENT_FLOOR,
            'groups': groups, 'field_gradient': fields,
            'gradient_fallbacks': int(prim.gradient_fallbacks)}


def time_gradients(prim: PrimitiveScene, pool: np.ndarray, batches: Sequence[int],
                   repeats: int = 5, budget_s: float = 0.05) -> dict:
    """µs per configuration of the distance gradients: coal (one at a time) and the kernel.

    ``exact`` and ``one`` are ``gradient(q)`` per configuration of each
    backend; ``batch_<m>`` is ``PrimitiveScene.gradients`` of m at once.
    Medians of ``repeats`` alternating rounds, CPU time of this thread.
    """
    exact = prim.exact
    k = 20

    def per_config(scene):
        return lambda q: [scene.gradient(x) for x in q]

    fns = {'exact': (per_config(exact), pool[:k], max(1, int(budget_s / (2e-4 * k)))),
           'one': (per_config(prim), pool[:k], max(1, int(budget_s / (2e-5 * k))))}
    for m in batches:
        fns[f'batch_{m}'] = (prim.gradients, np.ascontiguousarray(pool[:m]),
                             max(1, int(budget_s / (5e-6 * m))))
    times: dict[str, list[float]] = {name: [] for name in fns}
    for _ in range(repeats):
        for name, (fn, q, calls) in fns.items():
            times[name].append(_cpu_per_call(fn, q, calls) / len(q) * 1e6)
    out = {name: float(np.median(t)) for name, t in times.items()}
    out['ratio_one'] = out['exact'] / out['one']
    return out


def main(argv: Sequence[str] | None = None) -> int:
    """Run the checks and print the tables; 0 when every check passes."""
    ap = argparse.ArgumentParser(prog='hdrrt_scene_bench', description=__doc__.split('\n')[0])
    ap.add_argument('--configurations', type=int, default=100_000,
                    help='random configurations of the lower-bound check (default 1e5)')
    ap.add_argument('--batches', type=int, nargs='+', default=[1, 8, 18, 46, 256])
    ap.add_argument('--repeats', type=int, default=5, help='alternating timing rounds')
    ap.add_argument('--motions', type=int, default=1000)
    ap.add_argument('--step', type=float, default=1.0, help='motion length [rad] (ε)')
    ap.add_argument('--dense', type=float, default=0.005,
                    help='dense re-check step of certified motions [rad]')
    ap.add_argument('--gradients', type=int, default=1000,
                    help='random configurations of the gradient check (0: none)')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--json', help='also write the figures to this file')
    args = ap.parse_args(argv)
    rng = np.random.default_rng(args.seed)
    try:
        pipeline = PlanningPipeline(PlanningConfig())
        prim = PrimitiveScene(pipeline.scene)
    except HdrrtError as err:
        print(f'hdrrt_scene_bench: {err}', file=sys.stderr)
        return 2
    out = {'model_sha256': prim.model.digest(), 'pairs': len(prim.model.pairs),
           'groups': len(prim.group_names)}
    print(f'primitive model: {len(prim.model.body_names)} bodies, {out["pairs"]} pairs in '
          f'{out["groups"]} groups (sha256 {out["model_sha256"][:12]})')
    lb = lower_bound_check(prim, _region_samples(pipeline, args.configurations, rng))
    out['lower_bounds'] = lb
    print(f'\nlower bounds, {lb["configurations"]} configurations ({lb["free"]} free): '
          f'max(low - exact) = {lb["max_lower_bound_excess_m"]:.3g} m on free groups, '
          f'max low = {lb["max_lower_bound_in_contact_m"]:.3g} m on groups in contact, '
          f'max |est - exact| on free groups = {lb["max_estimate_error_m"]:.3g} m, '
          f'validity differences {lb["validity_differences"]}, '
          f'exact fallbacks {lb["exact_fallbacks"]}')
    pool = _region_samples(pipeline, max(args.batches), rng)
    rng.shuffle(pool)
    rows = time_queries(prim, pool, args.batches, args.repeats)
    out['timing'] = rows
    print('\nquery (collision + clearance), CPU µs per configuration, same process:')
    print(f'{"batch":>6} {"exact":>9} {"primitives":>11} {"kernel":>8} {"ratio":>7}')
    for r in rows:
        print(f'{r["batch"]:6d} {r["exact_us"]:9.2f} {r["primitives_us"]:11.3f} '
              f'{r["kernel_us"]:8.3f} {r["ratio"]:7.1f}')
    if args.motions:
        mc = motion_check(pipeline, prim, args.motions, args.step, args.dense, rng)
        out['motions'] = mc
        print(f'\nmotions: {mc["motions"]} of {args.step} rad, valid {mc["valid_exact"]} '
              f'(exact) / {mc["valid_primitives"]} (primitives), differences '
              f'{mc["validity_differences"]}; cost of Eq. (1), relative difference median '
              f'{mc["cost_rel_diff_median"]:.2e}, max {mc["cost_rel_diff_max"]:.2e}; '
              f'certified by primitives yet colliding at {args.dense} rad: '
              f'{mc["certified_then_colliding"]}')
    if args.gradients:
        gc = gradient_check(pipeline, prim, _region_samples(pipeline, args.gradients, rng))
        out['gradients'] = gc
        print(f'\ngroup gradients, {gc["configurations"]} free configurations: relative '
              f'error ‖a − b‖ / max(‖b‖, {GRADIENT_FLOOR} m/rad), median / max; central '
              f'differences of the kernel\'s estimates (step {gc["step_rad"]} rad) where the '
              'minimising pair does not switch')
        print(f'{"group":20} {"closed":>6} {"gjk":>5} {"switch":>6} {"FD closed form":>19} '
              f'{"FD gjk":>19} {"coal":>19} {"coal, gjk":>19}')
        for r in gc['groups']:
            print(f'{r["group"]:20} {r["closed_form"]:6d} {r["gjk"]:5d} '
                  f'{r["pair_switches"]:6d} ' + ' '.join(
                      f'{a:9.1e} {b:9.1e}' for a, b in (r['fd_closed_form'], r['fd_gjk'],
                                                        r['coal'], r['coal_gjk'])))
        for part, (a, b) in gc['field_gradient'].items():
            print(f'∇V ({part}), primitives against exact: relative difference median '
                  f'{a:.2e}, max {b:.2e}')
        print(f'configurations whose gradient went to the exact scene: '
              f'{gc["gradient_fallbacks"]}')
        tg = time_gradients(prim, pool, args.batches, args.repeats)
        out['gradient_timing'] = tg
        print('gradients, CPU µs per configuration, same process: ' + ', '.join(
            f'{k} {v:.2f}' for k, v in tg.items()))
    if args.json:
        with open(args.json, 'w', encoding='utf-8') as fh:
            json.dump(out, fh, indent=2)
    ok = (lb['max_lower_bound_excess_m'] <= EXACT_TOLERANCE
          and lb['max_lower_bound_in_contact_m'] == 0.0 and lb['validity_differences'] == 0
          and out.get('motions', {}).get('certified_then_colliding', 0) == 0)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
