# The sweeps of `lucent bench`, as tables that are easy to extend: one row per
# quality setting, with the curve (method) it belongs to on the charts and the
# renderers that run it. Add a setting by adding a row.
"""Sweep tables: SDL antialiasing settings, path-tracer samples per pixel."""

from collections import namedtuple

# name: unique id in the CSV; method: the chart curve; switches: POV-Ray
# switches (Lucent reads them too) or Lucent options; renderers: who runs it;
# quick: kept by --quick; needs: a Lucent option that must be in
# `lucent render --help` for the row to run (else it is skipped, and said so).
Setting = namedtuple("Setting", "name method switches renderers quick needs")
BOTH = ("lucent", "povray")


def _s(name, method, switches, renderers=BOTH, quick=False, needs=None):
    return Setting(name, method, switches, renderers, quick, needs)


# -J everywhere: no jitter, so that both renderers sample the same points.
SDL_SWEEP = [
    _s("aa-off", "AA off", ["-A", "-J"], quick=True),
    _s("am1-r3-t0.3", "AM1 +R3", ["+A0.3", "+AM1", "+R3", "-J"], quick=True),
    _s("am1-r3-t0.1", "AM1 +R3", ["+A0.1", "+AM1", "+R3", "-J"]),
    _s("am2-r3-t0.3", "AM2 +R3", ["+A0.3", "+AM2", "+R3", "-J"]),
    _s("am2-r3-t0.1", "AM2 +R3", ["+A0.1", "+AM2", "+R3", "-J"], quick=True),
    _s("am2-r3-t0.03", "AM2 +R3", ["+A0.03", "+AM2", "+R3", "-J"]),
    _s("am2-r4-t0.1", "AM2 +R4", ["+A0.1", "+AM2", "+R4", "-J"]),
    _s("am2-r4-t0.03", "AM2 +R4", ["+A0.03", "+AM2", "+R4", "-J"]),
    # Lucent only: it chooses antialiasing, depth etc. itself.
    _s("auto", "auto", ["--auto"], renderers=("lucent",), quick=True, needs="--auto"),
    # Lucent only: its own contrast-driven adaptive sampler (--aa contrast).
    _s("contrast-r3-t0.3", "contrast +R3", ["+A0.3", "+R3", "-J", "--aa=contrast"],
       renderers=("lucent",), needs="contrast"),
    _s("contrast-r3-t0.1", "contrast +R3", ["+A0.1", "+R3", "-J", "--aa=contrast"],
       renderers=("lucent",), needs="contrast"),
    _s("contrast-r4-t0.03", "contrast +R4", ["+A0.03", "+R4", "-J", "--aa=contrast"],
       renderers=("lucent",), needs="contrast"),
]

# The converged reference of an SDL scene (POV-Ray renders it, cached).
SDL_REFERENCE = ["+A0.0", "+AM2", "+R5", "-J"]

# Path tracer (glTF scenes): samples per pixel. "cheap" rows run only when the
# previous row's median wall time was under CHEAP_SECONDS.
GltfSetting = namedtuple("GltfSetting", "name method spp quick cheap")
GLTF_SWEEP = [
    GltfSetting("spp1", "path tracer", 1, True, False),
    GltfSetting("spp4", "path tracer", 4, True, False),
    GltfSetting("spp16", "path tracer", 16, False, False),
    GltfSetting("spp64", "path tracer", 64, False, False),
    GltfSetting("spp256", "path tracer", 256, False, True),
]
CHEAP_SECONDS = 3.0
GLTF_REFERENCE_SPP = 1024
# glTF scenes of reference/cycles (the path tracer's proofs against Cycles).
GLTF_SCENES = ["cornell", "spheres", "glass"]

# The corpus suite (corpus.py): POV-Ray's sample scenes in two modes, the
# issue's `+A0.3 -J` (POV-Ray's defaults spelt out: +AM1 +R3) and `-A`, both
# renderers, against a cached POV-Ray reference one step finer than either
# (AM2 at a third of the threshold). name: the CSV's setting and the mode's id.
CorpusMode = namedtuple("CorpusMode", "name label switches")
CORPUS_MODES = [
    CorpusMode("aa", "+A0.3 -J", ["+A0.3", "+AM1", "+R3", "-J"]),
    CorpusMode("noaa", "-A", ["-A", "-J"]),
]
CORPUS_REFERENCE = ["+A0.1", "+AM2", "+R3", "-J"]
CORPUS_SIZE = (640, 480)
CORPUS_SLOWEST = 20  # the slowest scenes listed (and profiled, with perf)

# The default SDL scenes (reference/pov/suite.py names); --scenes all: every
# installed scene of the suite. The default size is 1280x960, where
# POV-Ray's start-up (0.6-0.8 s) no longer hides the trace; --quick 160x120.
SDL_SIZE = (1280, 960)
DEFAULT_SDL_SCENES = ["whitted_classic", "quadric_shapes", "checker_textures",
                      "normal_bumps_dents", "area_light_grid"]


def sdl_settings(quick, has_option):
    """(settings to run, [(setting, reason) skipped]) for the SDL sweep."""
    run, skipped = [], []
    for s in SDL_SWEEP:
        if quick and not s.quick:
            continue
        if s.needs and not has_option(s.needs):
            skipped.append((s, f"`lucent render --help` does not mention {s.needs}"))
            continue
        run.append(s)
    return run, skipped


def gltf_settings(quick):
    return [s for s in GLTF_SWEEP if s.quick or not quick]
