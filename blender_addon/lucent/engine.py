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
Module level, for tests: cancel_active_renders() (any thread; jobs.py) and
last_render_info().

The engine frees what it makes: Blender frees a RenderEngine when its final
render ends or its viewport leaves Rendered shading, and __del__ (Blender's
free, as Cycles' engine.free) stops the viewport render and releases the
viewport's scene; the final render releases its own scene and render in
render()'s finally.
"""

import threading
import time
import traceback
from array import array
import ctypes

import bpy

from . import camera, capi, library, viewport
from .jobs import RenderJob, cancel_active_renders, render_settings  # noqa: F401 (module API)
from .report import Warnings
from .sync import SceneSync

POLL_SECONDS = 0.02

_lock = threading.Lock()
_last_info = {"status": None, "seconds": 0.0, "cancel_latency_s": None, "integrator": "",
              "warnings": [], "export_seconds": 0.0}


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
        self.free()

    def free(self):
        """Stops the viewport render and releases the viewport's scene, without
        waiting (the render thread releases its render when run returns, within
        ~100 ms). Called by __del__ when Blender frees the engine; safe to call
        again; never raises."""
        try:
            vp = getattr(self, "viewport", None)
            if vp is not None:
                self.viewport = None
                vp.close(timeout=0.0)
        except Exception:  # noqa: BLE001 (never into Blender's free)
            traceback.print_exc()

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
        jobs = []  # the render's job, once its handle exists (released below, whatever fails)
        try:
            lib = library.get()
            self._render(lib, depsgraph, scene_handle, warnings, info, jobs)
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
            for job in jobs:
                if job.thread.is_alive():
                    job.cancel()
                if job.thread.ident is not None:  # started
                    job.finish()
                job.release()
                if job.cancel_time is not None:
                    info["cancel_latency_s"] = time.perf_counter() - job.cancel_time
            if lib is not None and scene_handle.value:
                lib.lucent_scene_release(scene_handle)
            info["seconds"] = time.perf_counter() - t0
            info["warnings"] = warnings.list()
            _set_info(**info)

    def _render(self, lib, depsgraph, scene_handle, warnings, info, jobs):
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
        job = RenderJob(lib, handle, width, height)
        jobs.append(job)
        if any(name == "Albedo" for _, name, _ in extra):
            self.add_pass("Albedo", 3, "RGB")
        result = self.begin_result(0, 0, width, height)
        try:
            self._run_job(job, result, settings)
            info["integrator"] = (lib.lucent_render_integrator(handle) or b"").decode()
            if job.status == capi.ERROR_CANCELLED:
                info["status"] = "CANCELLED"
            elif job.status != capi.OK:
                raise capi.LucentError(job.status, job.error)
            else:
                info["status"] = "OK"
            self._write_passes(job, result, extra, final=job.status == capi.OK)
        finally:
            self.end_result(result, cancel=job.status not in (capi.OK, capi.ERROR_CANCELLED))

    def _run_job(self, job, result, settings):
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
                self._write_passes(job, result, [], final=False)
                self.update_result(result)
        job.finish()

    def _write_passes(self, job, result, extra, final):
        """ONE foreach_set of every pass of the layer, in the layer's pass order."""
        layer = result.layers[0]
        n = job.width * job.height
        status, combined = job.read() or (capi.ERROR_INTERNAL, None)
        job.lib.check(status)
        by_name = {"Combined": combined}
        if final:
            for pid, name, ch in extra:
                status, buf = job.read(pid, ch) or (capi.ERROR_INTERNAL, None)
                if status != capi.OK:
                    msg = "the %s pass could not be read (%s); it is left empty" % (
                        name, job.lib.last_error())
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
