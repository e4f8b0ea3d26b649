"""The Blender world as the ABI's world light, as Cycles reads it.

- No world: black (Cycles renders no light from an absent world).
- use_nodes off: world.color, strength 1.
- Nodes: the active World Output's Surface <- Background node; radiance =
  Color * Strength (W/(m^2 sr)), or, when Color is linked to an Environment
  Texture node with an image, that equirectangular image times Strength
  (lucent_scene_set_world_texture; the library applies Blender's
  equirectangular mapping in Y-up space, so no rotation is passed). A
  Mapping/vector input on the texture is not supported (warning, ignored).
- Anything else on the output: its Color input if any, with a warning.
- A NaN, infinite or negative strength or colour is replaced (NaN or
  infinite strength 1, negative strength 0, a bad colour channel 0) with a
  warning naming the world, never a failed render.
"""

import ctypes
import math

from .materials import _linked_node, _value


def _usable(world, strength, color, warnings):
    """(strength, colour) the library takes: a NaN or infinite strength
    becomes 1 and a negative one 0, a NaN, infinite or negative colour
    channel 0; each change is one warning naming the world."""
    notes = []
    if not math.isfinite(strength):
        notes.append("Strength is %s (1 used)" % ("NaN" if strength != strength else strength))
        strength = 1.0
    elif strength < 0.0:
        notes.append("Strength %g is negative (0 used)" % strength)
        strength = 0.0
    fixed = [c if math.isfinite(c) and c >= 0.0 else 0.0 for c in color]
    if fixed != list(color):
        notes.append("Color (%s) is not finite and non-negative (%s used)" % (
            ", ".join("%g" % c for c in color), ", ".join("%g" % c for c in fixed)))
    if notes:
        warnings.add("World %s: %s" % (world.name, "; ".join(notes)))
    return strength, fixed


def _background(world):
    outputs = [n for n in world.node_tree.nodes if n.type == "OUTPUT_WORLD"]
    if not outputs:
        return None
    out = next((n for n in outputs if n.is_active_output), outputs[0])
    return _linked_node(out.inputs.get("Surface"))[0]


def sync_world(lib, scene_handle, world, textures, warnings):
    """Sets the ABI scene's world from a Blender world (or None)."""
    color = (ctypes.c_float * 3)(0.0, 0.0, 0.0)
    if world is None:
        lib.check(lib.lucent_scene_set_world(scene_handle, color, 0.0))
        return
    if not world.use_nodes or world.node_tree is None:
        _, color[:] = _usable(world, 1.0, [float(x) for x in world.color], warnings)
        lib.check(lib.lucent_scene_set_world(scene_handle, color, 1.0))
        return
    node = _background(world)
    if node is None:
        lib.check(lib.lucent_scene_set_world(scene_handle, color, 0.0))
        return
    if node.type != "BACKGROUND":
        warnings.add("World %s: %s is not supported, its colour is used" % (world.name, node.name))
    c = _value(node, "Color", (0.0, 0.0, 0.0, 1.0))
    if not isinstance(c, tuple):
        c = (c, c, c)
    strength, c = _usable(world, float(_value(node, "Strength", 1.0)),
                          [float(x) for x in c[:3]], warnings)
    src, _ = _linked_node(node.inputs.get("Color"))
    if src is not None and src.type == "TEX_ENVIRONMENT" and src.image is not None:
        if src.inputs.get("Vector") is not None and src.inputs["Vector"].is_linked:
            warnings.add("World %s: the environment's vector input (mapping) is ignored"
                         % world.name)
        tex = textures.texture(src.image, owner="World %s: " % world.name)
        if tex >= 0:
            lib.check(lib.lucent_scene_set_world_texture(scene_handle, tex, strength, None))
            return
    elif src is not None:
        warnings.add("World %s: a %s on the background colour is not supported (its constant "
                      "is used)" % (world.name, src.bl_idname))
    color[:] = [float(c[0]), float(c[1]), float(c[2])]
    lib.check(lib.lucent_scene_set_world(scene_handle, color, strength))
