// The SDL scene statements (camera, light_source, global_settings,
// background, objects), the right-hand sides of #declare, the flattening of
// the parse tree into SceneDesc, and the importer's entry points.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

Value Parser::parse_rvalue() {
  Token t = peek();
  Value v;
  if (t.kind != TokenKind::Ident) return parse_expression();
  const std::string& k = t.text;
  if (is_object_start(t)) {
    next();
    v.kind = Value::Kind::Object;
    v.object = std::make_shared<PovObject>(parse_object(t));
  } else if (k == "texture") {
    next();
    v.kind = Value::Kind::Texture;
    v.texture = std::make_shared<MaterialDesc>(parse_layered_textures(parse_texture(default_material_)));
  } else if (k == "material") {
    next();
    v.kind = Value::Kind::Texture;
    v.texture = std::make_shared<MaterialDesc>(parse_material(default_material_));
  } else if (k == "pigment") {
    next();
    v.kind = Value::Kind::Pigment;
    v.pigment = std::make_shared<PigmentDesc>(parse_pigment(default_material_.pigment));
  } else if (k == "finish") {
    next();
    v.kind = Value::Kind::Finish;
    v.finish = std::make_shared<FinishDesc>(parse_finish(default_material_.finish));
  } else if (k == "interior") {
    next();
    v.kind = Value::Kind::Interior;
    v.interior = std::make_shared<InteriorDesc>(parse_interior(InteriorDesc{}));
  } else if (k == "camera") {
    next();
    v.kind = Value::Kind::Camera;
    v.camera = std::make_shared<PovCameraParams>(parse_camera(PovCameraParams{}));
  } else if (k == "light_source") {
    next();
    v.kind = Value::Kind::Light;
    std::optional<PovObject> looks_like;
    v.light = std::make_shared<LightDesc>(parse_light(t.loc, nullptr, &looks_like));
    if (looks_like) v.object = std::make_shared<PovObject>(std::move(*looks_like));
  } else if (k == "transform") {
    next();
    Transform tr;
    try_transform(t, tr);
    v.kind = Value::Kind::Transform;
    v.transform = std::make_shared<Transform>(tr);
  } else if (k == "array") {
    next();
    v = parse_array_decl(t.loc);
  } else if (k == "function") {
    next();
    v = parse_function_decl(t);
  } else if (k == "spline") {
    next();
    v = parse_spline_decl(t);
  } else if (k == "color_map" || k == "colour_map") {
    next();
    auto holder = std::make_shared<PigmentDesc>();
    holder->map = parse_color_map();
    v.kind = Value::Kind::ColorMap;
    v.pigment = holder;
  } else if (k == "sky_sphere") {
    next();
    v.kind = Value::Kind::SkySphere;
    v.sky_sphere = std::make_shared<SkySphereDesc>(parse_sky_sphere(t.loc));
  } else if (k == "fog") {
    next();
    v.kind = Value::Kind::Fog;
    v.fog = std::make_shared<FogDesc>(parse_fog(t.loc));
  } else if (k == "normal") {
    next();
    v.kind = Value::Kind::Normal;
    v.normal = parse_normal(nullptr);
  } else if (k == "pigment_map" ||
             k == "normal_map" || k == "slope_map" || k == "texture_map" || k == "density_map" ||
             k == "density" || k == "media" || k == "rainbow" ||
             k == "photons" || k == "radiosity" || k == "material_map") {
    next();
    unsupported(t.loc, "declared " + k);
    skip_block_after(t);
    v = Value::number(0.0);
  } else {
    return parse_expression();
  }
  return v;
}

