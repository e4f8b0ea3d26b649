"""The Lucent RenderEngine: final renders (F12, animation) through liblucent.

render(depsgraph) syncs the depsgraph into an ABI scene (sync.py), runs
lucent_render_run on a Python thread (ctypes releases the GIL) and polls
lucent_render_poll every ~20 ms: update_progress, update_stats ("Sample
k/N"), test_break() or cancel_active_renders() -> lucent_render_cancel, and
in progressive mode update_result with the latest pixels. At the end every
pass goes into the result with ONE layer.passes.foreach_set("rect", ...) of
all passes concatenated (row 0 at the bottom, as the ABI gives them).

Passes: Combined always; Depth with view_layer.use_pass_z; Normal with
view_layer.use_pass_normal (converted back to Blender's Z-up world);
Albedo with view_layer.lucent.use_pass_albedo.

Any failure ends in self.report({'ERROR'}, message), which makes the render
operator fail, so a black image is never passed off as a render. Warnings
(material fallbacks, missing textures) are reported once each.
Module level, for tests: cancel_active_renders() (any thread) and
last_render_info().
"""

import threading
import time
import traceback
from array import array
import ctypes

import bpy

from . import camera, capi, library
from .report import Warnings
from .sync import SceneSync

_INTEGRATORS = {"AUTO": capi.INTEGRATOR_AUTO, "WHITTED": capi.INTEGRATOR_WHITTED,
                "PATH": capi.INTEGRATOR_PATH}
POLL_SECONDS = 0.02

_lock = threading.Lock()
_active = set()
_last_info = {"status": None, "seconds": 0.0, "cancel_latency_s": None, "integrator": "",
              "warnings": [], "export_seconds": 0.0}


def cancel_active_renders():
    """Cancels every running Lucent render (final and viewport). Any thread."""
    with _lock:
        jobs = list(_active)
    for job in jobs:
        job.cancel()
    return len(jobs)


def last_render_info():
    """A copy of the last final render's summary (status, seconds, warnings, ...)."""
    with _lock:
        info = dict(_last_info)
        info["warnings"] = list(_last_info.get("warnings", []))
    return info


def _set_info(**kw):
    with _lock:
        _last_info.clear()
        _last_info.update(kw)


class RenderJob:
    """One ABI render running on a Python thread; cancellable from anywhere."""

    def __init__(self, lib, handle):
        self.lib = lib
        self.handle = handle
        self.status = None
        self.cancel_time = None
        self.error = ""
        self.lock = threading.Lock()  # guards the handle against cancel after release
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
        """Releases the handle (once); cancel() after this does nothing."""
        with _lock:
            _active.discard(self)
        with self.lock:
            if not self.released.is_set():
                self.released.set()
                self.lib.lucent_render_release(self.handle)

    def poll(self):
        done = ctypes.c_double(0.0)
        samples = ctypes.c_int32(0)
        running = ctypes.c_int32(0)
        self.lib.lucent_render_poll(self.handle, ctypes.byref(done), ctypes.byref(samples),
                                    ctypes.byref(running))
        return done.value, samples.value, bool(running.value)

    def finish(self):
        self.thread.join()
        with _lock:
            _active.discard(self)


def render_settings(lib, scene, width, height, preview=False):
    """LucentRenderSettings from scene.lucent."""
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


def wanted_passes(view_layer):
    """[(pass id, Blender pass name, channels)] beyond Combined, as the view layer asks."""
    out = []
    if view_layer.use_pass_z:
        out.append((capi.PASS_DEPTH, "Depth", 1))
    if view_layer.use_pass_normal:
        out.append((capi.PASS_NORMAL, "Normal", 3))
    if getattr(view_layer, "lucent", None) is not None and view_layer.lucent.use_pass_albedo:
        out.append((capi.PASS_ALBEDO, "Albedo", 3))
    return out


def normals_to_blender(n):
    """ABI world normals (x, y, z) -> Blender (x, -z, y), in a new array."""
    out = array("f", n)
    out[1::3] = array("f", [-v for v in n[2::3]])
    out[2::3] = n[1::3]
    return out


