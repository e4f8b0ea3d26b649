// export_scene: walks a SceneDesc's objects (CSG trees, clipped_by, mesh
// references), tessellates each shape into world space, cuts the triangles
// of CSG parts along the other parts' surfaces (the solids' inside tests), maps materials and lights and
// mirrors a left-handed scene (see scene_export.h).
#include "core/export/scene_export.h"

#include <cstdio>
#include <map>
#include <memory>

#include "core/base/error.h"
#include "core/export/export_mapping.h"
#include "core/geometry/shapes.h"
#include "core/mesh/mesh_clip.h"
#include "core/scene/scene.h"

namespace lucent {

namespace {

struct Piece {
  TriMesh mesh;  // world space
  int material = -1;
  bool exact = true;
  bool plane = false;  // unbounded: left out of the light's reference distance
};
using Pieces = std::vector<Piece>;

bool needs_solids(const ObjectDesc& o) {
  if (!o.clipped_by.empty() || std::holds_alternative<PlaneDesc>(o.shape) ||
      std::holds_alternative<QuadricDesc>(o.shape))
    return true;
  if (const auto* c = std::get_if<CsgDesc>(&o.shape)) {
    if (c->op != CsgDesc::Op::Union) return true;
    for (const ObjectDesc& k : c->children)
      if (needs_solids(k)) return true;
  }
  return false;
}

void reset_materials(ObjectDesc& o) {
  o.material = -1;
  if (auto* c = std::get_if<CsgDesc>(&o.shape))
    for (ObjectDesc& k : c->children) reset_materials(k);
  for (ObjectDesc& k : o.clipped_by) reset_materials(k);
}

class Exporter {
 public:
  Exporter(const SceneDesc& d, int detail) : d_(d) { opts_.detail = std::max(1, detail); }

  SceneExport run() {
    build_solids();
    for (const ObjectDesc& o : d_.objects) {
      Pieces pieces = walk(o, Transform(), -1);
      // One export object per material of the object.
      std::map<int, size_t> by_material;
      for (Piece& p : pieces) {
        if (p.mesh.triangle_count() == 0) continue;
        auto it = by_material.find(p.material);
        if (it == by_material.end()) {
          by_material[p.material] = out_.objects.size();
          ExportedObject e;
          e.name = o.name;
          e.exact = p.exact;
          out_.objects.push_back(std::move(e));
          objects_planes_.push_back(p.plane);
          objects_material_.push_back(p.material);
          material_users_.emplace(p.material, o.loc);  // the first user, for warnings
          it = by_material.find(p.material);
        }
        ExportedObject& e = out_.objects[it->second];
        e.mesh.append(std::move(p.mesh));
        e.exact = e.exact && p.exact;
      }
    }
    for (size_t i = 0; i < out_.objects.size(); ++i) {
      const MappedMaterial& m = material(objects_material_[i]);
      out_.objects[i].material = m.pbr;
      out_.objects[i].exact = out_.objects[i].exact && m.exact;
    }
    map_lights();
    out_.camera = d_.camera;
    if (camera_left_handed(d_.camera)) mirror();
    return std::move(out_);
  }

 private:
  void warn(const SourceLoc& loc, const std::string& text) {
    out_.warnings.push_back(loc.known() ? loc.str() + ": " + text : text);
  }

  // The solids for inside tests: the scene's objects plus, as extra top-level
  // objects, every part of a merge, intersection or difference and every
  // clipped_by object, placed in world space.
  void build_solids() {
    bool needed = false;
    for (const ObjectDesc& o : d_.objects) needed = needed || needs_solids(o);
    if (!needed) return;
    SceneDesc aux;
    aux.camera = d_.camera;
    for (const ObjectDesc& o : d_.objects) {
      if (std::holds_alternative<MeshRefDesc>(o.shape)) continue;
      ObjectDesc copy = o;
      reset_materials(copy);
      aux.objects.push_back(std::move(copy));
      collect(o, Transform(), aux);
    }
    try {
      solids_ = Scene::build(aux);
    } catch (const Error& e) {
      warn(SourceLoc{}, std::string("CSG parts are not cut (the solids could not be built: ") + e.what() + ")");
      return;
    }
    if (solids_->bounds_radius() > 1e-6) {
      opts_.plane_half_size = std::max(10.0, 10.0 * solids_->bounds_radius());
      world_center_ = solids_->bounds_center();
      Vec3 r(1.1 * solids_->bounds_radius());
      world_box_ = Bounds{world_center_ - r, world_center_ + r};
    }
  }

  void add_solid(const ObjectDesc& o, const Transform& parent, SceneDesc& aux) {
    ObjectDesc copy = o;
    copy.transform = o.transform.then(parent);
    for (ObjectDesc& c : copy.clipped_by) c.transform = c.transform.then(parent);
    reset_materials(copy);
    solid_index_[&o] = int(aux.objects.size());
    aux.objects.push_back(std::move(copy));
  }

