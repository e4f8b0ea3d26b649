"""ctest blender.memory: many Lucent renders in one Blender process leave
nothing behind. Decided on figures that do not depend on timing:

- after every render the library's own live-object counts
  (lucent_live_counts: scenes, renders, exports, snapshots, devices) are 0,
  so no ABI object leaks, whatever the allocator does;
- over renders WARMUP+1 .. RENDERS, the least-squares slope of the bytes the
  allocator has handed out and not had back (jemalloc's stats.allocated, which
  Blender links; glibc's mallinfo2 in-use bytes otherwise) stays under
  ALLOCATED_SLOPE_BAR, and so does the slope of the resident set measured
  right after the allocator returned its free pages to the system (jemalloc
  arena purge; glibc malloc_trim), under PURGED_RSS_SLOPE_BAR; the Python
  object count does not grow either (PYOBJ_SLOPE_BAR).

Why not the plain resident set: a render allocates and frees some 30 MiB
(snapshot, BVH, film), and Blender's jemalloc keeps freed pages resident
("dirty") and returns them on a ~10 s decay, so VmRSS swings by 10-25 MiB
between renders with no leak at all. Measured here (issue 16): with the
allocator's in-use bytes flat at 56.2-56.6 MiB over 40 renders, VmRSS went
263 -> 268 -> 245 MiB and its dirty pages 31 -> 36 -> 12 MiB, VmRSS minus
dirty pages staying within 1.5 MiB; the old test's "RSS render 1 -> 20 under
8 MiB" failed once at +9.1 (climbing with the dirty pages, then falling as
they decayed) and read -10.8 to +7.0 in other runs. Every figure is printed.

  run.py test_memory.py -- --zip Z --out DIR [--renders N]
"""

import ctypes
import gc
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import harness  # noqa: E402
import scenes  # noqa: E402

RENDERS = 50
WARMUP = 5  # the first renders load the library and fill caches
# Bars on the slopes over renders WARMUP+1 .. RENDERS (measured in the
# docstring of this file and in the FIGURE lines; a leak of one render's
# pixels, 0.3 MiB, or of one synced scene, ~2 MiB, is far above them).
ALLOCATED_SLOPE_BAR = 0.05  # MiB per render
PURGED_RSS_SLOPE_BAR = 0.10  # MiB per render
PYOBJ_SLOPE_BAR = 1.0  # Python objects per render


class _MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd",
                                                 "usmblks", "fsmblks", "uordblks", "fordblks",
                                                 "keepcost")]


class Allocator:
    """The process's malloc: jemalloc through mallctl when it is loaded (Blender
    links it), else glibc. allocated_mib() = bytes handed out and not freed;
    purge() returns free pages to the system."""

    def __init__(self):
        proc = ctypes.CDLL(None)
        self.mallctl = getattr(proc, "mallctl", None)
        if self.mallctl is not None:
            self.name = "jemalloc"
            self.mallctl.argtypes = [ctypes.c_char_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_size_t),
                                     ctypes.c_void_p, ctypes.c_size_t]
            self.mallctl.restype = ctypes.c_int
        else:
            self.name = "glibc"
            self.libc = ctypes.CDLL("libc.so.6")
            self.libc.mallinfo2.restype = _MallInfo2
            self.libc.malloc_trim.argtypes = [ctypes.c_size_t]

    def _je(self, name):
        one = ctypes.c_uint64(1)
        harness.check(self.mallctl(b"epoch", None, None, ctypes.byref(one), ctypes.sizeof(one)) == 0,
                      "jemalloc mallctl('epoch') failed")
        v = ctypes.c_size_t(0)
        n = ctypes.c_size_t(ctypes.sizeof(v))
        rc = self.mallctl(name, ctypes.byref(v), ctypes.byref(n), None, 0)
        harness.check(rc == 0, f"jemalloc mallctl({name!r}) failed ({rc}): built without stats?")
        return v.value

    def allocated_mib(self):
        if self.mallctl is not None:
            return self._je(b"stats.allocated") / 2**20
        return self.libc.mallinfo2().uordblks / 2**20

    def dirty_mib(self):
        """Free pages the allocator still holds resident (jemalloc; 0 for glibc)."""
        if self.mallctl is not None:
            return self._je(b"stats.arenas.4096.pdirty") * os.sysconf("SC_PAGESIZE") / 2**20
        return 0.0

    def purge(self):
        if self.mallctl is not None:
            harness.check(self.mallctl(b"arena.4096.purge", None, None, None, 0) == 0,
                          "jemalloc arena purge failed")
        else:
            self.libc.malloc_trim(0)


