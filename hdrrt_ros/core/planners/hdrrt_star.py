"""HD-RRT*: RRT* over the demonstration potential field, Sec. IV-B of [1].

RRT* (Karaman & Frazzoli [2]) minimising the path cost of Eq. (1) of [1],
with the modifications of Akgun & Stilman [3] that the paper adopts and its
own extension procedure:

* goal bias α before the first solution;
* after it, solution-biased sampling with probability β (a sample in a ball
  of radius ``solution_sample_radius``·ε around a node of the best path) and
  node rejection for uniform samples: x is discarded when
  c(x_near) + h(x_near, x) + h(x, x_goal) cannot beat the best cost, with the
  admissible bound h = ω_P‖·‖ (c_I, c_D ≥ 0);
* CSTEER (Alg. 1 of [1]): with probability 1 − γ the standard step of at most
  ε toward the sample; with probability γ a step of length ε toward q_goal,
  along −∇V or along a random unit vector orthogonal to ∇V, chosen with
  probabilities ω_P : ω_I : ω_D;
* parent choice and rewiring over the k = ⌈k_RRT ln n⌉ nearest nodes with
  k_RRT = rewire_factor · e · (1 + 1/d) [2].

Two options, off by default (the paper's behaviour), act on the first solution's tail:
a goal sample extends the tree's nearest node along the same straight line every time,
so where that step collides, goal bias makes no progress. ``goal_neighbours`` > 1 tries
the next nearest nodes when it fails; ``goal_sample_radius`` > 0 draws half the
goal-biased samples in a ball around q_goal, so that nodes approach it from many
directions.

A third option, ``bidirectional`` (off by default), replaces goal bias before the
first solution by a second tree grown from q_goal, the scheme of RRT*-Connect (Klemm
et al. [4]): each iteration extends one tree toward the sample with CSTEER (the goal
tree's ω_P step goes toward q_start; c_I and c_D do not depend on the direction, so
the descent steps serve both trees), then steps the other tree greedily toward the new
node, ε at a time, each step with parent choice and rewiring. Where the two meet, the goal
tree is re-rooted at the meeting node and joins the start tree with its costs
(c is symmetric), and the run goes on as [1]'s single tree. A goal inside a pocket of
free space is then left by the goal tree's own extensions instead of being entered by
the start tree's from one direction (reasons and figures: docs/bench/scene_backend.md).
``goal_neighbours`` does not apply then. ``synergy_step_size`` gives a subspace its own ε.
Where a node lies depends on the samples, the nearest nodes and CSTEER, never on the
tree's wiring; ``rewire_before_solution`` false uses that: before the first solution
nodes join their x_near without parent choice or rewiring, the first solution comes at
the same iteration at a fraction of the work, as an RRT path, and RRT*'s wiring improves
it from then on.

Planning happens in the coordinates of a :class:`PlanningSpace`: the whole C
or the synergy subspace B_k. Cost and validity are always evaluated in C.

Planning for human-likeness (the paper's future work, off by default):
with ``likeness_weight`` λ_L > 0 the problem's cost carries the term ω_L c_L
of :mod:`hdrrt_ros.core.likeness_cost` (Eq. (1) of [1] plus the operator's
local likeness along each motion, ω_L = λ_L / c_L(q_start, q_goal)), the
rewiring uses the cost of the reversed motion (c_L depends on the direction),
and the best path goes through the smoothing stage of that module
(:func:`~hdrrt_ros.core.likeness_cost.smooth_for_likeness`, in C): in the last
``likeness_smoothing_s`` of a timed budget, or after the iterations of an
iteration budget. The first solution is the tree's, as without the term.
With λ_L = 0 nothing of this runs: the planner is the paper's, bit for bit.

References
----------
[1] N. García, R. Suárez, J. Rosell, IEEE T-SMC: Systems, 2019.
[2] S. Karaman, E. Frazzoli, "Sampling-based algorithms for optimal motion
    planning", IJRR 30(7), 2011.
[3] B. Akgun, M. Stilman, "Sampling heuristics for optimal motion planning in
    high dimensions", IROS 2011.
"""

from __future__ import annotations

from dataclasses import dataclass
import logging
import math
from typing import Callable

import numpy as np

from ..errors import InvalidProblemError
from ..field import FieldEvaluation
from ..likeness_cost import LikenessSmoothingParams, smooth_for_likeness, SmoothLikeness
from ..params import ParamsBase, param
from .base import (PlannerStatus, PlanningProblem, PlanResult, ProgressCallback, ProgressSample,
                   Termination)

__all__ = ['HdrrtStarParams', 'HdrrtStar', 'csteer']

_LOG = logging.getLogger(__name__)

#: Scenes whose ``query_cost_s`` hint exceeds this [s per configuration] get
#: their neighbour motions evaluated one at a time, in order of the bound.
_SEQUENTIAL_QUERY_COST_S = 1e-5
_NO_NODES = np.empty(0, dtype=np.intp)
_NO_DISTANCES = np.empty(0)


