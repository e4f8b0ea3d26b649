# Renders one glTF reference scene with Blender 3.4's Cycles on the CPU and
# writes a linear float EXR: a fresh Blender scene, the glTF imported with the
# bundled importer (so Cycles sees what the glTF says), the world and light
# radii from the sidecar scenes.json, and render settings chosen to match a
# plain unbiased path tracer (see README.md).
#
#   blender -b --factory-startup --python render_cycles.py -- SCENE.glb OUT.exr
#       [--spp N] [--seed S] [--threads T] [--times FILE] [--sidecar scenes.json]
#       [--brdf gltf|principled] [--fresnel half|nv] [--max-bounces N]
# --brdf gltf (the default, the suite's references): every imported Principled
# BSDF is replaced by the glTF specification's BRDF built from Cycles nodes
# (gltf_brdf_nodes.py); --brdf principled renders the importer's Principled
# BSDF v1 as it is (refs/principled/). --fresnel nv and --max-bounces N
# (Cycles' total bounce limit; 1 = direct light only) are for investigations.
# --times FILE: merge {scene: {spp, seconds, seed, threads}} into that JSON file.

import argparse
import json
import os
import resource
import struct
import sys
import time

import bpy

# Blender takes its Python prefix from the first python3 on PATH; under pyenv
# that one lacks the Debian numpy the glTF add-on needs, so fall back to it.
try:
    import numpy
except ImportError:
    sys.path.append("/usr/lib/python3/dist-packages")
    import numpy

# Blender 3.4.1's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12)
# removed; it was an alias of the builtin bool.
if "bool" not in numpy.__dict__:
    numpy.bool = bool

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, ".."))
import bpy_scene_util  # noqa: E402 (needs bpy, imported above)
import gltf_brdf_nodes  # noqa: E402 (needs bpy, imported above)


def parse():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(prog="render_cycles.py")
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--spp", type=int)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--times")
    ap.add_argument("--sidecar", default=os.path.join(HERE, "scenes.json"))
    ap.add_argument("--brdf", choices=("gltf", "principled"), default="gltf")
    ap.add_argument("--fresnel", choices=("half", "nv"), default="half")
    ap.add_argument("--max-bounces", type=int)
    return ap.parse_args(argv)


def sidecar_entry(path, scene_file):
    with open(path) as f:
        scenes = json.load(f)["scenes"]
    name = os.path.splitext(os.path.basename(scene_file))[0]
    if name not in scenes:
        raise SystemExit(f"render_cycles.py: {name} is not in {path}")
    return name, scenes[name]


def set_world(sc, env, scene_dir):
    world = bpy.data.worlds.new("World")
    sc.world = world
    world.use_nodes = True
    nt = world.node_tree
    bg = nt.nodes["Background"]
    kind = env.get("type", "none")
    if kind == "none":
        bg.inputs["Color"].default_value = (0, 0, 0, 1)
        bg.inputs["Strength"].default_value = 0.0
    elif kind == "color":
        c = env["color"]
        bg.inputs["Color"].default_value = (c[0], c[1], c[2], 1)
        bg.inputs["Strength"].default_value = 1.0
    elif kind == "hdr":
        tex = nt.nodes.new("ShaderNodeTexEnvironment")
        tex.image = bpy.data.images.load(os.path.join(scene_dir, env["file"]))
        tex.interpolation = 'Linear'
        tex.projection = 'EQUIRECTANGULAR'
        nt.links.new(tex.outputs["Color"], bg.inputs["Color"])
        bg.inputs["Strength"].default_value = float(env.get("strength", 1.0))
    else:
        raise SystemExit(f"render_cycles.py: unknown environment type '{kind}'")


def set_lights(sc, lights):
    for ob in sc.objects:
        if ob.type != 'LIGHT':
            continue
        # The importer leaves Blender's default radius (0.25 m): glTF lights are
        # points, so use the radius the scene was built with, 0 if unknown.
        ob.data.shadow_soft_size = float(lights.get(ob.name, {}).get("radius", 0.0))
        if ob.data.type == 'SUN':
            ob.data.angle = 0.0


def plain_geometry(sc):
    # Cycles 3.x offsets shadow rays of smooth-shaded low-poly meshes (shadow
    # terminator geometry offset, default 0.1); a plain path tracer does not.
    for ob in sc.objects:
        for prop in ("shadow_terminator_geometry_offset", "shadow_terminator_offset"):
            if hasattr(ob, prop):
                setattr(ob, prop, 0.0)


