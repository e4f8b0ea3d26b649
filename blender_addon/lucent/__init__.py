"""Lucent: a Blender render engine backed by liblucent (the C ABI), loaded via ctypes.

Pure Python; talks to the renderer only through capi.py. The library is
loaded lazily (library.py) from $LUCENT_LIBRARY or the bundled
liblucent.so.0 next to this file, so enabling the addon never fails on a
missing library: the Render Properties panel and the console say what is
wrong and renders fail with that message.
Importing this package outside Blender (for capi.py) is allowed: bpy is only
needed by register().
"""

bl_info = {
    "name": "Lucent",
    "author": "Lucent developers",
    "version": (0, 2, 0),
    "blender": (3, 4, 0),
    "location": "Render Properties > Render Engine > Lucent",
    "description": "Lucent ray tracer (Whitted with POV-Ray semantics, and a path tracer)",
    "category": "Render",
}

_MODULES = ("properties", "engine", "ui", "pov_import")
_registered = []


def _modules():
    import importlib
    out = []
    for name in _MODULES:
        try:
            out.append(importlib.import_module("." + name, __name__))
        except ImportError as e:
            if name == "pov_import":  # the POV-Ray importer is optional (another module)
                print("Lucent: POV-Ray import not available: %s" % e)
                continue
            raise
    return out


def register():
    import bpy
    from . import engine
    for mod in _modules():
        if hasattr(mod, "register"):
            mod.register()
            _registered.append(mod)
        elif mod is engine:
            bpy.utils.register_class(engine.LucentRenderEngine)
            _registered.append(mod)


def unregister():
    import bpy
    from . import engine
    while _registered:
        mod = _registered.pop()
        if hasattr(mod, "unregister"):
            mod.unregister()
        elif mod is engine:
            engine.cancel_active_renders()
            bpy.utils.unregister_class(engine.LucentRenderEngine)
