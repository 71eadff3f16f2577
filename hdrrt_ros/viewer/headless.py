r"""Headless Chromium over the DevTools protocol: load a page, read its console, screenshot it.

A small client of the Chrome DevTools Protocol (CDP) over one WebSocket
(``websockets``, which viser already needs), enough to check the viewer as a
user's browser shows it: :class:`HeadlessBrowser` starts ``chromium
--headless`` with software WebGL (SwiftShader) on a free local port;
:meth:`HeadlessBrowser.open` loads a page and returns a :class:`Page` that
collects JavaScript errors (uncaught exceptions, ``console.error``, error log
entries), evaluates expressions, clicks, and takes screenshots as arrays.

The browser is Debian's ``chromium`` package (``/usr/bin/chromium``) or the
one named by ``HDRRT_CHROMIUM``; :func:`find_chromium` returns None when there
is none.
"""

from __future__ import annotations

import base64
import io
import itertools
import json
import os
from pathlib import Path
import re
import shutil
import subprocess
import tempfile
import threading
import time
from typing import Any

import numpy as np

__all__ = ['HeadlessBrowser', 'Page', 'BrowserError', 'find_chromium', 'canvas_rect',
           'set_time_slider', 'stable_screenshot', 'coloured_fraction', 'changed_fraction',
           'check_robots_move', 'MIN_COLOURED', 'MIN_CHANGED']

_CANDIDATES = ('chromium', 'chromium-browser', 'google-chrome', 'google-chrome-stable')


class BrowserError(RuntimeError):
    """The browser did not start, or a DevTools command failed or timed out."""


def find_chromium() -> str | None:
    """Path of a Chromium executable: ``HDRRT_CHROMIUM``, else the first on PATH; or None."""
    env = os.environ.get('HDRRT_CHROMIUM')
    if env:
        return env if Path(env).is_file() else None
    for name in _CANDIDATES:
        path = shutil.which(name)
        if path:
            return path
    return None


class Page:
    """One browser tab attached through the DevTools protocol.

    Attributes
    ----------
    errors : list of str
        JavaScript errors seen so far: uncaught exceptions, ``console.error``
        calls and log entries of level ``error``.
    console : list of str
        Every console message (``type: text``).
    """

    def __init__(self, browser: HeadlessBrowser, session: str) -> None:
        self._browser = browser
        self.session = session
        self.errors: list[str] = []
        self.console: list[str] = []

    def send(self, method: str, params: dict | None = None, timeout_s: float = 60.0) -> dict:
        """Send one CDP command to this tab and return its result."""
        return self._browser.send(method, params, session=self.session, timeout_s=timeout_s)

    def _event(self, method: str, params: dict) -> None:
        if method == 'Runtime.exceptionThrown':
            d = params.get('exceptionDetails', {})
            text = d.get('exception', {}).get('description') or d.get('text', '')
            self.errors.append(f'uncaught: {text}')
        elif method == 'Runtime.consoleAPICalled':
            args = ' '.join(str(a.get('value', a.get('description', '')))
                            for a in params.get('args', []))
            self.console.append(f'{params.get("type")}: {args}')
            if params.get('type') in ('error', 'assert'):
                self.errors.append(f'console.{params.get("type")}: {args}')
        elif method == 'Log.entryAdded':
            entry = params.get('entry', {})
            if entry.get('level') == 'error':
                self.errors.append(f'log: {entry.get("text")} ({entry.get("url", "")})')

    def evaluate(self, expression: str, timeout_s: float = 120.0) -> Any:
        """Evaluate a JavaScript expression (promises awaited); return its JSON value."""
        result = self.send('Runtime.evaluate', {'expression': expression, 'returnByValue': True,
                                                'awaitPromise': True}, timeout_s)
        if 'exceptionDetails' in result:
            raise BrowserError(f'{expression!r} threw: '
                               f'{result["exceptionDetails"].get("text", "")}')
        return result.get('result', {}).get('value')

    def wait_for(self, expression: str, timeout_s: float = 60.0, poll_s: float = 0.25) -> Any:
        """Poll ``expression`` until it is truthy; return its value.

        Raises
        ------
        BrowserError
            Not truthy within ``timeout_s``.
        """
        deadline = time.monotonic() + timeout_s
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                raise BrowserError(f'{expression!r} not true within {timeout_s:g} s')
            self._browser.pump(poll_s)

    def click(self, x: float, y: float) -> None:
        """Click the left mouse button at page coordinates (x, y) [CSS px]."""
        self.send('Input.dispatchMouseEvent', {'type': 'mouseMoved', 'x': x, 'y': y})
        for kind, buttons in (('mousePressed', 1), ('mouseReleased', 0)):
            self.send('Input.dispatchMouseEvent', {'type': kind, 'x': x, 'y': y, 'button': 'left',
                                                   'buttons': buttons, 'clickCount': 1})

    def screenshot(self, path: str | Path | None = None) -> np.ndarray:
        """Take a screenshot of the viewport; optionally save it as PNG.

        Returns
        -------
        ndarray of shape (height, width, 3), dtype uint8
        """
        from PIL import Image
        data = base64.b64decode(self.send('Page.captureScreenshot', {'format': 'png'},
                                          timeout_s=180.0)['data'])
        if path is not None:
            Path(path).write_bytes(data)
        return np.asarray(Image.open(io.BytesIO(data)).convert('RGB'))

    def settle(self, seconds: float) -> None:
        """Let the page run for ``seconds`` while its events are collected."""
        self._browser.pump(seconds)