PovCameraParams Parser::parse_camera(const PovCameraParams& base) {
  Token open = expect_sym("{", "after camera");
  PovCameraParams c = base;
  c.loc = open.loc;
  if (auto v = take_declared(Value::Kind::Camera)) c = *v->camera;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return c;
    Transform step;
    if (try_transform(t, step)) {
      c.transform = c.transform.then(step);
      continue;
    }
    const std::string& k = t.text;
    if (k == "perspective") c.orthographic = false;
    else if (k == "orthographic") c.orthographic = true;
    else if (k == "location") c.location = parse_vector();
    else if (k == "right") c.right = parse_vector();
    else if (k == "up") c.up = parse_vector();
    else if (k == "direction") c.direction = parse_vector();
    else if (k == "sky") c.sky = parse_vector();
    else if (k == "look_at") c.look_at = parse_vector();
    else if (k == "angle") {
      // The value is optional (Blender's exporter writes a bare `angle` for
      // orthographic cameras); without one the angle stays as it was.
      if (starts_float(peek_raw())) c.angle = parse_float();
    }
    else if (k == "fisheye" || k == "ultra_wide_angle" || k == "omnimax" || k == "panoramic" ||
             k == "spherical" || k == "cylinder") {
      unsupported(t.loc, "camera type " + k);
      if (k == "cylinder") parse_float();
    } else if (k == "focal_point" || k == "aperture" || k == "blur_samples" || k == "confidence" ||
               k == "variance") {
      unsupported(t.loc, "focal blur");
      Value v = parse_expression();
      if (k == "blur_samples" && accept_sym(",")) parse_expression();
    } else if (k == "normal") {
      unsupported(t.loc, "camera normal");
      skip_block_after(t);
    } else {
      fail(t.loc, "unexpected '" + k + "' in camera");
    }
  }
}

void transform_light(LightDesc& l, const Transform& t) {
  // Axes move as directions (POV-Ray's Transform_Light_Source).
  l.position = t.point(l.position);
  l.point_at = t.point(l.point_at);
  l.axis1 = t.vector(l.axis1);
  l.axis2 = t.vector(l.axis2);
}

void Parser::collect_lights(PovObject& o) {
  for (LightDesc& l : o.lights) scene_.lights.push_back(std::move(l));
  o.lights.clear();
  for (PovObject& c : o.children) collect_lights(c);
}

LightDesc Parser::parse_light(const SourceLoc& loc, const LightDesc* base,
                              std::optional<PovObject>* looks_like) {
  expect_sym("{", "after light_source");
  LightDesc l = base ? *base : LightDesc{};
  l.loc = loc;
  std::optional<PovObject> ll;
  bool declared = false;
  if (auto v = take_declared(Value::Kind::Light)) {
    l = *v->light;
    if (v->object) ll = copy_declared_object(*v->object, loc);
    declared = true;
  } else {
    l.position = parse_vector();
    accept_sym(",");
    l.color = parse_color().rgb;
  }
  for (;;) {
    Token t = next();
    if (t.sym("}")) break;
    Transform step;
    if (try_transform(t, step)) {
      transform_light(l, step);
      if (ll) apply_transform(*ll, step);
      continue;
    }
    if (declared && t.kind == TokenKind::Ident &&
        (t.text == "color" || t.text == "colour" || t.text.rfind("rgb", 0) == 0 ||
         t.text.rfind("srgb", 0) == 0)) {
      // POV-Ray reads a declared light's modifiers as an object's: a colour
      // there is a "quick colour" and ignored, with a warning.
      unget(t);
      parse_color();
      warn(t.loc, "a colour after a declared light_source is ignored (as POV-Ray does)");
      continue;
    }
    if (!try_light_item(l, t, ll)) fail(t.loc, "unexpected '" + t.text + "' in light_source");
  }
  if (l.circular && l.area && (l.size1 <= 1 || l.size2 <= 1))
    fail(loc, "a circular area_light must have more than 1 point per axis");
  if (ll) {
    if (looks_like) *looks_like = std::move(ll);
    else if (!ll->skipped) objects_.push_back(std::move(*ll));
  }
  return l;
}

