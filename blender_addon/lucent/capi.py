"""ctypes binding of liblucent's C ABI (capi/include/lucent.h, version 0.3).

Every struct, enum constant and function of lucent.h is declared here with
its argtypes and restype, so nothing else in the addon (or its tests) needs
to know ctypes details. Pure Python: it runs inside Blender or in any Python.

    lib = capi.load()                 # LUCENT_LIBRARY, else the bundled .so
    scene = ctypes.c_void_p()
    lib.check(lib.lucent_scene_create(None, ctypes.byref(scene)))

`load(path=None)` raises LucentLoadError with a readable message when the
library is missing, broken, or its version does not fit this binding (the
major must be equal, the minor at least the binding's). `check(status)`
raises LucentError(status, lucent_last_error()) for a failed call.

Growing structs (lucent.h): every struct with struct_size is filled by the
library's lucent_*_defaults(ptr, ctypes.sizeof(struct)), so struct_size is
this binding's own size and a newer library reads only that much (the
fields this binding lacks take their defaults). tests/capi/
check_ctypes_layout.py checks every Structure here against the header's
offsets and sizes.
"""

import ctypes
import os

VERSION_MAJOR = 0
VERSION_MINOR = 3
VERSION_PATCH = 0
VERSION = VERSION_MAJOR * 10000 + VERSION_MINOR * 100 + VERSION_PATCH
LIBRARY_NAME = "liblucent.so.%d" % VERSION_MAJOR
ENV_VAR = "LUCENT_LIBRARY"

# LucentStatus
OK = 0
ERROR_INVALID_ARGUMENT = 1
ERROR_SCENE = 2
ERROR_IO = 3
ERROR_CANCELLED = 4
ERROR_OUT_OF_MEMORY = 5
ERROR_INTERNAL = 6
STATUS_NAMES = {
    OK: "OK",
    ERROR_INVALID_ARGUMENT: "INVALID_ARGUMENT",
    ERROR_SCENE: "SCENE",
    ERROR_IO: "IO",
    ERROR_CANCELLED: "CANCELLED",
    ERROR_OUT_OF_MEMORY: "OUT_OF_MEMORY",
    ERROR_INTERNAL: "INTERNAL",
}

# LucentIntegrator
INTEGRATOR_AUTO = 0
INTEGRATOR_WHITTED = 1
INTEGRATOR_PATH = 2

# LucentPass
PASS_COMBINED = 0
PASS_DEPTH = 1
PASS_NORMAL = 2
PASS_ALBEDO = 3

# LucentCameraKind
CAMERA_PERSPECTIVE = 0
CAMERA_ORTHOGRAPHIC = 1

# LucentSensorFit
SENSOR_FIT_AUTO = 0
SENSOR_FIT_HORIZONTAL = 1
SENSOR_FIT_VERTICAL = 2

# LucentAlphaMode
ALPHA_OPAQUE = 0
ALPHA_MASK = 1
ALPHA_BLEND = 2

# LucentLightKind
LIGHT_POINT = 0
LIGHT_SPOT = 1
LIGHT_DIRECTIONAL = 2
LIGHT_RECTANGLE = 3
LIGHT_DISK = 4

# LucentDomain
DOMAIN_VERTEX = 0
DOMAIN_CORNER = 1
DOMAIN_LOOP = 2

c_float_p = ctypes.POINTER(ctypes.c_float)
c_uint32_p = ctypes.POINTER(ctypes.c_uint32)
c_int32_p = ctypes.POINTER(ctypes.c_int32)
c_double_p = ctypes.POINTER(ctypes.c_double)
Float3 = ctypes.c_float * 3
Float16 = ctypes.c_float * 16
Float9 = ctypes.c_float * 9

# Opaque handles are plain void pointers.
LucentDevice_p = ctypes.c_void_p
LucentScene_p = ctypes.c_void_p
LucentRender_p = ctypes.c_void_p
LucentExport_p = ctypes.c_void_p