class LucentRenderEngine(bpy.types.RenderEngine):
    bl_idname = "LUCENT"
    bl_label = "Lucent"
    bl_use_preview = False
    bl_use_shading_nodes_custom = False
    bl_use_postprocess = True

    def __init__(self):
        self.viewport = None
        self._warnings = None

    def __del__(self):
        vp = getattr(self, "viewport", None)
        if vp is not None:
            vp.stop()

    # --- passes --------------------------------------------------------------
    def update_render_passes(self, scene=None, renderlayer=None):
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        if renderlayer.use_pass_z:
            self.register_pass(scene, renderlayer, "Depth", 1, "Z", "VALUE")
        if renderlayer.use_pass_normal:
            self.register_pass(scene, renderlayer, "Normal", 3, "XYZ", "VECTOR")
        if getattr(renderlayer, "lucent", None) is not None and renderlayer.lucent.use_pass_albedo:
            self.register_pass(scene, renderlayer, "Albedo", 3, "RGB", "COLOR")

    # --- final render --------------------------------------------------------
    def render(self, depsgraph):
        t0 = time.perf_counter()
        warnings = Warnings()
        self._warnings = warnings
        info = {"status": "ERROR", "seconds": 0.0, "cancel_latency_s": None, "integrator": "",
                "warnings": [], "export_seconds": 0.0}
        lib = None
        scene_handle = ctypes.c_void_p()
        job = None
        try:
            lib = library.get()
            job = self._render(lib, depsgraph, scene_handle, warnings, info)
        except capi.LucentLoadError as e:
            info["error"] = str(e)
            self.report({"ERROR"}, "Lucent: %s" % e)
        except capi.LucentError as e:
            info["error"] = str(e)
            self.report({"ERROR"}, "Lucent: %s" % e)
        except Exception as e:  # noqa: BLE001 (must end in report, never a black image)
            traceback.print_exc()
            info["error"] = "%s: %s" % (type(e).__name__, e)
            self.report({"ERROR"}, "Lucent: internal error: %s" % info["error"])
        finally:
            if job is not None:
                if job.thread.is_alive():
                    job.cancel()
                job.finish()
                job.release()
                if job.cancel_time is not None:
                    info["cancel_latency_s"] = time.perf_counter() - job.cancel_time
            if lib is not None and scene_handle.value:
                lib.lucent_scene_release(scene_handle)
            info["seconds"] = time.perf_counter() - t0
            info["warnings"] = warnings.list()
            _set_info(**info)

    def _render(self, lib, depsgraph, scene_handle, warnings, info):
        scene = depsgraph.scene
        view_layer = depsgraph.view_layer
        width, height = camera.image_size(scene)
        t_sync = time.perf_counter()
        lib.check(lib.lucent_scene_create(None, ctypes.byref(scene_handle)))
        syncer = SceneSync(lib, scene_handle, warnings)
        cam_obj = scene.camera.evaluated_get(depsgraph) if scene.camera is not None else None
        cam = camera.from_camera_object(lib, scene, cam_obj, warnings)
        try:
            lib.check(lib.lucent_scene_set_camera(scene_handle, ctypes.byref(cam)))
        except capi.LucentError as e:
            # The camera decides every pixel: a clear error naming it, no image.
            raise capi.LucentError(e.status, "Camera %s cannot be rendered: %s" % (
                scene.camera.name if scene.camera is not None else "(default)", e.message))
        syncer.sync(depsgraph)
        info["export_seconds"] = time.perf_counter() - t_sync
        info["triangles"] = syncer.triangles
        for w in warnings:
            self.report({"WARNING"}, "Lucent: %s" % w)
            print("Lucent: warning: %s" % w)

        settings = render_settings(lib, scene, width, height)
        extra = wanted_passes(view_layer)
        for pid, _, _ in extra:
            settings.passes |= 1 << pid
        handle = ctypes.c_void_p()
        lib.check(lib.lucent_render_create(scene_handle, ctypes.byref(settings), ctypes.byref(handle)))
        job = RenderJob(lib, handle)
        if any(name == "Albedo" for _, name, _ in extra):
            self.add_pass("Albedo", 3, "RGB")
        result = self.begin_result(0, 0, width, height)
        try:
            self._run_job(lib, job, result, settings, width, height)
            info["integrator"] = (lib.lucent_render_integrator(handle) or b"").decode()
            if job.status == capi.ERROR_CANCELLED:
                info["status"] = "CANCELLED"
            elif job.status != capi.OK:
                raise capi.LucentError(job.status, job.error)
            else:
                info["status"] = "OK"
            self._write_passes(lib, handle, result, width, height, extra,
                               final=job.status == capi.OK)
        finally:
            self.end_result(result, cancel=job.status not in (capi.OK, capi.ERROR_CANCELLED))
        return job

    def _run_job(self, lib, job, result, settings, width, height):
        job.start()
        last_samples = 0
        total = max(1, settings.samples)
        while job.thread.is_alive():
            job.thread.join(POLL_SECONDS)
            done, samples, _ = job.poll()
            self.update_progress(min(1.0, max(0.0, done)))
            self.update_stats("", "Sample %d/%d" % (samples, total))
            if job.cancel_time is None and self.test_break():
                job.cancel()
            if settings.progressive and samples != last_samples and samples > 0 \
                    and job.thread.is_alive():
                last_samples = samples
                self._write_passes(lib, job.handle, result, width, height, [], final=False)
                self.update_result(result)
        job.finish()

    def _write_passes(self, lib, handle, result, width, height, extra, final):
        """ONE foreach_set of every pass of the layer, in the layer's pass order."""
        layer = result.layers[0]
        n = width * height
        combined = array("f", [0.0]) * (4 * n)
        lib.check(lib.lucent_render_read_pixels(handle, capi.buffer_address(combined), len(combined)))
        by_name = {"Combined": combined}
        if final:
            for pid, name, ch in extra:
                buf = array("f", [0.0]) * (ch * n)
                status = lib.lucent_render_read_pass(handle, pid, capi.buffer_address(buf), len(buf))
                if status != capi.OK:
                    msg = "the %s pass could not be read (%s); it is left empty" % (
                        name, lib.last_error())
                    self.report({"WARNING"}, "Lucent: " + msg)
                    if self._warnings is not None:
                        self._warnings.add(msg)
                    continue
                by_name[name] = normals_to_blender(buf) if pid == capi.PASS_NORMAL else buf
        parts = []
        for p in layer.passes:
            buf = by_name.get(p.name)
            if buf is None or len(buf) != p.channels * n:
                buf = array("f", [0.0]) * (p.channels * n)
            parts.append(buf)
        layer.passes.foreach_set("rect", parts[0] if len(parts) == 1 else _concat(parts))

    # --- viewport --------------------------------------------------------------
    def view_update(self, context, depsgraph):
        from . import viewport
        try:
            if self.viewport is None:
                self.viewport = viewport.ViewportSession(library.get())
            self.viewport.sync(depsgraph)
        except (capi.LucentLoadError, capi.LucentError) as e:
            self._viewport_error = str(e)
            print("Lucent: viewport: %s" % e)
        except Exception as e:  # noqa: BLE001 (never into Blender's draw loop)
            traceback.print_exc()
            self._viewport_error = "%s: %s" % (type(e).__name__, e)
            print("Lucent: viewport: internal error: %s" % self._viewport_error)

    def view_draw(self, context, depsgraph):
        from . import viewport
        try:
            viewport.draw(self, context, depsgraph)
        except Exception as e:  # noqa: BLE001 (never into Blender's draw loop)
            traceback.print_exc()
            print("Lucent: viewport: internal error: %s: %s" % (type(e).__name__, e))


def _concat(parts):
    out = array("f")
    for p in parts:
        out.extend(p)
    return out
