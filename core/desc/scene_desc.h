// SceneDesc: the neutral, plain-data scene that every importer (POV-Ray SDL,
// glTF) and the C ABI write, and that the scene builder turns into a
// render-ready Scene. Nothing here knows about Embree, integrators or films.
// Everything an importer can get wrong carries a SourceLoc.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/base/source_loc.h"
#include "core/math/transform.h"
#include "core/math/types.h"
#include "core/desc/material_desc.h"
#include "core/desc/pbr_desc.h"
#include "core/desc/shape_desc.h"

namespace lucent {

// ---- Camera ---------------------------------------------------------------
// The resolved POV-Ray camera vectors (after look_at, angle and sky).
struct CameraDesc {
  enum class Kind { Perspective, Orthographic };
  Kind kind = Kind::Perspective;
  Vec3 location{0.0, 0.0, 0.0};
  Vec3 direction{0.0, 0.0, 1.0};
  Vec3 right{1.33, 0.0, 0.0};
  Vec3 up{0.0, 1.0, 0.0};
  // Film-plane shift in units of the film's width and height (x0 += shift.x,
  // y0 += shift.y in camera.h's terms): Blender's lens shift.
  Vec2 shift{0.0, 0.0};
  // Camera rays see only hits between the planes clip_start and clip_end
  // ahead along the forward axis (Blender's clipping).
  double clip_start = 0.0;
  double clip_end = kInfinity;
  // Thin lens (perspective only): aperture radius in world units (0 = pinhole)
  // and the distance along `direction` of the plane in focus.
  double aperture_radius = 0.0;
  double focus_distance = 1.0;
  SourceLoc loc;
};

// ---- Lights ---------------------------------------------------------------
struct LightDesc {
  enum class Kind { Point, Spot, Parallel };
  Kind kind = Kind::Point;
  Vec3 position{0.0};
  Color color{1.0};
  Vec3 point_at{0.0, 0.0, 1.0};  // spot axis target; parallel: light travels position -> point_at
  double radius = 30.0;          // spot: full-intensity cone half-angle, degrees
  double falloff = 45.0;         // spot: zero-intensity cone half-angle, degrees
  double tightness = 0.0;        // spot: cos^tightness
  double fade_distance = 0.0;    // 0 = no distance attenuation
  double fade_power = 0.0;
  bool shadowless = false;
  // area_light <axis1>, <axis2>, size1, size2 (POV-Ray's grid of point lights).
  bool area = false;
  Vec3 axis1{0.0, 0.0, 1.0};
  Vec3 axis2{0.0, 1.0, 0.0};
  int size1 = 0, size2 = 0;
  int adaptive = 100;  // POV-Ray's default: subdivide all the way down
  bool jitter = false;
  bool circular = false;
  bool orient = false;
  bool area_illumination = false;
  SourceLoc loc;
};

// ---- Shapes ---------------------------------------------------------------
// A reference to SceneDesc::meshes; many objects may place one mesh (instancing).
struct MeshRefDesc { int mesh = -1; };

struct ObjectDesc;
struct CsgDesc {
  enum class Op { Union, Merge, Intersection, Difference };
  Op op = Op::Union;
  std::vector<ObjectDesc> children;
  // POV-Ray's split_union (on by default): a union's members enter the
  // scene's bounding hierarchy one by one. Off keeps the union one object.
  bool split_union = true;
};

using ShapeDesc = std::variant<SphereDesc, PlaneDesc, BoxDesc, CylinderDesc, ConeDesc, DiscDesc,
                               TorusDesc, TriangleDesc, SmoothTriangleDesc, MeshRefDesc, CsgDesc,
                               PolygonDesc, PrismDesc, LatheDesc, SorDesc, SuperellipsoidDesc,
                               BlobDesc, HeightFieldDesc, QuadricDesc>;

struct ObjectFlags {
  bool no_shadow = false;
  bool no_reflection = false;
  bool no_image = false;
  bool double_illuminate = false;
  bool hollow = false;
  bool no_radiosity = false;  // invisible to radiosity gather rays
};

struct ObjectDesc {
  std::string name;
  ShapeDesc shape;
  Transform transform;  // object space to parent (world for top-level objects)
  int material = -1;    // index into SceneDesc::materials; -1 = inherit (top level: default)
  bool inverse = false;
  ObjectFlags flags;
  // POV-Ray clipped_by: the object's surface is kept only inside all of
  // these. Each is placed like the object itself (its transform is to the
  // object's parent), so transforms after clipped_by move both.
  std::vector<ObjectDesc> clipped_by;
  SourceLoc loc;
};

// A triangle mesh with optional per-vertex normals and uvs, and optional
// per-triangle material indices (into SceneDesc::materials).
struct MeshDesc {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;     // empty, or one per position
  std::vector<Vec2> uvs;         // empty, or one per position (glTF TEXCOORD_0)
  std::vector<Vec2> uvs1;        // empty, or one per position (glTF TEXCOORD_1)
  std::vector<Vec4> tangents;    // empty, or one per position: xyz unit, w = +-1 bitangent sign
  std::vector<Vec4> colors;      // empty, or one per position: linear RGBA (glTF COLOR_0)
  std::vector<uint32_t> indices;  // 3 per triangle
  std::vector<int> triangle_materials;  // empty, or one per triangle
  SourceLoc loc;

