// SDL objects: the finite and infinite primitives, triangle meshes (mesh and
// mesh2), CSG, `object { Id }`, and the object modifiers (materials,
// transforms that textures follow, flags). Unsupported shapes are parsed,
// warned about once and left out.
#include <cmath>
#include <cstdio>
#include <map>

#include "core/base/error.h"
#include "core/base/limits.h"
#include "core/base/memory_budget.h"
#include "importers/pov/pov_keywords.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

// A count for a message: %g, since it may be far beyond any integer type
// (uint64_t(1e300) is undefined; found by make test-asan).
std::string format_count(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", n);
  return buf;
}


Vec3 unit_or(const Vec3& v, const Vec3& fallback) {
  double l = glm::length(v);
  return l > 0.0 ? v / l : fallback;
}

// What copying `o` allocates, as parse_object counts a node: each node with
// its material, lights and per-triangle material pointers (a mesh's arrays
// are shared, not copied). Stops adding once past `cap`, so that measuring a
// tree too big to copy costs no more than the copy the budget refuses.
uint64_t object_tree_bytes(const PovObject& o, uint64_t cap) {
  uint64_t bytes = sizeof(PovObject) + sizeof(MaterialDesc) + o.lights.size() * sizeof(LightDesc) +
                   o.triangle_materials.size() * sizeof(std::shared_ptr<MaterialDesc>);
  for (const std::vector<PovObject>* list : {&o.children, &o.clip, &o.bound})
    for (const PovObject& c : *list) {
      if (bytes > cap) return bytes;
      bytes += object_tree_bytes(c, cap - bytes);
    }
  return bytes;
}

}  // namespace

bool Parser::is_object_start(const Token& t) const {
  if (t.kind != TokenKind::Ident) return false;
  return has_role(t.text, kShape | kUnsupportedShape);
}

PovObject Parser::copy_declared_object(const PovObject& declared, const SourceLoc& loc) {
  account(object_tree_bytes(declared, opts_.max_scene_bytes), loc);
  return declared;
}

MaterialDesc& Parser::material_of(PovObject& o) {
  if (!o.material) o.material = default_material_;
  return *o.material;
}

void Parser::apply_transform(PovObject& o, const Transform& t) {
  o.desc.transform = o.desc.transform.then(t);
  std::function<void(PovObject&)> follow = [&](PovObject& n) {
    if (n.material) transform_material(*n.material, t);
    // Copy on write: a declared mesh's textures are shared with its copies, so
    // transform fresh copies (one per shared texture, keeping the sharing).
    std::map<const MaterialDesc*, std::shared_ptr<MaterialDesc>> moved;
    for (auto& m : n.triangle_materials) {
      if (!m) continue;
      auto [at, fresh] = moved.emplace(m.get(), nullptr);
      if (fresh) {
        at->second = std::make_shared<MaterialDesc>(*m);
        transform_material(*at->second, t);
      }
      m = at->second;
    }
    for (LightDesc& l : n.lights) transform_light(l, t);
    for (PovObject& c : n.children) follow(c);
  };
  follow(o);
  for (PovObject& c : o.clip) apply_transform(c, t);
  for (PovObject& c : o.bound) apply_transform(c, t);
}

