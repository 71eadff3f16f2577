"""Tables II and III of [1] on the assembly task: HD-RRT* against OMPL, with Q_P.

Usage (also ``ros2 run hdrrt_ros hdrrt_bench …``; ``hdrrt-bench`` is an alias)::

    hdrrt_bench                                  # every case, 100 runs, 100 s / 10 s
    hdrrt_bench --cases a,b,f --runs 10          # a subset
    hdrrt_bench --runs 2 --iterations 200        # iteration budgets: reproducible
    hdrrt_bench --resume                         # continue an interrupted run
    hdrrt_bench --ray local                      # the same runs as Ray tasks
    hdrrt_bench --merge out/a out/rest --out out/all   # one table of separate runs

Cases (Sec. V of [1], Tables II and III; ``--cases`` takes the keys):

=====================  =====================================================
``a``                  HD-RRT* in C (12-D), budget ``--budget-c``
``b``                  HD-RRT* in B_k (k at 95 % of the demonstrations'
                       variance), budget ``--budget-bk``
``c``                  ref. [34] of [1]: OMPL RRTConnect, first solution, no
                       cost, in the 4-D zero-order subspace of the shipped
                       task trials of *all* tasks pooled (``bags/mapped``,
                       roles ``task_*`` and ``extra_*``), budget
                       ``--budget-bk``
``d``, ``e``           OMPL RRT in C / in B_k (it stops at its first solution)
``f``                  the artificial path: two straight segments q_start →
                       q_m → q_goal through a q_m outside B(⁰S_G) of the free
                       movements (:mod:`hdrrt_ros.pipeline.artificial`);
                       deterministic, so one run
``a+likeness``,        HD-RRT* + likeness in C / in B_k: ``likeness_weight``
``b+likeness``         :data:`LIKENESS_WEIGHT` (the likeness term of the cost
                       and the smoothing stage, docs/likeness_planning.md)
``RRTConnect`` …       what a MoveIt user would pick: OMPL RRTConnect,
                       RRTstar, InformedRRTstar, BITstar in C (path-length
                       objective), budget ``--budget-c``; ``<id>+simplify``
                       with OMPL's path simplification (``simplifyMax``)
=====================  =====================================================

Every run plans through :class:`~hdrrt_ros.pipeline.planning.PlanningPipeline`
(the planner node's pipeline) in a fresh process (OMPL seeds only before its
first random number), two at a time by default, or as Ray tasks
(``--ray``). Run ``i`` of a case uses the seed ``--seed0 + i``. Each finished
run is appended to ``runs.jsonl`` at once; ``--resume`` skips the runs
already there.

Metrics per run (:mod:`hdrrt_ros.core.metrics`): used time, time to first
solution, L = Σ‖Δq‖₂ and Σ|Δq|, c_P of Eq. (1) of [1] with the task's
weights ω_Γ = 1 / c_Γ(q_start, q_goal) *re-evaluated for every path with one
objective* (the field of the five task demonstrations, resolution δ), unit
cost, tree-growing success (n/a for OMPL: no extend step), Q_P of Eq. (13)
(``config/cells/free_movements.npz``, δ_Q = 0.01 rad), Q_L with the model of
``--likeness-model`` (default the held-out split
``config/cells/free_movements_likeness_score.npz``: the likeness term of HD-RRT*
is fitted on the other split), success, and an
independent dense re-check of the path (0.01 rad).

Outputs in ``--out`` (default ``results/bench``): ``runs.jsonl`` (every
field, with the anytime profile), ``runs.csv``, ``summary.csv`` (mean, std,
median per case and metric), ``tables.md`` (Tables II/III style, header with
the scene and cells files' SHA-256), ``box_qp.png``,
``box_time_first_solution.png`` and ``cost_over_time.png`` (HD-RRT* in C
and B_k, from the PlanResult progress samples). ``tables.md`` also has the
anytime summary (:func:`anytime_summary`): best cost at the first solution,
at 10 s and at the end of the budget.

The package: :mod:`.cases` (the case table, the job list), :mod:`.runner`
(one run and its scoring), :mod:`.report` (tables, plots), :mod:`.cli`.

References
----------
[1] N. García, R. Suárez, J. Rosell, "Motion planning by demonstration with
    human-likeness evaluation for dual-arm robots", IEEE T-SMC: Systems, 2019.
"""

from ...pipeline.artificial import ArtificialPath, artificial_path
from .cases import (BenchError, CASES, CaseSpec, LIKENESS_SCORING_MODEL, LIKENESS_WEIGHT,
                    make_jobs, pooled_config)
from .cli import main
from .report import AnytimeSummary, anytime_summary, merge_runs, write_outputs
from .runner import run_artificial, run_case, scoring_cost

__all__ = ['AnytimeSummary', 'ArtificialPath', 'BenchError', 'CASES', 'CaseSpec',
           'LIKENESS_SCORING_MODEL', 'LIKENESS_WEIGHT', 'anytime_summary', 'artificial_path',
           'main', 'make_jobs', 'merge_runs', 'pooled_config', 'run_artificial', 'run_case',
           'scoring_cost', 'write_outputs']
