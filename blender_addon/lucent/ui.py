"""Render Properties panels for Lucent, and LUCENT in the standard panels' COMPAT_ENGINES.

The main panel first shows whether liblucent loaded (with the error when it
did not), then samples, integrator, light paths, clamp, threads, progressive
and seed; a pass panel adds the Albedo toggle. The light, camera, material
and world panels of Blender's own UI that Cycles / Eevee use get "LUCENT"
added to COMPAT_ENGINES, so users can edit those settings with Lucent active.
"""

import bpy

from . import library


class _LucentPanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {"LUCENT"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES


class LUCENT_PT_render(_LucentPanel, bpy.types.Panel):
    bl_label = "Lucent"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        ok, message = library.status()
        box = layout.box()
        box.label(text=message, icon="INFO" if ok else "ERROR")
        p = context.scene.lucent
        col = layout.column()
        col.prop(p, "integrator")
        col.prop(p, "samples")
        col.prop(p, "preview_samples")
        col.prop(p, "progressive")
        col.prop(p, "seed")
        col.prop(p, "threads")


class LUCENT_PT_light_paths(_LucentPanel, bpy.types.Panel):
    bl_label = "Light Paths"
    bl_parent_id = "LUCENT_PT_render"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        p = context.scene.lucent
        col = layout.column(align=True)
        col.prop(p, "max_bounces", text="Total")
        col.prop(p, "max_diffuse")
        col.prop(p, "max_glossy")
        col.prop(p, "max_transmission")
        col.prop(p, "max_transparent")
        layout.prop(p, "clamp_indirect")


class LUCENT_PT_passes(bpy.types.Panel):
    bl_label = "Lucent Passes"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "view_layer"
    COMPAT_ENGINES = {"LUCENT"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        vl = context.view_layer
        col = layout.column()
        col.prop(vl, "use_pass_z", text="Depth")
        col.prop(vl, "use_pass_normal", text="Normal")
        col.prop(vl.lucent, "use_pass_albedo")


classes = (LUCENT_PT_render, LUCENT_PT_light_paths, LUCENT_PT_passes)

# Blender panels whose settings Lucent reads.
_COMPAT_PANELS = (
    "DATA_PT_context_light", "DATA_PT_light", "DATA_PT_EEVEE_light", "DATA_PT_spot",
    "DATA_PT_area", "DATA_PT_context_camera", "DATA_PT_lens", "DATA_PT_camera",
    "DATA_PT_camera_dof", "DATA_PT_camera_dof_aperture", "DATA_PT_camera_display",
    "DATA_PT_camera_safe_areas", "MATERIAL_PT_preview", "EEVEE_MATERIAL_PT_context_material",
    "EEVEE_MATERIAL_PT_surface", "MATERIAL_PT_viewport", "WORLD_PT_context_world",
    "EEVEE_WORLD_PT_surface", "WORLD_PT_viewport_display", "RENDER_PT_format",
    "RENDER_PT_dimensions", "RENDER_PT_output", "RENDER_PT_color_management",
    "VIEWLAYER_PT_layer",
)
_added = []


def _compat_add():
    for name in _COMPAT_PANELS:
        panel = getattr(bpy.types, name, None)
        engines = getattr(panel, "COMPAT_ENGINES", None) if panel is not None else None
        if engines is not None and "LUCENT" not in engines:
            engines.add("LUCENT")
            _added.append(panel)


def _compat_remove():
    while _added:
        panel = _added.pop()
        panel.COMPAT_ENGINES.discard("LUCENT")


def register():
    for cls in classes:
        bpy.utils.register_class(cls)
    _compat_add()


def unregister():
    _compat_remove()
    for cls in reversed(classes):
        bpy.utils.unregister_class(cls)