PovObject Parser::parse_object(const Token& kw) {
  NestingGuard guard(*this, kw.loc);
  PovObject o;
  o.desc.loc = kw.loc;
  o.desc.name = kw.text;
  account(sizeof(PovObject) + sizeof(MaterialDesc), kw.loc);
  const std::string& k = kw.text;
  if (has_role(k, kUnsupportedShape)) {
    unsupported(kw.loc, "shape '" + k + "'");
    skip_block_after(kw);
    o.skipped = true;
    return o;
  }
  expect_sym("{", ("after " + k).c_str());
  if (k == "sphere") {
    SphereDesc s;
    s.center = parse_vector();
    accept_sym(",");
    s.radius = parse_float();
    o.desc.shape = s;
  } else if (k == "plane") {
    Token at = peek();
    Vec3 n = parse_vector();
    accept_sym(",");
    double d = parse_float();
    double len = glm::length(n);
    if (len == 0.0) fail(at.loc, "plane normal is zero");
    // POV-Ray: the plane lies `d` units along the normalised normal.
    o.desc.shape = PlaneDesc{n / len, d};
  } else if (k == "quadric") {
    QuadricDesc q;
    q.square = parse_vector();
    accept_sym(",");
    q.mixed = parse_vector();
    accept_sym(",");
    q.linear = parse_vector();
    accept_sym(",");
    Token at = peek();
    q.constant = parse_float();
    if (q.square == Vec3(0.0) && q.mixed == Vec3(0.0) && q.linear == Vec3(0.0))
      fail(at.loc, "quadric has no x, y or z terms");
    o.desc.shape = q;
  } else if (k == "box") {
    BoxDesc b;
    b.corner1 = parse_vector();
    accept_sym(",");
    b.corner2 = parse_vector();
    o.desc.shape = b;
  } else if (k == "cylinder") {
    CylinderDesc c;
    c.base = parse_vector();
    accept_sym(",");
    c.cap = parse_vector();
    accept_sym(",");
    c.radius = parse_float();
    o.desc.shape = c;
  } else if (k == "cone") {
    ConeDesc c;
    c.base = parse_vector();
    accept_sym(",");
    c.base_radius = parse_float();
    accept_sym(",");
    c.cap = parse_vector();
    accept_sym(",");
    c.cap_radius = parse_float();
    o.desc.shape = c;
  } else if (k == "disc") {
    DiscDesc d;
    d.center = parse_vector();
    accept_sym(",");
    Token at = peek();
    d.normal = parse_vector();
    if (glm::length(d.normal) == 0.0) fail(at.loc, "disc normal is zero");
    d.normal = glm::normalize(d.normal);
    accept_sym(",");
    d.radius = parse_float();
    if (accept_sym(",")) d.hole_radius = parse_float();
    o.desc.shape = d;
  } else if (k == "torus") {
    TorusDesc t;
    t.major = parse_float();
    accept_sym(",");
    t.minor = parse_float();
    o.desc.shape = t;
  } else if (k == "triangle") {
    TriangleDesc t;
    for (int i = 0; i < 3; ++i) {
      if (i) accept_sym(",");
      t.p[i] = parse_vector();
    }
    o.desc.shape = t;
  } else if (k == "smooth_triangle") {
    SmoothTriangleDesc t;
    for (int i = 0; i < 3; ++i) {
      if (i) accept_sym(",");
      t.p[i] = parse_vector();
      accept_sym(",");
      t.n[i] = unit_or(parse_vector(), Vec3(0, 1, 0));
    }
    o.desc.shape = t;
  } else if (k == "polygon") {
    parse_polygon_body(o);
  } else if (k == "prism") {
    parse_prism_body(o);
  } else if (k == "lathe") {
    parse_lathe_body(o);
  } else if (k == "sor") {
    parse_sor_body(o);
  } else if (k == "superellipsoid") {
    parse_superellipsoid_body(o);
  } else if (k == "blob") {
    parse_blob_body(o);
  } else if (k == "height_field") {
    parse_height_field_body(o);
  } else if (k == "mesh" || k == "mesh2") {
    if (k == "mesh") parse_mesh_body(o);
    else parse_mesh2_body(o);
    if (o.mesh)
      account(o.mesh->positions.size() * sizeof(Vec3) * 2 + o.mesh->indices.size() * sizeof(uint32_t) * 2 +
                  o.mesh->uvs.size() * sizeof(Vec2),
              kw.loc);
  } else if (k == "union" || k == "merge" || k == "intersection" || k == "difference") {
    CsgDesc c;
    c.op = k == "union"          ? CsgDesc::Op::Union
           : k == "merge"        ? CsgDesc::Op::Merge
           : k == "intersection" ? CsgDesc::Op::Intersection
                                 : CsgDesc::Op::Difference;
    o.desc.shape = c;
  } else if (k == "object") {
    Token id = next();
    Value held;
    const Value* v = id.kind == TokenKind::Ident ? lookup(id.text) : nullptr;
    if (v && v->kind == Value::Kind::Array) {
      held = parse_identifier_value(id);
      v = &held;
    }
    if (v && v->kind == Value::Kind::Object) {
      o = copy_declared_object(*v->object, id.loc);
    } else if (v && v->kind == Value::Kind::Light) {
      // POV-Ray places a declared light with object { } too.
      o.desc.shape = CsgDesc{};
      o.lights.push_back(*v->light);
    } else if (is_object_start(id)) {
      o = parse_object(id);
    } else {
      fail(id.loc, "expected a declared object in object { }, found '" + id.text + "'");
    }
    o.desc.loc = kw.loc;
  }
  parse_object_body(o, kw);
  if (std::holds_alternative<CsgDesc>(o.desc.shape) && o.children.empty() && !o.mesh) {
    if (o.lights.empty()) warn(kw.loc, k + " has no supported children; left out");
    o.skipped = true;  // its lights, if any, still join the scene
  }
  return o;
}

