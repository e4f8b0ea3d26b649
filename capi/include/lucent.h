/* lucent.h: Lucent's C ABI (pure C99). Hosts such as the Blender addon load
 * liblucent.so.N (N = LUCENT_VERSION_MAJOR) and call only these functions.
 * Every call returns a status; no C++ exception ever crosses this boundary.
 * The ABI grows by minor versions without breaking older callers: see "Growing
 * structs" below.
 * Threading is stated per call below. In short: a scene may be used by
 * several renders at once (a render takes a snapshot when it is created;
 * later edits of the scene do not reach it); edits of one scene come from one
 * thread at a time; one render handle is run by one thread at a time, while
 * lucent_render_cancel, _poll and _read_pixels may be called from any thread
 * at any time. Pixels are linear float RGBA, row 0 at the
 * bottom (Blender's order). */
#ifndef LUCENT_H
#define LUCENT_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Marks the exported functions (the library is built with hidden visibility). */
#if defined(__GNUC__) || defined(__clang__)
#define LUCENT_API __attribute__((visibility("default")))
#else
#define LUCENT_API
#endif

/* The ABI version this header describes; the soname carries the major. */
#define LUCENT_VERSION_MAJOR 0
#define LUCENT_VERSION_MINOR 3
#define LUCENT_VERSION_PATCH 0
/* The version as one number: major * 10000 + minor * 100 + patch. */
#define LUCENT_VERSION (LUCENT_VERSION_MAJOR * 10000 + LUCENT_VERSION_MINOR * 100 + LUCENT_VERSION_PATCH)

/* Growing structs. A struct whose first field is `struct_size` can gain fields at its end in a
 * later minor version; a new field's 0 means the behaviour from before it existed. The CALLER owns
 * struct_size: the inline init functions (lucent_render_settings_init, lucent_camera_init,
 * lucent_pbr_material_init, lucent_pov_material_init) fill the caller's struct with the library's
 * defaults and set struct_size to the caller's own sizeof; LucentMeshData is zeroed and given
 * sizeof by the caller; LucentLiveCounts by lucent_live_counts_init. A call that reads such a
 * struct reads only the first min(struct_size, the library's sizeof) bytes:
 * - an older caller (struct_size of an earlier version) works: the fields past its size take their
 *   defaults (those of the init functions);
 * - a newer caller (struct_size larger than the library's) works when every byte past the
 *   library's size is 0 (it asks for nothing the library lacks); a non-zero byte there fails the
 *   call with LUCENT_ERROR_INVALID_ARGUMENT, naming the struct, the byte and both sizes;
 * - struct_size below the struct's first version (0.2 for the structs of 0.2; see
 *   LUCENT_*_SIZE_* below), between two versions' sizes, or above LUCENT_MAX_STRUCT_SIZE fails
 *   with LUCENT_ERROR_INVALID_ARGUMENT.
 * A call that fills such a struct (the *_defaults functions, lucent_live_counts) writes the first
 * min(struct_size, sizeof) bytes and zeroes the rest up to struct_size. LucentLight and
 * LucentExportObject have no struct_size: their layout is fixed within major 0 (they grow only
 * through new functions), and lucent_export_camera writes the 0.2 LucentCamera. */
#define LUCENT_MAX_STRUCT_SIZE 4096u
/* The size of each growing struct in each version that changed it. */
#define LUCENT_RENDER_SETTINGS_SIZE_0_2 64u
#define LUCENT_RENDER_SETTINGS_SIZE_0_3 72u
#define LUCENT_CAMERA_SIZE_0_2 96u
#define LUCENT_PBR_MATERIAL_SIZE_0_2 96u
#define LUCENT_POV_MATERIAL_SIZE_0_2 64u
#define LUCENT_MESH_DATA_SIZE_0_2 128u
#define LUCENT_LIVE_COUNTS_SIZE_0_3 48u

