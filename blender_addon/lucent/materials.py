"""Blender materials as LucentPbrMaterial (the Principled BSDF and its fallbacks).

Principled BSDF (Blender 3.4 inputs): Base Color, Metallic, Roughness, IOR,
Transmission, Emission, Emission Strength, Alpha, Specular (Principled 0.5
is the ABI's 1: specular = 2 * Specular), Normal through a Normal Map node
(tangent space, its Strength). An input linked to an Image Texture node
(directly, or through Separate RGB / Separate Color for one channel, or a
Normal Map node for Normal) uses that image; the constant then becomes 1 for
Base Color (the ABI multiplies) and is ignored elsewhere (the ABI replaces).
Alpha < 1 or a linked Alpha is coverage (ALPHA_BLEND), as Cycles renders it.

Fallbacks, each with ONE warning per material when approximated:
- Diffuse BSDF: base colour = Color, specular 0 (no highlight), exact.
- Emission: black base, emission = Color * Strength, exact.
- Glass BSDF: transmission 1, IOR, Roughness, base colour = Color.
- Glossy BSDF: metallic 1, base colour = Color, Roughness.
- Mix / Add Shader: the first connected shader input (warning).
- anything else, or no output: material.diffuse_color (warning).
- use_nodes off: Cycles' diffuse of material.diffuse_color, exact.
No material on a slot: Cycles' default surface, diffuse grey 0.8.

Bad input never stops a render: an invalid link (a cycle, mismatched
sockets) or a reroute chain that never ends counts as no link (warning); a
NaN, infinite or out-of-range value (IOR <= 0, a negative colour, Specular
or strength) is replaced (sanitise(), one note per input); a material the
library still refuses becomes the default grey with a warning naming it.
"""

import ctypes
import math

from . import capi

_IMAGE = "TEX_IMAGE"
_SEPARATE = ("SEPRGB", "SEPARATE_COLOR", "SEPARATE_RGB")
_CHANNELS = {"R": 0, "G": 1, "B": 2, "Red": 0, "Green": 1, "Blue": 2}


def _input(node, name):
    return node.inputs.get(name) if node is not None else None


def _value(node, name, default):
    sock = _input(node, name)
    if sock is None or not hasattr(sock, "default_value"):
        return default
    v = sock.default_value
    try:
        return tuple(float(x) for x in v)
    except TypeError:
        return float(v)


_MAX_REROUTES = 64


def _usable(link):
    """A link Blender would evaluate: valid (not part of a cycle, not between
    mismatched sockets) and not muted."""
    return link.is_valid and not getattr(link, "is_muted", False)


def _linked_node(sock):
    """(node, from_socket_name) feeding `sock`, or (None, None); reroutes
    followed. An invalid or muted link, or a chain of more than 64 reroutes
    (a cycle), counts as no link (see broken_link)."""
    if sock is None or not sock.is_linked:
        return None, None
    link = sock.links[0]
    if not _usable(link):
        return None, None
    node, out = link.from_node, link.from_socket
    hops = 0
    while node is not None and node.type == "REROUTE":
        hops += 1
        if hops > _MAX_REROUTES or not node.inputs[0].is_linked:
            return None, None
        link = node.inputs[0].links[0]
        if not _usable(link):
            return None, None
        node, out = link.from_node, link.from_socket
    return node, (out.name if out is not None else None)


def broken_link(sock):
    """True when `sock` is linked but _linked_node ignores the link because it
    is invalid (a cycle, mismatched sockets) or runs through too many reroutes
    (muted links and dangling reroutes are the user's choice, not broken)."""
    if sock is None or not sock.is_linked:
        return False
    link = sock.links[0]
    for _ in range(_MAX_REROUTES + 1):
        if not link.is_valid:
            return True
        if getattr(link, "is_muted", False):
            return False
        node = link.from_node
        if node is None or node.type != "REROUTE":
            return False
        if not node.inputs[0].is_linked:
            return False
        link = node.inputs[0].links[0]
    return True