  // The bytes its arrays hold (what a copy of it costs the memory budget).
  uint64_t bytes() const {
    return positions.size() * sizeof(Vec3) + normals.size() * sizeof(Vec3) +
           (uvs.size() + uvs1.size()) * sizeof(Vec2) + (tangents.size() + colors.size()) * sizeof(Vec4) +
           indices.size() * sizeof(uint32_t) + triangle_materials.size() * sizeof(int);
  }
  // "mesh 'name'" or "mesh N" for messages.
  std::string label(size_t index) const {
    return name.empty() ? "mesh " + std::to_string(index) : "mesh '" + name + "'";
  }
};

// ---- Atmosphere -----------------------------------------------------------
// sky_sphere: pigments evaluated on the ray direction (after the inverse of
// `transform`), the last one outermost.
struct SkySphereDesc {
  std::vector<PigmentDesc> pigments;
  Color emission{1.0};
  Transform transform;
  SourceLoc loc;
};

struct FogDesc {
  int type = 1;  // 1 constant, 2 ground
  double distance = 0.0;
  ColorFT color{};
  double offset = 0.0;  // fog_offset
  double alt = 0.0;     // fog_alt
  Vec3 up{0.0, 1.0, 0.0};  // unit
  bool turbulent = false;
  Vec3 turbulence{0.0};
  int octaves = 6;
  double omega = 0.5;
  double lambda = 2.0;
  double turb_depth = 0.5;
  SourceLoc loc;
};

// ---- Global settings ------------------------------------------------------
// global_settings { radiosity { } }: POV-Ray 3.7's keywords and defaults. Lucent
// replaces the irradiance cache by Monte Carlo gathering, so only enabled,
// recursion_limit, brightness, gray_threshold, max_sample, adc_bailout and
// normal change the render; the cache's tuning is kept for reference.
struct RadiositySettings {
  bool enabled = false;
  int count = 35, direction_pool = 1600;  // count N [, M]
  double error_bound = 1.8;
  int recursion_limit = 2;
  double brightness = 1.0;
  double gray_threshold = 0.0;
  double low_error_factor = 0.5;
  double minimum_reuse = 0.015, maximum_reuse = 0.2;
  int nearest_count = 5, nearest_count_pretrace = 0;  // nearest_count N [, M]
  double pretrace_start = 0.08, pretrace_end = 0.04;
  bool always_sample = false, normal = false, media = false, subsurface = false;
  double adc_bailout = 0.01;
  double max_sample = -1.0;  // <= 0: no limit on a gathered sample's brightness
  SourceLoc loc;
};

// POV-Ray 3.7's largest max_trace_level (it warns and uses 256 above it);
// the Whitted integrator recurses once per level, so this also bounds its stack.
constexpr int kMaxTraceLevelLimit = 256;

struct GlobalSettings {
  ColorFT background{};  // POV-Ray default: black
  int max_trace_level = 5;  // 1..kMaxTraceLevelLimit (the scene builder clamps)
  double adc_bailout = 1.0 / 255.0;
  Color ambient_light{1.0};
  double assumed_gamma = 1.0;
  // POV-Ray's legacy mode (#version < 3.7 and no assumed_gamma): working
  // values go to the file unchanged, with no gamma encoding at all.
  bool gamma_off = false;
  int noise_generator = 2;
  double language_version = 3.7;  // the scene's final #version (sky_sphere filtering differs before 3.7)
  RadiositySettings radiosity;
  SourceLoc loc;
};

struct SceneDesc {
  CameraDesc camera;
  std::vector<LightDesc> lights;
  std::vector<MaterialDesc> materials;
  std::vector<MeshDesc> meshes;
  std::vector<ObjectDesc> objects;
  MaterialDesc default_material;  // POV-Ray's #default texture
  GlobalSettings globals;
  std::vector<SkySphereDesc> sky_sphere;  // empty or one
  std::vector<FogDesc> fogs;
  // Physically based scenes (glTF, the C ABI): images for textures and the
  // environment, physical lights, and the environment (none: black).
  std::vector<ImageDesc> images;
  std::vector<PhysicalLightDesc> physical_lights;
  std::vector<EnvironmentDesc> environment;  // empty or one
  std::string source;  // the file it came from, or a description

  int add_material(MaterialDesc m) {
    materials.push_back(std::move(m));
    return static_cast<int>(materials.size()) - 1;
  }
};

}  // namespace lucent