/* Status codes every call returns. */
typedef enum LucentStatus {
  LUCENT_OK = 0,                     /* success */
  LUCENT_ERROR_INVALID_ARGUMENT = 1, /* a null handle, a bad count, NaN, out of range */
  LUCENT_ERROR_SCENE = 2,            /* the scene file is malformed (message has file:line) */
  LUCENT_ERROR_IO = 3,               /* a file could not be read */
  LUCENT_ERROR_CANCELLED = 4,        /* the render was cancelled (pixels so far are kept) */
  LUCENT_ERROR_OUT_OF_MEMORY = 5,    /* an allocation failed */
  LUCENT_ERROR_INTERNAL = 6          /* anything else (the message says what) */
} LucentStatus;

/* Which integrator renders (see `lucent render --integrator`). */
typedef enum LucentIntegrator {
  LUCENT_INTEGRATOR_AUTO = 0,    /* Whitted when it gives the whole image, else path */
  LUCENT_INTEGRATOR_WHITTED = 1, /* Whitted ray tracing with POV-Ray semantics */
  LUCENT_INTEGRATOR_PATH = 2     /* the path tracer */
} LucentIntegrator;

/* Image passes a render can produce (LucentRenderSettings.passes is a bit mask of 1 << pass). */
typedef enum LucentPass {
  LUCENT_PASS_COMBINED = 0, /* 4 floats: linear RGBA (always rendered) */
  LUCENT_PASS_DEPTH = 1,    /* 1 float: first hit's distance along the camera's forward axis; 1e10 for none */
  LUCENT_PASS_NORMAL = 2,   /* 3 floats: first hit's world-space shading normal; 0 for none */
  LUCENT_PASS_ALBEDO = 3    /* 3 floats: first hit's base colour (Cycles' denoising albedo); 0 for none */
} LucentPass;

/* Opaque handles. */
typedef struct LucentDevice LucentDevice; /* the library instance: threads and the error callback */
typedef struct LucentScene LucentScene;   /* a scene: loaded from a file or built with the verbs below */
typedef struct LucentRender LucentRender; /* one render of a scene snapshot and its pixels */
typedef struct LucentExport LucentExport; /* a scene tessellated into triangle meshes (host import) */

/* Called on every failed call that involves the device (its scenes and renders), on the
 * failing thread, with the status and the same message as lucent_last_error. */
typedef void (*LucentErrorFn)(void* user, LucentStatus status, const char* message);

/* Render settings; fill with lucent_render_settings_init, then change fields. */
typedef struct LucentRenderSettings {
  uint32_t struct_size;        /* the caller's sizeof(LucentRenderSettings), set by init (ABI growth) */
  int32_t width, height;       /* image size in pixels (1..65536) */
  int32_t samples;             /* path tracer samples per pixel (1..16777216) */
  int32_t integrator;          /* a LucentIntegrator */
  int32_t max_bounces;         /* path depth limits (0..1024), Cycles' defaults */
  int32_t max_diffuse, max_glossy, max_transmission, max_transparent;
  double clamp_indirect;       /* 0: off */
  int32_t threads;             /* 0: the device's thread count (0 there: all cores) */
  uint32_t seed;               /* sample seed: a render repeats for a seed */
  int32_t progressive;         /* non-zero: passes of 1, 1, 2, 4, ... samples */
  uint32_t passes;             /* bit mask of (1 << LucentPass) beyond COMBINED (default 0) */
  /* 0.3 */
  int32_t radiosity_samples;   /* POV-Ray radiosity: gather rays per first-level point (0: 256; 1..65536) */
  int32_t radiosity_deeper_samples; /* ... per deeper point (0: 1; 1..65536) */
} LucentRenderSettings;

/* Called now and then during lucent_render_run, from one of its worker threads
 * (one call at a time): `done` is 0..1; `samples` the path tracer's samples per
 * pixel finished so far. */
typedef void (*LucentProgressFn)(void* user, double done, int32_t samples);

/* Called after each finished progressive pass (and once at the end of any render), from a worker
 * thread, with the combined pixels so far (width * height * 4 floats, row 0 at the bottom), valid
 * only during the call. */
