// SceneBuilder: SceneDesc -> Scene. Validates the description (reporting the
// source location of anything malformed), resolves material inheritance
// through CSG trees, composes transforms into each leaf, builds the shapes and
// hands everything to the accelerator.
#include <algorithm>
#include <cmath>
#include <variant>

#include "core/base/error.h"
#include "core/base/limits.h"
#include "core/base/memory_budget.h"
#include "core/geometry/shapes.h"
#include "core/scene/scene.h"
#include "core/scene/scene_features.h"

namespace lucent {

class SceneBuilder {
 public:
  explicit SceneBuilder(const SceneDesc& d) : desc_(d), scene_(new Scene()) {}

  std::unique_ptr<Scene> build() {
    Scene& s = *scene_;
    s.camera_ = desc_.camera;
    check_camera();
    s.globals_ = desc_.globals;
    if (s.globals_.max_trace_level < 1) s.globals_.max_trace_level = 1;
    s.globals_.max_trace_level = std::min(s.globals_.max_trace_level, kMaxTraceLevelLimit);
    for (const LightDesc& l : desc_.lights) {
      if (!is_finite(l.position) || !is_finite(l.color) || !is_finite(l.point_at))
        throw Error(l.loc, "light_source position, colour and point_at must be finite");
      s.lights_.emplace_back(l);
    }
    if (!desc_.sky_sphere.empty()) {
      const SkySphereDesc& sky = desc_.sky_sphere.back();
      s.sky_ = std::make_unique<SkySphere>();
      for (const PigmentDesc& p : sky.pigments) s.sky_->pigments.emplace_back(p);
      s.sky_->emission = sky.emission;
      s.sky_->transform = sky.transform;
    }
    for (const FogDesc& f : desc_.fogs) {
      if (!is_finite(f.up) || !(glm::length(f.up) > 0.0))
        throw Error(f.loc, "fog: the up vector must be finite and non-zero");
      s.fogs_.push_back(f);
    }
    for (const MaterialDesc& m : desc_.materials) s.materials_.emplace_back(m);
    s.materials_.emplace_back(desc_.default_material);
    for (const Material& m : s.materials_) s.all_opaque_ = s.all_opaque_ && m.opaque();
    default_material_ = int(s.materials_.size()) - 1;
    for (size_t i = 0; i < desc_.meshes.size(); ++i) {
      const MeshDesc& m = desc_.meshes[i];
      check_mesh(m, i, desc_.materials.size());
      // The scene's copy, and Embree's (float vertices, its BVH is charged by Embree itself).
      charge_memory(m.bytes() + m.positions.size() * 12 + m.indices.size() * 4, m.label(i), m.loc);
    }
    s.meshes_ = desc_.meshes;

    std::vector<AccelSolid> solids;
    int see_through_crossings = 0;  // most see-through surfaces one ray meets
    for (size_t i = 0; i < desc_.objects.size(); ++i) {
      const ObjectDesc& o = desc_.objects[i];
      int object = int(i);
      int material = resolve_material(o.material, default_material_, o.loc);
      s.objects_.push_back({o.name, material, o.flags, o.loc});
      if (const auto* ref = std::get_if<MeshRefDesc>(&o.shape)) {
        if (ref->mesh < 0 || size_t(ref->mesh) >= s.meshes_.size())
          throw Error(o.loc, "object refers to mesh " + std::to_string(ref->mesh) +
                                 ", but the scene has " + std::to_string(s.meshes_.size()));
        s.instances_.push_back({ref->mesh, object, material, o.transform});
        s.solids_.push_back(nullptr);
        continue;
      }
      s.solids_.push_back(build_solid(o, Transform(), material, object));
      bool see_through = !desc_opaque(s, o, material);
      if (see_through && !o.flags.no_shadow) see_through_crossings += shape_crossing_bound(o.shape);
      add_accel_solids(s, o, *s.solids_.back(), material, object, hidden_mask(o.flags), solids);
    }
    // Shadow rays may first ask for an opaque blocker only when no ray can
    // cross 256 see-through surfaces before one (the filtering walk's cap);
    // the bound is kept 4x below the cap against rounding's repeated crossings.
    s.opaque_first_shadows_ = !s.all_opaque_ && s.instances_.empty() &&
                              see_through_crossings * 4 < 256;

    std::vector<AccelMesh> meshes;
    for (const MeshDesc& m : s.meshes_) meshes.push_back({&m.positions, &m.indices});
    std::vector<AccelMeshInstance> instances;
    for (const Scene::Instance& inst : s.instances_) {
      const ObjectDesc& o = desc_.objects[size_t(inst.object)];
      instances.push_back({inst.mesh, inst.to_world.matrix(), inst.object, hidden_mask(o.flags)});
    }
    s.accel_ = std::make_unique<Accelerator>(std::move(solids), std::move(meshes), std::move(instances));
    build_physical_side(desc_, s);
    s.path_features_ = path_tracing_features(desc_);
    return std::move(scene_);
  }