class HeadlessBrowser:
    """A headless Chromium process driven over the DevTools protocol.

    Parameters
    ----------
    executable : str, optional
        Chromium binary; :func:`find_chromium` by default.
    width, height : int
        Window size [CSS px].
    start_timeout_s : float
        Time the browser gets to open its DevTools port [s].

    Raises
    ------
    BrowserError
        No browser, or it did not start.
    """

    def __init__(self, executable: str | None = None, *, width: int = 960, height: int = 640,
                 start_timeout_s: float = 60.0) -> None:
        from websockets.sync.client import connect
        exe = executable or find_chromium()
        if exe is None:
            raise BrowserError('no Chromium found (Debian: apt-get install chromium; or set '
                               'HDRRT_CHROMIUM)')
        self._profile = tempfile.TemporaryDirectory(prefix='hdrrt_chromium_')
        cmd = [exe, '--headless', '--no-sandbox', '--no-first-run', '--no-default-browser-check',
               '--disable-extensions', '--disable-background-networking', '--mute-audio',
               '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
               '--remote-debugging-address=127.0.0.1', '--remote-debugging-port=0',
               f'--user-data-dir={self._profile.name}', f'--window-size={width},{height}',
               'about:blank']
        self.process = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, text=True)
        url = self._devtools_url(start_timeout_s)
        self._ws = connect(url, max_size=None, open_timeout=start_timeout_s)
        self._ids = itertools.count(1)
        self._pages: dict[str, Page] = {}
        self._results: dict[int, dict] = {}

    def _devtools_url(self, timeout_s: float) -> str:
        found: list[str] = []
        lines: list[str] = []

        def read() -> None:
            for line in self.process.stderr:
                lines.append(line)
                m = re.search(r'DevTools listening on (ws://\S+)', line)
                if m and not found:
                    found.append(m.group(1))
        threading.Thread(target=read, daemon=True).start()
        deadline = time.monotonic() + timeout_s
        while not found:
            if self.process.poll() is not None or time.monotonic() > deadline:
                self.close()
                raise BrowserError('chromium did not open its DevTools port: '
                                   + ''.join(lines[-10:]))
            time.sleep(0.05)
        return found[0]

    def _dispatch(self, raw: str | bytes) -> None:
        msg = json.loads(raw)
        if 'id' in msg:
            self._results[msg['id']] = msg
        elif 'method' in msg:
            page = self._pages.get(msg.get('sessionId', ''))
            if page is not None:
                page._event(msg['method'], msg.get('params', {}))

    def pump(self, seconds: float) -> None:
        """Process incoming events for ``seconds``."""
        deadline = time.monotonic() + seconds
        while (left := deadline - time.monotonic()) > 0:
            try:
                self._dispatch(self._ws.recv(timeout=left))
            except TimeoutError:
                return

    def send(self, method: str, params: dict | None = None, *, session: str | None = None,
             timeout_s: float = 60.0) -> dict:
        """Send a CDP command (to a tab when ``session`` is given); return its result."""
        cid = next(self._ids)
        msg: dict[str, Any] = {'id': cid, 'method': method, 'params': params or {}}
        if session:
            msg['sessionId'] = session
        self._ws.send(json.dumps(msg))
        deadline = time.monotonic() + timeout_s
        while cid not in self._results:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError(f'{method}: no answer within {timeout_s:g} s')
            try:
                self._dispatch(self._ws.recv(timeout=left))
            except TimeoutError:
                continue
        answer = self._results.pop(cid)
        if 'error' in answer:
            raise BrowserError(f'{method}: {answer["error"].get("message")}')
        return answer.get('result', {})

    def open(self, url: str, *, timeout_s: float = 60.0) -> Page:
        """Open ``url`` in a new tab with console and error collection; return the tab."""
        target = self.send('Target.createTarget', {'url': 'about:blank'})['targetId']
        session = self.send('Target.attachToTarget', {'targetId': target,
                                                      'flatten': True})['sessionId']
        page = Page(self, session)
        self._pages[session] = page
        for domain in ('Runtime', 'Log', 'Page'):
            page.send(f'{domain}.enable')
        page.send('Page.navigate', {'url': url}, timeout_s)
        page.wait_for('document.readyState === "complete"', timeout_s)
        return page

    def close(self) -> None:
        """Stop the browser and remove its profile."""
        ws = getattr(self, '_ws', None)
        if ws is not None:
            try:
                ws.close()
            except Exception:  # noqa: BLE001 - closing a dead socket
                pass
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(10.0)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        self._profile.cleanup()

    def __enter__(self) -> HeadlessBrowser:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# -- checks of a viewer page ------------------------------------------------------------------