typedef void (*LucentPassFn)(void* user, int32_t samples_done, const float* rgba, int32_t width, int32_t height);

/* Camera projections. */
typedef enum LucentCameraKind {
  LUCENT_CAMERA_PERSPECTIVE = 0, /* pinhole or thin lens */
  LUCENT_CAMERA_ORTHOGRAPHIC = 1 /* parallel rays */
} LucentCameraKind;

/* How the sensor size maps to the image (Blender's sensor_fit). */
typedef enum LucentSensorFit {
  LUCENT_SENSOR_FIT_AUTO = 0,       /* sensor_width spans the larger image dimension */
  LUCENT_SENSOR_FIT_HORIZONTAL = 1, /* sensor_width spans the image width */
  LUCENT_SENSOR_FIT_VERTICAL = 2    /* sensor_height spans the image height */
} LucentSensorFit;

/* A camera; fill with lucent_camera_init (a perspective camera at the origin looking down -Z
 * with a 50 mm lens on a 36 mm sensor, Blender's default), then change fields. */
typedef struct LucentCamera {
  uint32_t struct_size;      /* the caller's sizeof(LucentCamera), set by init */
  int32_t kind;              /* a LucentCameraKind */
  float position[3];         /* world position */
  float forward[3];          /* viewing direction (need not be unit) */
  float up[3];               /* roughly up; must not be parallel to forward */
  float aspect;              /* image width / height (> 0) */
  float yfov;                /* perspective: vertical field of view in radians; 0: use the lens below */
  float focal_length;        /* perspective, when yfov is 0: lens focal length (mm) */
  float sensor_width, sensor_height; /* sensor size (mm) */
  int32_t sensor_fit;        /* a LucentSensorFit */
  float ortho_scale;         /* orthographic: view size across the fitted dimension (world units) */
  float shift_x, shift_y;    /* lens shift in units of the larger image dimension (Blender's) */
  float clip_start, clip_end; /* only surfaces between these planes across the view axis are seen (Blender's) */
  float aperture_radius;     /* thin lens radius in world units (0: pinhole, everything sharp) */
  float focus_distance;      /* distance to the plane in focus (> 0 when aperture_radius > 0) */
} LucentCamera;

/* Alpha modes of a material (glTF's). */
typedef enum LucentAlphaMode {
  LUCENT_ALPHA_OPAQUE = 0, /* alpha ignored */
  LUCENT_ALPHA_MASK = 1,   /* alpha < alpha_cutoff is a hole */
  LUCENT_ALPHA_BLEND = 2   /* alpha is the coverage */
} LucentAlphaMode;

/* A physically based (glTF metallic-roughness) material; colours linear. Fill with
 * lucent_pbr_material_init, then change fields. A texture field is a texture index from
 * lucent_scene_add_texture_*, or -1 for none; a texture replaces (Blender) rather than
 * multiplies the constant, except base colour, which it multiplies. */
typedef struct LucentPbrMaterial {
  uint32_t struct_size;  /* the caller's sizeof(LucentPbrMaterial), set by init */
  float base_color[4];   /* rgba */
  float metallic, roughness;
  float emission[3];     /* emitted radiance colour */
  float emission_strength;
  float transmission, ior;
  int32_t double_sided;  /* non-zero: both faces render (Blender: always) */
  int32_t alpha_mode;    /* a LucentAlphaMode */
  float alpha_cutoff;    /* LUCENT_ALPHA_MASK threshold */
  float specular;        /* dielectric specular scale: 1 = F0 of 0.04 at ior 1.5 (Principled 0.5) */
  int32_t base_color_texture;  /* rgba, sRGB-encoded unless the texture is linear */
  int32_t metallic_texture;    /* first channel */
  int32_t roughness_texture;   /* first channel */
  int32_t normal_texture;      /* tangent-space normal map (linear) */
  float normal_strength;       /* normal map strength (1) */
  int32_t emission_texture;    /* rgb, multiplies emission */
  int32_t alpha_texture;       /* first channel (or the base colour texture's alpha when equal) */
} LucentPbrMaterial;