# Callbacks (keep a reference to the Python object while C may call it).
LucentErrorFn = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int, ctypes.c_char_p)
LucentProgressFn = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_double, ctypes.c_int32)
LucentPassFn = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int32, c_float_p,
                                ctypes.c_int32, ctypes.c_int32)

# Null callbacks (ctypes does not accept None for a CFUNCTYPE argument).
NO_ERROR_FN = LucentErrorFn()
NO_PROGRESS_FN = LucentProgressFn()
NO_PASS_FN = LucentPassFn()


class LucentRenderSettings(ctypes.Structure):
    """Render settings; fill with Library.render_settings() (lucent_render_settings_defaults)."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("width", ctypes.c_int32),
        ("height", ctypes.c_int32),
        ("samples", ctypes.c_int32),
        ("integrator", ctypes.c_int32),
        ("max_bounces", ctypes.c_int32),
        ("max_diffuse", ctypes.c_int32),
        ("max_glossy", ctypes.c_int32),
        ("max_transmission", ctypes.c_int32),
        ("max_transparent", ctypes.c_int32),
        ("clamp_indirect", ctypes.c_double),
        ("threads", ctypes.c_int32),
        ("seed", ctypes.c_uint32),
        ("progressive", ctypes.c_int32),
        ("passes", ctypes.c_uint32),
        # 0.3
        ("radiosity_samples", ctypes.c_int32),
        ("radiosity_deeper_samples", ctypes.c_int32),
    ]


class LucentCamera(ctypes.Structure):
    """A camera; fill with Library.camera() (lucent_camera_defaults)."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("kind", ctypes.c_int32),
        ("position", Float3),
        ("forward", Float3),
        ("up", Float3),
        ("aspect", ctypes.c_float),
        ("yfov", ctypes.c_float),
        ("focal_length", ctypes.c_float),
        ("sensor_width", ctypes.c_float),
        ("sensor_height", ctypes.c_float),
        ("sensor_fit", ctypes.c_int32),
        ("ortho_scale", ctypes.c_float),
        ("shift_x", ctypes.c_float),
        ("shift_y", ctypes.c_float),
        ("clip_start", ctypes.c_float),
        ("clip_end", ctypes.c_float),
        ("aperture_radius", ctypes.c_float),
        ("focus_distance", ctypes.c_float),
    ]


class LucentPbrMaterial(ctypes.Structure):
    """A glTF metallic-roughness material; fill with Library.pbr_material()."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("base_color", ctypes.c_float * 4),
        ("metallic", ctypes.c_float),
        ("roughness", ctypes.c_float),
        ("emission", Float3),
        ("emission_strength", ctypes.c_float),
        ("transmission", ctypes.c_float),
        ("ior", ctypes.c_float),
        ("double_sided", ctypes.c_int32),
        ("alpha_mode", ctypes.c_int32),
        ("alpha_cutoff", ctypes.c_float),
        ("specular", ctypes.c_float),
        ("base_color_texture", ctypes.c_int32),
        ("metallic_texture", ctypes.c_int32),
        ("roughness_texture", ctypes.c_int32),
        ("normal_texture", ctypes.c_int32),
        ("normal_strength", ctypes.c_float),
        ("emission_texture", ctypes.c_int32),
        ("alpha_texture", ctypes.c_int32),
    ]


class LucentPovMaterial(ctypes.Structure):
    """A POV-Ray finish material; fill with Library.pov_material()."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("color", Float3),
        ("filter", ctypes.c_float),
        ("transmit", ctypes.c_float),
        ("ambient", ctypes.c_float),
        ("diffuse", ctypes.c_float),
        ("brilliance", ctypes.c_float),
        ("phong", ctypes.c_float),
        ("phong_size", ctypes.c_float),
        ("specular", ctypes.c_float),
        ("roughness", ctypes.c_float),
        ("reflection", ctypes.c_float),
        ("metallic", ctypes.c_int32),
        ("ior", ctypes.c_float),
    ]