void Parser::parse_global_settings() {
  Token open = expect_sym("{", "after global_settings");
  scene_.globals.loc = open.loc;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return;
    const std::string& k = t.text;
    if (k == "assumed_gamma") {
      double gamma = parse_float();
      if (gamma_seen_) warn(t.loc, "new instance of assumed_gamma ignored");
      else scene_.globals.assumed_gamma = gamma;
      gamma_seen_ = true;
    } else if (k == "max_trace_level") {
      double level = parse_float();
      if (level > kMaxTraceLevelLimit) {
        warn(t.loc, "Maximum max_trace_level is " + std::to_string(kMaxTraceLevelLimit) + " but " +
                        std::to_string(long(level)) + " was specified: using max_trace_level " +
                        std::to_string(kMaxTraceLevelLimit) + " (as POV-Ray does)");
        level = kMaxTraceLevelLimit;
      }
      scene_.globals.max_trace_level = int(level);
    } else if (k == "adc_bailout") {
      scene_.globals.adc_bailout = parse_float();
    } else if (k == "ambient_light") {
      scene_.globals.ambient_light = parse_color().rgb;
    } else if (k == "radiosity") {
      parse_radiosity_settings(t);
    } else if (k == "photons" || k == "subsurface") {
      unsupported(t.loc, k);
      skip_block_after(t);
    } else if (k == "charset") {
      next();
    } else if (k == "number_of_waves" || k == "noise_generator" || k == "max_intersections" ||
               k == "mm_per_unit" || k == "hf_gray_16" || k == "irid_wavelength") {
      if (k == "number_of_waves") number_of_waves_ = parse_int();
      else if (k == "noise_generator") scene_.globals.noise_generator = parse_int();
      else if (k == "irid_wavelength") parse_color();
      else if (k == "hf_gray_16") parse_bool_optional(true);
      else parse_float();
    } else {
      fail(t.loc, "unexpected '" + k + "' in global_settings");
    }
  }
}

void Parser::parse_background() {
  expect_sym("{", "after background");
  scene_.globals.background = parse_color();
  expect_sym("}", "after the background colour");
}

void Parser::parse_statement(const Token& t) {
  if (t.sym(";")) return;
  if (t.ident("camera")) {
    PovCameraParams p = parse_camera(PovCameraParams{});
    p.loc = t.loc;
    scene_.camera = resolve_pov_camera(p);
    scene_.camera.loc = t.loc;
    camera_seen_ = true;
  } else if (t.ident("light_source")) {
    scene_.lights.push_back(parse_light(t.loc, nullptr, nullptr));
  } else if (t.ident("global_settings")) {
    parse_global_settings();
  } else if (t.ident("default")) {
    directive_default(t);  // the old form of #default, still valid in 3.7
  } else if (t.ident("background")) {
    parse_background();
  } else if (is_object_start(t)) {
    PovObject o = parse_object(t);
    collect_lights(o);
    if (!o.skipped) objects_.push_back(std::move(o));
  } else if (t.ident("sky_sphere")) {
    if (!scene_.sky_sphere.empty()) warn(t.loc, "only one sky_sphere allowed (the last one is used)");
    scene_.sky_sphere.assign(1, parse_sky_sphere(t.loc));
  } else if (t.ident("fog")) {
    scene_.fogs.push_back(parse_fog(t.loc));
  } else if (t.ident("rainbow") || t.ident("media") ||
             t.ident("photons") || t.ident("radiosity")) {
    unsupported(t.loc, t.text);
    skip_block_after(t);
  } else if (t.kind == TokenKind::Ident && lookup(t.text)) {
    fail(t.loc, "'" + t.text + "' (a " + kind_name(lookup(t.text)->kind) +
                    ") cannot stand alone here; place objects with object { " + t.text + " }");
  } else if (t.kind == TokenKind::Ident && !is_keyword(t.text)) {
    fail(t.loc, "undeclared identifier '" + t.text + "'");
  } else {
    fail(t.loc, "expected an object, camera, light_source, background or global_settings, found '" +
                    t.text + "'");
  }
}