/* A POV-Ray finish material (Whitted); colours linear. Fill with lucent_pov_material_init. */
typedef struct LucentPovMaterial {
  uint32_t struct_size;       /* the caller's sizeof(LucentPovMaterial), set by init */
  float color[3];             /* pigment rgb */
  float filter, transmit;     /* pigment filter and transmit */
  float ambient, diffuse, brilliance;
  float phong, phong_size, specular, roughness;
  float reflection;           /* reflection amount */
  int32_t metallic;           /* non-zero: highlights and reflection take the pigment's colour */
  float ior;                  /* interior ior (1: none) */
} LucentPovMaterial;

/* Light kinds of lucent_scene_add_light (Cycles' units: W/sr, W/m^2, W/(m^2 sr)). */
typedef enum LucentLightKind {
  LUCENT_LIGHT_POINT = 0,       /* position, intensity (W/sr), radius */
  LUCENT_LIGHT_SPOT = 1,        /* also direction, inner/outer cone angles (radians) */
  LUCENT_LIGHT_DIRECTIONAL = 2, /* direction, intensity (W/m^2), angle (radians) */
  LUCENT_LIGHT_RECTANGLE = 3,   /* position (centre), direction (emitting side), axis_u, size, radiance */
  LUCENT_LIGHT_DISK = 4         /* as RECTANGLE; size holds the two diameters (an ellipse) */
} LucentLightKind;

/* A light; intensity is W/sr (point, spot), W/m^2 (directional) or the emitted radiance in
 * W/(m^2 sr) (rectangle, disk: one-sided, emitting along direction). */
typedef struct LucentLight {
  int32_t kind;            /* a LucentLightKind */
  float position[3];
  float direction[3];      /* where the light travels */
  float intensity[3];
  float radius, angle, inner_cone, outer_cone;
  float axis_u[3];         /* rectangle, disk: the direction of size[0] (perpendicular to direction) */
  float size[2];           /* rectangle, disk: extent along axis_u and along direction x axis_u */
  int32_t spot_falloff;    /* spot edge: 0 glTF's (a^2), 1 Cycles' (cos to the axis x smoothstep(a)) */
  int32_t camera_invisible; /* rectangle, disk: non-zero hides the light from camera rays */
} LucentLight;

/* A triangle mesh's arrays, copied by lucent_scene_add_mesh / update_mesh. Per-vertex data is
 * indexed by `indices`; per-corner data has 3 entries per triangle in triangle order; per-loop
 * data is indexed by `loop_indices` (Blender's loop_triangles.loops). */
typedef enum LucentDomain {
  LUCENT_DOMAIN_VERTEX = 0, /* one entry per position */
  LUCENT_DOMAIN_CORNER = 1, /* three entries per triangle */
  LUCENT_DOMAIN_LOOP = 2    /* loop_count entries, read through loop_indices */
} LucentDomain;

typedef struct LucentMeshData {
  uint32_t struct_size;          /* the caller's sizeof(LucentMeshData) (zero the struct, then set it) */
  const float* positions;        /* vertex_count * 3 */
  size_t vertex_count;
  const uint32_t* indices;       /* triangle_count * 3, into positions */
  size_t triangle_count;
  const int32_t* materials;      /* triangle_count scene material indices, or null: material 0 */
  const uint32_t* loop_indices;  /* triangle_count * 3 indices < loop_count, for LOOP-domain data */
  size_t loop_count;
  const float* normals;          /* xyz (or null) */
  int32_t normals_domain;        /* a LucentDomain */
  const float* uvs;              /* uv, v = 0 at the image's bottom (Blender's) (or null) */
  int32_t uvs_domain;
  const float* tangents;         /* xyzw, w = bitangent sign (or null: generated for normal maps) */
  int32_t tangents_domain;
  const float* colors;           /* linear rgba (or null) */
  int32_t colors_domain;
} LucentMeshData;