 private:
  // POV-Ray's no_image / no_reflection / no_shadow / no_radiosity as the ray kinds an object hides from.
  static RayKindMask hidden_mask(const ObjectFlags& f) {
    RayKindMask m = 0;
    if (f.no_image) m |= ray_kind_bit(RayKind::Camera);
    if (f.no_reflection) m |= ray_kind_bit(RayKind::Reflected);
    if (f.no_shadow) m |= ray_kind_bit(RayKind::Shadow);
    if (f.no_radiosity) m |= ray_kind_bit(RayKind::Radiosity);
    return m;
  }

  // The object's entries in the accelerator: one for the whole solid, or,
  // for a union that POV-Ray splits (split_union, on by default; not
  // inverted, not clipped), one per member, nested unions flattened, so the
  // scene's BVH bounds each member and a ray tests O(log n) of them instead
  // of the union walking all its members. A member keeps the object's id (its
  // inside tests, interior and flags are the whole union's) and adds its own
  // no_shadow / no_image / no_reflection / no_radiosity to the union's, as
  // POV-Ray tests each union member's flags. Entries are numbered in
  // declaration order, which settles hits at exactly the same distance.
  void add_accel_solids(const Scene& s, const ObjectDesc& o, const Solid& solid, int material,
                        int object, RayKindMask hidden, std::vector<AccelSolid>& out) const {
    const auto* csg = std::get_if<CsgDesc>(&o.shape);
    const auto* node = dynamic_cast<const SolidCsg*>(&solid);
    bool split = csg && node && csg->op == CsgDesc::Op::Union && csg->split_union &&
                 !o.inverse && o.clipped_by.empty();
    if (!split) {
      bool see_through = !desc_opaque(s, o, material);
      out.push_back({&solid, object, hidden, see_through, int(out.size())});
      return;
    }
    for (size_t i = 0; i < csg->children.size(); ++i) {
      const ObjectDesc& c = csg->children[i];
      int child_material = resolve_material(c.material, material, c.loc);
      add_accel_solids(s, c, *node->children()[i], child_material, object,
                       RayKindMask(hidden | hidden_mask(c.flags)), out);
    }
  }

  // True when every material the object's surfaces (children, clips) can
  // show is opaque.
  bool desc_opaque(const Scene& s, const ObjectDesc& o, int inherited) const {
    int material = resolve_material(o.material, inherited, o.loc);
    if (!s.materials_[size_t(material)].opaque()) return false;
    if (const auto* csg = std::get_if<CsgDesc>(&o.shape))
      for (const ObjectDesc& c : csg->children)
        if (!desc_opaque(s, c, material)) return false;
    for (const ObjectDesc& c : o.clipped_by)
      if (!desc_opaque(s, c, material)) return false;
    return true;
  }

  int resolve_material(int m, int inherited, const SourceLoc& loc) const {
    if (m < 0) return inherited;
    if (size_t(m) >= desc_.materials.size())
      throw Error(loc, "material index " + std::to_string(m) + " out of range (scene has " +
                           std::to_string(desc_.materials.size()) + ")");
    return m;
  }

  void check_camera() const {
    const CameraDesc& c = desc_.camera;
    if (!is_finite(c.location) || !is_finite(c.direction) || !is_finite(c.right) || !is_finite(c.up))
      throw Error(c.loc, "camera vectors must be finite");
    if (glm::length(c.direction) == 0.0 || glm::length(c.right) == 0.0 || glm::length(c.up) == 0.0)
      throw Error(c.loc, "camera direction, right and up must be non-zero");
  }

