r"""Put a viewer together: the shipped robot and task scene, the cells that score η, the motions.

:func:`view` is the library form of the ``hdrrt_view`` command: it loads the
robot (``urdf/dual_ur5.urdf``; collision geometry from its ``<collision>``
elements, else from ``config/robot/dual_ur5.yaml``), the task scene
(``config/assembly_task.yaml``: table and held objects), the first-order
synergy cells (``config/cells/free_movements.npz``), scores every motion
(η per segment, Q_P) and returns a serving :class:`MotionViewer`.
:func:`write_viewer_html` writes the same as one HTML file, without a
server: what ``dual_arm_demo`` leaves in ``results/demo``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Callable, Sequence

from .app import MotionViewer
from .geometry import Primitive, RobotGeometry, scene_primitives
from .motions import Motion, load_motions, score_motion

__all__ = ['ViewerAssets', 'load_assets', 'view', 'write_viewer_html', 'robot_boxes',
           'DEFAULT_SCENE', 'DEFAULT_CELLS']

DEFAULT_SCENE = 'config/assembly_task.yaml'
DEFAULT_CELLS = 'config/cells/free_movements.npz'


@dataclass(frozen=True)
class ViewerAssets:
    """What every viewer draws and scores with.

    Attributes
    ----------
    robot : RobotGeometry
    scene_primitives : tuple of Primitive
        Table and held objects of the task scene.
    urdf_path : Path
    joint_names : tuple of str
        The robot's 12 joints, the cells' column order.
    scorer : callable or None
        ``Motion -> Motion`` adding η and Q_P; None without cells.
    """

    robot: RobotGeometry
    scene_primitives: tuple[Primitive, ...]
    urdf_path: Path
    joint_names: tuple[str, ...]
    scorer: Callable[[Motion], Motion] | None


def load_assets(scene_file: str | Path | None = None, cells_file: str | Path | None = None,
                *, score: bool = True) -> ViewerAssets:
    """Load the robot, the task scene and (when ``score``) the synergy cells.

    Parameters
    ----------
    scene_file : str or Path, optional
        Task scene YAML; the shipped assembly task by default.
    cells_file : str or Path, optional
        Cells (``SynergyCells.save``); the shipped ones by default.
    score : bool
        Load the cells and score motions.
    """
    from ..robot.scene import load_scene
    from ..io.resources import find_share_file
    from ..core.synergies import SynergyCells
    scene, _, _ = load_scene(Path(scene_file) if scene_file else find_share_file(DEFAULT_SCENE))
    robot = scene.robot
    geometry = RobotGeometry(robot.urdf_path, tuple(robot.shapes.values()))
    scorer = None
    if score:
        cells = SynergyCells.load(Path(cells_file) if cells_file
                                  else find_share_file(DEFAULT_CELLS))
        scorer = partial(score_motion, cells=cells, cell_joint_names=robot.joint_names)
    return ViewerAssets(geometry, scene_primitives(scene), Path(robot.urdf_path),
                        tuple(robot.joint_names), scorer)


def _motions(sources: Sequence[str | Path | Motion], assets: ViewerAssets) -> list[Motion]:
    out: list[Motion] = []
    for s in sources:
        out.extend([s] if isinstance(s, Motion) else load_motions(s))
    if assets.scorer is not None:
        out = [m if m.eta is not None else assets.scorer(m) for m in out]
    return out


def view(sources: Sequence[str | Path | Motion] = (), *, assets: ViewerAssets | None = None,
         host: str = '127.0.0.1', port: int = 8080, layout: str = 'side',
         geometry: str = 'visual', fps: float = 30.0, shadows: bool = True) -> MotionViewer:
    """Serve a viewer of ``sources`` (bags, ``trajectories.npz`` files or motions).

    The server runs in background threads until :meth:`MotionViewer.close`;
    it binds to the loopback address unless ``host`` says otherwise.

    Returns
    -------
    MotionViewer
    """
    assets = assets or load_assets()
    viewer = MotionViewer(assets.robot, assets.scene_primitives, host=host, port=port,
                          layout=layout, geometry=geometry, fps=fps, shadows=shadows)
    for m in _motions(sources, assets):
        viewer.add_motion(m)
    return viewer


def write_viewer_html(path: str | Path, sources: Sequence[str | Path | Motion], *,
                      assets: ViewerAssets | None = None, layout: str = 'side',
                      geometry: str = 'visual', fps: float = 30.0, shadows: bool = True) -> Path:
    """Write a self-contained HTML viewer of ``sources`` (opens from disk, no server).

    A viewer is served on a free loopback port only while the file is
    recorded.
    """
    with view(sources, assets=assets, port=0, layout=layout, geometry=geometry,
              fps=fps, shadows=shadows) as viewer:
        return viewer.export_html(path)


def robot_boxes(sources: Sequence[str | Path | Motion], *, assets: ViewerAssets | None = None,
                layout: str = 'side') -> Callable[[float, float], dict]:
    """Screen boxes of the robots of a viewer of ``sources``, for a canvas size.

    Returns
    -------
    callable
        ``(width, height) -> {label: (x0, y0, x1, y1)}`` [px] under the
        initial camera, for any viewer (served or recorded) of the same
        sources and layout (the layout and camera depend on nothing else).
    """
    assets = assets or load_assets()

    def boxes(width: float, height: float) -> dict:
        with view(sources, assets=assets, port=0, layout=layout) as viewer:
            return {label: viewer.robot_box(k, width, height)
                    for k, label in enumerate(viewer.labels)}
    return boxes
