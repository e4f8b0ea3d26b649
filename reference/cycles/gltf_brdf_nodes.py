# Cycles node graphs for the glTF 2.0 specification's BRDF, used by
# render_cycles.py --brdf gltf: after Blender's glTF importer has built a
# Principled BSDF (v1) per material, replace_principled() swaps it for Cycles
# closures mixed the way the glTF spec (and Lucent's GltfBsdf) mixes its
# lobes, keeping every texture input the importer wired.
#
#   w        = (1 - n.v)^5                      (Layer Weight "Facing" ^ 5)
#   F_nv     = F0 + (1 - F0) w,  F0 = ((ior - 1)/(ior + 1))^2
#   spec(c)  = GGX reflection with a Fresnel at the half vector rising from
#              c at normal incidence to 1 at grazing: a Principled BSDF with
#              Metallic 1 (no diffuse, sheen, clearcoat or transmission
#              closure), Base Color c, Specular F0 / 0.08 (Cycles 3.4 then
#              uses F = c + (1 - c) (F_ior(h.v) - F0) / (1 - F0), F_ior the
#              exact dielectric Fresnel of the ior; close to Schlick)
#   opaque   = Diffuse(base (1 - F_nv), roughness 0 = Lambert) + spec(F0)
#   diel     = Mix(transmission, opaque, Glass(base, GGX, roughness, ior))
#   surface  = Mix(metallic, diel, spec(base)) [+ Emission(emission, strength)]
#              [then Mix(alpha, Transparent, surface)]
#   volume   = Volume Absorption from KHR_materials_volume (Beer's law:
#              sigma_a = -ln(attenuationColor) / attenuationDistance)
#
# fresnel="nv" instead builds the specular from Fresnel-less Glossy BSDFs
# weighted by Schlick at n.v (opaque = Mix(F_nv, Diffuse(base), Glossy(white)),
# metal = Glossy(Mix(w, base, white))); README.md measures how much darker
# glTF's half-vector Fresnel is at grazing angles than that.
# Cycles squares the roughness (alpha = roughness^2) as glTF does. What the
# nodes cannot express (Cycles 3.4's GGX uses the uncorrelated Smith G1 G1;
# the Glass BSDF colour also tints its reflection) is listed in README.md.

import math

import bpy

GGX = 'GGX'


class Graph:
    """Small helpers for building nodes in one material's node tree."""

    def __init__(self, nt):
        self.nt = nt
        self.x = -1400

    def node(self, kind, **props):
        n = self.nt.nodes.new(kind)
        n.location = (self.x, -300 * (len(self.nt.nodes) % 6))
        self.x += 60
        for k, v in props.items():
            setattr(n, k, v)
        return n

    def feed(self, socket, value):
        """value: an output socket (linked) or a constant (set)."""
        if isinstance(value, bpy.types.NodeSocket):
            self.nt.links.new(value, socket)
        elif value is not None:
            socket.default_value = value

    def math(self, op, a, b=None, c=None, clamp=False):
        n = self.node('ShaderNodeMath', operation=op, use_clamp=clamp)
        for i, v in enumerate((a, b, c)):
            if v is not None:
                self.feed(n.inputs[i], v)
        return n.outputs[0]

    def mix_shader(self, fac, a, b):
        n = self.node('ShaderNodeMixShader')
        self.feed(n.inputs[0], fac)
        self.nt.links.new(a, n.inputs[1])
        self.nt.links.new(b, n.inputs[2])
        return n.outputs[0]


def source(principled, name):
    """What feeds a Principled input: the linked output socket or its constant."""
    inp = principled.inputs[name]
    if inp.is_linked:
        return inp.links[0].from_socket
    v = inp.default_value
    return tuple(v) if hasattr(v, "__len__") else float(v)


def is_zero(v):
    if isinstance(v, bpy.types.NodeSocket):
        return False
    return all(abs(c) == 0.0 for c in (v[:3] if isinstance(v, tuple) else (v,)))


def beer_absorption(volume):
    """(colour, density) of a Cycles Volume Absorption whose
    sigma_a = (1 - colour) * density equals -ln(attenuationColor) / distance,
    or None for no absorption (no extension, infinite distance, white colour)."""
    if not volume or "attenuationDistance" not in volume:
        return None
    dist = float(volume["attenuationDistance"])
    col = [float(c) for c in volume.get("attenuationColor", [1.0, 1.0, 1.0])]
    if dist <= 0.0 or not math.isfinite(dist):
        return None
    sigma = [(-math.log(max(c, 1e-6)) / dist) for c in col]
    density = max(sigma)
    if density <= 0.0:
        return None
    return (tuple(1.0 - s / density for s in sigma) + (1.0,), density)