void Parser::parse_object_body(PovObject& o, const Token& kw) {
  bool csg = std::holds_alternative<CsgDesc>(o.desc.shape) && kw.text != "object";
  for (;;) {
    Token t = next();
    if (t.sym("}")) return;
    if (t.kind == TokenKind::End) fail(kw.loc, kw.text + " has no closing '}'");
    if (csg && is_object_start(t)) {
      PovObject child = parse_object(t);
      if (!child.skipped) o.children.push_back(std::move(child));
      else o.lights.insert(o.lights.end(), child.lights.begin(), child.lights.end());
      continue;
    }
    if (csg && t.ident("light_source")) {
      o.lights.push_back(parse_light(t.loc, nullptr, nullptr));
      continue;
    }
    if (!try_object_modifier(o, t))
      fail(t.loc, "unexpected '" + t.text + "' in " + kw.text);
  }
}

bool Parser::try_object_modifier(PovObject& o, const Token& t) {
  Transform step;
  if (try_transform(t, step)) {
    apply_transform(o, step);
    return true;
  }
  if (t.kind != TokenKind::Ident) return false;
  const std::string& k = t.text;
  if (k == "texture") {
    // A second texture on the object is layered on top of the first.
    MaterialDesc m = parse_texture(default_material_);
    if (o.textured && o.material) {
      layer_texture(*o.material, m, t.loc);
    } else {
      if (o.material) m.interior = o.material->interior;
      o.material = m;
    }
    o.textured = true;
  } else if (k == "pigment") {
    PigmentDesc& p = top_fields(material_of(o), t.loc).pigment;
    p = parse_pigment(p);
    o.textured = true;
  } else if (k == "finish") {
    FinishDesc& f = top_fields(material_of(o), t.loc).finish;
    f = parse_finish(f);
    o.textured = true;
  } else if (k == "normal") {
    std::shared_ptr<NormalDesc>& n = top_fields(material_of(o), t.loc).normal;
    n = parse_normal(n);
    o.textured = true;
  } else if (k == "interior") {
    MaterialDesc& m = material_of(o);
    m.interior = parse_interior(m.interior);
  } else if (k == "material") {
    o.material = parse_material(material_of(o));
    o.textured = true;
  } else if (k == "radiosity") {
    // An object's radiosity { importance } only tunes global radiosity, which
    // warns on its own where global_settings asks for it.
    skip_block_after(t);
  } else if (k == "photons" || k == "interior_texture") {
    unsupported(t.loc, k);
    skip_block_after(t);
  } else if (k == "bounded_by" || k == "clipped_by") {
    parse_clip_or_bound(o, t);
  } else if (k == "inverse") {
    o.desc.inverse = !o.desc.inverse;
  } else if (k == "no_shadow") {
    o.desc.flags.no_shadow = true;
  } else if (k == "no_reflection") {
    o.desc.flags.no_reflection = true;
  } else if (k == "no_image") {
    o.desc.flags.no_image = true;
  } else if (k == "double_illuminate") {
    o.desc.flags.double_illuminate = true;
  } else if (k == "hollow") {
    o.desc.flags.hollow = parse_bool_optional(true);
  } else if (k == "no_radiosity") {
    o.desc.flags.no_radiosity = parse_bool_optional(true);
  } else if (k == "sturm") {
    parse_bool_optional(true);
  } else if (k == "split_union") {
    bool split = parse_bool_optional(true);
    if (auto* csg = std::get_if<CsgDesc>(&o.desc.shape)) csg->split_union = split;
  } else if (k == "cutaway_textures" || k == "hierarchy") {
    parse_bool_optional(true);
  } else if (k == "open") {
    if (auto* c = std::get_if<CylinderDesc>(&o.desc.shape)) c->open = true;
    else if (auto* c2 = std::get_if<ConeDesc>(&o.desc.shape)) c2->open = true;
    else if (auto* c3 = std::get_if<PrismDesc>(&o.desc.shape)) c3->open = true;
    else if (auto* c4 = std::get_if<SorDesc>(&o.desc.shape)) c4->open = true;
    else fail(t.loc, "'open' applies only to cylinders, cones, prisms and sors");
  } else if (k == "smooth" && std::holds_alternative<HeightFieldDesc>(o.desc.shape)) {
    std::get<HeightFieldDesc>(o.desc.shape).smooth = true;
  } else if (k == "water_level" && std::holds_alternative<HeightFieldDesc>(o.desc.shape)) {
    std::get<HeightFieldDesc>(o.desc.shape).water_level = parse_float();
  } else if (k == "inside_vector") {
    parse_vector();
  } else {
    return false;
  }
  return true;
}