_VISIBLE_SLIDERS = ('Array.from(document.querySelectorAll(".mantine-Slider-root"))'
                    '.filter(e => e.getBoundingClientRect().width > 0)')


def _rect(page: Page, expression: str) -> dict:
    return json.loads(page.evaluate(f'JSON.stringify({expression}.getBoundingClientRect())'))


def canvas_rect(page: Page, timeout_s: float = 60.0) -> dict:
    """Rectangle of the largest canvas (the 3D view) once its size stops changing [CSS px]."""
    largest = ('Array.from(document.querySelectorAll("canvas")).sort((a, b) => '
               'b.width * b.height - a.width * a.height)[0]')
    page.wait_for(f'{largest} !== undefined && {largest}.getBoundingClientRect().width > 0',
                  timeout_s)
    last = None
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        rect = _rect(page, largest)
        if rect == last:
            return rect
        last = rect
        page.settle(0.5)
    return last


def set_time_slider(page: Page, fraction: float, timeout_s: float = 60.0) -> None:
    """Click the time slider at ``fraction`` ∈ [0, 1] of its length (GUI or playback bar).

    In a recorded file (viser's playback bar) playback is paused first, so
    that the time stays where it was put.
    """
    page.wait_for(f'{_VISIBLE_SLIDERS}.length > 0', timeout_s)
    embedded = page.evaluate('window.__VISER_EMBED_DATA__ !== undefined')
    if embedded and page.evaluate('window.__hdrrt_paused__ === undefined'):
        # the play/pause button: the nearest button left of the slider, on its row
        button = json.loads(page.evaluate(
            f'(() => {{ const s = {_VISIBLE_SLIDERS}[0].getBoundingClientRect(); '
            'const cy = s.y + s.height / 2; return JSON.stringify(Array.from('
            'document.querySelectorAll("button")).map(b => b.getBoundingClientRect()).filter('
            'r => r.width > 0 && r.right <= s.x && Math.abs(r.y + r.height / 2 - cy) < 20)'
            '.sort((p, q) => q.x - p.x)[0]); })()'))
        page.click(button['x'] + 0.5 * button['width'], button['y'] + 0.5 * button['height'])
        page.evaluate('window.__hdrrt_paused__ = true')
    rect = _rect(page, f'{_VISIBLE_SLIDERS}[0]')
    page.click(rect['x'] + fraction * rect['width'], rect['y'] + 0.5 * rect['height'])