@dataclass(frozen=True)
class HdrrtStarParams(ParamsBase):
    """Tunable parameters of HD-RRT* (Sec. IV-B of [1]); defaults are the paper's."""

    step_size: float = param(0.2, 1e-4, 100.0, 'ε: maximum extension [rad], task dependent')
    synergy_step_size: float = param(
        0.0, 0.0, 100.0, 'ε in a subspace (B_k) [rad]; 0: step_size in every space, as in [1]')
    goal_bias: float = param(0.05, 0.0, 1.0, 'α: probability of sampling q_goal')
    goal_neighbours: int = param(
        1, 1, 10_000, 'before the first solution, a q_goal sample whose step from the nearest '
        'node fails is tried from the next nearest nodes, this many in all (1: only the '
        'nearest, as in [1])')
    goal_sample_radius: float = param(
        0.0, 0.0, 100.0, 'before the first solution, half the goal-biased samples are drawn '
        'uniformly in a ball of this radius (units of ε) around q_goal (0: q_goal itself, '
        'as in [1])')
    bidirectional: bool = param(
        False, None, None, 'before the first solution, also grow a tree from q_goal and step '
        'each tree toward the other\'s new nodes (RRT*-Connect); the trees join at the first '
        'solution (false: one tree and goal bias, as in [1]); needs likeness_weight 0')
    rewire_before_solution: bool = param(
        True, None, None, 'parent choice and rewiring from the first iteration on (true, as in '
        '[1]); false: before the first solution a new node joins its x_near, which leaves '
        'every node where it is (the first solution comes at the same iteration, as an RRT '
        'path through them) and saves the neighbour motions; the wiring starts after it')
    solution_bias: float = param(0.1, 0.0, 1.0,
                                 'β: probability of sampling around the best path')
    csteer_probability: float = param(0.1, 0.0, 1.0, 'γ: probability of a CSTEER step, Alg. 1')
    solution_sample_radius: float = param(
        2.0, 0.0, 100.0, 'radius of solution-biased samples, in units of ε')
    node_rejection: bool = param(True, None, None, 'reject samples that cannot improve')
    max_rejections: int = param(100, 1, 1_000_000, 'retries of a rejected sample')
    rewire_factor: float = param(1.1, 1.0, 100.0, 'k_RRT = rewire_factor·e·(1 + 1/d)')
    progress_period_s: float = param(0.5, 0.01, 3600.0,
                                     'period of the progress callback [s]')
    likeness_weight: float = param(
        0.0, 0.0, 1000.0, 'λ_L: weight of the likeness term of the cost, ω_L = λ_L / '
        'c_L(q_start, q_goal), and smoothing of the path for Q_L (0: the cost of Eq. 1 of '
        '[1], no smoothing)')
    likeness_smoothing_s: float = param(
        3.0, 0.0, 3600.0, 'with λ_L > 0: the end of a timed budget kept for smoothing the '
        'best path for Q_L [s]')
    likeness_smoothing_iterations: int = param(
        300, 0, 1_000_000, 'with λ_L > 0: gradient steps of the smoothing at most')
    likeness_candidates: int = param(
        3, 1, 1000, 'with λ_L > 0: the best path and up to this many − 1 earlier best paths '
        'are smoothed in turn while the budget lasts; the one of highest Q_L (planner\'s '
        'model) is returned')


class _Tree:
    """Growable arrays of nodes, parents, costs-to-come and children lists."""

    def __init__(self, dim: int, capacity: int = 1024) -> None:
        self.x = np.empty((capacity, dim))
        self.parent = np.full(capacity, -1, dtype=np.intp)
        self.cost = np.empty(capacity)
        self.v = np.empty(capacity)          # V at each node (for the motion-cost bound)
        # clearance and group clearances at each node, when kept (reused as the
        # known end of the motions from the node: MotionCost.motions(known_from=…))
        self.clear: np.ndarray | None = None
        self.gclear: np.ndarray | None = None
        self.children: list[list[int]] = []
        self.size = 0

    def keep_states(self, n_groups: int) -> None:
        """Keep each node's clearances from now on (before the first node is added)."""
        self.clear = np.empty(self.x.shape[0])
        self.gclear = np.empty((self.x.shape[0], n_groups))

    def add(self, x: np.ndarray, parent: int, cost: float, v: float,
            state: FieldEvaluation | None = None) -> int:
        if self.size == self.x.shape[0]:
            cap = 2 * self.size
            self.x = np.resize(self.x, (cap, self.x.shape[1]))
            self.parent = np.resize(self.parent, cap)
            self.cost = np.resize(self.cost, cap)
            self.v = np.resize(self.v, cap)
            if self.clear is not None:
                self.clear = np.resize(self.clear, cap)
                self.gclear = np.resize(self.gclear, (cap, self.gclear.shape[1]))
        i = self.size
        self.x[i] = x
        self.parent[i] = parent
        self.cost[i] = cost
        self.v[i] = v
        if self.clear is not None:
            self.clear[i] = state.clearance[0]
            self.gclear[i] = state.group_clearance[0]
        self.children.append([])
        if parent >= 0:
            self.children[parent].append(i)
        self.size += 1
        return i

    def sq_distances(self, x: np.ndarray) -> np.ndarray:
        diff = self.x[:self.size] - x
        return np.einsum('ij,ij->i', diff, diff)

    def reparent(self, i: int, new_parent: int, new_cost: float) -> None:
        self.children[self.parent[i]].remove(i)
        self.children[new_parent].append(i)
        self.parent[i] = new_parent
        delta = new_cost - self.cost[i]
        # propagate the cost change through the subtree of i
        stack = [i]
        while stack:
            u = stack.pop()
            self.cost[u] += delta
            stack.extend(self.children[u])

    def states(self, nodes: np.ndarray) -> FieldEvaluation:
        """Return the kept evaluation of V and the clearances at ``nodes`` (all valid)."""
        return FieldEvaluation(self.v[nodes], np.ones(len(nodes), dtype=bool),
                               self.clear[nodes], self.gclear[nodes])

    def graft(self, other: '_Tree', root: int, at: int) -> np.ndarray:
        """Add every node of ``other``, re-rooted at its node ``root``, below node ``at``.

        ``other.x[root]`` is ``self.x[at]``: ``root`` itself is not added, its
        children hang from ``at``. Edge costs are kept (motion costs are
        symmetric), costs-to-come are those through ``at``. Returns the index
        in this tree of each node of ``other`` (``at`` for ``root``).
        """
        n = other.size
        parent = other.parent[:n]
        edge = np.zeros(n)
        has = parent >= 0
        edge[has] = other.cost[:n][has] - other.cost[parent[has]]
        # reverse the parent pointers on the path root → other's root
        new_parent, new_edge = parent.copy(), edge.copy()
        u, prev, prev_edge = root, -1, 0.0
        while u >= 0:
            p, e = int(parent[u]), float(edge[u])
            new_parent[u], new_edge[u] = prev, prev_edge
            prev, prev_edge, u = u, e, p
        children: list[list[int]] = [[] for _ in range(n)]
        for v in range(n):
            if new_parent[v] >= 0:
                children[new_parent[v]].append(v)
        index = np.full(n, -1, dtype=np.intp)
        index[root] = at
        queue = [root]
        for u in queue:                      # breadth first: parents before children
            for v in children[u]:
                state = other.states(np.array([v])) if other.clear is not None else None
                pi = int(index[u])
                index[v] = self.add(other.x[v], pi, float(self.cost[pi] + new_edge[v]),
                                    float(other.v[v]), state)
                queue.append(v)
        return index

    def branch(self, i: int) -> list[int]:
        nodes = []
        while i >= 0:
            nodes.append(i)
            i = int(self.parent[i])
        return nodes[::-1]