void Parser::parse_mesh_body(PovObject& o) {
  auto mesh = std::make_shared<MeshDesc>();
  mesh->loc = o.desc.loc;
  bool smooth = false;
  struct Tri {
    Vec3 p[3], n[3];
    bool smooth;
  };
  std::vector<Tri> tris;
  for (;;) {
    Token t = next();
    if (t.ident("triangle") || t.ident("smooth_triangle")) {
      Tri tri{};
      tri.smooth = t.text == "smooth_triangle";
      expect_sym("{", ("after " + t.text).c_str());
      for (int i = 0; i < 3; ++i) {
        if (i) accept_sym(",");
        tri.p[i] = parse_vector();
        if (tri.smooth) {
          accept_sym(",");
          tri.n[i] = unit_or(parse_normal_vector(), Vec3(0, 1, 0));
        }
      }
      std::shared_ptr<MaterialDesc> mat;
      for (;;) {
        Token m = next();
        if (m.sym("}")) break;
        if (m.ident("texture")) mat = std::make_shared<MaterialDesc>(parse_texture(default_material_));
        else fail(m.loc, "unexpected '" + m.text + "' in a mesh triangle");
      }
      smooth = smooth || tri.smooth;
      tris.push_back(tri);
      o.triangle_materials.push_back(mat);
      continue;
    }
    unget(t);
    break;
  }
  for (const Tri& tri : tris) {
    uint32_t base = uint32_t(mesh->positions.size());
    Vec3 face = unit_or(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]), Vec3(0, 1, 0));
    for (int i = 0; i < 3; ++i) {
      mesh->positions.push_back(tri.p[i]);
      if (smooth) mesh->normals.push_back(tri.smooth ? tri.n[i] : face);
    }
    mesh->indices.insert(mesh->indices.end(), {base, base + 1, base + 2});
  }
  if (tris.empty()) fail(o.desc.loc, "mesh has no triangles");
  o.mesh = mesh;
  o.desc.shape = MeshRefDesc{};
}

