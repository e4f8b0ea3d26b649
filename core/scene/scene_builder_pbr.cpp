// The physically based half of the scene builder: physical lights, the
// environment, images, emissive triangles (glTF emissive meshes become area
// lights) and the scene's bounding sphere, which the light sampler needs to
// weigh directional and environment light against the rest.
#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "core/lights/area_light.h"
#include "core/scene/scene.h"

namespace lucent {

namespace {

Bounds scene_bounds(const Scene& s, const std::vector<std::unique_ptr<Solid>>& solids) {
  Bounds b;
  for (const auto& solid : solids)
    if (solid && solid->bounds().finite()) b.extend(solid->bounds());
  for (size_t o = 0; o < s.objects().size(); ++o)
    if (!solids[o]) b.extend(s.object_bounds(int(o)));
  return b;
}

// The Whitted integrator's reading of a physical light, for the stand-in
// materials (whitted_stand_in): a Lambertian surface of albedo a under a
// light of intensity I at distance d reflects a / pi * I cos / d^2. POV-Ray's
// diffuse gives a * colour * cos * attenuation, and with fade_distance 1 and
// fade_power 2 its attenuation is 2 / (1 + d^2), so colour = I / (2 pi)
// matches beyond a few units (and overshoots by up to 2x close in). A
// directional light of irradiance E becomes a parallel light of colour E / pi.
// A rectangle or disk light of radiance L and area A has intensity
// I(theta) = L A cos(theta) toward angle theta off its axis, so it becomes a
// spot of colour L A / (2 pi) with the same fade, cos^1 falloff (tightness 1,
// cones of 90 degrees: nothing behind it), spread over a 5 x 5 POV-Ray
// area_light grid spanning the light (circular for a disk) for its soft
// shadows. POV-Ray lights are not seen by camera rays, so neither is it.
LightDesc whitted_light(const PhysicalLightDesc& p) {
  LightDesc l;
  l.loc = p.loc;
  l.position = p.position;
  l.point_at = p.position + p.direction;
  if (p.kind == PhysicalLightDesc::Kind::Rectangle || p.kind == PhysicalLightDesc::Kind::Disk) {
    AreaLight a(p);  // validated already by the physical light
    l.kind = LightDesc::Kind::Spot;
    l.point_at = a.center() + a.normal();
    l.color = a.radiance() * (a.area() / (2.0 * kPi));
    l.fade_distance = 1.0;
    l.fade_power = 2.0;
    l.radius = 90.0;
    l.falloff = 90.0;
    l.tightness = 1.0;
    l.area = true;
    l.axis1 = a.axis_u() * p.size.x;
    l.axis2 = a.axis_v() * p.size.y;
    l.size1 = l.size2 = 5;
    l.circular = a.disk();
    return l;
  }
  if (p.kind == PhysicalLightDesc::Kind::Directional) {
    l.kind = LightDesc::Kind::Parallel;
    l.position = -p.direction * 1e6;
    l.point_at = Vec3(0.0);
    l.color = p.intensity / kPi;
    return l;
  }
  l.color = p.intensity / (2.0 * kPi);
  l.fade_distance = 1.0;
  l.fade_power = 2.0;
  if (p.kind == PhysicalLightDesc::Kind::Spot) {
    l.kind = LightDesc::Kind::Spot;
    l.radius = p.inner_cone * 180.0 / kPi;
    l.falloff = std::max(p.outer_cone, p.inner_cone + 1e-6) * 180.0 / kPi;
  }
  return l;
}

}  // namespace

void build_physical_side(const SceneDesc& desc, Scene& s) {
  for (const Material& m : s.materials_) s.has_pbr_ = s.has_pbr_ || m.pbr != nullptr;
  for (const ImageDesc& im : desc.images) {
    if (im.width < 1 || im.height < 1 || im.channels < 1 || im.channels > 4 ||
        im.pixels.size() != size_t(im.width) * size_t(im.height) * size_t(im.channels))
      throw Error(im.loc, "image '" + im.name + "': its size and pixel data do not agree");
  }
  // Textures share the description's pixel buffers (in the images' own
  // precision), so a model's big images are held once, however many slots,
  // the environment and render snapshots use them.
  s.srgb_textures_.assign(desc.images.size(), -1);
  s.linear_textures_.assign(desc.images.size(), -1);
  auto use = [&](const TextureRef& ref, bool srgb, const SourceLoc& loc) {
    if (!ref.present()) return;
    if (size_t(ref.image) >= desc.images.size())
      throw Error(loc, "texture refers to image " + std::to_string(ref.image) + ", but the scene has " +
                           std::to_string(desc.images.size()));
    int& slot = (srgb ? s.srgb_textures_ : s.linear_textures_)[size_t(ref.image)];
    if (slot >= 0) return;
    slot = int(s.textures_.size());
    const ImageDesc& image = desc.images[size_t(ref.image)];
    s.textures_.emplace_back(image, srgb && !image.linear);  // a linear image stays as stored
  };
  for (const Material& m : s.materials_) {
    if (!m.pbr) continue;
    const PbrMaterialDesc& p = *m.pbr;
    use(p.base_color_tex, true, p.loc);
    use(p.emissive_tex, true, p.loc);
    use(p.metallic_roughness_tex, false, p.loc);
    use(p.normal_tex, false, p.loc);
    use(p.occlusion_tex, false, p.loc);
    use(p.transmission_tex, false, p.loc);
  }
  for (const PhysicalLightDesc& l : desc.physical_lights) {
    s.physical_lights_.emplace_back(l);
    s.lights_.emplace_back(whitted_light(l));  // only the Whitted integrator reads lights()
  }
  if (!desc.environment.empty()) {
    const EnvironmentDesc& e = desc.environment.back();
    if (!is_finite(e.color) || !std::isfinite(e.strength) || min_component(e.color) < 0.0 || e.strength < 0.0)
      throw Error(e.loc, "environment colour and strength must be finite and not negative");
    const ImageDesc* image = nullptr;
    if (e.image >= 0) {
      if (size_t(e.image) >= desc.images.size())
        throw Error(e.loc, "environment image " + std::to_string(e.image) + " out of range");
      image = &desc.images[size_t(e.image)];  // the environment shares its pixels
    }
    s.environment_ = std::make_unique<Environment>(e, image);
  }

  Bounds b = scene_bounds(s, s.solids_);
  if (b.finite()) {
    s.bounds_center_ = 0.5 * (b.lo + b.hi);
    s.bounds_radius_ = std::max(1e-6, 0.5 * glm::length(b.hi - b.lo));
  }

  // Emissive triangles, per instance.
  for (size_t i = 0; i < s.instances_.size(); ++i) {
    Scene::Instance& inst = s.instances_[i];
    const MeshDesc& mesh = s.meshes_[size_t(inst.mesh)];
    size_t tris = mesh.indices.size() / 3;
    int first = -1;
    for (size_t t = 0; t < tris; ++t) {
      int mi = inst.material;
      if (!mesh.triangle_materials.empty() && mesh.triangle_materials[t] >= 0) mi = mesh.triangle_materials[t];
      const Material& mat = s.materials_[size_t(mi)];
      if (!mat.pbr || !(max_component(mat.pbr->emission()) > 0.0)) continue;
      if (first < 0) {
        first = int(s.emitter_lookup_.size());
        s.emitter_lookup_.resize(s.emitter_lookup_.size() + tris, -1);
      }
      EmissiveTriangle e;
      const Vec3& a = mesh.positions[mesh.indices[3 * t]];
      const Vec3& bb = mesh.positions[mesh.indices[3 * t + 1]];
      const Vec3& c = mesh.positions[mesh.indices[3 * t + 2]];
      e.p0 = inst.to_world.point(a);
      e.p1 = inst.to_world.point(bb);
      e.p2 = inst.to_world.point(c);
      Vec3 cr = glm::cross(e.p1 - e.p0, e.p2 - e.p0);
      e.area = 0.5 * glm::length(cr);
      if (!(e.area > 0.0)) continue;
      Vec3 n = inst.to_world.normal(glm::cross(bb - a, c - a));
      e.normal = glm::normalize(n);
      e.emission = mat.pbr->emission();
      e.material = mat.pbr.get();
      for (int k = 0; k < 3; ++k) {
        uint32_t vi = mesh.indices[3 * t + size_t(k)];
        if (!mesh.uvs.empty()) e.uv[k] = mesh.uvs[vi];
        if (!mesh.uvs1.empty()) e.uv1[k] = mesh.uvs1[vi];
      }
      e.double_sided = mat.pbr->double_sided;
      e.instance = int(i);
      e.triangle = uint32_t(t);
      s.emitter_lookup_[size_t(first) + t] = int(s.emitters_.size());
      s.emitters_.push_back(e);
    }
    inst.first_emitter = first;
  }
}

}  // namespace lucent
