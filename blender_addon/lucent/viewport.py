"""Viewport rendering: a progressive render on a thread, drawn with the gpu module.

ViewportSession holds everything that is not drawing, so tests drive it
headless (no GPU needed):
- sync(depsgraph): the first call exports the whole depsgraph; later calls
  look at depsgraph.updates and re-export only meshes whose geometry
  changed, update changed materials, move changed instances and lights.
  Any change restarts sampling.
- set_view(view_matrix, projection, width, height): a camera move or a
  resize only calls lucent_scene_set_camera (no geometry export) and
  restarts sampling.
- latest(): (samples, width, height, array('f') RGBA) of the newest pass.
- counters: full_syncs, camera_sets, restarts, plus SceneSync's
  mesh_exports / mesh_updates / instance_moves / material_updates.
- warnings: what the syncs found wrong (report.Warnings); each new one is
  printed to the console once ("Lucent: viewport: warning: ...").
Restarting never waits for the old render: it is cancelled and its thread
releases it when run returns (within ~100 ms), so the UI never blocks.
close() releases the session's LucentScene at once (a running render keeps
its own snapshot) and may wait for the render thread; the engine's free
(RenderEngine.__del__) calls it without waiting, so a viewport session
leaves nothing alive in the library once its render thread has ended.

draw(engine, context, depsgraph) is view_draw: it feeds the region's view to
the session, uploads the newest pixels into a GPUTexture when they changed,
draws it with the display-space shader bound (Blender's colour management)
and tags a redraw while the render refines.
"""

import ctypes
import time

from . import camera, capi
from .jobs import RenderJob, render_settings
from .report import Warnings
from .sync import SceneSync, dirty_from_updates


class _ViewJob(RenderJob):
    """A viewport render that releases itself when its run ends."""

    def __init__(self, lib, handle, width, height):
        super().__init__(lib, handle, width, height)
        self.final = None

    def _run(self):
        super()._run()
        try:
            if self.status == capi.OK:
                # Keep the finished image: the handle is released right after.
                _, samples, _ = self.poll()
                read = self.read()
                if read is not None and read[0] == capi.OK:
                    self.final = (samples, self.width, self.height, read[1])
        finally:
            self.release()