  void collect(const ObjectDesc& o, const Transform& parent, SceneDesc& aux) {
    Transform to_world = o.transform.then(parent);
    for (const ObjectDesc& c : o.clipped_by) add_solid(c, parent, aux);
    if (const auto* csg = std::get_if<CsgDesc>(&o.shape))
      for (const ObjectDesc& c : csg->children) {
        if (csg->op != CsgDesc::Op::Union) add_solid(c, to_world, aux);
        collect(c, to_world, aux);
      }
  }

  // -1 when there are no solids (every test then keeps the triangle).
  int solid(const ObjectDesc& o) const {
    if (!solids_) return -1;
    auto it = solid_index_.find(&o);
    return it == solid_index_.end() ? -1 : it->second;
  }

  bool inside(int solid, const Vec3& p) const { return solid >= 0 && solids_->inside_object(solid, p); }

  // Keeps the parts of the pieces inside every solid of `in` and outside
  // every solid of `out`, cut along their surfaces (mesh_clip.h).
  void cull(Pieces& pieces, const std::vector<int>& in, const std::vector<int>& out) const {
    auto keep = [&](const Vec3& c) {
      for (int s : in)
        if (s >= 0 && !inside(s, c)) return false;
      for (int s : out)
        if (inside(s, c)) return false;
      return true;
    };
    for (Piece& p : pieces) clip_mesh(p.mesh, keep);
  }

  Pieces walk(const ObjectDesc& o, const Transform& parent, int inherited, bool fine = false) {
    Transform to_world = o.transform.then(parent);
    int mat = o.material >= 0 ? o.material : inherited;
    Pieces pieces;
    fine = fine || !o.clipped_by.empty();  // cut parts: split finely
    if (const auto* csg = std::get_if<CsgDesc>(&o.shape)) {
      std::vector<Pieces> kids;
      std::vector<int> ids;
      for (const ObjectDesc& c : csg->children) {
        kids.push_back(walk(c, to_world, mat, fine || csg->op != CsgDesc::Op::Union));
        ids.push_back(solid(c));
      }
      bool cut = csg->op != CsgDesc::Op::Union && kids.size() > 1;
      for (size_t k = 0; cut && k < kids.size(); ++k) {
        std::vector<int> others;
        for (size_t j = 0; j < kids.size(); ++j)
          if (j != k && !(csg->op == CsgDesc::Op::Difference && j == 0)) others.push_back(ids[j]);
        switch (csg->op) {
          case CsgDesc::Op::Merge: cull(kids[k], {}, others); break;
          case CsgDesc::Op::Intersection: cull(kids[k], others, {}); break;
          case CsgDesc::Op::Difference:
            if (k == 0) {
              cull(kids[k], {}, others);
            } else {
              cull(kids[k], {ids[0]}, others);
              for (Piece& p : kids[k]) p.mesh.flip();  // the cavity faces inwards
            }
            break;
          case CsgDesc::Op::Union: break;
        }
        for (Piece& p : kids[k]) p.exact = false;
      }
      if (cut) {
        static const char* names[] = {"union", "merge", "intersection", "difference"};
        warn(o.loc, std::string(names[int(csg->op)]) + " approximated: its parts cut along the others' surfaces at the tessellation's resolution" +
                        (solids_ ? "" : " (not cut: no solids)"));
      }
      for (Pieces& k : kids)
        for (Piece& p : k) pieces.push_back(std::move(p));
    } else if (const auto* ref = std::get_if<MeshRefDesc>(&o.shape)) {
      mesh_pieces(o, *ref, to_world, mat, pieces);
    } else {
      Piece p;
      p.material = mat;
      p.plane = std::holds_alternative<PlaneDesc>(o.shape);
      std::string note;
      TessellateOptions opts = opts_;
      opts.plane_center = to_world.inverse_point(world_center_);
      if (world_box_.finite() && !world_box_.empty()) opts.region = to_world.inverse().bounds(world_box_);
      opts.fine = fine && solids_;
      if (p.plane && opts.fine) opts.plane_grid = 16 * opts_.detail;
      bool made = false;
      try {
        made = tessellate_shape(o.shape, opts, p.mesh, note);
      } catch (const Error& e) {
        throw Error(o.loc, e.what());
      }
      if (!note.empty()) warn(o.loc, note);
      if (!made) return pieces;
      p.exact = note.empty();
      if (!to_world.is_identity()) p.mesh.transform(to_world);
      pieces.push_back(std::move(p));
    }
    if (!o.clipped_by.empty()) {
      std::vector<int> clips;
      for (const ObjectDesc& c : o.clipped_by) clips.push_back(solid(c));
      cull(pieces, clips, {});
      for (Piece& p : pieces) p.exact = false;
      warn(o.loc, "clipped_by approximated: cut along the clipping surfaces at the tessellation's resolution");
    }
    if (o.inverse)
      for (Piece& p : pieces) p.mesh.flip();
    return pieces;
  }