def _unit(v: np.ndarray) -> np.ndarray:
    """UNIT(v) of [1]: v/‖v‖ if ‖v‖ ≠ 0, else v."""
    n = math.sqrt(float(v @ v))          # = np.linalg.norm(v), without its overhead
    return v / n if n > 0.0 else v


def _rand_orth_norm(v: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """RANDORTHNORM(v) of [1]: a random unit vector ⟂ v if ‖v‖ ≠ 0, else v."""
    n = math.sqrt(float(v @ v))
    if n == 0.0 or v.size < 2:
        return np.zeros_like(v) if v.size < 2 else v
    u = v / n
    r = rng.standard_normal(v.size)
    r -= (r @ u) * u
    rn = math.sqrt(float(r @ r))
    return r / rn if rn > 0.0 else np.zeros_like(v)


def csteer(x_near: np.ndarray, x_rand: np.ndarray, x_goal: np.ndarray,
           gradient: Callable[[np.ndarray], np.ndarray], weights: tuple[float, float, float],
           step_size: float, gamma: float, rng: np.random.Generator) -> np.ndarray:
    r"""CSTEER of Alg. 1 of [1]: extend x_near toward x_rand or down the cost.

    .. math::

        x_{new} = \begin{cases}
          x_{near} + \min(ε, ‖x_{rand} − x_{near}‖)\,\mathrm{UNIT}(x_{rand} − x_{near})
            & \text{with prob. } 1 − γ\\
          x_{near} + \min(ε, ‖x_{goal} − x_{near}‖)\,\mathrm{UNIT}(x_{goal} − x_{near})
            & γ\,ω_P / Σω \;(\text{minimises } c_P)\\
          x_{near} − ε\,\mathrm{UNIT}(∇V(x_{near})) & γ\,ω_I / Σω \;(c_I)\\
          x_{near} + ε\,\mathrm{RANDORTHNORM}(∇V(x_{near})) & γ\,ω_D / Σω \;(c_D)
        \end{cases}

    Parameters
    ----------
    x_near, x_rand, x_goal : ndarray of shape (d,)
        Nearest node, random sample and goal, in planning coordinates.
    gradient : callable
        x ↦ ∇V at x in planning coordinates, shape (d,); called only for the
        gradient steps.
    weights : (float, float, float)
        ω_P, ω_I, ω_D of Eq. (1).
    step_size : float
        ε [rad].
    gamma : float
        γ, the probability of a cost-descent step.
    rng : numpy.random.Generator
        Source of RAND01() and of the random orthogonal direction.
    """
    if rng.random() >= gamma:
        d = x_rand - x_near
        return x_near + min(step_size, math.sqrt(float(d @ d))) * _unit(d)
    w_p, w_i, w_d = weights
    omega = (w_p + w_i + w_d) * rng.random()
    if omega < w_p:
        d = x_goal - x_near
        return x_near + min(step_size, math.sqrt(float(d @ d))) * _unit(d)
    grad = gradient(x_near)
    if omega < w_p + w_i:
        return x_near - step_size * _unit(grad)
    return x_near + step_size * _rand_orth_norm(grad, rng)


@dataclass
class _ParentChoice:
    """The parent chosen for x_new and what rewiring reuses of that choice."""

    parent: int
    cost: float                             # c(x_new) through ``parent``
    motions: list                           # (nodes, their motions to x_new) evaluated
    lb_edge: np.ndarray                     # ĉ_j of every neighbour
    evaluated: np.ndarray                   # neighbours whose motion is in ``motions``


class HdrrtStar:
    """The HD-RRT* planner of [1].

    Parameters
    ----------
    params : HdrrtStarParams, optional
        Planner parameters; the paper's defaults otherwise.

    Notes
    -----
    Runs bounded by iterations, or stopped at the first solution, are
    reproducible: the same seed gives the same path. Timed runs record their
    seed and iteration count in the :class:`PlanResult`.
    """

    name = 'HD-RRT*'

    def __init__(self, params: HdrrtStarParams | None = None) -> None:
        self.params = params or HdrrtStarParams()

    def solve(self, problem: PlanningProblem, termination: Termination, *,
              seed: int | None = None,
              progress_callback: ProgressCallback | None = None) -> PlanResult:
        """Plan from ``problem.q_start`` to ``problem.q_goal``.

        Parameters
        ----------
        problem : PlanningProblem
            Space, cost objective, start and goal.
        termination : Termination
            Time/iteration budget, first-solution stop or cancel event.
        seed : int, optional
            Seed of the random generator; drawn from entropy and recorded if
            not given.
        progress_callback : callable, optional
            Called about every ``progress_period_s`` with a
            :class:`ProgressSample` (iterations, best cost, elapsed time).

        Returns
        -------
        PlanResult
            Status, raw tree path in C (no smoothing), costs and statistics.
        """
        if seed is None:
            seed = int(np.random.SeedSequence().entropy % (2 ** 63))
        run = _Run(self.params, problem, termination, seed, progress_callback)
        return run.execute()


class _Run:
    """State of one HD-RRT* run (kept out of the planner object: reentrant)."""

    def __init__(self, params: HdrrtStarParams, problem: PlanningProblem,
                 termination: Termination, seed: int,
                 progress_callback: ProgressCallback | None) -> None:
        self.p = params
        self.problem = problem
        self.term = termination
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.callback = progress_callback
        self.cost = problem.cost
        self.x_start, self.x_goal = problem.endpoints()
        self.space = problem.space.including(np.stack([self.x_start, self.x_goal]))
        self.dim = self.space.dim
        # ε per space: a subspace's own ε where one is given
        self.eps = (params.synergy_step_size if params.synergy_step_size > 0.0
                    and not problem.space.is_identity else params.step_size)
        w = self.cost.weights
        self.w_p, self.w_i, self.w_d = w.path, w.integral, w.variation
        self.k_rrt = params.rewire_factor * math.e * (1.0 + 1.0 / self.dim)
        self.tree = _Tree(self.dim)
        # the goal tree before the first solution (bidirectional), and whose turn it is
        self.gtree: _Tree | None = _Tree(self.dim) if params.bidirectional else None
        self._grow_goal_tree = False
        # neighbour motions per batch in choose-parent: one at a time where a
        # scene query is expensive (each one can end the search; the same tree
        # either way, docs/design.md), all at once where the per-call overhead
        # dominates (the analytic planar scene)
        query_cost_s = getattr(self.cost.field.scene, 'query_cost_s', 0.0)
        self._chunk = 1 if query_cost_s > _SEQUENTIAL_QUERY_COST_S else 1 << 30
        # on such scenes x_new is checked alone before the motion x_near → x_new
        self._endpoint_first = query_cost_s > _SEQUENTIAL_QUERY_COST_S
        self._reuse = False          # tree nodes keep V and clearances (set in execute)
        # uniform samples as lower + (upper − lower)·U: the arithmetic and the
        # random stream of Generator.uniform, without its broadcasting overhead
        self._lower, self._span = self.space.lower, self.space.upper - self.space.lower
        self.goal_node = -1
        self.best_cost = math.inf
        self.best_branch: list[int] = []
        self.attempted = 0
        self.valid_ext = 0
        self.progress: list[ProgressSample] = []
        self.first_solution_s = math.nan
        self._reported_offset = 0.0
        self.likeness = self.cost.likeness if params.likeness_weight > 0 else None
        self.best_paths: list[np.ndarray] = []
        if params.likeness_weight > 0 and params.bidirectional:
            raise InvalidProblemError(
                'HD-RRT*: bidirectional needs likeness_weight 0: the goal tree\'s motions run '
                'against the path\'s direction, and the likeness term depends on it')
        if params.likeness_weight > 0 and self.likeness is None:
            raise InvalidProblemError(
                'HD-RRT*: likeness_weight > 0 but the problem\'s cost has no likeness term '
                '(MotionCost(likeness=…): the planner\'s Q_L model is not loaded)')

    # -- sampling -------------------------------------------------------------
    def _sample(self) -> np.ndarray | None:
        rng = self.rng
        if self.goal_node < 0:
            if rng.random() < self.p.goal_bias:
                radius = self.p.goal_sample_radius * self.eps
                if radius > 0.0 and rng.random() < 0.5:
                    # the ball around q_goal: nodes near it from many directions
                    direction = _unit(rng.standard_normal(self.dim))
                    x = self.x_goal + radius * rng.random() ** (1.0 / self.dim) * direction
                    return np.minimum(np.maximum(x, self.space.lower), self.space.upper)
                return self.x_goal.copy()
            return self._uniform()
        if rng.random() < self.p.solution_bias and len(self.best_branch) > 1:
            centre = self.tree.x[self.best_branch[rng.integers(len(self.best_branch))]]
            radius = self.p.solution_sample_radius * self.eps
            direction = _unit(rng.standard_normal(self.dim))
            x = centre + radius * rng.random() ** (1.0 / self.dim) * direction
            return np.minimum(np.maximum(x, self.space.lower), self.space.upper)
        if not self.p.node_rejection:
            return self._uniform()
        for _ in range(self.p.max_rejections):
            x = self._uniform()
            d2 = self.tree.sq_distances(x)
            near = int(d2.argmin())
            # c(x_near) + h(x_near → x) + h(x → x_goal) with h = ω_P‖·‖ admissible
            bound = self.tree.cost[near] + self.w_p * (
                math.sqrt(d2[near]) + float(np.linalg.norm(self.x_goal - x)))
            if bound < self.best_cost:
                return x
        return None

    def _uniform(self) -> np.ndarray:
        """Return a uniform sample of the planning box (``space.sample_uniform``)."""
        return self._lower + self._span * self.rng.random(self.dim)

    def _csteer(self, x_near: np.ndarray, x_rand: np.ndarray,
                target: np.ndarray) -> np.ndarray:
        """CSTEER (Alg. 1 of [1]) in the planning box; its ω_P step goes toward ``target``."""
        space = self.space
        x = csteer(x_near, x_rand, target,
                   lambda x: space.project_gradient(self.cost.field.gradient(space.lift(x))),
                   (self.w_p, self.w_i, self.w_d), self.eps, self.p.csteer_probability,
                   self.rng)
        return np.minimum(np.maximum(x, space.lower), space.upper)

    # -- bookkeeping ----------------------------------------------------------
    def _update_best(self, iteration: int) -> None:
        if self.goal_node < 0:
            return
        c = float(self.tree.cost[self.goal_node])
        if c < self.best_cost - 1e-12:
            now = self.term.elapsed()
            if not math.isfinite(self.best_cost):
                self.first_solution_s = now
            self.best_cost = c
            self.best_branch = self.tree.branch(self.goal_node)
            if self.likeness is not None:
                # the best paths so far (their tree edges are certified motions)
                self.best_paths.append(self.tree.x[self.best_branch].copy())
                del self.best_paths[:-self.p.likeness_candidates]
            self.progress.append(ProgressSample(now, iteration, c + self._reported_offset))

    def _nearest(self, x: np.ndarray) -> int:
        """Return the index of the tree node nearest to x (Euclidean, planning coordinates)."""
        return int(self.tree.sq_distances(x).argmin())

    def _neighbours(self, x_new: np.ndarray, near: int,
                    tree: _Tree) -> tuple[np.ndarray, np.ndarray]:
        """Return the k = ⌈k_RRT ln(n + 1)⌉ nearest nodes of x_new but x_near, with distances."""
        n = tree.size
        d_new = np.sqrt(tree.sq_distances(x_new))
        k = min(n, max(1, math.ceil(self.k_rrt * math.log(n + 1))))
        nbrs = d_new.argpartition(k - 1)[:k] if k < n else np.arange(n)
        nbrs = nbrs[nbrs != near]
        return nbrs, d_new[nbrs]

    def _extend(self, x_rand: np.ndarray) -> None:
        """One extension: CSTEER, choose parent, rewire (lazy, exact).

        The motion x_near → x_new is evaluated first (it decides the tree
        growing success). The other neighbours x_j are ranked by the
        admissible bound c(x_j) + ĉ_j with ĉ_j = ω_P‖x_j − x_new‖ +
        ω_D|V(x_j) − V(x_new)| ≤ c(x_j, x_new) (:meth:`MotionCost.motion_lower_bound`)
        and evaluated in that order, one by one on expensive scenes, until the
        bound of the next one cannot beat the best parent found; for rewiring
        only those with c(x_new) + ĉ_j < c(x_j) are evaluated, reusing the
        motions of the parent choice (c is symmetric). The result equals
        evaluating every neighbour.

        With ``goal_neighbours`` > 1, a q_goal sample before the first
        solution whose step from the nearest node is invalid is tried from
        the next nearest nodes in turn: the nearest node's straight step
        toward q_goal is the same on every goal sample, so where it is
        blocked goal bias alone makes no progress.
        """
        near = self._nearest(x_rand)
        if self._extend_from(near, x_rand) >= 0 or self.p.goal_neighbours <= 1 \
                or self.goal_node >= 0 or float(np.sum((x_rand - self.x_goal) ** 2)) > 1e-24:
            return
        d2 = self.tree.sq_distances(x_rand)
        k = min(self.p.goal_neighbours, d2.size)
        order = np.argsort(d2, kind='stable')[:k]
        for other in order[order != near]:
            if self._extend_from(int(other), x_rand) >= 0:
                return

    def _extend_from(self, near: int, x_rand: np.ndarray, tree: _Tree | None = None,
                     steer: bool = True) -> int:
        """Extend ``tree`` (the start tree) from node ``near`` toward x_rand.

        Both trees step with CSTEER (the goal tree's ω_P step goes toward
        q_start); with ``steer`` false (the connect steps) the step is the
        standard one of at most ε toward x_rand.
        Returns the index of the tree's node at x_new (added, or the one already
        there), or -1 if the motion x_near → x_new is invalid.
        """
        start_tree = tree is None or tree is self.tree
        tree = self.tree if tree is None else tree
        x_near = tree.x[near]
        if steer:
            x_new = self._csteer(x_near, x_rand, self.x_goal if start_tree else self.x_start)
        else:
            d = x_rand - x_near
            x_new = np.minimum(np.maximum(
                x_near + min(self.eps, math.sqrt(float(d @ d))) * _unit(d),
                self.space.lower), self.space.upper)
        step = x_new - x_near
        if float(step @ step) < 1e-24:
            return near              # nothing to add, nothing failed
        self.attempted += 1
        lift = self.space.lift
        q_new = lift(x_new)
        new_state = None
        if self._reuse:
            new_state, ok = self.cost.evaluate_states(q_new[None])
            if not ok[0]:
                return -1            # the motion cannot be valid: skip its other points
            first = self.cost.motions(lift(x_near)[None], q_new[None],
                                      known_from=tree.states([near]), known_to=new_state)
        else:
            if self._endpoint_first and not self.cost.states_valid(q_new[None])[0]:
                return -1
            first = self.cost.motions(lift(x_near)[None], q_new[None])
        if not first.valid[0]:
            return -1
        self.valid_ext += 1
        v_new = float(first.end_values[0, 1])
        if self.goal_node < 0 and not self.p.rewire_before_solution:
            # the node joins x_near; where nodes lie does not depend on the wiring
            nbrs, d_nbrs = _NO_NODES, _NO_DISTANCES
        else:
            nbrs, d_nbrs = self._neighbours(x_new, near, tree)
        choice = self._choose_parent(nbrs, d_nbrs, q_new, v_new, near,
                                     float(tree.cost[near] + first.cost[0]), tree, new_state)
        parent, new_cost = choice.parent, choice.cost
        to_goal = x_new - self.x_goal
        is_goal = start_tree and float(to_goal @ to_goal) < 1e-24
        if is_goal and self.goal_node >= 0:
            # the goal is in the tree already: improve its parent if possible
            if new_cost < tree.cost[self.goal_node] - 1e-12 and parent != self.goal_node:
                tree.reparent(self.goal_node, parent, new_cost)
            return self.goal_node
        i = tree.add(x_new, parent, new_cost, v_new, new_state)
        if is_goal:
            self.goal_node = i
        # x_new → x_near: the reversed motion (its own cost with a likeness term)
        back = first.cost if first.cost_reverse is None else first.cost_reverse
        if parent != near and new_cost + float(back[0]) < tree.cost[near] - 1e-12:
            tree.reparent(near, i, new_cost + float(back[0]))
        if nbrs.size:
            self._rewire(i, nbrs, q_new, choice, tree, new_state)
        return i

    def _extend_bidirectional(self, x_rand: np.ndarray) -> None:
        """One iteration before the first solution with ``bidirectional`` (RRT*-Connect [4]).

        The trees take turns: the one whose turn it is extends toward x_rand
        (a q_goal sample stands for q_start when it is the goal tree's turn),
        then the other steps toward the new node, ε at a time, until it reaches
        it or a step is invalid. Each step is a full extension (parent choice,
        rewiring), so either tree stays an RRT* tree. Where they meet, the goal
        tree is grafted onto the start tree (:meth:`_Tree.graft`): q_goal is then
        the start tree's node, and the single-tree run of [1] goes on.
        """
        grow_goal = self._grow_goal_tree
        self._grow_goal_tree = not grow_goal
        gtree = self.gtree
        a, b = (gtree, self.tree) if grow_goal else (self.tree, gtree)
        if grow_goal and float(np.sum((x_rand - self.x_goal) ** 2)) < 1e-24:
            x_rand = self.x_start
        i = self._extend_from(int(a.sq_distances(x_rand).argmin()), x_rand, a)
        if i < 0 or self.goal_node >= 0:
            # an invalid step, or the start tree reached q_goal by itself
            if self.goal_node >= 0:
                self.gtree = None
            return
        target = a.x[i].copy()
        while True:
            # each valid step brings b's nearest node ε closer: the loop ends
            d2 = b.sq_distances(target)
            j = int(d2.argmin())
            if d2[j] < 1e-24:
                break
            j = self._extend_from(j, target, b, steer=False)
            if self.goal_node >= 0:
                self.gtree = None
                return
            if j < 0:
                return
        s_c, g_c = (i, j) if a is self.tree else (j, i)
        index = self.tree.graft(gtree, g_c, s_c)
        self.goal_node = int(index[0])
        self.gtree = None

    def _motions_to_new(self, nodes: np.ndarray, q_new: np.ndarray, tree: _Tree,
                        new_state: FieldEvaluation | None):
        """Uncertified motions from ``tree``'s ``nodes`` to q_new (their known ends reused)."""
        q_from = self.space.lift(tree.x[nodes])
        q_to = q_new[None].repeat(nodes.size, axis=0)
        # with a likeness term, ω_L c_L is added only to the motions that could be used
        if new_state is None:
            return self.cost.motions(q_from, q_to, certify=False, lazy_likeness=True)
        return self.cost.motions(q_from, q_to, certify=False,
                                 known_from=tree.states(nodes), known_to=new_state,
                                 lazy_likeness=True)

    def _choose_parent(self, nbrs: np.ndarray, d_nbrs: np.ndarray, q_new: np.ndarray,
                       v_new: float, near: int, cost_via_near: float, tree: _Tree,
                       new_state: FieldEvaluation | None = None) -> _ParentChoice:
        """Return the cheapest valid parent of x_new among x_near and ``nbrs`` (lazy, exact)."""
        choice = _ParentChoice(near, cost_via_near, [], np.empty(0),
                               np.zeros(nbrs.size, dtype=bool))
        if not nbrs.size:
            return choice
        new_cost = cost_via_near
        lb_edge = self.cost.motion_lower_bound(d_nbrs, tree.v[nbrs], v_new)
        choice.lb_edge = lb_edge
        evaluated, done = choice.evaluated, choice.motions
        cost_nbrs = tree.cost[nbrs]
        lb_through = cost_nbrs + lb_edge
        if self._chunk >= nbrs.size:
            # one batch: every neighbour that could be a better parent or be
            # rewired (c(x_new) ≥ lb_new for any parent)
            lb_new = min(new_cost, float(lb_through.min()))
            batches = [((lb_through < new_cost)
                        | (lb_new + lb_edge < cost_nbrs)).nonzero()[0]]
        else:
            # one at a time in increasing order of the bound c(x_j) + ĉ_j,
            # while the bound can still beat the best parent
            order = lb_through.argsort()
            batches = (order[p:p + self._chunk] for p in range(0, order.size, self._chunk))
        for take in batches:
            if self._chunk < nbrs.size:
                if not lb_through[take[0]] < new_cost:
                    break
                take = take[lb_through[take] < new_cost]
            if not take.size:
                continue
            evaluated[take] = True
            cand = nbrs[take]
            # lazy collision checking: costs and point checks first, the
            # certification of pieces only for motions that would win
            batch = self._motions_to_new(cand, q_new, tree, new_state)
            done.append((cand, batch))
            through = np.where(batch.valid, tree.cost[cand] + batch.cost, np.inf)
            better = (through < new_cost).nonzero()[0]
            if better.size and batch.likeness_pending is not None:
                # so far Eq. (1) without ω_L c_L ≥ 0 (a lower bound): add it where it
                # could win
                self.cost.add_likeness(batch, better)
                through[better] = tree.cost[cand[better]] + batch.cost[better]
                better = better[through[better] < new_cost]
            if better.size:
                ok = self.cost.certify(batch, better)
                through[better[~ok]] = np.inf
                best = int(through.argmin())
                if through[best] < new_cost:
                    choice.parent, new_cost = int(cand[best]), float(through[best])
        choice.cost = new_cost
        return choice

    def _rewire(self, i: int, nbrs: np.ndarray, q_new: np.ndarray, choice: _ParentChoice,
                tree: _Tree, new_state: FieldEvaluation | None = None) -> None:
        """Reparent the neighbours x_j with c(x_new) + c(x_new → x_j) < c(x_j) to x_new = node i.

        Only where the bound allows it. Edge costs are > 0, so an ancestor of
        x_new never passes the test (no cycles). c is symmetric (c_P, the
        trapezoid c_I and the total variation c_D are invariant under
        reversal): the x_j → x_new motions of the parent choice serve.
        """
        new_cost, parent, done = choice.cost, choice.parent, choice.motions
        may = (new_cost + choice.lb_edge < tree.cost[nbrs] - 1e-12) & (nbrs != parent)
        if not may.any():
            return
        rest = nbrs[may & ~choice.evaluated]
        if rest.size:
            done.append((rest, self._motions_to_new(rest, q_new, tree, new_state)))
        for cand, batch in done:
            # x_new → x_j is the reverse of the evaluated x_j → x_new
            back = batch.cost if batch.cost_reverse is None else batch.cost_reverse
            rewire = (batch.valid & (new_cost + back < tree.cost[cand] - 1e-12)
                      & (cand != parent)).nonzero()[0]
            if rewire.size and batch.likeness_pending is not None:
                # a lower bound so far (without ω_L c_L): add it, then test again
                self.cost.add_likeness(batch, rewire)
                rewire = rewire[new_cost + back[rewire] < tree.cost[cand[rewire]] - 1e-12]
            if rewire.size:
                rewire = rewire[self.cost.certify(batch, rewire)]
            for p_ in rewire:
                j = int(cand[p_])
                c = new_cost + float(back[p_])
                if c < tree.cost[j] - 1e-12:       # an earlier rewire may have lowered it
                    tree.reparent(j, i, c)

    # -- planning for likeness ---------------------------------------------------
    def _smoothing_due(self) -> bool:
        """With a likeness term and a path: the budget's last ``likeness_smoothing_s`` began."""
        if self.likeness is None or self.goal_node < 0 or self.term.time_limit_s is None:
            return False
        return self.term.elapsed() >= self.term.time_limit_s - self.p.likeness_smoothing_s

    def _smooth(self, path: np.ndarray) -> tuple[np.ndarray, str]:
        """Smooth the best paths for Q_L (planner's model) within the budget left.

        The best path first, then up to ``likeness_candidates`` − 1 earlier best
        paths, most recent first, while the budget lasts; returns the smoothed
        path of highest exact Q_L under the planner's model.
        """
        term, cost = self.term, self.cost

        def deadline() -> bool:
            if term.cancel is not None and term.cancel.is_set():
                return True
            return term.time_limit_s is not None and term.elapsed() >= term.time_limit_s

        smooth = SmoothLikeness(self.likeness.smooth.model)
        params = LikenessSmoothingParams(iterations=self.p.likeness_smoothing_iterations)
        candidates = [path] + [self.problem.to_path(x) for x in self.best_paths[-2::-1]]
        best, seconds, steps, tried = None, 0.0, 0, 0
        for q in candidates:
            if tried and deadline():
                break
            out = smooth_for_likeness(q, smooth, cost.motions_valid, cost.space.lower,
                                      cost.space.upper, params=params, rng=self.rng,
                                      deadline=deadline)
            tried += 1
            seconds += out.seconds
            steps += out.iterations
            if best is None or out.q_l_after > best[1].q_l_after:
                best = (tried, out)
        which, out = best
        return out.path, (f'; smoothed for Q_L in {seconds:.2f} s ({tried} of '
                          f'{len(candidates)} best paths, {steps} steps; kept path {which}): '
                          f'{out.q_l_before:.3f} -> {out.q_l_after:.3f} with the planner\'s '
                          'model')

    def execute(self) -> PlanResult:
        problem = self.problem
        result = PlanResult(PlannerStatus.TIMEOUT, HdrrtStar.name, problem.space.name,
                            seed=self.seed)
        connectors = problem.connector_motions()
        ok_start, ok_goal = (bool(v) for v in connectors.valid)
        # reported costs are those of whole paths: the tree's plus both connectors
        self._reported_offset = float(connectors.cost.sum())
        if not ok_start or not ok_goal:
            result.status = (PlannerStatus.INVALID_START if not ok_start
                             else PlannerStatus.INVALID_GOAL)
            result.message = ('the straight motion from q_start to its projection onto '
                              f'{problem.space.name} is not collision-free' if not ok_start
                              else 'the straight motion from the projection of q_goal onto '
                              f'{problem.space.name} to q_goal is not collision-free')
            result.planning_time_s = self.term.elapsed()
            return result
        state = self.cost.field.evaluate(self.space.lift(self.x_start)[None])
        # on expensive scenes the nodes keep V and their clearances: each motion
        # from a node or to x_new then sends only its inner points to the scene
        self._reuse = (self._endpoint_first and state.clearance is not None
                       and state.group_clearance is not None)
        if self._reuse:
            self.tree.keep_states(state.group_clearance.shape[1])
        self.tree.add(self.x_start, -1, 0.0, float(state.value[0]), state)
        if float(np.sum((self.x_start - self.x_goal) ** 2)) < 1e-24:
            self.goal_node = 0
            self.gtree = None
        if self.gtree is not None:
            goal_state = self.cost.field.evaluate(self.space.lift(self.x_goal)[None])
            if self._reuse:
                self.gtree.keep_states(goal_state.group_clearance.shape[1])
            self.gtree.add(self.x_goal, -1, 0.0, float(goal_state.value[0]), goal_state)
        iteration = 0
        self._update_best(iteration)
        next_report = self.term.elapsed() + self.p.progress_period_s
        while not self.term.should_stop(iteration, self.goal_node >= 0) \
                and not self._smoothing_due():
            iteration += 1
            x_rand = self._sample()
            if x_rand is not None:
                if self.gtree is not None:
                    self._extend_bidirectional(x_rand)
                else:
                    self._extend(x_rand)
                self._update_best(iteration)
            if self.callback is not None and self.term.elapsed() >= next_report:
                next_report += self.p.progress_period_s
                self.callback(ProgressSample(self.term.elapsed(), iteration,
                                             self.best_cost + self._reported_offset))
        result.planning_time_s = self.term.elapsed()
        result.iterations = iteration
        result.tree_size = self.tree.size
        result.extensions_attempted = self.attempted
        result.extensions_valid = self.valid_ext
        result.progress = self.progress
        result.time_to_first_solution_s = self.first_solution_s
        result.tree_nodes = self.space.lift(self.tree.x[:self.tree.size].copy())
        result.tree_parents = self.tree.parent[:self.tree.size].copy()
        if self.goal_node < 0:
            cancelled = self.term.cancel is not None and self.term.cancel.is_set()
            result.status = PlannerStatus.CANCELLED if cancelled else PlannerStatus.TIMEOUT
            result.message = f'no solution after {iteration} iterations'
            return result
        branch = self.tree.branch(self.goal_node)
        path = problem.to_path(self.tree.x[branch])
        result.message = f'solved in {iteration} iterations'
        if self.likeness is not None:
            path, note = self._smooth(path)
            result.message += note
            result.planning_time_s = self.term.elapsed()
        path_cost = self.cost.path(path)
        result.status = PlannerStatus.EXACT_SOLUTION
        result.path = path
        result.cost = path_cost.cost
        result.cost_components = path_cost.components
        _LOG.debug('HD-RRT*: %s, cost %.4f, %d nodes, %.3f s', result.message,
                   result.cost, self.tree.size, result.planning_time_s)
        return result