def output_shader(tree):
    """The node linked to the active Material Output's Surface input."""
    outputs = [n for n in tree.nodes if n.type == "OUTPUT_MATERIAL"]
    if not outputs:
        return None
    chosen = None
    for n in outputs:
        if n.is_active_output and n.target in ("ALL", "CYCLES"):
            chosen = n
            break
    chosen = chosen or outputs[0]
    return _linked_node(chosen.inputs.get("Surface"))[0]


# (field, component or None, Blender's name, scale from Blender's value,
# replacement for a non-finite value, smallest allowed value or None, whether
# the smallest itself is refused (IOR must be > 0)).
_CHECKED = (
    ("base_color", 0, "Base Color red", 1.0, 0.8, 0.0, False),
    ("base_color", 1, "Base Color green", 1.0, 0.8, 0.0, False),
    ("base_color", 2, "Base Color blue", 1.0, 0.8, 0.0, False),
    ("base_color", 3, "Alpha", 1.0, 1.0, None, False),
    ("metallic", None, "Metallic", 1.0, 0.0, None, False),
    ("roughness", None, "Roughness", 1.0, 0.5, None, False),
    ("ior", None, "IOR", 1.0, 1.45, 0.0, True),
    ("transmission", None, "Transmission", 1.0, 0.0, None, False),
    ("specular", None, "Specular", 2.0, 1.0, 0.0, False),
    ("emission", 0, "Emission red", 1.0, 0.0, 0.0, False),
    ("emission", 1, "Emission green", 1.0, 0.0, 0.0, False),
    ("emission", 2, "Emission blue", 1.0, 0.0, 0.0, False),
    ("emission_strength", None, "Emission Strength", 1.0, 0.0, 0.0, False),
    ("normal_strength", None, "Normal Map Strength", 1.0, 1.0, None, False),
    ("alpha_cutoff", None, "alpha cutoff", 1.0, 0.5, None, False),
)


def _fmt(v):
    return "%g" % v


def sanitise(m, notes):
    """Replaces what the ABI would refuse (NaN, infinities, a negative colour or
    strength, IOR <= 0) by a usable value, one note each naming the input."""
    for field, k, name, scale, default, lowest, strict in _CHECKED:
        v = getattr(m, field) if k is None else getattr(m, field)[k]
        new = None
        if not math.isfinite(v):
            new = default
            notes.add("%s is %s (%s used)" % (name, "NaN" if v != v else _fmt(v / scale),
                                              _fmt(default / scale)))
        elif lowest is not None and (v < lowest or (strict and v <= lowest)):
            new = default if strict else lowest
            notes.add("%s %s is %s (%s used)" % (name, _fmt(v / scale),
                                                 "not above 0" if strict else "negative",
                                                 _fmt(new / scale)))
        if new is not None:
            if k is None:
                setattr(m, field, new)
            else:
                getattr(m, field)[k] = new


class _Notes:
    """Collects one material's notes (joined into one warning)."""

    def __init__(self):
        self.items = []

    def add(self, message):
        if message not in self.items:
            self.items.append(message)