/* One tessellated object of a LucentExport; its arrays belong to the export. Its layout is
 * fixed within major 0 (material is the 0.2 LucentPbrMaterial). */
typedef struct LucentExportObject {
  const char* name;              /* the scene's name for it ("" if none) */
  const float* positions;        /* vertex_count * 3, world space (Y up) */
  const float* normals;          /* vertex_count * 3 */
  size_t vertex_count;
  const uint32_t* indices;       /* triangle_count * 3 */
  size_t triangle_count;
  LucentPbrMaterial material;    /* the nearest physically based material (textures -1) */
  int32_t exact;                 /* 0: the shape or material was approximated (see the warnings) */
} LucentExportObject;

/* How many of the library's objects are alive in this process (leak checks for hosts and
 * tests). Set struct_size (lucent_live_counts_init), then call lucent_live_counts. */
typedef struct LucentLiveCounts {
  uint32_t struct_size;  /* the caller's sizeof(LucentLiveCounts) */
  uint32_t reserved;     /* 0 */
  uint64_t devices;      /* device states: a released device lives on while its scenes, renders or exports hold it */
  uint64_t scenes;       /* scenes not released */
  uint64_t renders;      /* renders not released */
  uint64_t exports;      /* exports not released */
  uint64_t snapshots;    /* scene snapshots (the SceneDesc and built BVH renders share): each is held by its
                          * scene until the next edit and by every render made from it */
} LucentLiveCounts;

/* The library's version (LUCENT_VERSION of the build); hosts check it first. Any thread. */
LUCENT_API uint32_t lucent_version(void);
/* The message of the calling thread's last failed call ("" if none). Any thread. */
LUCENT_API const char* lucent_last_error(void);

/* Creates a device; `threads` 0 uses every core. Any thread. */
LUCENT_API LucentStatus lucent_device_create(int32_t threads, LucentDevice** out_device);
/* Sets (or clears with null) the device's error callback. Not while the device is in use elsewhere. */
LUCENT_API LucentStatus lucent_device_set_error_callback(LucentDevice* device, LucentErrorFn fn, void* user);
/* Sets the memory budget for scene building on this device's scenes, in bytes: a scene's meshes
 * and textures, the render snapshot's copy of the meshes and the built scene (its BVH included). A
 * call that would take a scene over it fails with LUCENT_ERROR_OUT_OF_MEMORY and a message
 * ("scene building needs about 5.2 GiB (...), more than the memory budget of 4.0 GiB ...")
 * before allocating. 0 restores the default: 3/4 of the physical memory or of the cgroup
 * limit, whichever is smaller. Scenes made before the call keep the limit they had for data
 * already added; later calls on them use the new one. */
LUCENT_API LucentStatus lucent_device_set_memory_limit(LucentDevice* device, uint64_t bytes);
/* Releases a device (null is allowed); its scenes and renders keep it alive. */
LUCENT_API void lucent_device_release(LucentDevice* device);

/* Fill the first `struct_size` bytes of a struct with the defaults (and zero any bytes past the
 * library's sizeof), setting its struct_size; struct_size as "Growing structs" says. Any thread.
 * Call them through the init functions below, which pass the caller's sizeof. */
/* Render settings: 320x240, 64 samples, auto, Cycles' bounce limits. */
LUCENT_API LucentStatus lucent_render_settings_defaults(LucentRenderSettings* settings, uint32_t struct_size);
/* The camera of LucentCamera's comment. */
LUCENT_API LucentStatus lucent_camera_defaults(LucentCamera* camera, uint32_t struct_size);
/* A white dielectric, roughness 0.5, no textures. */
LUCENT_API LucentStatus lucent_pbr_material_defaults(LucentPbrMaterial* material, uint32_t struct_size);
/* POV-Ray's default finish (white, ambient 0.1, diffuse 0.6). */
LUCENT_API LucentStatus lucent_pov_material_defaults(LucentPovMaterial* material, uint32_t struct_size);

