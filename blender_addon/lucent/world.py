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
"""

import ctypes

from .materials import _linked_node, _value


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
        color[:] = [float(x) for x in world.color]
        lib.check(lib.lucent_scene_set_world(scene_handle, color, 1.0))
        return
    node = _background(world)
    if node is None:
        lib.check(lib.lucent_scene_set_world(scene_handle, color, 0.0))
        return
    if node.type != "BACKGROUND":
        warnings.add("World %s: %s is not supported, its colour is used" % (world.name, node.name))
    strength = float(_value(node, "Strength", 1.0))
    c = _value(node, "Color", (0.0, 0.0, 0.0, 1.0))
    if not isinstance(c, tuple):
        c = (c, c, c)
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
