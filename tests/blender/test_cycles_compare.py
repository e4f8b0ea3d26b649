"""ctest blender.cycles.NAME: builds scene NAME of scenes.py in bpy, renders it
with the installed Lucent addon (path tracer) and compares the EXR with the
committed Cycles reference refs/NAME.exr (glTF BRDF as Cycles nodes, see
make_cycles_refs.py) by `lucent diff`: relative L1 error of 4x4-pixel blocks
against the scene's bar in scenes.py, or the measured figure of
known_differences.md for a scene listed there (such a scene fails when it
gets worse than that figure, and also when it meets the normal bar, so the
entry is removed). The error against Cycles' own Principled BSDF
(refs/principled/NAME.exr) is printed for the record, not tested.

  run.py test_cycles_compare.py -- --zip Z --lucent CLI --out DIR NAME
"""

import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import harness  # noqa: E402
import scenes  # noqa: E402

KNOWN = os.path.join(HERE, "known_differences.md")


def known_figure(name):
    """The allowed relative L1 error of a scene listed in known_differences.md
    (a table row "| `NAME` | FIGURE | ... |"), or None."""
    if not os.path.exists(KNOWN):
        return None
    pattern = re.compile(r"^\|\s*`" + re.escape(name) + r"`\s*\|\s*([0-9.]+)\s*\|")
    with open(KNOWN) as f:
        for line in f:
            m = pattern.match(line)
            if m:
                return float(m.group(1))
    return None


def num(value, digits=2):
    return "?" if value is None else f"{value:.{digits}f}"


def cycles_seconds(name):
    """The Cycles reference's render time and samples (refs/times.json)."""
    path = os.path.join(HERE, "refs", "times.json")
    try:
        with open(path) as f:
            t = json.load(f)["gltf"][name]
        return f"{t['seconds']:.2f} ({t['spp']} spp, {t['threads']} threads, reference)"
    except (OSError, KeyError, ValueError):
        return "?"


def main():
    args = harness.parse_args(lambda ap: ap.add_argument("scene"))
    name = args.scene
    if name not in scenes.SCENES:
        harness.fail(f"unknown scene {name!r}")
    spec = scenes.SCENES[name]
    ref = os.path.join(HERE, "refs", name + ".exr")
    if not os.path.isfile(ref):
        harness.fail(f"no Cycles reference {ref}: run make_cycles_refs.py (README.md)")
    harness.install_addon(args.zip)
    engine = harness.engine_module()

    sc = scenes.build(name)
    harness.common_render_settings(sc, scenes.WIDTH, scenes.HEIGHT)
    harness.use_lucent(sc, spec.lucent_spp, 'PATH')
    out = os.path.join(args.out, name + ".exr")
    seconds = harness.render_to(out)
    info = engine.last_render_info()
    harness.log(f"last_render_info: {info}")
    harness.check(info.get("status") == 'OK', f"render status {info.get('status')}")
    harness.check(os.path.isfile(out), f"Blender wrote no {out}")
    w, h, px = harness.read_exr(out)
    harness.check((w, h) == (scenes.WIDTH, scenes.HEIGHT), f"image is {w}x{h}")
    stats = harness.pixel_stats(px)
    harness.check(stats["finite"], "the image has NaN or Inf pixels")
    harness.check(max(stats["mean"]) > 0.01, f"the image is black (mean {stats['mean']})")
    for warning in info.get("warnings", []):
        harness.log(f"render warning: {warning}")

    known = known_figure(name)
    bar = known if known is not None else spec.fail_relative
    heatmap = os.path.join(args.out, name + "_heatmap.png")
    harness.images(lucent=out, reference=ref, heatmap=heatmap)
    passed, result = harness.lucent_diff(args.lucent, out, ref, block=4, fail_relative=bar,
                                         heatmap=heatmap)
    rel = result["relative_l1"]
    harness.figure(f"cycles.{name}.relative_l1", f"{rel:.4f} (bar {bar}"
                   + (", known difference" if known is not None else "") + ")")
    harness.figure(f"cycles.{name}.bias", f"{result['bias']:+.4f}")
    harness.figure(f"cycles.{name}.lucent_seconds",
                   f"{seconds:.2f} operator (render {num(info.get('seconds'))}, "
                   f"sync {num(info.get('export_seconds'), 3)}, {spec.lucent_spp} spp)")
    harness.figure(f"cycles.{name}.cycles_seconds", cycles_seconds(name))
    principled = os.path.join(HERE, "refs", "principled", name + ".exr")
    if os.path.isfile(principled):
        _, pr = harness.lucent_diff(args.lucent, out, principled, block=4)
        harness.figure(f"cycles.{name}.relative_l1_vs_principled",
                       f"{pr['relative_l1']:.4f} (bias {pr['bias']:+.4f}, for the record)")
    harness.check(passed, f"relative L1 error {rel:.4f} against Cycles exceeds {bar} "
                  f"(bias {result['bias']:+.4f}; heatmap {heatmap})")
    if known is not None and rel <= spec.fail_relative:
        harness.fail(f"{name} is listed in known_differences.md ({known}) but now meets the "
                     f"bar {spec.fail_relative} ({rel:.4f}): remove the entry")
    harness.finish()


main()