#ifndef LUCENT_BUILDING_LIBRARY
/* Fill a struct with the defaults, struct_size = the caller's sizeof (inline: compiled into the
 * caller, so the size is the one of the header the caller was built with). */
static inline LucentStatus lucent_render_settings_init(LucentRenderSettings* settings) {
  return lucent_render_settings_defaults(settings, (uint32_t)sizeof(*settings));
}
static inline LucentStatus lucent_camera_init(LucentCamera* camera) {
  return lucent_camera_defaults(camera, (uint32_t)sizeof(*camera));
}
static inline LucentStatus lucent_pbr_material_init(LucentPbrMaterial* material) {
  return lucent_pbr_material_defaults(material, (uint32_t)sizeof(*material));
}
static inline LucentStatus lucent_pov_material_init(LucentPovMaterial* material) {
  return lucent_pov_material_defaults(material, (uint32_t)sizeof(*material));
}
/* Sets counts->struct_size to the caller's sizeof (lucent_live_counts writes the rest). */
static inline void lucent_live_counts_init(LucentLiveCounts* counts) {
  counts->struct_size = (uint32_t)sizeof(*counts);
}
#else
/* The library still exports the 0.2 functions of these names for callers built against 0.2
 * (where they were not inline): each fills the 0.2 struct (LUCENT_*_SIZE_0_2 bytes). */
LUCENT_API LucentStatus lucent_render_settings_init(LucentRenderSettings* settings);
LUCENT_API LucentStatus lucent_camera_init(LucentCamera* camera);
LUCENT_API LucentStatus lucent_pbr_material_init(LucentPbrMaterial* material);
LUCENT_API LucentStatus lucent_pov_material_init(LucentPovMaterial* material);
#endif

/* Fills `counts` (struct_size set) with the objects alive now. Any thread; the counts of objects
 * other threads create or release meanwhile may be either side of the change. */
LUCENT_API LucentStatus lucent_live_counts(LucentLiveCounts* counts);

/* Loads a .pov or .gltf/.glb scene; image_width/height size the default camera; device may be
 * null. Any thread. */
LUCENT_API LucentStatus lucent_scene_load_file(LucentDevice* device, const char* path, int32_t image_width,
                                               int32_t image_height, LucentScene** out_scene);
/* Creates an empty scene to fill with the calls below (Y up, metres); device may be null. */
LUCENT_API LucentStatus lucent_scene_create(LucentDevice* device, LucentScene** out_scene);

/* The scene edits below may be called from one thread at a time per scene; renders created
 * earlier keep their snapshot. Indices returned are stable until removed. */

/* Sets the camera. */
LUCENT_API LucentStatus lucent_scene_set_camera(LucentScene* scene, const LucentCamera* camera);
/* Adds an image texture from a file OIIO reads; `linear` non-zero: the values are linear data
 * even in a colour slot. Its index goes to *out_texture. */
LUCENT_API LucentStatus lucent_scene_add_texture_file(LucentScene* scene, const char* path, int32_t linear,
                                                      int32_t* out_texture);
/* Adds an image texture from width * height * channels floats (1..4 channels), row 0 at the
 * bottom (Blender's image.pixels), values as stored (sRGB-encoded for colour unless `linear`). */
LUCENT_API LucentStatus lucent_scene_add_texture_pixels(LucentScene* scene, const float* pixels, int32_t width,
                                                        int32_t height, int32_t channels, int32_t linear,
                                                        int32_t* out_texture);
/* Adds a physically based material; its index goes to *out_index. */
LUCENT_API LucentStatus lucent_scene_add_material(LucentScene* scene, const LucentPbrMaterial* material,
                                                  int32_t* out_index);
/* Adds a POV-Ray finish material (rendered by Whitted); its index goes to *out_index. */
LUCENT_API LucentStatus lucent_scene_add_pov_material(LucentScene* scene, const LucentPovMaterial* material,
                                                      int32_t* out_index);