class LucentLight(ctypes.Structure):
    """A light (no init function: zero it, then fill)."""
    _fields_ = [
        ("kind", ctypes.c_int32),
        ("position", Float3),
        ("direction", Float3),
        ("intensity", Float3),
        ("radius", ctypes.c_float),
        ("angle", ctypes.c_float),
        ("inner_cone", ctypes.c_float),
        ("outer_cone", ctypes.c_float),
        ("axis_u", Float3),
        ("size", ctypes.c_float * 2),
        ("spot_falloff", ctypes.c_int32),
        ("camera_invisible", ctypes.c_int32),
    ]


class LucentMeshData(ctypes.Structure):
    """A triangle mesh's arrays (copied by add_mesh / update_mesh).

    The pointer fields are void pointers so that array.array addresses
    (buffer_address(buf)) go in directly; the arrays must outlive the call."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("positions", ctypes.c_void_p),
        ("vertex_count", ctypes.c_size_t),
        ("indices", ctypes.c_void_p),
        ("triangle_count", ctypes.c_size_t),
        ("materials", ctypes.c_void_p),
        ("loop_indices", ctypes.c_void_p),
        ("loop_count", ctypes.c_size_t),
        ("normals", ctypes.c_void_p),
        ("normals_domain", ctypes.c_int32),
        ("uvs", ctypes.c_void_p),
        ("uvs_domain", ctypes.c_int32),
        ("tangents", ctypes.c_void_p),
        ("tangents_domain", ctypes.c_int32),
        ("colors", ctypes.c_void_p),
        ("colors_domain", ctypes.c_int32),
    ]


class LucentExportObject(ctypes.Structure):
    """One tessellated object of an export; its arrays belong to the export."""
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("positions", c_float_p),
        ("normals", c_float_p),
        ("vertex_count", ctypes.c_size_t),
        ("indices", c_uint32_p),
        ("triangle_count", ctypes.c_size_t),
        ("material", LucentPbrMaterial),
        ("exact", ctypes.c_int32),
    ]


class LucentLiveCounts(ctypes.Structure):
    """The library's live objects (lucent_live_counts); struct_size set by live_counts()."""
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved", ctypes.c_uint32),
        ("devices", ctypes.c_uint64),
        ("scenes", ctypes.c_uint64),
        ("renders", ctypes.c_uint64),
        ("exports", ctypes.c_uint64),
        ("snapshots", ctypes.c_uint64),
    ]


class LucentLoadError(RuntimeError):
    """The library could not be loaded or its version does not fit."""


class LucentError(RuntimeError):
    """A lucent_* call failed; .status is the LucentStatus, .message the text."""

    def __init__(self, status, message):
        self.status = int(status)
        self.message = message or ""
        name = STATUS_NAMES.get(self.status, str(self.status))
        super().__init__("Lucent error %s: %s" % (name, self.message or "(no message)"))


_P = ctypes.POINTER
_S = ctypes.c_int  # LucentStatus as returned
_i32 = ctypes.c_int32
_u32 = ctypes.c_uint32
_vp = ctypes.c_void_p