void Parser::parse_mesh2_body(PovObject& o) {
  std::vector<Vec3> verts, norms;
  std::vector<Vec2> uvs;
  std::vector<std::shared_ptr<MaterialDesc>> textures;
  std::vector<std::array<int, 3>> faces, normal_faces;
  std::vector<int> face_tex;
  auto read_list = [&](const Token& kw, auto&& read_one) {
    expect_sym("{", ("after " + kw.text).c_str());
    Token count_at = peek();
    double n = parse_float();
    if (!(n >= 0.0)) fail(count_at.loc, kw.text + ": the count must be a number >= 0");
    if (n > double(kMaxMeshElements))
      fail(count_at.loc, kw.text + ": count " + format_count(n) + " is more than the limit of " +
                             std::to_string(kMaxMeshElements) + " elements per mesh (kMaxMeshElements)");
    // Before reading: the list and the mesh made of it (about 48 bytes an entry).
    check_memory(uint64_t(n), 48, kw.text + " of " + std::to_string(uint64_t(n)) + " entries", count_at.loc);
    for (long i = 0; i < long(n); ++i) {
      accept_sym(",");  // POV-Ray lets the commas be left out
      read_one();
    }
    accept_sym(",");
    expect_sym("}", ("after the " + std::to_string(long(n)) + " entries of " + kw.text).c_str());
  };
  auto read_face = [&](std::vector<std::array<int, 3>>& out) {
    Token at = peek();
    Vec3 f = parse_vector();
    out.push_back({int_of(f.x, at.loc), int_of(f.y, at.loc), int_of(f.z, at.loc)});
  };
  for (;;) {
    Token t = next();
    if (t.ident("vertex_vectors")) {
      read_list(t, [&] { verts.push_back(parse_vector()); });
    } else if (t.ident("normal_vectors")) {
      read_list(t, [&] { norms.push_back(unit_or(parse_normal_vector(), Vec3(0, 1, 0))); });
    } else if (t.ident("uv_vectors")) {
      read_list(t, [&] {
        Vec3 v = parse_vector();
        uvs.push_back(Vec2(v.x, v.y));
      });
    } else if (t.ident("texture_list")) {
      read_list(t, [&] {
        Token k = next();
        if (!k.ident("texture")) fail(k.loc, "expected texture in texture_list");
        textures.push_back(std::make_shared<MaterialDesc>(parse_texture(default_material_)));
      });
    } else if (t.ident("face_indices")) {
      read_list(t, [&] {
        read_face(faces);
        int tex = -1;
        if (peek_raw().sym(",")) {
          // An optional texture index (or three) follows the face.
          Token comma = next();
          Token n = peek_raw();
          if (n.kind == TokenKind::Number || n.sym("(")) {
            tex = parse_int();
            for (int i = 0; i < 2 && peek_raw().sym(","); ++i) {
              Token c2 = next();
              if (peek_raw().sym("<")) {
                unget(c2);
                break;
              }
              parse_float();
            }
          } else {
            unget(comma);
          }
        }
        face_tex.push_back(tex);
      });
    } else if (t.ident("normal_indices")) {
      read_list(t, [&] { read_face(normal_faces); });
    } else if (t.ident("uv_indices")) {
      std::vector<std::array<int, 3>> ignored;
      read_list(t, [&] { read_face(ignored); });
    } else {
      unget(t);
      break;
    }
  }
  auto mesh = std::make_shared<MeshDesc>();
  mesh->loc = o.desc.loc;
  bool use_normals = !norms.empty();
  bool use_uvs = !uvs.empty() && uvs.size() == verts.size();
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto& face = faces[f];
    const auto& nf = normal_faces.empty() ? face : (f < normal_faces.size() ? normal_faces[f] : face);
    uint32_t base = uint32_t(mesh->positions.size());
    for (int i = 0; i < 3; ++i) {
      if (face[size_t(i)] < 0 || size_t(face[size_t(i)]) >= verts.size())
        fail(o.desc.loc, "mesh2 face " + std::to_string(f) + " has a vertex index out of range");
      mesh->positions.push_back(verts[size_t(face[size_t(i)])]);
      if (use_normals) {
        if (nf[size_t(i)] < 0 || size_t(nf[size_t(i)]) >= norms.size())
          fail(o.desc.loc, "mesh2 face " + std::to_string(f) + " has a normal index out of range");
        mesh->normals.push_back(norms[size_t(nf[size_t(i)])]);
      }
      if (use_uvs) mesh->uvs.push_back(uvs[size_t(face[size_t(i)])]);
    }
    mesh->indices.insert(mesh->indices.end(), {base, base + 1, base + 2});
    int tex = f < face_tex.size() ? face_tex[f] : -1;
    if (tex >= 0 && size_t(tex) < textures.size()) o.triangle_materials.push_back(textures[size_t(tex)]);
    else o.triangle_materials.push_back(nullptr);
  }
  if (faces.empty()) fail(o.desc.loc, "mesh2 has no face_indices");
  o.mesh = mesh;
  o.desc.shape = MeshRefDesc{};
}

}  // namespace lucent::pov
