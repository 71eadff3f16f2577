r"""The browser 3D viewer: the dual-UR5, its task scene and motions on a timeline (viser).

:class:`MotionViewer` serves a viser scene (``http://127.0.0.1:<port>``, the
loopback address unless another ``host`` is given) with, per motion:

- the dual-UR5 of ``urdf/dual_ur5.urdf`` (visual primitives, the collision
  model, or both: the *geometry* switch) with the torso, the task's table
  and the objects held in the hands;
- the paths of both tool flanges, each segment coloured by its η
  (:func:`~hdrrt_ros.viewer.motions.eta_colours`: green along the human
  synergies, red against them or outside B(⁰S_G)), and a label with Q_P and
  the η of the current segment;
- for a demonstration, the human's arms as a stick figure beside the robot,
  drawn at the mapping's scale σ.

Motions stand side by side (``layout='side'``, one slot of
``spacing_m`` along +y each, left to right on screen, the human in the slot after its robot) or
overlaid (``layout='overlay'``: every robot at the origin, the second and
later ones translucent). The GUI has a time slider, play/pause, a speed
selector, the geometry switch and a score table. :meth:`MotionViewer.export_html`
writes the same scene as one self-contained HTML file, its timeline recorded
at ``fps`` frames per second, played by viser's playback bar (time slider,
play/pause, speed) without any server.

Nothing here imports rclpy; see :mod:`hdrrt_ros.viewer.live`.
"""

from __future__ import annotations

import contextlib
import io
import math
from pathlib import Path
import threading
from typing import Sequence

import numpy as np
import pinocchio as pin

from .geometry import Primitive, RobotGeometry
from .motions import HumanFigure, Motion, eta_colours, sample_at

__all__ = ['MotionViewer', 'GEOMETRY_MODES', 'LAYOUTS', 'SPEEDS']

GEOMETRY_MODES = ('visual', 'collision', 'both')
LAYOUTS = ('side', 'overlay')
SPEEDS = ('0.25', '0.5', '1', '2', '4')
#: Height of the floor grid in the torso frame [m] (the waist is at 0).
FLOOR_Z = -0.85
HUMAN_RGB = (60, 60, 60)
#: Colour of the human's arms (the demonstration pictures use the same orange).
HUMAN_ARM_RGB = (255, 127, 14)
TOOL_FRAMES = ('left_tool0', 'right_tool0')


def _wxyz(rot: np.ndarray) -> np.ndarray:
    x, y, z, w = pin.Quaternion(rot).coeffs()
    return np.array([w, x, y, z])


def _rgb(rgba: Sequence[float]) -> tuple[int, int, int]:
    return tuple(int(round(255 * c)) for c in rgba[:3])


class _Track:
    """Scene nodes of one motion and its precomputed samples."""

    def __init__(self, index: int, motion: Motion, offset: np.ndarray,
                 human_offset: np.ndarray, opacity: float | None) -> None:
        self.index = index
        self.motion = motion
        self.offset = offset
        self.human_offset = human_offset
        self.opacity = opacity
        self.root = f'/motion_{index}'
        self.links: dict[str, object] = {}
        self.groups: dict[str, list] = {'visual': [], 'collision': []}
        self.paths: dict[str, object] = {}
        self.label = None
        self.bones = None
        self.tool_points: np.ndarray | None = None