def slope(values):
    """Least-squares slope of values against 0, 1, 2, ..."""
    n = len(values)
    mx = (n - 1) / 2.0
    my = sum(values) / n
    sxx = sum((i - mx) ** 2 for i in range(n))
    return sum((i - mx) * (v - my) for i, v in enumerate(values)) / sxx


def main():
    args = harness.parse_args(lambda ap: ap.add_argument("--renders", type=int, default=RENDERS))
    renders = max(args.renders, WARMUP + 10)
    harness.install_addon(args.zip)
    engine = harness.engine_module()
    from lucent import library
    lib = library.get()
    alloc = Allocator()
    harness.log(f"allocator: {alloc.name}")
    sc = scenes.build("spheres")
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    harness.use_lucent(sc, 16, 'PATH')
    out = os.path.join(args.out, "memory.exr")
    rss, purged, allocated, dirty, pyobj = [], [], [], [], []
    for i in range(renders):
        seconds = harness.render_to(out)
        info = engine.last_render_info()
        harness.check(info.get("status") == 'OK', f"render {i + 1}: {info}")
        gc.collect()
        live = lib.live_counts()
        harness.check(all(v == 0 for v in live.values()),
                      f"render {i + 1}: the library still holds objects after the render: {live}")
        rss.append(harness.rss_kib() / 1024.0)
        dirty.append(alloc.dirty_mib())
        allocated.append(alloc.allocated_mib())
        alloc.purge()
        purged.append(harness.rss_kib() / 1024.0)
        pyobj.append(len(gc.get_objects()))
        harness.log(f"render {i + 1}: {seconds:.2f} s, RSS {rss[-1]:.1f} MiB (dirty {dirty[-1]:.1f}), "
                    f"purged {purged[-1]:.1f}, allocated {allocated[-1]:.2f} MiB, "
                    f"{pyobj[-1]} Python objects, live {live}")
    _, _, px = harness.read_exr(out)
    stats = harness.pixel_stats(px)
    harness.check(stats["finite"] and max(stats["mean"]) > 0.05, f"last render: {stats}")

    s_alloc = slope(allocated[WARMUP:])
    s_purged = slope(purged[WARMUP:])
    s_pyobj = slope(pyobj[WARMUP:])
    harness.figure("memory.renders", f"{renders} (slopes over renders {WARMUP + 1}..{renders}), "
                   f"allocator {alloc.name}")
    harness.figure("memory.live_counts_after_each_render", "all 0")
    harness.figure("memory.allocated_slope_mib_per_render",
                   f"{s_alloc:+.4f} (bar {ALLOCATED_SLOPE_BAR}); range {min(allocated[WARMUP:]):.2f}"
                   f"..{max(allocated[WARMUP:]):.2f} MiB")
    harness.figure("memory.purged_rss_slope_mib_per_render",
                   f"{s_purged:+.4f} (bar {PURGED_RSS_SLOPE_BAR}); range {min(purged[WARMUP:]):.1f}"
                   f"..{max(purged[WARMUP:]):.1f} MiB")
    harness.figure("memory.python_objects_slope_per_render",
                   f"{s_pyobj:+.3f} (bar {PYOBJ_SLOPE_BAR}); {pyobj[WARMUP]} -> {pyobj[-1]}")
    harness.figure("memory.rss_mib (not tested: allocator noise)", " ".join(f"{v:.1f}" for v in rss))
    harness.figure("memory.dirty_mib", " ".join(f"{v:.1f}" for v in dirty))
    harness.figure("memory.rss_growth_after_first_mib (not tested)",
                   f"{rss[-1] - rss[0]:+.1f}; swing {max(rss) - min(rss):.1f}; rss minus dirty swing "
                   f"{max(r - d for r, d in zip(rss, dirty)) - min(r - d for r, d in zip(rss, dirty)):.1f}")
    harness.check(s_alloc < ALLOCATED_SLOPE_BAR,
                  f"the allocator's in-use bytes grow {s_alloc:.4f} MiB a render "
                  f"(bar {ALLOCATED_SLOPE_BAR}): a leak outside the ABI objects")
    harness.check(s_purged < PURGED_RSS_SLOPE_BAR,
                  f"the purged resident set grows {s_purged:.4f} MiB a render (bar {PURGED_RSS_SLOPE_BAR})")
    harness.check(s_pyobj < PYOBJ_SLOPE_BAR,
                  f"Python objects grow {s_pyobj:.3f} a render (bar {PYOBJ_SLOPE_BAR}): the addon keeps "
                  f"something per render")
    harness.finish()


main()
