"""Lucent's settings, saved in the .blend: `scene.lucent` and `view_layer.lucent`.

scene.lucent: samples, preview_samples (viewport), integrator ('AUTO',
'WHITTED', 'PATH'), the path depth limits (max_bounces, max_diffuse,
max_glossy, max_transmission, max_transparent; Cycles' defaults),
clamp_indirect (0 = off), threads (0 = all cores), progressive, seed.
view_layer.lucent.use_pass_albedo adds the Albedo pass (Depth and Normal use
Blender's own view_layer.use_pass_z / use_pass_normal).
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty


class LucentSceneSettings(bpy.types.PropertyGroup):
    samples: IntProperty(name="Samples", description="Path tracer samples per pixel (final render)",
                         default=64, min=1, max=1 << 24, soft_max=4096)
    preview_samples: IntProperty(name="Viewport Samples",
                                 description="Samples per pixel of the viewport render",
                                 default=32, min=1, max=1 << 24, soft_max=4096)
    integrator: EnumProperty(
        name="Integrator",
        items=[("AUTO", "Auto", "Whitted when it renders the whole scene, else the path tracer"),
               ("WHITTED", "Whitted", "Whitted ray tracing with POV-Ray semantics"),
               ("PATH", "Path", "The path tracer (Cycles-like)")],
        default="AUTO")
    max_bounces: IntProperty(name="Max Bounces", default=12, min=0, max=1024)
    max_diffuse: IntProperty(name="Diffuse", default=4, min=0, max=1024)
    max_glossy: IntProperty(name="Glossy", default=4, min=0, max=1024)
    max_transmission: IntProperty(name="Transmission", default=12, min=0, max=1024)
    max_transparent: IntProperty(name="Transparent", default=8, min=0, max=1024)
    clamp_indirect: FloatProperty(name="Clamp Indirect",
                                  description="Clamp indirect light samples (0: off)",
                                  default=10.0, min=0.0, soft_max=100.0)
    threads: IntProperty(name="Threads", description="Render threads (0: all cores)",
                         default=0, min=0, max=1024)
    progressive: BoolProperty(name="Progressive",
                              description="Refine the image pass by pass while rendering",
                              default=True)
    seed: IntProperty(name="Seed", description="Sample seed (a render repeats for a seed)",
                      default=0, min=0)


class LucentViewLayerSettings(bpy.types.PropertyGroup):
    use_pass_albedo: BoolProperty(name="Albedo",
                                  description="Render the Albedo pass (first hit's base colour)",
                                  default=False)


classes = (LucentSceneSettings, LucentViewLayerSettings)


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    bpy.types.Scene.lucent = PointerProperty(type=LucentSceneSettings)
    bpy.types.ViewLayer.lucent = PointerProperty(type=LucentViewLayerSettings)


def unregister():
    del bpy.types.ViewLayer.lucent
    del bpy.types.Scene.lucent
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