class ViewportSession:
    def __init__(self, lib):
        self.lib = lib
        self.handle = ctypes.c_void_p()
        lib.check(lib.lucent_scene_create(None, ctypes.byref(self.handle)))
        self.warnings = Warnings()
        self.syncer = SceneSync(lib, self.handle, self.warnings)
        self.scene = None
        self.view = None
        self.size = (0, 0)
        self.job = None
        self.counters = {"full_syncs": 0, "incremental_syncs": 0, "camera_sets": 0, "restarts": 0}
        self._pixels = None
        self._pixels_samples = -1
        self._stopped = False
        self._printed = 0  # warnings printed so far

    # --- scene -------------------------------------------------------------
    def sync(self, depsgraph):
        if self._stopped:
            return
        self.scene = depsgraph.scene
        if self.counters["full_syncs"] == 0:
            self.syncer.sync(depsgraph)
            self.counters["full_syncs"] += 1
        else:
            dirty, mats, other = dirty_from_updates(depsgraph)
            for mat in mats:
                self.syncer.update_material(mat)
            if dirty or other or mats:
                if dirty or other:
                    self.syncer.sync(depsgraph, dirty_objects=dirty)
                self.counters["incremental_syncs"] += 1
            else:
                self._print_warnings()
                return
        self._print_warnings()
        self.restart()

    def _print_warnings(self):
        """The viewport cannot self.report: new warnings go to the console, once each."""
        items = self.warnings.list()
        for w in items[self._printed:]:
            print("Lucent: viewport: warning: %s" % w)
        self._printed = len(items)

    def set_view(self, view_matrix, projection, width, height, clip=(0.01, 1000.0)):
        """Sets the viewport camera; restarts only when the view or size changed."""
        key = (tuple(tuple(float(x) for x in row) for row in view_matrix),
               tuple(tuple(float(x) for x in row) for row in projection), int(width), int(height))
        if key == self.view or self._stopped:
            return False
        self.view = key
        self.size = (max(1, int(width)), max(1, int(height)))
        cam = camera.from_view(self.lib, view_matrix, projection, width, height, clip)
        self.lib.check(self.lib.lucent_scene_set_camera(self.handle, ctypes.byref(cam)))
        self.counters["camera_sets"] += 1
        self.restart()
        return True

    # --- rendering -----------------------------------------------------------
    def restart(self):
        """Cancels the running render (without waiting) and starts a new one."""
        if self._stopped or self.scene is None or self.view is None:
            return
        self._cancel_current()
        w, h = self.size
        settings = render_settings(self.lib, self.scene, w, h, preview=True)
        handle = ctypes.c_void_p()
        self.lib.check(self.lib.lucent_render_create(self.handle, ctypes.byref(settings),
                                                     ctypes.byref(handle)))
        self.job = _ViewJob(self.lib, handle, w, h)
        self.job.total = settings.samples
        self._pixels_samples = -1
        self.counters["restarts"] += 1
        self.job.start()

    def _cancel_current(self):
        job = self.job
        self.job = None
        if job is not None and not job.released.is_set():
            job.cancel()

    def running(self):
        return self.job is not None and self.job.thread.is_alive()

    def latest(self):
        """(samples, width, height, pixels) of the newest finished pass, or None."""
        job = self.job
        if job is None:
            return self._pixels
        if job.released.is_set():
            if job.final is not None and job.final[0] != self._pixels_samples:
                self._pixels = job.final
                self._pixels_samples = job.final[0]
            return self._pixels
        _, samples, _ = job.poll()
        if samples != self._pixels_samples and samples > 0:
            read = job.read()  # None when the job was released meanwhile
            if read is not None and read[0] == capi.OK:
                self._pixels = (samples, job.width, job.height, read[1])
                self._pixels_samples = samples
        return self._pixels

    def wait(self, timeout=None):
        """Waits for the current render to end (tests)."""
        job = self.job
        if job is not None:
            t0 = time.monotonic()
            job.released.wait(timeout)
            # The handle is released just before the thread ends: join it too,
            # so running() is false once wait() returns.
            left = None if timeout is None else max(0.0, timeout - (time.monotonic() - t0))
            job.thread.join(left)

    def stop(self):
        self._stopped = True
        self._cancel_current()

    def close(self, timeout=2.0):
        """Stops rendering and releases the scene at once (a running render keeps
        its snapshot); then waits up to `timeout` seconds for the render thread
        to release its render (0: do not wait). Safe to call again."""
        job = self.job
        self.stop()
        if self.handle.value:
            self.lib.lucent_scene_release(self.handle)
            # In place: the syncer holds this same c_void_p, so a late call
            # passes null (an error), never the released scene.
            self.handle.value = None
        if job is not None and timeout:
            job.released.wait(timeout)
            job.thread.join(timeout)


# --- drawing (needs a GPU context; not run headless) ---------------------------

class _Texture:
    def __init__(self):
        self.key = None
        self.texture = None


def draw(engine, context, depsgraph):
    session = getattr(engine, "viewport", None)
    if session is None:
        return
    region = context.region
    rv3d = context.region_data
    scene = depsgraph.scene
    try:
        clip = (context.space_data.clip_start, context.space_data.clip_end)
        session.set_view(rv3d.view_matrix, rv3d.window_matrix, region.width, region.height, clip)
        latest = session.latest()
    except capi.LucentError as e:
        print("Lucent: viewport: %s" % e)
        return
    if latest is None:
        engine.tag_redraw()
        return
    import gpu
    from gpu_extras.presets import draw_texture_2d
    samples, w, h, px = latest
    cache = getattr(engine, "_lucent_texture", None)
    if cache is None:
        cache = _Texture()
        engine._lucent_texture = cache
    if cache.key != (samples, w, h, id(px)):
        buf = gpu.types.Buffer("FLOAT", w * h * 4, px)
        cache.texture = gpu.types.GPUTexture((w, h), format="RGBA16F", data=buf)
        cache.key = (samples, w, h, id(px))
    gpu.state.blend_set("ALPHA_PREMULT")
    engine.bind_display_space_shader(scene)
    draw_texture_2d(cache.texture, (0, 0), region.width, region.height)
    engine.unbind_display_space_shader()
    gpu.state.blend_set("NONE")
    if session.running():
        engine.tag_redraw()