class MotionViewer:
    """A viser scene of the dual-UR5 playing motions on one timeline.

    Parameters
    ----------
    robot : RobotGeometry
        Robot tree and primitives (visual and collision).
    scene_primitives : sequence of Primitive
        Table (frame ``torso``) and held objects (tool frames) of the task.
    host : str
        Address the server binds to; loopback by default.
    port : int
        HTTP/WebSocket port (0: any free one, see :attr:`port`).
    layout : {'side', 'overlay'}
    geometry : {'visual', 'collision', 'both'}
    spacing_m : float
        Distance between side-by-side slots [m].
    fps : float
        Frame rate of playback and of :meth:`export_html` [1/s].
    shadows : bool
        Let the default lights cast shadows (costly in software rendering).

    Attributes
    ----------
    server : viser.ViserServer
    time_s : float
        Current time on the timeline [s].
    """

    def __init__(self, robot: RobotGeometry, scene_primitives: Sequence[Primitive] = (), *,
                 host: str = '127.0.0.1', port: int = 8080, layout: str = 'side',
                 geometry: str = 'visual', spacing_m: float = 1.6, fps: float = 30.0,
                 shadows: bool = True) -> None:
        import viser
        if layout not in LAYOUTS:
            raise ValueError(f'layout={layout!r}: expected one of {LAYOUTS}')
        if geometry not in GEOMETRY_MODES:
            raise ValueError(f'geometry={geometry!r}: expected one of {GEOMETRY_MODES}')
        if not fps > 0:
            raise ValueError(f'fps={fps!r}: expected > 0')
        self.robot = robot
        self.scene_primitives = tuple(scene_primitives)
        self.layout = layout
        self.geometry = geometry
        self.spacing_m = float(spacing_m)
        self.fps = float(fps)
        self.time_s = 0.0
        self.tracks: list[_Track] = []
        self._lock = threading.RLock()
        self._syncing = False
        self._playing = False
        self._speed = 1.0
        self._stop = threading.Event()
        # viser prints a banner of its own: the callers print the address they serve
        with contextlib.redirect_stdout(io.StringIO()):
            self.server = viser.ViserServer(host=host, port=port, verbose=False)
        self.server.scene.set_up_direction('+z')
        self.server.scene.configure_default_lights(cast_shadow=bool(shadows))
        self.server.scene.add_grid('/floor', width=8.0, height=8.0, plane='xy',
                                   position=(0.0, 0.0, FLOOR_Z))
        self._build_gui()
        self._player = threading.Thread(target=self._play_loop, name='hdrrt_view playback',
                                        daemon=True)
        self._player.start()

    # -- properties --------------------------------------------------------------------
    @property
    def port(self) -> int:
        """Return the port the server listens on."""
        return int(self.server.get_port())

    @property
    def url(self) -> str:
        """Address of the page."""
        return f'http://{self.server.get_host()}:{self.port}'

    @property
    def duration_s(self) -> float:
        """End of the timeline: the longest motion [s]."""
        return max((t.motion.duration_s for t in self.tracks), default=0.0)

    @property
    def labels(self) -> list[str]:
        """Labels of the motions shown, in slot order."""
        return [t.motion.label for t in self.tracks]

    # -- building ----------------------------------------------------------------------
    def _build_gui(self) -> None:
        gui = self.server.gui
        with gui.add_folder('Playback'):
            self._slider = gui.add_slider('time [s]', min=0.0, max=1.0, step=0.01,
                                          initial_value=0.0)
            self._play = gui.add_checkbox('play', initial_value=False)
            self._speed_gui = gui.add_dropdown('speed', SPEEDS, initial_value='1')
        self._geometry_gui = gui.add_dropdown('geometry', GEOMETRY_MODES,
                                              initial_value=self.geometry)
        self._scores = gui.add_markdown('')
        gui.configure_theme(show_share_button=False)
        gui.main_panel.dock_right()

        @self._slider.on_update
        def _(_event) -> None:
            if not self._syncing:
                self.set_time(self._slider.value)

        @self._play.on_update
        def _(_event) -> None:
            self._playing = bool(self._play.value)

        @self._speed_gui.on_update
        def _(_event) -> None:
            self._speed = float(self._speed_gui.value)

        @self._geometry_gui.on_update
        def _(_event) -> None:
            self.set_geometry(self._geometry_gui.value)

    def _slot(self, k: int) -> np.ndarray:
        return np.array([0.0, self.spacing_m * k, 0.0])

    def add_motion(self, motion: Motion) -> int:
        """Add a motion in the next slot (or overlaid); return its index."""
        with self._lock:
            index = len(self.tracks)
            if self.layout == 'overlay':
                slot, human_slot = 0, 1
                opacity = None if index == 0 else 0.45
            else:
                slot = sum(1 + (t.motion.human is not None) for t in self.tracks)
                human_slot = slot + 1
                opacity = None
            track = _Track(index, motion, self._slot(slot), self._slot(human_slot), opacity)
            self._build_track(track)
            self.tracks.append(track)
            self._update_timeline()
            self._update_track(track, self.time_s)
            self.frame_all()
            return index

    def replace_motion(self, index: int, motion: Motion) -> None:
        """Show ``motion`` in the slot of motion ``index`` instead."""
        with self._lock:
            old = self.tracks[index]
            self.server.scene.remove_by_name(old.root)
            track = _Track(index, motion, old.offset, old.human_offset, old.opacity)
            self._build_track(track)
            self.tracks[index] = track
            self._update_timeline()
            self._update_track(track, self.time_s)

    def _add_primitive(self, name: str, p: Primitive, opacity: float | None):
        scene = self.server.scene
        rgb = _rgb(p.rgba)
        alpha = p.rgba[3] if p.rgba[3] < 1.0 else None
        if opacity is not None:
            alpha = opacity if alpha is None else alpha * opacity
        pose = dict(wxyz=_wxyz(p.placement[:3, :3]), position=p.placement[:3, 3])
        if p.kind == 'box':
            return [scene.add_box(name, color=rgb, dimensions=p.size, opacity=alpha, **pose)]
        if p.kind == 'sphere':
            return [scene.add_icosphere(name, radius=p.size[0], color=rgb, opacity=alpha,
                                        subdivisions=2, **pose)]
        if p.kind == 'cylinder':
            return [scene.add_cylinder(name, radius=p.size[0], height=p.size[1], color=rgb,
                                       opacity=alpha, radial_segments=24, **pose)]
        # capsule: a cylinder and two spheres along its z axis
        radius, length = p.size
        out = [scene.add_cylinder(f'{name}/shaft', radius=radius, height=length, color=rgb,
                                  opacity=alpha, radial_segments=24, **pose)]
        for end, sign in (('a', -1.0), ('b', 1.0)):
            centre = p.placement[:3, 3] + sign * 0.5 * length * p.placement[:3, 2]
            out.append(scene.add_icosphere(f'{name}/{end}', radius=radius, color=rgb,
                                           opacity=alpha, subdivisions=2, position=centre))
        return out

    def _build_track(self, track: _Track) -> None:
        scene = self.server.scene
        m = track.motion
        scene.add_frame(track.root, show_axes=False, position=track.offset)
        robot_root = f'{track.root}/robot'
        scene.add_frame(robot_root, show_axes=False)
        for link in self.robot.links:
            track.links[link] = scene.add_frame(f'{robot_root}/{link}', show_axes=False)
        for group, prims in (('visual', self.robot.visual),
                             ('collision', self.robot.collision)):
            for p in prims:
                handles = self._add_primitive(f'{robot_root}/{p.link}/{group}/{p.name}', p,
                                              track.opacity)
                track.groups[group].extend(handles)
        for p in self.scene_primitives:
            parent = track.root if p.link == 'torso' else f'{robot_root}/{p.link}'
            self._add_primitive(f'{parent}/task/{p.name}', p, track.opacity)
        self._apply_geometry(track)
        poses = self.robot.link_poses(m.positions, m.joint_names)
        tools = [self.robot.links.index(f) for f in TOOL_FRAMES]
        track.tool_points = poses[:, tools][..., :3, 3]                 # (p, 2, 3)
        colours = eta_colours(m.eta) if m.eta is not None else None
        for k, frame in enumerate(TOOL_FRAMES):
            pts = track.tool_points[:, k]
            if len(pts) < 2:
                continue
            seg = np.stack([pts[:-1], pts[1:]], axis=1)                # (p − 1, 2, 3)
            if colours is None:
                cols = np.full(seg.shape, 90, dtype=np.uint8)
            else:
                cols = np.repeat(colours[:, None, :], 2, axis=1)
            track.paths[frame] = scene.add_line_segments(
                f'{track.root}/path/{frame}', points=seg, colors=cols, thickness=0.03)
        track.label = scene.add_label(f'{track.root}/label', self._label_text(track, 0.0),
                                      position=(0.0, 0.0, 1.05), anchor='bottom-center')
        if m.human is not None:
            self._build_human(track, m.human)

    def _build_human(self, track: _Track, human: HumanFigure) -> None:
        scene = self.server.scene
        # thorax origin at the robot's shoulder height, scaled by σ
        height = 0.5 * (self.robot.link_poses(np.zeros((1, 0)), ())[0][
            [self.robot.links.index('left_base_link'),
             self.robot.links.index('right_base_link')], 2, 3].sum())
        root = f'{track.root}/human'
        scene.add_frame(root, show_axes=False, position=track.human_offset - track.offset
                        + np.array([0.0, 0.0, height]), scale=human.scale)
        scene.add_line_segments(f'{root}/spine', points=np.array(
            [[[0.0, 0.0, 0.0], [0.0, 0.0, -0.45]], [[0.0, 0.0, 0.0], [0.0, 0.0, 0.12]]]),
            colors=HUMAN_RGB, thickness=0.02)
        scene.add_icosphere(f'{root}/head', radius=0.09, color=(120, 120, 120),
                            position=(0.0, 0.0, 0.22), subdivisions=2)
        track.bones = scene.add_line_segments(f'{root}/arms', points=self._bones(human, 0),
                                              colors=HUMAN_ARM_RGB, thickness=0.03)
        scene.add_label(f'{root}/label', f'{track.motion.label}: the human (σ = '
                        f'{human.scale:.2f})', position=(0.0, 0.0, -0.5),
                        anchor='top-center')

    @staticmethod
    def _bones(human: HumanFigure, i: int, j: int | None = None, w: float = 0.0) -> np.ndarray:
        pts = human.points[i] if j is None else (1 - w) * human.points[i] + w * human.points[j]
        return np.array([[pts[a], pts[b]] for a, b in HumanFigure.BONES])

    def _label_text(self, track: _Track, t: float) -> str:
        m = track.motion
        text = m.label
        if not math.isnan(m.q_p):
            text += f'  Q_P {m.q_p:.3f}'
        if m.eta is not None and len(m.eta):
            i, _, _ = sample_at(m.times_s, t)
            eta = m.eta[min(i, len(m.eta) - 1)]
            text += f'  η(t) {eta:.2f}' if not math.isnan(eta) else '  η(t) n/a'
        return text

    # -- state -------------------------------------------------------------------------
    def _update_timeline(self) -> None:
        self._slider.max = max(self.duration_s, 0.01)
        rows = ['| motion | Q_P | samples | duration [s] |', '|---|---|---|---|']
        for t in self.tracks:
            m = t.motion
            q_p = 'n/a' if math.isnan(m.q_p) else f'{m.q_p:.3f}'
            rows.append(f'| {m.label} | {q_p} | {len(m.times_s)} | {m.duration_s:.2f} |')
        rows.append('')
        rows.append('Path colour: η of Eq. (8), green 0 (human-like) → red 1.')
        self._scores.content = '\n'.join(rows)

    def _update_track(self, track: _Track, t: float) -> None:
        m = track.motion
        i, j, w = sample_at(m.times_s, t)
        q = (1 - w) * m.positions[i] + w * m.positions[j]
        poses = self.robot.link_poses(q[None], m.joint_names)[0]
        for k, link in enumerate(self.robot.links):
            handle = track.links[link]
            handle.position = poses[k, :3, 3]
            handle.wxyz = _wxyz(poses[k, :3, :3])
        track.label.text = self._label_text(track, t)
        if track.bones is not None:
            track.bones.points = self._bones(m.human, i, j, w)

    def set_time(self, t: float) -> None:
        """Move every motion to time ``t`` [s] (clamped to each motion's span)."""
        with self._lock:
            self.time_s = float(min(max(t, 0.0), self.duration_s))
            with self.server.atomic():
                for track in self.tracks:
                    self._update_track(track, self.time_s)
            self._syncing = True
            try:
                self._slider.value = round(self.time_s, 2)
            finally:
                self._syncing = False

    def _apply_geometry(self, track: _Track) -> None:
        for group, handles in track.groups.items():
            show = self.geometry in (group, 'both')
            for h in handles:
                h.visible = show

    def set_geometry(self, mode: str) -> None:
        """Show the visual primitives, the collision model, or both."""
        if mode not in GEOMETRY_MODES:
            raise ValueError(f'geometry={mode!r}: expected one of {GEOMETRY_MODES}')
        with self._lock:
            self.geometry = mode
            for track in self.tracks:
                self._apply_geometry(track)
            if self._geometry_gui.value != mode:
                self._geometry_gui.value = mode

    def path_colours(self, index: int, frame: str = 'left_tool0') -> np.ndarray:
        """Colours of the path of ``frame`` of motion ``index`` as held by the scene.

        Returns
        -------
        ndarray of shape (p − 1, 3), dtype uint8
            One colour per segment (both ends of a segment share it).
        """
        colours = np.asarray(self.tracks[index].paths[frame].colors)
        return colours.reshape(-1, 2, 3)[:, 0].astype(np.uint8)

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper corners of everything drawn over the whole timeline [m]."""
        pts = []
        for t in self.tracks:
            poses = self.robot.link_poses(t.motion.positions[::10], t.motion.joint_names)
            pts.append(poses[:, :, :3, 3].reshape(-1, 3) + t.offset)
            if t.motion.human is not None:
                pts.append(np.array([t.human_offset]))
        if not pts:
            return np.array([-0.5, -0.5, -0.5]), np.array([0.5, 0.5, 1.0])
        pts = np.concatenate(pts)
        return pts.min(axis=0) - 0.3, pts.max(axis=0) + 0.3

    def project(self, points: np.ndarray, width: float, height: float) -> np.ndarray:
        """Pixel coordinates of world points in a canvas of ``width`` × ``height`` [px].

        Uses the initial camera (position, look-at, up +z, vertical field of
        view), the view a page shows until the user moves the camera.

        Parameters
        ----------
        points : ndarray of shape (n, 3)
            Points in the viewer's world frame [m].
        width, height : float
            Size of the canvas [CSS px].

        Returns
        -------
        ndarray of shape (n, 2)
            (x, y) from the canvas's top-left corner [px]; NaN behind the camera.
        """
        camera = self.server.initial_camera
        eye = np.asarray(camera.position, dtype=float)
        forward = np.asarray(camera.look_at, dtype=float) - eye
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        rel = np.atleast_2d(points) - eye
        depth = rel @ forward
        f = 0.5 * height / math.tan(0.5 * float(camera.fov))
        with np.errstate(divide='ignore', invalid='ignore'):
            x = 0.5 * width + f * (rel @ right) / depth
            y = 0.5 * height - f * (rel @ up) / depth
        out = np.stack([x, y], axis=1)
        out[depth <= 0] = np.nan
        return out

    def robot_box(self, index: int, width: float, height: float) -> tuple[int, int, int, int]:
        """Screen box (x0, y0, x1, y1) [px] that holds robot ``index`` over its whole motion."""
        t = self.tracks[index]
        poses = self.robot.link_poses(t.motion.positions[::5], t.motion.joint_names)
        pts = poses[:, :, :3, 3].reshape(-1, 3) + t.offset
        xy = self.project(pts, width, height)
        lo = np.floor(np.nanmin(xy, axis=0)).astype(int)
        hi = np.ceil(np.nanmax(xy, axis=0)).astype(int)
        return (max(lo[0], 0), max(lo[1], 0), min(hi[0], int(width)), min(hi[1], int(height)))

    def frame_all(self) -> None:
        """Point the initial camera at everything drawn, from the front and above."""
        lo, hi = self.bounds()
        centre = 0.5 * (lo + hi)
        extent = float(np.max(hi - lo))
        camera = self.server.initial_camera
        camera.look_at = centre
        camera.position = centre + np.array([1.0, -0.2, 0.8]) * (0.45 * extent + 0.5)
        camera.up = (0.0, 0.0, 1.0)

    # -- playback ----------------------------------------------------------------------
    def _play_loop(self) -> None:
        period = 1.0 / self.fps
        while not self._stop.wait(period):
            if not self._playing or not self.tracks:
                continue
            t = self.time_s + period * self._speed
            self.set_time(0.0 if t > self.duration_s + 1e-9 else t)

    def play(self, playing: bool = True) -> None:
        """Start or pause playback (as the GUI's play box)."""
        self._play.value = bool(playing)
        self._playing = bool(playing)

    def export_html(self, path: str | Path, *, fps: float | None = None) -> Path:
        """Write the scene and its whole timeline as one self-contained HTML file.

        The file embeds viser's client and a recording of the timeline at
        ``fps`` (default :attr:`fps`) frames per second; it opens from disk
        in a browser, without a server, with viser's playback bar (time
        slider, play/pause, speed). The GUI panel is not part of it: the
        scores are in the labels. The scene state is left at time 0.

        Returns
        -------
        Path
            ``path``.
        """
        fps = self.fps if fps is None else float(fps)
        path = Path(path)
        with self._lock:
            was_playing, self._playing = self._playing, False
            self.set_time(0.0)
            self.server._websock_server._record_handles.clear()
            serializer = self.server.get_scene_serializer()
            n = max(1, int(math.ceil(self.duration_s * fps)))
            for k in range(1, n + 1):
                serializer.insert_sleep(1.0 / fps)
                self.set_time(min(k / fps, self.duration_s))
            html = serializer.as_html()
            self.set_time(0.0)
            self._playing = was_playing
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(html, encoding='utf-8')
        return path

    def serve_forever(self) -> None:
        """Block until interrupted (Ctrl-C), then stop the server."""
        try:
            while not self._stop.wait(3600.0):
                pass
        except KeyboardInterrupt:
            pass
        finally:
            self.close()

    def close(self) -> None:
        """Stop playback and the server."""
        self._stop.set()
        with contextlib.redirect_stdout(io.StringIO()):
            self.server.stop()
            self._player.join(2.0)

    def __enter__(self) -> MotionViewer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
