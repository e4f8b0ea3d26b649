/* lucent.h: Lucent's C ABI (pure C99). Hosts such as the Blender addon load
 * liblucent.so.N (N = LUCENT_VERSION_MAJOR) and call only these functions.
 * Every call returns a status; no C++ exception ever crosses this boundary.
 * Threading: every function may be called from any thread; a scene may be
 * used by several renders at once (a render takes a snapshot when it is
 * created; later edits of the scene do not reach it, and edits of one scene
 * must come from one thread at a time); one render
 * handle is used by one thread at a time, except lucent_render_cancel, which
 * any thread may call at any time. Pixels are linear float RGBA, row 0 at the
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
#define LUCENT_VERSION_MINOR 1
#define LUCENT_VERSION_PATCH 0
/* The version as one number: major * 10000 + minor * 100 + patch. */
#define LUCENT_VERSION (LUCENT_VERSION_MAJOR * 10000 + LUCENT_VERSION_MINOR * 100 + LUCENT_VERSION_PATCH)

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

/* Opaque handles. */
typedef struct LucentScene LucentScene;   /* a loaded, immutable scene */
typedef struct LucentRender LucentRender; /* one render of a scene and its pixels */

/* Render settings; fill with lucent_render_settings_init, then change fields. */
typedef struct LucentRenderSettings {
  uint32_t struct_size;        /* sizeof(LucentRenderSettings), set by init (ABI growth) */
  int32_t width, height;       /* image size in pixels (1..65536) */
  int32_t samples;             /* path tracer samples per pixel (1..16777216) */
  int32_t integrator;          /* a LucentIntegrator */
  int32_t max_bounces;         /* path depth limits (0..1024), Cycles' defaults */
  int32_t max_diffuse, max_glossy, max_transmission, max_transparent;
  double clamp_indirect;       /* 0: off */
  int32_t threads;             /* 0: all cores */
  uint32_t seed;               /* sample seed: a render repeats for a seed */
  int32_t progressive;         /* non-zero: passes of 1, 1, 2, 4, ... samples */
} LucentRenderSettings;

/* Called now and then during lucent_render_run, from one of its worker threads
 * (one call at a time): `done` is 0..1; `samples` the path tracer's samples per
 * pixel finished so far. */
typedef void (*LucentProgressFn)(void* user, double done, int32_t samples);

/* A physically based (glTF metallic-roughness) material; colours linear. */
typedef struct LucentPbrMaterial {
  float base_color[4];   /* rgba */
  float metallic, roughness;
  float emission[3];     /* emitted radiance colour */
  float emission_strength;
  float transmission, ior;
  int32_t double_sided;  /* non-zero: both faces render */
} LucentPbrMaterial;

/* Light kinds of lucent_scene_add_light (Cycles' units: W/sr, W/m^2). */
typedef enum LucentLightKind {
  LUCENT_LIGHT_POINT = 0,       /* position, intensity (W/sr), radius */
  LUCENT_LIGHT_SPOT = 1,        /* also direction, inner/outer cone angles (radians) */
  LUCENT_LIGHT_DIRECTIONAL = 2  /* direction, intensity (W/m^2), angle (radians) */
} LucentLightKind;

typedef struct LucentLight {
  int32_t kind;            /* a LucentLightKind */
  float position[3];
  float direction[3];      /* where the light travels */
  float intensity[3];
  float radius, angle, inner_cone, outer_cone;
} LucentLight;

/* The library's version (LUCENT_VERSION of the build); hosts check it first. */
LUCENT_API uint32_t lucent_version(void);
/* The message of the calling thread's last failed call ("" if none). */
LUCENT_API const char* lucent_last_error(void);

/* Fills `settings` with the defaults (320x240, 64 samples, auto). */
LUCENT_API LucentStatus lucent_render_settings_init(LucentRenderSettings* settings);

/* Loads a .pov or .gltf/.glb scene; image_width/height size the default camera. */
LUCENT_API LucentStatus lucent_scene_load_file(const char* path, int32_t image_width, int32_t image_height,
                                    LucentScene** out_scene);
/* Creates an empty scene to fill with the calls below (Y up, metres). */
LUCENT_API LucentStatus lucent_scene_create(LucentScene** out_scene);
/* Perspective camera at `position` looking along `forward` with `up`, vertical field
 * of view `yfov` (radians) and aspect width/height. */
LUCENT_API LucentStatus lucent_scene_set_camera(LucentScene* scene, const float position[3], const float forward[3],
                                     const float up[3], float yfov, float aspect);
/* Adds a material; its index (0, 1, ...) goes to *out_index. */
LUCENT_API LucentStatus lucent_scene_add_material(LucentScene* scene, const LucentPbrMaterial* material,
                                       int32_t* out_index);
/* Adds a triangle mesh, copied from the caller's arrays: `vertex_count` positions (xyz),
 * optional normals (xyz, or null), optional uvs (uv with v = 0 at the image's bottom,
 * Blender's convention; or null), `triangle_count` * 3 indices, and optional
 * per-triangle material indices (or null: the instance's material 0). */
LUCENT_API LucentStatus lucent_scene_add_mesh(LucentScene* scene, const float* positions, const float* normals,
                                   const float* uvs, size_t vertex_count, const uint32_t* indices,
                                   const int32_t* materials, size_t triangle_count, int32_t* out_mesh);
/* Places mesh `mesh` (once stored, placed any number of times) with a column-major
 * 4x4 object-to-world matrix; needs at least one material (material 0 by default). */
LUCENT_API LucentStatus lucent_scene_add_instance(LucentScene* scene, int32_t mesh, const float matrix[16]);
/* Adds a light. */
LUCENT_API LucentStatus lucent_scene_add_light(LucentScene* scene, const LucentLight* light);
/* Sets the world: a constant radiance colour times strength. */
LUCENT_API LucentStatus lucent_scene_set_world(LucentScene* scene, const float color[3], float strength);
/* Releases a scene (null is allowed); renders still using it keep it alive. */
LUCENT_API void lucent_scene_release(LucentScene* scene);

/* Creates a render of `scene` with `settings` (copied). */
LUCENT_API LucentStatus lucent_render_create(const LucentScene* scene, const LucentRenderSettings* settings,
                                  LucentRender** out_render);
/* Renders (blocking); `progress` may be null. LUCENT_ERROR_CANCELLED after a cancel. */
LUCENT_API LucentStatus lucent_render_run(LucentRender* render, LucentProgressFn progress, void* user);
/* Asks a running (or the next) run to stop; it returns within about 100 ms. */
LUCENT_API LucentStatus lucent_render_cancel(LucentRender* render);
/* Copies the pixels (width * height * 4 floats, RGBA, row 0 at the bottom). */
LUCENT_API LucentStatus lucent_render_read_pixels(const LucentRender* render, float* rgba, size_t float_count);
/* Which integrator the last run used: "whitted", "path" or "" before a run. */
LUCENT_API const char* lucent_render_integrator(const LucentRender* render);
/* Releases a render (null is allowed). */
LUCENT_API void lucent_render_release(LucentRender* render);

#ifdef __cplusplus
}
#endif

#endif /* LUCENT_H */