# name: (restype, argtypes) for every function of lucent.h.
FUNCTIONS = {
    "lucent_version": (_u32, []),
    "lucent_last_error": (ctypes.c_char_p, []),
    "lucent_device_create": (_S, [_i32, _P(_vp)]),
    "lucent_device_set_error_callback": (_S, [_vp, LucentErrorFn, _vp]),
    "lucent_device_set_memory_limit": (_S, [_vp, ctypes.c_uint64]),
    "lucent_device_release": (None, [_vp]),
    "lucent_render_settings_defaults": (_S, [_P(LucentRenderSettings), _u32]),
    "lucent_camera_defaults": (_S, [_P(LucentCamera), _u32]),
    "lucent_pbr_material_defaults": (_S, [_P(LucentPbrMaterial), _u32]),
    "lucent_pov_material_defaults": (_S, [_P(LucentPovMaterial), _u32]),
    "lucent_live_counts": (_S, [_P(LucentLiveCounts)]),
    "lucent_scene_load_file": (_S, [_vp, ctypes.c_char_p, _i32, _i32, _P(_vp)]),
    "lucent_scene_create": (_S, [_vp, _P(_vp)]),
    "lucent_scene_set_camera": (_S, [_vp, _P(LucentCamera)]),
    "lucent_scene_add_texture_file": (_S, [_vp, ctypes.c_char_p, _i32, c_int32_p]),
    "lucent_scene_add_texture_pixels": (_S, [_vp, _vp, _i32, _i32, _i32, _i32, c_int32_p]),
    "lucent_scene_add_material": (_S, [_vp, _P(LucentPbrMaterial), c_int32_p]),
    "lucent_scene_add_pov_material": (_S, [_vp, _P(LucentPovMaterial), c_int32_p]),
    "lucent_scene_update_material": (_S, [_vp, _i32, _P(LucentPbrMaterial)]),
    "lucent_scene_add_mesh": (_S, [_vp, _P(LucentMeshData), c_int32_p]),
    "lucent_scene_update_mesh": (_S, [_vp, _i32, _P(LucentMeshData)]),
    "lucent_scene_remove_mesh": (_S, [_vp, _i32]),
    "lucent_scene_add_instance": (_S, [_vp, _i32, c_float_p, c_int32_p]),
    "lucent_scene_set_instance_matrix": (_S, [_vp, _i32, c_float_p]),
    "lucent_scene_remove_instance": (_S, [_vp, _i32]),
    "lucent_scene_add_light": (_S, [_vp, _P(LucentLight), c_int32_p]),
    "lucent_scene_update_light": (_S, [_vp, _i32, _P(LucentLight)]),
    "lucent_scene_remove_light": (_S, [_vp, _i32]),
    "lucent_scene_set_world": (_S, [_vp, c_float_p, ctypes.c_float]),
    "lucent_scene_set_world_texture": (_S, [_vp, _i32, ctypes.c_float, c_float_p]),
    "lucent_scene_release": (None, [_vp]),
    "lucent_scene_export": (_S, [_vp, _i32, _P(_vp)]),
    "lucent_export_object_count": (_S, [_vp, c_int32_p]),
    "lucent_export_object": (_S, [_vp, _i32, _P(LucentExportObject)]),
    "lucent_export_warning_count": (_S, [_vp, c_int32_p]),
    "lucent_export_warning": (ctypes.c_char_p, [_vp, _i32]),
    "lucent_export_camera": (_S, [_vp, _P(LucentCamera)]),
    "lucent_export_light_count": (_S, [_vp, c_int32_p]),
    "lucent_export_light": (_S, [_vp, _i32, _P(LucentLight)]),
    "lucent_export_release": (None, [_vp]),
    "lucent_render_create": (_S, [_vp, _P(LucentRenderSettings), _P(_vp)]),
    "lucent_render_set_pass_callback": (_S, [_vp, LucentPassFn, _vp]),
    "lucent_render_run": (_S, [_vp, LucentProgressFn, _vp]),
    "lucent_render_cancel": (_S, [_vp]),
    "lucent_render_poll": (_S, [_vp, c_double_p, c_int32_p, c_int32_p]),
    "lucent_render_read_pixels": (_S, [_vp, _vp, ctypes.c_size_t]),
    "lucent_render_read_pass": (_S, [_vp, _i32, _vp, ctypes.c_size_t]),
    "lucent_pass_channels": (_i32, [_i32]),
    "lucent_render_integrator": (ctypes.c_char_p, [_vp]),
    "lucent_render_release": (None, [_vp]),
}


def version_string(number):
    """'M.m.p' for a LUCENT_VERSION number."""
    number = int(number)
    return "%d.%d.%d" % (number // 10000, number // 100 % 100, number % 100)


def default_library_path():
    """LUCENT_LIBRARY if set, else liblucent.so.N next to this file."""
    env = os.environ.get(ENV_VAR)
    if env:
        return env
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), LIBRARY_NAME)


def buffer_address(buf):
    """The address of an array.array's (or bytearray's) first element, as c_void_p.

    The caller keeps `buf` alive (and unresized) while C may read it."""
    if len(buf) == 0:
        return None
    addr, _ = buf.buffer_info()
    return addr


def _optional(name):
    return name.startswith("lucent_export_") or name == "lucent_scene_export"