  static void check_mesh(const MeshDesc& m, size_t index, size_t material_count) {
    std::string label = m.label(index);
    if (m.positions.size() > kMaxMeshElements || m.indices.size() / 3 > kMaxMeshElements)
      throw Error(m.loc, label + " has " + std::to_string(m.positions.size()) + " vertices and " +
                             std::to_string(m.indices.size() / 3) + " triangles, more than the limit of " +
                             std::to_string(kMaxMeshElements) + " of each (kMaxMeshElements)");
    for (int tm : m.triangle_materials)
      if (tm >= int(material_count))
        throw Error(m.loc, "mesh triangle material " + std::to_string(tm) + " out of range");
    if (m.indices.size() % 3 != 0) throw Error(m.loc, "mesh index count is not a multiple of 3");
    for (uint32_t i : m.indices)
      if (i >= m.positions.size())
        throw Error(m.loc, "mesh index " + std::to_string(i) + " out of range (" +
                               std::to_string(m.positions.size()) + " vertices)");
    if (!m.normals.empty() && m.normals.size() != m.positions.size())
      throw Error(m.loc, "mesh has " + std::to_string(m.normals.size()) + " normals for " +
                             std::to_string(m.positions.size()) + " vertices");
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
      throw Error(m.loc, "mesh uv count does not match its vertex count");
    if (!m.triangle_materials.empty() && m.triangle_materials.size() != m.indices.size() / 3)
      throw Error(m.loc, "mesh per-triangle material count does not match its triangle count");
    auto finite_all = [&](const auto& values, const char* what) {
      for (size_t k = 0; k < values.size(); ++k)
        if (!is_finite(values[k]))
          throw Error(m.loc, label + ": " + what + " " + std::to_string(k) + " is not finite (NaN or infinity)");
    };
    finite_all(m.positions, "vertex");
    finite_all(m.normals, "normal");
    finite_all(m.uvs, "uv");
    finite_all(m.uvs1, "uv1");
    finite_all(m.tangents, "tangent");
    finite_all(m.colors, "colour");
  }

  std::unique_ptr<Solid> build_solid(const ObjectDesc& o, const Transform& parent_to_world,
                                     int inherited_material, int object) const {
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(o.transform.matrix()[c].x) || !std::isfinite(o.transform.matrix()[c].y) ||
          !std::isfinite(o.transform.matrix()[c].z) || !std::isfinite(o.transform.matrix()[c].w))
        throw Error(o.loc, "object transform is not finite");
    Transform to_world = o.transform.then(parent_to_world);
    int material = resolve_material(o.material, inherited_material, o.loc);
    std::unique_ptr<Solid> solid;
    if (const auto* csg = std::get_if<CsgDesc>(&o.shape)) {
      if (csg->children.empty()) throw Error(o.loc, "CSG object without children");
      std::vector<std::unique_ptr<Solid>> children;
      for (const ObjectDesc& c : csg->children) {
        if (std::holds_alternative<MeshRefDesc>(c.shape))
          throw Error(c.loc, "meshes inside CSG are not supported");
        children.push_back(build_solid(c, to_world, material, object));
      }
      solid = std::make_unique<SolidCsg>(csg_op(csg->op), std::move(children));
    } else {
      std::unique_ptr<Shape> shape;
      try {
        shape = build_shape(o.shape);
      } catch (const Error& e) {
        if (e.loc().known()) throw;
        throw Error(o.loc, e.what());  // a shape constructor's complaint, located
      }
      Bounds b = shape->bounds();
      if (glm::any(glm::isnan(b.lo)) || glm::any(glm::isnan(b.hi)))
        throw Error(o.loc, "shape parameters are not finite");
      solid = std::make_unique<SolidLeaf>(std::move(shape), to_world, material, object);
    }
    if (o.inverse) solid->set_inverted(true);
    if (!o.clipped_by.empty()) {
      std::vector<std::unique_ptr<Solid>> clips;
      for (const ObjectDesc& c : o.clipped_by) {
        if (std::holds_alternative<MeshRefDesc>(c.shape))
          throw Error(c.loc, "meshes in clipped_by are not supported");
        clips.push_back(build_solid(c, parent_to_world, material, object));
      }
      solid = std::make_unique<SolidClipped>(std::move(solid), std::move(clips));
    }
    return solid;
  }

  static SolidCsg::Op csg_op(CsgDesc::Op op) {
    switch (op) {
      case CsgDesc::Op::Union: return SolidCsg::Op::Union;
      case CsgDesc::Op::Merge: return SolidCsg::Op::Merge;
      case CsgDesc::Op::Intersection: return SolidCsg::Op::Intersection;
      case CsgDesc::Op::Difference: return SolidCsg::Op::Difference;
    }
    return SolidCsg::Op::Union;
  }

  const SceneDesc& desc_;
  std::unique_ptr<Scene> scene_;
  int default_material_ = 0;
};

std::unique_ptr<Scene> Scene::build(const SceneDesc& desc) { return SceneBuilder(desc).build(); }

}  // namespace lucent