class MaterialConverter:
    """Converts and uploads materials; remembers ABI ids and warns once per material."""

    def __init__(self, lib, scene_handle, textures, warnings):
        self.lib = lib
        self.scene = scene_handle
        self.textures = textures
        self.warnings = warnings
        self.ids = {}
        self._default = None

    # --- ids -----------------------------------------------------------------
    def default_id(self):
        """Cycles' default surface (diffuse 0.8 grey) for empty slots."""
        if self._default is None:
            m = self.lib.pbr_material()
            m.base_color[:] = [0.8, 0.8, 0.8, 1.0]
            m.specular = 0.0
            m.roughness = 1.0
            m.metallic = 0.0
            self._default = self._add(m)
        return self._default

    def material_id(self, material):
        if material is None:
            return self.default_id()
        if material.name not in self.ids:
            try:
                self.ids[material.name] = self._add(self.convert(material))
            except capi.LucentError as e:
                # Whatever the library still refuses: this material only falls back.
                self.warnings.add("Material %s could not be used (%s): rendered as grey diffuse"
                                  % (material.name, e.message))
                self.ids[material.name] = self.default_id()
        return self.ids[material.name]

    def update(self, material):
        """Re-converts an edited material in place (viewport)."""
        if material.name in self.ids:
            try:
                self.lib.check(self.lib.lucent_scene_update_material(
                    self.scene, self.ids[material.name], ctypes.byref(self.convert(material))))
            except capi.LucentError as e:
                self.warnings.add("Material %s could not be updated (%s): its last version is "
                                  "kept" % (material.name, e.message))

    def _add(self, m):
        out = ctypes.c_int32(-1)
        self.lib.check(self.lib.lucent_scene_add_material(self.scene, ctypes.byref(m),
                                                          ctypes.byref(out)))
        return out.value

    # --- conversion ----------------------------------------------------------
    def convert(self, material):
        """A LucentPbrMaterial for `material`; what is approximated becomes ONE warning."""
        outer = self.warnings
        self.warnings = _Notes()
        try:
            m = self._convert(material)
            sanitise(m, self.warnings)
        finally:
            notes, self.warnings = self.warnings, outer
        if notes.items:
            outer.add("Material %s: %s" % (material.name, "; ".join(notes.items)))
        return m

    def _convert(self, material):
        m = self.lib.pbr_material()
        m.double_sided = 1
        if not material.use_nodes or material.node_tree is None:
            self._diffuse(m, tuple(material.diffuse_color))
            return m
        node = output_shader(material.node_tree)
        approx = None
        depth = 0
        while node is not None and node.type in ("MIX_SHADER", "ADD_SHADER") and depth < 16:
            approx = "a %s: only its first shader is rendered" % node.name
            first = None
            for sock in node.inputs:
                if sock.type == "SHADER" and sock.is_linked:
                    first = _linked_node(sock)[0]
                    break
            node = first
            depth += 1
        kind = node.type if node is not None else None
        if kind == "BSDF_PRINCIPLED":
            self._principled(m, node, material.name)
        elif kind == "BSDF_DIFFUSE":
            self._diffuse(m, _value(node, "Color", (0.8, 0.8, 0.8, 1.0)))
            self._base_texture(m, node, "Color", material.name)
        elif kind == "EMISSION":
            m.base_color[:] = [0.0, 0.0, 0.0, 1.0]
            m.specular = 0.0
            m.emission[:] = list(_value(node, "Color", (1.0, 1.0, 1.0, 1.0))[:3])
            m.emission_strength = _value(node, "Strength", 1.0)
        elif kind == "BSDF_GLASS":
            m.base_color[:] = list(_value(node, "Color", (1.0, 1.0, 1.0, 1.0))[:3]) + [1.0]
            m.transmission = 1.0
            m.metallic = 0.0
            m.ior = _value(node, "IOR", 1.45)
            m.roughness = _value(node, "Roughness", 0.0)
        elif kind in ("BSDF_GLOSSY", "BSDF_ANISOTROPIC"):
            m.base_color[:] = list(_value(node, "Color", (0.8, 0.8, 0.8, 1.0))[:3]) + [1.0]
            m.metallic = 1.0
            m.roughness = _value(node, "Roughness", 0.5)
            self._base_texture(m, node, "Color", material.name)
        elif node is not None:
            approx = "shader %s is not supported, rendered as its viewport colour" % node.bl_idname
            self._diffuse(m, tuple(material.diffuse_color))
        else:
            approx = ("no shader reaches its Material Output (nothing connected, or an invalid "
                      "link: a cycle or mismatched sockets), rendered as its viewport colour")
            self._diffuse(m, tuple(material.diffuse_color))
        if approx:
            self.warnings.add(approx)
        return m

    @staticmethod
    def _diffuse(m, color):
        c = list(color) + [1.0] * (4 - len(color))
        m.base_color[:] = [c[0], c[1], c[2], 1.0]
        m.metallic = 0.0
        m.roughness = 1.0
        m.specular = 0.0

    def _texture_of(self, node, name, owner, want_channel=False, linear=None):
        """The texture index feeding input `name` (-1 if none or unsupported)."""
        sock = _input(node, name)
        src, out_name = _linked_node(sock)
        if src is None:
            self._note_broken(sock, name)
            return -1, None
        channel = None
        if src.type in _SEPARATE:
            channel = _CHANNELS.get(out_name)
            sep = src
            src, out_name = _linked_node(sep.inputs[0])
            if src is None:
                self._note_broken(sep.inputs[0], "%s's %s" % (name, sep.name))
                return -1, None
        if src.type == _IMAGE and src.image is None:
            self.warnings.add("%s is driven by an Image Texture node with no image (its "
                              "constant is used)" % name)
            return -1, None
        if src.type != _IMAGE:
            self.warnings.add("%s is driven by a %s node, which is not supported "
                              "(its constant is used)" % (name, src.bl_idname))
            return -1, None
        if out_name == "Alpha" and channel is None:
            channel = 3
        if channel is None and want_channel:
            channel = 0 if out_name != "Alpha" else 3
        owner_txt = "Material %s: " % owner
        return self.textures.texture(src.image, channel=channel, linear=linear, owner=owner_txt), src

    def _note_broken(self, sock, name):
        if broken_link(sock):
            self.warnings.add("%s is linked through an invalid link (a cycle or mismatched "
                              "sockets), which is ignored" % name)

    def _base_texture(self, m, node, name, owner):
        tex, _ = self._texture_of(node, name, owner)
        if tex >= 0:
            m.base_color_texture = tex
            m.base_color[:] = [1.0, 1.0, 1.0, m.base_color[3]]

    def _principled(self, m, node, owner):
        bc = _value(node, "Base Color", (0.8, 0.8, 0.8, 1.0))
        alpha = _value(node, "Alpha", 1.0)
        m.base_color[:] = [bc[0], bc[1], bc[2], alpha]
        m.metallic = _value(node, "Metallic", 0.0)
        m.roughness = _value(node, "Roughness", 0.5)
        m.ior = _value(node, "IOR", 1.45)
        m.transmission = _value(node, "Transmission", 0.0)
        m.specular = 2.0 * _value(node, "Specular", 0.5)
        em = _value(node, "Emission", (0.0, 0.0, 0.0, 1.0))
        m.emission[:] = [em[0], em[1], em[2]]
        m.emission_strength = _value(node, "Emission Strength", 1.0)
        # Base colour texture (sRGB unless the image is linear); constant becomes white.
        base_tex, base_img = self._texture_of(node, "Base Color", owner)
        if base_tex >= 0:
            m.base_color_texture = base_tex
            m.base_color[0] = m.base_color[1] = m.base_color[2] = 1.0
        tex, _ = self._texture_of(node, "Metallic", owner, want_channel=True, linear=True)
        m.metallic_texture = tex
        tex, _ = self._texture_of(node, "Roughness", owner, want_channel=True, linear=True)
        m.roughness_texture = tex
        tex, _ = self._texture_of(node, "Emission", owner)
        if tex >= 0:
            m.emission_texture = tex
            m.emission[:] = [1.0, 1.0, 1.0]
        # Alpha: the base colour image's own alpha shares its texture.
        src, out_name = _linked_node(_input(node, "Alpha"))
        if src is None:
            self._note_broken(_input(node, "Alpha"), "Alpha")
        else:
            if src.type == _IMAGE and src is base_img and out_name == "Alpha":
                m.alpha_texture = base_tex
            else:
                m.alpha_texture, _ = self._texture_of(node, "Alpha", owner, want_channel=True,
                                                      linear=True)
        if m.alpha_texture >= 0 or alpha < 1.0:
            m.alpha_mode = capi.ALPHA_BLEND
        # Normal map: Principled Normal <- Normal Map (tangent) <- Image Texture.
        nmap, _ = _linked_node(_input(node, "Normal"))
        if nmap is None:
            self._note_broken(_input(node, "Normal"), "Normal")
        else:
            if nmap.type == "NORMAL_MAP" and nmap.space == "TANGENT":
                tex, _ = self._texture_of(nmap, "Color", owner, linear=True)
                m.normal_texture = tex
                m.normal_strength = _value(nmap, "Strength", 1.0)
            else:
                self.warnings.add("Normal is driven by a %s node, which is not supported "
                                  "(ignored)" % nmap.bl_idname)
        for name in ("Subsurface", "Clearcoat", "Sheen"):
            if _value(node, name, 0.0) > 0.0:
                self.warnings.add("Principled %s is not supported (ignored)" % name)
                break
