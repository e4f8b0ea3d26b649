"""Render jobs: what final renders (engine.py) and the viewport (viewport.py) share.

- RenderJob: one ABI render (a LucentRender handle) run on a Python thread
  (ctypes releases the GIL during lucent_render_run); cancel() from any
  thread, release() once, after which cancel() and read() do nothing.
- The registry of running jobs: cancel_active_renders() cancels every one
  (final and viewport), from any thread.
- render_settings(): LucentRenderSettings from scene.lucent.
- read_pixels(): the one pixel read-back (any pass, into a new array('f')).
engine.py and viewport.py import this module and not each other.
"""

import ctypes
import threading
import time
from array import array

from . import capi

_INTEGRATORS = {"AUTO": capi.INTEGRATOR_AUTO, "WHITTED": capi.INTEGRATOR_WHITTED,
                "PATH": capi.INTEGRATOR_PATH}

_lock = threading.Lock()
_active = set()


def cancel_active_renders():
    """Cancels every running Lucent render (final and viewport). Any thread.
    Returns how many were cancelled."""
    with _lock:
        jobs = list(_active)
    for job in jobs:
        job.cancel()
    return len(jobs)


def active_count():
    """How many jobs are registered (started and not finished or released)."""
    with _lock:
        return len(_active)


def read_pixels(lib, handle, width, height, pass_id=capi.PASS_COMBINED, channels=4):
    """(status, array('f') of width * height * channels floats, row 0 at the
    bottom) of one pass of a render. COMBINED may be read at any time (the
    last finished pass; zeros before the first); other passes after the run.
    On a failed status the array is all zeros and lucent_last_error says why."""
    buf = array("f", bytes(4 * channels * int(width) * int(height)))
    status = lib.lucent_render_read_pass(handle, int(pass_id), capi.buffer_address(buf), len(buf))
    return int(status), buf


def render_settings(lib, scene, width, height, preview=False):
    """LucentRenderSettings from scene.lucent (preview: the viewport's samples, progressive)."""
    p = scene.lucent
    s = lib.render_settings()
    s.width, s.height = int(width), int(height)
    s.samples = int(p.preview_samples if preview else p.samples)
    s.integrator = _INTEGRATORS.get(p.integrator, capi.INTEGRATOR_AUTO)
    s.max_bounces = p.max_bounces
    s.max_diffuse = p.max_diffuse
    s.max_glossy = p.max_glossy
    s.max_transmission = p.max_transmission
    s.max_transparent = p.max_transparent
    s.clamp_indirect = p.clamp_indirect
    s.threads = p.threads
    s.seed = p.seed
    s.progressive = 1 if (p.progressive or preview) else 0
    return s


class RenderJob:
    """One ABI render running on a Python thread; cancellable from anywhere."""

    def __init__(self, lib, handle, width=0, height=0):
        self.lib = lib
        self.handle = handle
        self.width, self.height = int(width), int(height)
        self.status = None
        self.cancel_time = None
        self.error = ""
        self.lock = threading.Lock()  # guards the handle against use after release
        self.released = threading.Event()
        self.thread = threading.Thread(target=self._run, name="lucent-render", daemon=True)

    def _run(self):
        try:
            self.status = int(self.lib.lucent_render_run(self.handle, capi.NO_PROGRESS_FN, None))
            if self.status not in (capi.OK, capi.ERROR_CANCELLED):
                self.error = self.lib.last_error()
        except Exception as e:  # noqa: BLE001 (the thread must never die silently)
            self.status = capi.ERROR_INTERNAL
            self.error = str(e)

    def start(self):
        with _lock:
            _active.add(self)
        self.thread.start()

    def cancel(self):
        with self.lock:
            if self.released.is_set():
                return
            if self.cancel_time is None:
                self.cancel_time = time.perf_counter()
            self.lib.lucent_render_cancel(self.handle)

    def release(self):
        """Releases the handle (once); cancel() and read() after this do nothing."""
        with _lock:
            _active.discard(self)
        with self.lock:
            if not self.released.is_set():
                self.released.set()
                self.lib.lucent_render_release(self.handle)

    def poll(self):
        """(fraction done, samples per pixel so far, running); zeros once released."""
        done = ctypes.c_double(0.0)
        samples = ctypes.c_int32(0)
        running = ctypes.c_int32(0)
        with self.lock:
            if not self.released.is_set():
                self.lib.lucent_render_poll(self.handle, ctypes.byref(done), ctypes.byref(samples),
                                            ctypes.byref(running))
        return done.value, samples.value, bool(running.value)

    def read(self, pass_id=capi.PASS_COMBINED, channels=4):
        """read_pixels() of this job's render; None once it is released."""
        with self.lock:
            if self.released.is_set():
                return None
            return read_pixels(self.lib, self.handle, self.width, self.height, pass_id, channels)

    def finish(self):
        self.thread.join()
        with _lock:
            _active.discard(self)