ObjectDesc Parser::flatten(const PovObject& o, std::map<const MeshDesc*, int>& meshes, SceneDesc& into) {
  ObjectDesc d = o.desc;
  d.material = o.material ? into.add_material(*o.material) : -1;
  if (o.mesh) {
    auto it = meshes.find(o.mesh.get());
    int index;
    if (it == meshes.end()) {
      MeshDesc m = *o.mesh;
      m.name = o.desc.name;
      bool any = false;
      for (const auto& tm : o.triangle_materials) any = any || tm != nullptr;
      // A texture has no interior in POV-Ray: every triangle refracts with
      // the mesh object's interior. One material per distinct texture.
      const InteriorDesc& interior = (o.material ? *o.material : default_material_).interior;
      std::map<const MaterialDesc*, int> added;
      if (any)
        for (const auto& tm : o.triangle_materials) {
          if (!tm) {
            m.triangle_materials.push_back(-1);
            continue;
          }
          auto [at, fresh] = added.emplace(tm.get(), 0);
          if (fresh) {
            MaterialDesc with_interior = *tm;
            with_interior.interior = interior;
            at->second = into.add_material(std::move(with_interior));
          }
          m.triangle_materials.push_back(at->second);
        }
      into.meshes.push_back(std::move(m));
      index = int(into.meshes.size()) - 1;
      meshes[o.mesh.get()] = index;
    } else {
      index = it->second;
    }
    d.shape = MeshRefDesc{index};
  } else if (auto* csg = std::get_if<CsgDesc>(&d.shape)) {
    csg->children.clear();
    for (const PovObject& c : o.children) csg->children.push_back(flatten(c, meshes, into));
  }
  if (!o.clip.empty() && o.mesh) {
    unsupported(o.desc.loc, "clipped_by on a mesh");
  } else {
    for (const PovObject& c : o.clip) {
      if (c.mesh) {
        unsupported(c.desc.loc, "a mesh in clipped_by");
        continue;
      }
      d.clipped_by.push_back(flatten(c, meshes, into));
    }
  }
  return d;
}

SceneDesc Parser::finish_scene() {
  // POV-Ray 3.7: a scene that ends with #version < 3.7 and never set
  // assumed_gamma gets no gamma handling at all.
  if (!gamma_seen_ && version_ < 3.7 - 1e-9) scene_.globals.gamma_off = true;
  scene_.globals.language_version = version_;
  if (!camera_seen_) scene_.camera = resolve_pov_camera(PovCameraParams{});
  scene_.default_material = default_material_;
  std::map<const MeshDesc*, int> meshes;
  for (const PovObject& o : objects_) scene_.objects.push_back(flatten(o, meshes, scene_));
  if (number_of_waves_ != 10) {
    for (MaterialDesc& m : scene_.materials) set_number_of_waves(m, number_of_waves_);
    set_number_of_waves(scene_.default_material, number_of_waves_);
  }
  return std::move(scene_);
}

SceneDesc Parser::parse_text(const std::string& text, const std::string& name) {
  scene_.source = name;
  for (const auto& [key, value] : opts_.declares) {
    char* end = nullptr;
    double x = std::strtod(value.c_str(), &end);
    bool number = !value.empty() && end && *end == '\0';
    declare(key, number ? Value::number(x) : Value::string(value), false, SourceLoc{"<declare>", 0, 0});
  }
  push_text(text, name);
  try {
    for (;;) {
      Token t = next();
      if (t.kind == TokenKind::End) break;
      parse_statement(t);
    }
  } catch (const Error& e) {
    // Name the macro calls and #includes that led to the error.
    if (chain_added_ || sources_.size() < 2) throw;
    chain_added_ = true;
    throw with_chain(e, call_chain());
  }
  return finish_scene();
}

SceneDesc Parser::parse_file(const std::string& path) {
  note_read_file(path);
  std::ifstream probe(path);
  if (!probe) throw Error("cannot open scene '" + path + "'");
  std::stringstream ss;
  ss << probe.rdbuf();
  return parse_text(ss.str(), path);
}

}  // namespace lucent::pov

namespace lucent {

SceneDesc load_pov_scene(const std::string& path, const PovOptions& opts) {
  pov::Parser p(opts);
  return p.parse_file(path);
}

SceneDesc load_pov_string(const std::string& text, const std::string& name, const PovOptions& opts) {
  pov::Parser p(opts);
  return p.parse_text(text, name);
}

}  // namespace lucent
