// The values an SDL identifier can hold: numbers, vectors, colours, strings,
// and declared scene items (objects, textures, pigments, finishes, interiors,
// cameras, lights), arrays and macros; plus the parse tree of objects whose
// textures still follow later transforms.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/desc/pov_camera.h"
#include "core/desc/scene_desc.h"
#include "importers/pov/pov_function.h"
#include "importers/pov/pov_lexer.h"

namespace lucent::pov {

// One object as parsed: its shape (CSG children are held in `children`, not
// in the CsgDesc), its own texture and interior (empty: inherit), its
// transform, and for meshes the shared mesh data (shared so that declared
// meshes placed many times become one MeshDesc).
struct PovObject {
  ObjectDesc desc;
  std::optional<MaterialDesc> material;
  std::vector<PovObject> children;
  std::shared_ptr<MeshDesc> mesh;
  // Mesh: each triangle's own texture, or null. Triangles that share a
  // texture_list entry share one pointer, so they become one material (one
  // interior for refraction) and each transform is applied to it once.
  std::vector<std::shared_ptr<MaterialDesc>> triangle_materials;
  bool skipped = false;  // an unsupported shape, parsed and left out
  bool textured = false;  // a texture, pigment, normal, finish or material was given
  // clipped_by and bounded_by objects, placed in the object's parent frame
  // (later transforms of the object move them too). bounded_by is kept only
  // for clipped_by { bounded_by }: otherwise POV-Ray uses it to speed up.
  // Lights carried by the object (light_source inside CSG, object { Light }):
  // they move with its transforms and join the scene where it is placed.
  std::vector<LightDesc> lights;
  std::vector<PovObject> clip;
  std::vector<PovObject> bound;
};

struct Value;
struct PovArray {
  std::vector<int> dims;
  std::vector<std::shared_ptr<Value>> items;  // null: not yet assigned
};

struct MacroDef {
  std::string name;
  std::vector<std::string> params;
  std::vector<bool> optional;  // per parameter: declared `optional` (may be left out)
  std::shared_ptr<const TokenList> tokens;
  size_t body_begin = 0, body_end = 0;  // body tokens, up to the #end
  SourceLoc loc;
};

struct Value {
  enum class Kind {
    Float, Vector, Color, String, Object, Texture, Pigment, Finish, Interior,
    Camera, Light, Array, Macro, Transform, Function, ColorMap, Normal, SkySphere, Fog, Spline
  };
  Kind kind = Kind::Float;
  int terms = 1;  // Float 1, Vector 2-5, Color 5
  std::array<double, 5> v{0.0, 0.0, 0.0, 0.0, 0.0};
  std::string str;
  std::shared_ptr<const PovObject> object;
  std::shared_ptr<const MaterialDesc> texture;
  std::shared_ptr<const PigmentDesc> pigment;  // also a ColorMap's entries, in its map
  std::shared_ptr<const FinishDesc> finish;
  std::shared_ptr<NormalDesc> normal;  // shared: never modified in place
  std::shared_ptr<const InteriorDesc> interior;
  std::shared_ptr<const PovCameraParams> camera;
  std::shared_ptr<const LightDesc> light;  // a looks_like object rides in `object`
  std::shared_ptr<const SkySphereDesc> sky_sphere;
  std::shared_ptr<const FogDesc> fog;
  std::shared_ptr<PovArray> array;
  std::shared_ptr<const MacroDef> macro;
  std::shared_ptr<const Transform> transform;
  std::shared_ptr<const FunctionDef> function;
  std::shared_ptr<const SplineDef> spline;

  bool numeric() const { return kind == Kind::Float || kind == Kind::Vector || kind == Kind::Color; }
  // A number, or an array of numbers (whose elements start expressions).
  bool numeric_or_numeric_array() const;
  static Value number(double x) {
    Value r;
    r.v[0] = x;
    return r;
  }
  static Value vector(const Vec3& p) {
    Value r;
    r.kind = Kind::Vector;
    r.terms = 3;
    r.v = {p.x, p.y, p.z, 0.0, 0.0};
    return r;
  }
  static Value color(double r, double g, double b, double f = 0.0, double t = 0.0) {
    Value c;
    c.kind = Kind::Color;
    c.terms = 5;
    c.v = {r, g, b, f, t};
    return c;
  }
  static Value string(std::string s) {
    Value r;
    r.kind = Kind::String;
    r.str = std::move(s);
    return r;
  }
  Vec3 vec3() const { return terms == 1 ? Vec3(v[0]) : Vec3(v[0], v[1], v[2]); }
};

// The name of a value's kind, for error messages ("expected a float, found a string").
const char* kind_name(Value::Kind k);

}  // namespace lucent::pov
