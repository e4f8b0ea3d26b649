// Plain-data description of the physically based side of a scene: the glTF
// 2.0 metallic-roughness material (with transmission, ior, volume and
// emissive strength), its image textures, physical lights in radiometric
// units and the environment. The glTF importer and the C ABI fill these; the
// scene builder makes them render-ready; only the path tracer uses them.
//
// Units: Lucent's radiometric units are Cycles' (so a Blender scene exported
// to glTF renders as Cycles renders it). Radiance is in W/(m^2 sr); a point
// or spot light has radiant intensity `intensity` W/sr (irradiance
// intensity/r^2 facing it); a directional light gives irradiance
// `intensity` W/m^2 on a surface facing it. The glTF importer converts
// glTF's photometric units (candela, lux) and documents how.
#pragma once

#include <string>
#include <vector>

#include "core/base/source_loc.h"
#include "core/desc/image_pixels.h"
#include "core/math/transform.h"
#include "core/math/types.h"

namespace lucent {

// A decoded image, values as stored, in the source's precision (8- and
// 16-bit integers stay integers and read as 0..1; no colour-space
// conversion). Row 0 is the top row (glTF's uv (0, 0) is the top-left
// corner). Copies share the pixel buffer (image_pixels.h).
struct ImageDesc {
  std::string name;  // file name or "data:" / "bufferView N" for embedded ones
  int width = 0, height = 0, channels = 0;
  ImagePixels pixels;  // width * height * channels, interleaved
  // Data, even in a colour slot: never decoded from sRGB (the C ABI's linear textures).
  bool linear = false;
  SourceLoc loc;
};

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };
enum class TextureFilter { Nearest, Linear };

// One texture slot of a material: an image, which uv set, glTF's sampler and
// KHR_texture_transform. `image` = -1: no texture in this slot.
struct TextureRef {
  int image = -1;    // index into SceneDesc::images
  int texcoord = 0;  // 0 = MeshDesc::uvs, 1 = MeshDesc::uvs1
  TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
  TextureFilter mag_filter = TextureFilter::Linear, min_filter = TextureFilter::Linear;
  // KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv.
  Vec2 offset{0.0, 0.0};
  double rotation = 0.0;  // radians
  Vec2 scale{1.0, 1.0};
  double strength = 1.0;  // normalTexture.scale or occlusionTexture.strength

  bool present() const { return image >= 0; }
};

// The glTF metallic-roughness material with KHR_materials_transmission,
// _ior, _volume and _emissive_strength. Colours are linear; textures marked
// sRGB are decoded from sRGB when sampled.
struct PbrMaterialDesc {
  Vec4 base_color{1.0};      // baseColorFactor (rgb linear, alpha)
  TextureRef base_color_tex;  // sRGB; rgba multiplies base_color
  double metallic = 1.0;
  double roughness = 1.0;          // perceptual roughness; alpha = roughness^2
  TextureRef metallic_roughness_tex;  // linear; roughness in G, metallic in B
  TextureRef normal_tex;              // tangent-space, strength = glTF scale
  TextureRef occlusion_tex;           // R; strength (unused by the path tracer's light transport)
  Color emissive{0.0};
  TextureRef emissive_tex;  // sRGB
  double emissive_strength = 1.0;
  // KHR_materials_specular specularFactor: scales the dielectric specular
  // layer (0: a pure Lambertian diffuse, as the analytic tests need).
  double specular = 1.0;
  enum class AlphaMode { Opaque, Mask, Blend };
  AlphaMode alpha_mode = AlphaMode::Opaque;
  double alpha_cutoff = 0.5;
  bool double_sided = false;
  double transmission = 0.0;
  TextureRef transmission_tex;  // R
  double ior = 1.5;
  // KHR_materials_volume: thickness_factor > 0 makes the mesh a volume
  // boundary; light inside is absorbed by attenuation_color over
  // attenuation_distance (Beer-Lambert).
  double thickness = 0.0;
  Color attenuation_color{1.0};
  double attenuation_distance = kInfinity;
  SourceLoc loc;

  Color emission() const { return emissive * emissive_strength; }
};

// A physical light (radiometric, Cycles' units; see the top of this file).
struct PhysicalLightDesc {
  // Rectangle and Disk are one-sided area lights (Blender's area lights):
  // centred at `position`, emitting radiance `intensity` W/(m^2 sr) towards
  // `direction`, with extent size.x along axis_u and size.y along
  // direction x axis_u (a Disk's size holds its two diameters: an ellipse).
  enum class Kind { Point, Spot, Directional, Rectangle, Disk };
  Kind kind = Kind::Point;
  Vec3 position{0.0};
  Vec3 direction{0.0, 0.0, -1.0};  // spot and directional: where the light travels (unit)
  Color intensity{1.0};            // W/sr (point, spot) or W/m^2 (directional)
  double radius = 0.0;             // point/spot: a sphere light of this radius (soft shadows)
  double inner_cone = 0.0;         // spot, radians: full intensity inside
  double outer_cone = kPi / 4.0;   // spot, radians: zero outside (glTF's smooth falloff between)
  double angle = 0.0;              // directional: angular diameter, radians (0 = sharp)
  Vec3 axis_u{1.0, 0.0, 0.0};      // rectangle, disk: unit, perpendicular to direction
  Vec2 size{1.0, 1.0};             // rectangle, disk: extents (diameters) in metres
  // Spot edge: glTF's (a^2 with a linear in cos between the cones) or
  // Cycles 3.4's (cos to the axis times smoothstep(a)), which Blender scenes use.
  enum class SpotFalloff { Gltf, Cycles };
  SpotFalloff spot_falloff = SpotFalloff::Gltf;
  // Rectangle and disk lights: whether camera rays see them (Blender's
  // visible_camera; Cycles hides lights from the camera unless it is set).
  bool visible_to_camera = true;
  std::string name;
  SourceLoc loc;
};

// Light from infinitely far away: `color` * `strength`, times the
// equirectangular `image` when there is one (linear radiance).
// The mapping is Blender's equirectangular world texture seen through the
// glTF exporter's axis change (Blender (x, y, z) = Lucent (x, -z, y)), so a
// Cycles world lines up: a world direction d (unit, after the inverse of
// `transform`) reads the image at u = 0.5 + atan2(d.z, d.x) / (2 pi),
// v = 0.5 - asin(d.y) / pi, with v = 0 the top row.
struct EnvironmentDesc {
  Color color{1.0};
  double strength = 1.0;
  int image = -1;       // index into SceneDesc::images (linear, e.g. an .hdr or .exr)
  Transform transform;  // map space to world
  SourceLoc loc;
};

}  // namespace lucent