/* Replaces material `index` (either kind) by a physically based one. */
LUCENT_API LucentStatus lucent_scene_update_material(LucentScene* scene, int32_t index,
                                                     const LucentPbrMaterial* material);
/* Adds a triangle mesh copied from `data`; its index goes to *out_mesh. */
LUCENT_API LucentStatus lucent_scene_add_mesh(LucentScene* scene, const LucentMeshData* data, int32_t* out_mesh);
/* Replaces mesh `mesh`'s data; its instances stay. */
LUCENT_API LucentStatus lucent_scene_update_mesh(LucentScene* scene, int32_t mesh, const LucentMeshData* data);
/* Removes mesh `mesh` and every instance of it. */
LUCENT_API LucentStatus lucent_scene_remove_mesh(LucentScene* scene, int32_t mesh);
/* Places mesh `mesh` (stored once, placed any number of times) with a column-major 4x4
 * object-to-world matrix; needs at least one material. Its index goes to *out_instance. */
LUCENT_API LucentStatus lucent_scene_add_instance(LucentScene* scene, int32_t mesh, const float matrix[16],
                                                  int32_t* out_instance);
/* Moves instance `instance`. */
LUCENT_API LucentStatus lucent_scene_set_instance_matrix(LucentScene* scene, int32_t instance,
                                                         const float matrix[16]);
/* Removes instance `instance`. */
LUCENT_API LucentStatus lucent_scene_remove_instance(LucentScene* scene, int32_t instance);
/* Adds a light; its index goes to *out_light (may be null). */
LUCENT_API LucentStatus lucent_scene_add_light(LucentScene* scene, const LucentLight* light, int32_t* out_light);
/* Replaces light `index`. */
LUCENT_API LucentStatus lucent_scene_update_light(LucentScene* scene, int32_t index, const LucentLight* light);
/* Removes light `index`. */
LUCENT_API LucentStatus lucent_scene_remove_light(LucentScene* scene, int32_t index);
/* Sets the world: a constant radiance colour times strength. */
LUCENT_API LucentStatus lucent_scene_set_world(LucentScene* scene, const float color[3], float strength);
/* Sets the world to an equirectangular texture (Blender's Environment Texture mapping, seen in
 * Y-up world space) times strength; `rotation` is a row-major 3x3 world-to-map matrix or null. */
LUCENT_API LucentStatus lucent_scene_set_world_texture(LucentScene* scene, int32_t texture, float strength,
                                                       const float rotation[9]);
/* Releases a scene (null is allowed); renders still using it keep their snapshot. */
LUCENT_API void lucent_scene_release(LucentScene* scene);

/* Tessellates a loaded scene's shapes into triangle meshes with the nearest physically based
 * materials (for a host's importer); `detail` 1..64 scales the tessellation (1: default).
 * Frame: everything an export gives (positions, normals, camera, lights) is right-handed with
 * y up, the ABI world. A .pov scene is left-handed (x right, y up, z into the screen) when its
 * camera's right vector points along up x direction (POV-Ray's default); its export then
 * negates z and reverses each triangle's winding, so a right-handed host shows the image
 * POV-Ray renders, not its mirror (Blender: (x, y, z) -> Blender (x, -z, y) as for any ABI
 * world data). glTF scenes and .pov scenes with a right-handed camera (right = -(up x
 * direction)) are exported as they are. Triangles face outwards counter-clockwise.
 * Light units: POV-Ray's unit-less colour c becomes a point or spot intensity
 * c * 0.6 * pi * d^2 W/sr (d: the light's distance to the centre of the exported geometry;
 * times POV-Ray's fade at d when fade_distance is set), so a surface of base colour rho facing
 * it at d looks as POV-Ray's default finish (diffuse 0.6) shows it; parallel lights give
 * c * 0.6 * pi W/m^2; area lights become sphere lights of half their larger axis.
 * Plane, CSG intersection/difference/merge, clipped_by, blob and quadric are approximated or
 * skipped: each such case adds a warning and clears the object's `exact`. Any thread; the
 * export does not depend on the scene afterwards. */