def replace_principled(mat, gltf_material, fresnel="half"):
    """Rebuilds mat's surface (and volume) as the glTF BRDF; gltf_material is
    the file's JSON material (for KHR_materials_volume) or None; fresnel:
    "half" or "nv" (above). Returns a one-line description, or None when the
    material has no Principled BSDF."""
    nt = mat.node_tree
    p = next((n for n in nt.nodes if n.bl_idname == 'ShaderNodeBsdfPrincipled'), None)
    if fresnel not in ("half", "nv"):
        raise SystemExit(f"render_cycles.py: unknown Fresnel mode '{fresnel}'")
    out = next((n for n in nt.nodes if n.bl_idname == 'ShaderNodeOutputMaterial'
                and n.is_active_output), None) or \
        next((n for n in nt.nodes if n.bl_idname == 'ShaderNodeOutputMaterial'), None)
    if p is None or out is None:
        return None
    g = Graph(nt)
    base = source(p, "Base Color")
    metallic = source(p, "Metallic")
    roughness = source(p, "Roughness")
    transmission = source(p, "Transmission")
    ior = source(p, "IOR")
    emission = source(p, "Emission")
    strength = source(p, "Emission Strength")
    alpha = source(p, "Alpha")
    normal = p.inputs["Normal"].links[0].from_socket if p.inputs["Normal"].is_linked else None
    if isinstance(ior, bpy.types.NodeSocket):
        raise SystemExit(f"render_cycles.py: material {mat.name}: a textured IOR is not handled")

    def closure(kind, color, with_roughness=True, **props):
        n = g.node(kind, **props)
        g.feed(n.inputs["Color"], color)
        if with_roughness:
            g.feed(n.inputs["Roughness"], roughness)
        if normal is not None:
            g.feed(n.inputs["Normal"], normal)
        return n

    lw = g.node('ShaderNodeLayerWeight')
    lw.inputs["Blend"].default_value = 0.5  # Facing = 1 - |n.v| exactly
    if normal is not None:
        g.feed(lw.inputs["Normal"], normal)
    w = g.math('POWER', lw.outputs["Facing"], 5.0)
    f0 = ((ior - 1.0) / (ior + 1.0)) ** 2
    f_diel = g.math('MULTIPLY_ADD', w, 1.0 - f0, f0, clamp=True)

    def fresnel_ggx(color, specular):
        n = g.node('ShaderNodeBsdfPrincipled', distribution=GGX)
        g.feed(n.inputs["Base Color"], color)
        n.inputs["Metallic"].default_value = 1.0
        n.inputs["Specular"].default_value = specular
        g.feed(n.inputs["Roughness"], roughness)
        if normal is not None:
            g.feed(n.inputs["Normal"], normal)
        return n.outputs[0]

    if fresnel == "half":
        kept = g.node('ShaderNodeMixRGB', blend_type='MULTIPLY')
        kept.inputs["Fac"].default_value = 1.0
        g.feed(kept.inputs["Color1"], base)
        g.feed(kept.inputs["Color2"], g.math('SUBTRACT', 1.0, f_diel))
        diffuse = closure('ShaderNodeBsdfDiffuse', kept.outputs["Color"], with_roughness=False)
        add = g.node('ShaderNodeAddShader')
        nt.links.new(diffuse.outputs[0], add.inputs[0])
        nt.links.new(fresnel_ggx((f0, f0, f0, 1.0), f0 / 0.08), add.inputs[1])
        diel = add.outputs[0]
    else:
        diffuse = closure('ShaderNodeBsdfDiffuse', base, with_roughness=False)
        spec = closure('ShaderNodeBsdfGlossy', (1.0, 1.0, 1.0, 1.0), distribution=GGX)
        diel = g.mix_shader(f_diel, diffuse.outputs[0], spec.outputs[0])
    diffuse.inputs["Roughness"].default_value = 0.0  # Lambert, not Oren-Nayar
    parts = [f"F0 {f0:.4f}, Fresnel at {'the half vector' if fresnel == 'half' else 'n.v'}"]
    if not is_zero(transmission):
        glass = closure('ShaderNodeBsdfGlass', base, distribution=GGX)
        glass.inputs["IOR"].default_value = ior
        diel = g.mix_shader(transmission, diel, glass.outputs[0])
        parts.append("glass")

    if fresnel == "half":
        metal = fresnel_ggx(base, 0.5)
    else:
        tint = g.node('ShaderNodeMixRGB', blend_type='MIX')
        g.feed(tint.inputs["Fac"], w)
        g.feed(tint.inputs["Color1"], base)
        tint.inputs["Color2"].default_value = (1.0, 1.0, 1.0, 1.0)
        metal = closure('ShaderNodeBsdfGlossy', tint.outputs["Color"], distribution=GGX).outputs[0]
    surface = g.mix_shader(metallic, diel, metal)

    if not is_zero(emission) and not is_zero(strength):
        em = g.node('ShaderNodeEmission')
        g.feed(em.inputs["Color"], emission)
        g.feed(em.inputs["Strength"], strength)
        add = g.node('ShaderNodeAddShader')
        nt.links.new(surface, add.inputs[0])
        nt.links.new(em.outputs[0], add.inputs[1])
        surface = add.outputs[0]
        parts.append("emission")
    if isinstance(alpha, bpy.types.NodeSocket) or alpha < 1.0:
        transparent = g.node('ShaderNodeBsdfTransparent')
        surface = g.mix_shader(alpha, transparent.outputs[0], surface)
        parts.append("alpha")
    nt.links.new(surface, out.inputs["Surface"])

    # The importer's Volume Absorption (density from its own mapping) is
    # replaced by Beer's law from the file's KHR_materials_volume.
    for link in list(out.inputs["Volume"].links):
        nt.nodes.remove(link.from_node)
    ext = (gltf_material or {}).get("extensions", {})
    absorb = beer_absorption(ext.get("KHR_materials_volume"))
    if absorb:
        va = g.node('ShaderNodeVolumeAbsorption')
        va.inputs["Color"].default_value = absorb[0]
        va.inputs["Density"].default_value = absorb[1]
        nt.links.new(va.outputs[0], out.inputs["Volume"])
        parts.append(f"absorption density {absorb[1]:.4g}")
    nt.nodes.remove(p)
    return ", ".join(parts)