def stable_screenshot(page: Page, *, tries: int = 6, tolerance: float = 1e-3) -> np.ndarray:
    """Screenshot once two consecutive ones differ in at most ``tolerance`` of the pixels."""
    last = page.screenshot()
    for _ in range(tries):
        page.settle(0.5)
        shot = page.screenshot()
        if shot.shape == last.shape and changed_fraction(shot, last) <= tolerance:
            return shot
        last = shot
    return last


def coloured_fraction(image: np.ndarray, box: tuple[int, int, int, int] | None = None) -> float:
    """Fraction of the pixels in ``box`` (x0, y0, x1, y1) that are coloured, not grey or white.

    The viewer's background is white with a grey grid; the robot (blue
    links), the table, the held objects and the η-coloured paths are
    saturated: a pixel counts when its channels spread by more than 40 of 255.
    """
    if box is not None:
        x0, y0, x1, y1 = box
        image = image[y0:y1, x0:x1]
    if image.size == 0:
        return 0.0
    spread = image.max(axis=2).astype(int) - image.min(axis=2).astype(int)
    return float(np.mean(spread > 40))


def changed_fraction(a: np.ndarray, b: np.ndarray,
                     box: tuple[int, int, int, int] | None = None) -> float:
    """Fraction of the pixels in ``box`` whose colours differ by more than 30 (sum of channels)."""
    if box is not None:
        x0, y0, x1, y1 = box
        a, b = a[y0:y1, x0:x1], b[y0:y1, x0:x1]
    if a.size == 0:
        return 0.0
    return float(np.mean(np.abs(a.astype(int) - b.astype(int)).sum(axis=2) > 30))


#: A robot covers at least this share of its screen box with coloured pixels.
MIN_COLOURED = 0.02
#: Two slider positions change at least this share of each robot's screen box.
MIN_CHANGED = 0.01


def check_robots_move(page: Page, robot_boxes, fractions: tuple[float, float] = (0.05, 0.95),
                      save_to: str | Path | None = None) -> list[str]:
    """Check that every robot is drawn and that the time slider moves it.

    The slider is put at each of ``fractions`` of its length and the page
    screenshot once it is still (:func:`stable_screenshot`). Each robot's
    screen box must hold at least :data:`MIN_COLOURED` coloured pixels in
    both, and at least :data:`MIN_CHANGED` of it must differ between them.

    Parameters
    ----------
    page : Page
        A loaded viewer page (served or a recorded file).
    robot_boxes : callable
        ``(width, height) -> {label: (x0, y0, x1, y1)}``: each robot's box in
        a canvas of that size [px], e.g. from :meth:`MotionViewer.robot_box`
        of a viewer laid out like the page's.
    fractions : pair of float
        Slider positions, each in [0, 1].
    save_to : str or Path, optional
        Folder to save the screenshots in (``shot0.png``, ``shot1.png``).

    Returns
    -------
    list of str
        One line per robot that failed, with its numbers; empty when all pass.
    """
    canvas_rect(page)
    images = []
    for k, fraction in enumerate(fractions):
        set_time_slider(page, fraction)
        images.append(stable_screenshot(page))
        if save_to is not None:
            from PIL import Image
            Image.fromarray(images[-1]).save(Path(save_to) / f'shot{k}.png')
    # the layout is final once the page rendered (the GUI panel docks after connecting)
    canvas = canvas_rect(page)
    x0, y0 = int(canvas['x']), int(canvas['y'])
    failed = []
    for label, (a, b, c, d) in robot_boxes(canvas['width'], canvas['height']).items():
        box = (a + x0, b + y0, c + x0, d + y0)
        coloured = [coloured_fraction(img, box) for img in images]
        changed = changed_fraction(images[0], images[1], box)
        if min(coloured) < MIN_COLOURED or changed < MIN_CHANGED:
            failed.append(f'{label}: box {box}, coloured {coloured}, changed {changed:.3f}')
    return failed