LUCENT_API LucentStatus lucent_scene_export(const LucentScene* scene, int32_t detail, LucentExport** out_export);
/* The number of objects in an export. */
LUCENT_API LucentStatus lucent_export_object_count(const LucentExport* exp, int32_t* out_count);
/* Object `index` of an export (its pointers live as long as the export). */
LUCENT_API LucentStatus lucent_export_object(const LucentExport* exp, int32_t index, LucentExportObject* out_object);
/* The number of warnings (what could not be mapped exactly). */
LUCENT_API LucentStatus lucent_export_warning_count(const LucentExport* exp, int32_t* out_count);
/* Warning `index` (it lives as long as the export). */
LUCENT_API const char* lucent_export_warning(const LucentExport* exp, int32_t index);
/* The scene's camera, as a LucentCamera for the export's aspect: the 0.2 struct
 * (LUCENT_CAMERA_SIZE_0_2 bytes written, struct_size set to that). */
LUCENT_API LucentStatus lucent_export_camera(const LucentExport* exp, LucentCamera* out_camera);
/* The number of lights in an export (POV-Ray lights converted to physical ones). */
LUCENT_API LucentStatus lucent_export_light_count(const LucentExport* exp, int32_t* out_count);
/* Light `index` of an export. */
LUCENT_API LucentStatus lucent_export_light(const LucentExport* exp, int32_t index, LucentLight* out_light);
/* Releases an export (null is allowed). */
LUCENT_API void lucent_export_release(LucentExport* exp);

/* Creates a render of a snapshot of `scene` with `settings` (copied). Any thread. */
LUCENT_API LucentStatus lucent_render_create(const LucentScene* scene, const LucentRenderSettings* settings,
                                             LucentRender** out_render);
/* Sets the callback run after each pass (null clears it); before lucent_render_run. */
LUCENT_API LucentStatus lucent_render_set_pass_callback(LucentRender* render, LucentPassFn fn, void* user);
/* Renders (blocking); `progress` may be null. LUCENT_ERROR_CANCELLED after a cancel. */
LUCENT_API LucentStatus lucent_render_run(LucentRender* render, LucentProgressFn progress, void* user);
/* Asks a running (or the next) run to stop; it returns within about 100 ms. Any thread, any time. */
LUCENT_API LucentStatus lucent_render_cancel(LucentRender* render);
/* Polls a render from any thread, even while it runs: the fraction done (0..1), the samples per
 * pixel finished and whether run is in progress (any pointer may be null). */
LUCENT_API LucentStatus lucent_render_poll(const LucentRender* render, double* out_done, int32_t* out_samples,
                                           int32_t* out_running);
/* Copies the combined pixels (width * height * 4 floats, RGBA, row 0 at the bottom). Any thread,
 * even during a run: it gives the last finished pass (zeros before the first). */
LUCENT_API LucentStatus lucent_render_read_pixels(const LucentRender* render, float* rgba, size_t float_count);
/* Copies a pass (width * height * channels floats, row 0 at the bottom) after a run; the pass
 * must have been asked for in settings.passes (COMBINED is always there). */
LUCENT_API LucentStatus lucent_render_read_pass(const LucentRender* render, int32_t pass, float* out,
                                                size_t float_count);
/* The number of floats per pixel of a pass (4, 1, 3, 3), or 0 for an unknown pass. Any thread. */
LUCENT_API int32_t lucent_pass_channels(int32_t pass);
/* Which integrator the last run used: "whitted", "path" or "" before a run. */
LUCENT_API const char* lucent_render_integrator(const LucentRender* render);
/* Releases a render (null is allowed); it must not be running. */
LUCENT_API void lucent_render_release(LucentRender* render);

#ifdef __cplusplus
}
#endif

#endif /* LUCENT_H */