def _missing_function(name):
    def call(*_args):
        raise LucentError(ERROR_INTERNAL, "%s is not in this Lucent library" % name)
    call.__name__ = name
    return call


class Library:
    """A loaded liblucent: every lucent_* function as an attribute, plus helpers."""

    def __init__(self, cdll, path):
        self.cdll = cdll
        self.path = path
        missing = []
        for name, (restype, argtypes) in FUNCTIONS.items():
            try:
                fn = getattr(cdll, name)
            except AttributeError:
                missing.append(name)
                setattr(self, name, _missing_function(name))
                continue
            fn.restype = restype
            fn.argtypes = argtypes
            setattr(self, name, fn)
        self.missing = missing

    @property
    def version(self):
        return int(self.lucent_version())

    def last_error(self):
        msg = self.lucent_last_error()
        return msg.decode("utf-8", "replace") if msg else ""

    def check(self, status):
        """Raise LucentError for a failed status; return the status otherwise."""
        status = int(status)
        if status != OK:
            raise LucentError(status, self.last_error())
        return status

    # Small conveniences used throughout the addon. The structs are filled
    # with this binding's sizeof (lucent.h, "Growing structs").
    def _defaults(self, fn, struct):
        s = struct()
        self.check(fn(ctypes.byref(s), ctypes.sizeof(s)))
        return s

    def render_settings(self):
        return self._defaults(self.lucent_render_settings_defaults, LucentRenderSettings)

    def camera(self):
        return self._defaults(self.lucent_camera_defaults, LucentCamera)

    def pbr_material(self):
        return self._defaults(self.lucent_pbr_material_defaults, LucentPbrMaterial)

    def pov_material(self):
        return self._defaults(self.lucent_pov_material_defaults, LucentPovMaterial)

    def live_counts(self):
        """The library's live objects: {'devices', 'scenes', 'renders', 'exports', 'snapshots'}."""
        c = LucentLiveCounts()
        c.struct_size = ctypes.sizeof(c)
        self.check(self.lucent_live_counts(ctypes.byref(c)))
        return {name: int(getattr(c, name)) for name, _ in LucentLiveCounts._fields_[2:]}


_module_check_lib = None


def check(status):
    """Raise LucentError(status, lucent_last_error()) through the last loaded library."""
    if int(status) == OK:
        return int(status)
    msg = _module_check_lib.last_error() if _module_check_lib is not None else ""
    raise LucentError(status, msg)


def load(path=None):
    """Load liblucent and check its version; returns a Library.

    `path` defaults to $LUCENT_LIBRARY, else liblucent.so.N next to this file.
    Raises LucentLoadError with a message saying what went wrong."""
    global _module_check_lib
    path = path or default_library_path()
    if not os.path.exists(path):
        raise LucentLoadError(
            "Lucent library not found: %s (set %s or reinstall the addon zip)" % (path, ENV_VAR))
    try:
        cdll = ctypes.CDLL(path)
    except OSError as e:
        raise LucentLoadError("Lucent library %s could not be loaded: %s" % (path, e)) from e
    if not hasattr(cdll, "lucent_version"):
        raise LucentLoadError("%s is not a Lucent library (no lucent_version)" % path)
    cdll.lucent_version.restype = ctypes.c_uint32
    cdll.lucent_version.argtypes = []
    found = int(cdll.lucent_version())
    major, minor = found // 10000, found // 100 % 100
    if major != VERSION_MAJOR or minor < VERSION_MINOR:
        raise LucentLoadError(
            "Lucent library %s has version %s; this addon needs %d.%d or a later %d.x"
            % (path, version_string(found), VERSION_MAJOR, VERSION_MINOR, VERSION_MAJOR))
    lib = Library(cdll, path)
    # The host-import functions are optional (a call to a missing one raises
    # LucentError); every other function must be there.
    required = [n for n in lib.missing if not _optional(n)]
    if required:
        raise LucentLoadError("Lucent library %s lacks functions: %s"
                              % (path, ", ".join(required)))
    _module_check_lib = lib
    return lib