def gltf_json(path):
    """The JSON chunk of a .glb file (or a .gltf file's JSON)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"glTF":
        return json.loads(data)
    length, kind = struct.unpack_from("<II", data, 12)
    if kind != 0x4E4F534A:
        raise SystemExit(f"render_cycles.py: {path}: first chunk is not JSON")
    return json.loads(data[20:20 + length])


def use_gltf_brdf(scene_file, fresnel):
    """Replaces each imported Principled BSDF by the glTF BRDF's node graph."""
    by_name = {m.get("name"): m for m in gltf_json(scene_file).get("materials", [])}
    for mat in sorted(bpy.data.materials, key=lambda m: m.name):
        if not mat.use_nodes or mat.node_tree is None:
            continue
        what = gltf_brdf_nodes.replace_principled(mat, by_name.get(mat.name), fresnel)
        if what is None:
            print(f"render_cycles.py: material {mat.name}: no Principled BSDF, left as is")
        else:
            print(f"render_cycles.py: material {mat.name}: glTF BRDF ({what})")


def set_cycles(sc, spp, seed, threads, width, height):
    bpy_scene_util.plain_cycles(sc, spp, seed)
    sc.render.film_transparent = False
    sc.render.resolution_x = width
    sc.render.resolution_y = height
    sc.render.resolution_percentage = 100
    sc.render.threads_mode = 'FIXED'
    sc.render.threads = threads
    sc.render.use_persistent_data = False
    vs = sc.view_settings
    vs.view_transform = 'Standard'
    vs.look = 'None'
    vs.exposure = 0.0
    vs.gamma = 1.0
    sc.sequencer_colorspace_settings.name = 'sRGB'
    # No date, render time or host name in the EXR header: references stay
    # byte-for-byte repeatable (Cycles CPU renders are pixel-for-pixel so).
    for prop in dir(sc.render):
        if prop.startswith("use_stamp") and isinstance(getattr(sc.render, prop), bool):
            setattr(sc.render, prop, False)
    im = sc.render.image_settings
    im.file_format = 'OPEN_EXR'
    im.color_mode = 'RGB'
    im.color_depth = '16'
    im.exr_codec = 'ZIP'


def main():
    args = parse()
    name, entry = sidecar_entry(args.sidecar, args.scene)
    spp = args.spp or entry["spp"]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    for ob in list(bpy.data.objects):
        bpy.data.objects.remove(ob, do_unlink=True)
    bpy.ops.import_scene.gltf(filepath=os.path.abspath(args.scene))
    sc = bpy.context.scene
    if args.brdf == "gltf":
        use_gltf_brdf(os.path.abspath(args.scene), args.fresnel)
    cams = sorted((ob for ob in sc.objects if ob.type == 'CAMERA'), key=lambda o: o.name)
    if not cams:
        raise SystemExit(f"render_cycles.py: {args.scene} has no camera")
    sc.camera = cams[0]
    set_world(sc, entry.get("environment", {}), os.path.dirname(os.path.abspath(args.scene)))
    set_lights(sc, entry.get("lights", {}))
    plain_geometry(sc)
    set_cycles(sc, spp, args.seed, args.threads, entry["width"], entry["height"])
    if args.max_bounces is not None:
        sc.cycles.max_bounces = args.max_bounces

    out = os.path.abspath(args.out)
    sc.render.filepath = out
    t0 = time.time()
    cpu0 = resource.getrusage(resource.RUSAGE_SELF)
    bpy.ops.render.render(write_still=True)
    seconds = time.time() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_SELF)
    cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    load = os.getloadavg()[0]
    print(f"render_cycles.py: {name} ({args.brdf} BRDF) {spp} spp seed {args.seed} "
          f"on {args.threads} threads: "
          f"{seconds:.1f} s ({cpu:.1f} s CPU, load {load:.1f}) -> {out}")
    if args.times:
        times = {}
        if os.path.exists(args.times):
            with open(args.times) as f:
                times = json.load(f)
        times[name] = {"brdf": args.brdf, "spp": spp, "seconds": round(seconds, 2),
                       "cpu_seconds": round(cpu, 2),
                       "load_average": round(load, 2), "seed": args.seed,
                       "threads": args.threads, "blender": bpy.app.version_string,
                       "width": entry["width"], "height": entry["height"]}
        with open(args.times, "w") as f:
            json.dump({k: times[k] for k in sorted(times)}, f, indent=2)
            f.write("\n")


main()