  void mesh_pieces(const ObjectDesc& o, const MeshRefDesc& ref, const Transform& to_world, int mat,
                   Pieces& pieces) {
    if (ref.mesh < 0 || size_t(ref.mesh) >= d_.meshes.size())
      throw Error(o.loc, "object refers to mesh " + std::to_string(ref.mesh) + ", but the scene has " +
                             std::to_string(d_.meshes.size()));
    const MeshDesc& m = d_.meshes[size_t(ref.mesh)];
    size_t tris = m.indices.size() / 3;
    for (uint32_t i : m.indices)
      if (i >= m.positions.size()) throw Error(m.loc, "mesh index out of range");
    std::map<int, std::vector<size_t>> groups;  // material -> triangles
    bool single = m.triangle_materials.empty();
    if (single) {
      groups[mat];
    } else {
      for (size_t t = 0; t < tris; ++t) {
        int tm = t < m.triangle_materials.size() ? m.triangle_materials[t] : -1;
        groups[tm >= 0 ? tm : mat].push_back(t);
      }
    }
    for (auto& [material, list] : groups) {
      Piece p;
      p.material = material;
      if (single) {
        p.mesh.positions = m.positions;
        p.mesh.indices = m.indices;
        p.mesh.normals = m.normals;
      } else {
        std::vector<uint32_t> remap(m.positions.size(), UINT32_MAX);
        for (size_t t : list)
          for (int k = 0; k < 3; ++k) {
            uint32_t v = m.indices[3 * t + size_t(k)];
            if (remap[v] == UINT32_MAX) {
              remap[v] = uint32_t(p.mesh.positions.size());
              p.mesh.positions.push_back(m.positions[v]);
              if (!m.normals.empty()) p.mesh.normals.push_back(m.normals[v]);
            }
            p.mesh.indices.push_back(remap[v]);
          }
      }
      if (p.mesh.normals.size() != p.mesh.positions.size()) smooth_normals(p.mesh);
      p.mesh.transform(to_world);
      pieces.push_back(std::move(p));
    }
  }

  const MappedMaterial& material(int index) {
    auto it = materials_.find(index);
    if (it != materials_.end()) return it->second;
    bool valid = index >= 0 && size_t(index) < d_.materials.size();
    const MaterialDesc& desc = valid ? d_.materials[size_t(index)] : d_.default_material;
    MappedMaterial m = map_material(desc, d_.globals);
    if (!m.notes.empty()) {
      std::string text = "material";
      if (!desc.name.empty()) text += " '" + desc.name + "'";
      if (!valid) text += " (the default texture)";
      text += ": ";
      for (size_t i = 0; i < m.notes.size(); ++i) text += (i ? "; " : "") + m.notes[i];
      auto user = material_users_.find(index);
      warn(desc.loc.known() || user == material_users_.end() ? desc.loc : user->second, text);
    }
    return materials_.emplace(index, std::move(m)).first->second;
  }

  void map_lights() {
    Bounds b;
    for (size_t i = 0; i < out_.objects.size(); ++i)
      if (!objects_planes_[i])
        for (const Vec3& p : out_.objects[i].mesh.positions) b.extend(p);
    Vec3 center = b.finite() ? 0.5 * (b.lo + b.hi) : d_.camera.location;
    for (const LightDesc& l : d_.lights) {
      std::vector<std::string> notes;
      double dist = glm::length(l.position - center);
      if (!(dist > 1e-6)) dist = std::max(1.0, glm::length(l.position - d_.camera.location));
      out_.lights.push_back(map_light(l, dist, notes));
      std::string text = "light";
      for (size_t i = 0; i < notes.size(); ++i) text += (i ? "; " : ": ") + notes[i];
      warn(l.loc, text);
    }
    for (const PhysicalLightDesc& l : d_.physical_lights) out_.lights.push_back(l);
  }

  void mirror() {
    out_.mirrored = true;
    Transform flip = Transform::scale(Vec3(1.0, 1.0, -1.0));
    for (ExportedObject& e : out_.objects) e.mesh.transform(flip);
    auto z = [](Vec3 v) { return Vec3(v.x, v.y, -v.z); };
    CameraDesc& c = out_.camera;
    c.location = z(c.location);
    c.direction = z(c.direction);
    c.up = z(c.up);
    c.right = z(c.right);
    for (PhysicalLightDesc& l : out_.lights) {
      l.position = z(l.position);
      l.direction = z(l.direction);
      l.axis_u = z(l.axis_u);
    }
  }

  const SceneDesc& d_;
  TessellateOptions opts_;
  SceneExport out_;
  std::unique_ptr<Scene> solids_;
  std::map<const ObjectDesc*, int> solid_index_;
  Vec3 world_center_{0.0};
  Bounds world_box_;  // around the bounded solids (empty: none)
  std::map<int, MappedMaterial> materials_;
  std::vector<bool> objects_planes_;
  std::vector<int> objects_material_;
  std::map<int, SourceLoc> material_users_;
};

}  // namespace

bool camera_left_handed(const CameraDesc& c) {
  return glm::dot(c.right, glm::cross(c.up, c.direction)) > 0.0;
}

SceneExport export_scene(const SceneDesc& desc, int detail) { return Exporter(desc, detail).run(); }

}  // namespace lucent
