// The path tracer's main loop (see path_tracer.h). One path per call: at
// each surface, emission (weighted against light sampling when the path
// found it by chance), alpha pass-through, light sampling, then a BSDF
// sample for the next segment. Sample dimensions are drawn from the pixel's
// sequence in a fixed order, so renders repeat exactly.
#include "core/render/path_tracer.h"

#include <algorithm>
#include <cmath>

#include "core/math/ray_offset.h"
#include "core/render/path_material.h"

namespace lucent {

namespace {

double power_heuristic(double a, double b) {
  double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

Vec3 offset_origin(const SurfacePoint& sp, const Vec3& dir, const Vec3& from) {
  Vec3 g = glm::dot(sp.geometric_normal, dir) >= 0.0 ? sp.geometric_normal : -sp.geometric_normal;
  if (sp.on_mesh) return offset_ray_origin_float(sp.point, g);
  return offset_ray_origin_double(sp.point, g, from);
}

// A frame around unit n whose first axis follows `tangent` where one is given.
Frame shading_frame(const Vec3& n, const Vec3& tangent) {
  Vec3 t = tangent - n * glm::dot(n, tangent);
  double len = glm::length(t);
  if (!(len > 1e-9)) return Frame::from_normal(n);
  t /= len;
  return Frame(t, glm::cross(n, t), n);
}

PbrShading shade(const Scene& scene, const SurfacePoint& sp) {
  if (sp.material && sp.material->pbr) return shade_pbr(scene, *sp.material->pbr, sp);
  return shade_pov_as_pbr(sp);
}

bool material_has_cutouts(const Material& m) {
  if (m.pbr) return m.pbr->alpha_mode != PbrMaterialDesc::AlphaMode::Opaque || !m.pbr->double_sided;
  return !m.opaque();
}

}  // namespace

struct PathIntegrator::Vertex {
  Vec3 point;
  Vec3 ng;  // geometric normal on the side the shading frame's z points to
  Frame frame;
  Vec3 wo;  // local
  const GltfBsdf* bsdf;
  const SurfacePoint* sp;
  Vec3 ray_origin;
};

PathIntegrator::PathIntegrator(const Scene& scene, const PathSettings& settings)
    : scene_(scene), s_(settings), lights_(scene) {
  // Every material counts, per-triangle ones included (a glTF mesh's
  // primitives each have their own).
  for (const Material& m : scene.materials())
    transparent_shadows_ = transparent_shadows_ || material_has_cutouts(m);
}

bool PathIntegrator::visible(const Vec3& from, const Vec3& wi, double distance,
                             RayCounters& c) const {
  double tmax = distance;
  Ray ray{from, wi};
  ++c.shadow;
  if (!transparent_shadows_) return !scene_.occluded(ray, tmax, RayKind::Shadow);
  // Cut-outs let shadow rays through where they are fully transparent
  // (MASK below the cutoff, single-sided back faces); everything else blocks.
  for (int pass = 0; pass <= s_.max_transparent; ++pass) {
    AccelHit hit;
    if (!scene_.intersect(ray, tmax, RayKind::Shadow, hit)) return true;
    SurfacePoint sp = scene_.surface(ray, hit);
    PbrShading sh = shade(scene_, sp);
    bool back = glm::dot(ray.direction, sp.geometric_normal) > 0.0;
    bool culled = back && sp.material && sp.material->pbr && !sh.double_sided;
    if (!culled && sh.alpha > 0.0) return false;
    ray.origin = offset_origin(sp, ray.direction, ray.origin);
    if (std::isfinite(tmax)) tmax -= hit.t;
    if (!(tmax > 0.0)) return true;
  }
  return false;
}

Color PathIntegrator::direct(const Vertex& v, PixelSequence& seq, RayCounters& c) const {
  double u_choice = seq.next_1d();
  Vec2 u = seq.next_2d();
  LightSampleResult ls;
  if (lights_.empty() || !lights_.sample(v.point, u_choice, u, ls)) return Color(0.0);
  Vec3 wi = v.frame.to_local(ls.wi);
  // Directions on the other side of the geometric surface than the shading
  // frame says are dropped (no light leaks through interpolated normals).
  if ((glm::dot(ls.wi, v.ng) > 0.0) != (wi.z > 0.0)) return Color(0.0);
  Color f = v.bsdf->eval(v.wo, wi) * std::fabs(wi.z);
  if (!(max_component(f) > 0.0)) return Color(0.0);
  Vec3 origin = offset_origin(*v.sp, ls.wi, v.ray_origin);
  if (std::isfinite(ls.distance)) {
    // Aim the shadow ray from the offset origin at the sampled point itself
    // and stop a relative margin short of it: the offset moves the origin
    // off the surface, and at grazing angles a ray kept parallel to wi would
    // meet the light's surface well before the sampled distance.
    Vec3 to = v.point + ls.wi * ls.distance - origin;
    double len = glm::length(to);
    if (!(len > 0.0) || !visible(origin, to / len, len * (1.0 - 1e-4), c)) return Color(0.0);
  } else if (!visible(origin, ls.wi, kInfinity, c)) {
    return Color(0.0);
  }
  double w = ls.delta ? 1.0 : power_heuristic(ls.pdf, v.bsdf->pdf(v.wo, wi));
  return f * ls.radiance * (w / ls.pdf);
}

Color PathIntegrator::li(const Ray& camera_ray, PixelSequence& seq, RayCounters& c,
                         float& alpha, double tmax, FirstHit* first) const {
  Color L(0.0), beta(1.0);
  Ray ray = camera_ray;
  ray.direction = glm::normalize(ray.direction);
  RayKind kind = RayKind::Camera;
  ++c.camera;
  alpha = 0.0f;
  int bounces = 0, diffuse = 0, glossy = 0, transmission = 0, transparent = 0;
  bool prev_delta = true;  // camera rays count as delta: emission is taken in full
  double prev_pdf = 0.0;
  Vec3 prev_point = ray.origin;
  Color sigma(0.0);  // absorption of the medium the ray travels in

  auto add = [&](const Color& contribution) {
    Color x = contribution;
    if (s_.clamp_indirect > 0.0 && bounces > 0) {
      double l = luminance(x);
      if (l > s_.clamp_indirect) x *= s_.clamp_indirect / l;
    }
    if (is_finite(x)) L += x;
  };
  // Sphere, sun and area lights the segment finds (their MIS weight against
  // NEE). Camera rays see only area lights, as in Cycles 3.4 (lights are
  // visible to the camera there, and its sphere lights become disks facing
  // the ray; ours stay hidden so existing images keep their look).
  auto hit_lights = [&](double seg_end) {
    const auto& pl = scene_.physical_lights();
    for (size_t i = 0; i < pl.size(); ++i) {
      if (kind == RayKind::Camera && !pl[i].visible_to_camera()) continue;
      double t, pdf;
      Color le;
      if (!pl[i].hit(ray, seg_end, t, le, pdf)) continue;
      double w = prev_delta ? 1.0 : power_heuristic(prev_pdf, pdf * lights_.physical_prob(int(i)));
      add(beta * le * w);
    }
  };

  // Only the camera segment is clipped (what cut-outs let through included).
  double seg_tmax = tmax;
  for (;;) {
    AccelHit hit;
    bool found = scene_.intersect(ray, seg_tmax, kind, hit);
    hit_lights(found ? hit.t : seg_tmax);
    if (!found) {
      if (const Environment* env = scene_.environment()) {
        Color le = env->radiance(ray.direction);
        double w = prev_delta ? 1.0 : power_heuristic(prev_pdf, lights_.pdf_environment(ray.direction));
        add(beta * le * w);
      }
      break;
    }
    if (max_component(sigma) > 0.0) beta *= glm::exp(-sigma * hit.t);
    SurfacePoint sp = scene_.surface(ray, hit);
    PbrShading sh = shade(scene_, sp);
    bool front = glm::dot(ray.direction, sp.geometric_normal) < 0.0;
    bool pbr = sp.material && sp.material->pbr;
    // Cut-outs: fully or stochastically transparent, or a culled back face.
    bool culled = !front && pbr && !sh.double_sided && !sh.volume;
    double u_alpha = seq.next_1d();
    if (culled || (sh.alpha < 1.0 && u_alpha >= sh.alpha)) {
      if (++transparent > s_.max_transparent) break;
      if (std::isfinite(seg_tmax)) seg_tmax -= glm::length(sp.point - ray.origin);
      ray.origin = offset_origin(sp, ray.direction, ray.origin);
      continue;
    }
    if (kind == RayKind::Camera) {
      alpha = 1.0f;
      if (first) {
        first->hit = true;
        first->point = sp.point;
        first->normal = glm::dot(sh.normal, ray.direction) > 0.0 ? -sh.normal : sh.normal;
        first->albedo = sh.bsdf.base_color;
      }
    }

    if (max_component(sh.emission) > 0.0 && (front || sh.double_sided)) {
      double w = 1.0;
      if (!prev_delta) {
        int e = scene_.emitter_index(sp.instance, sp.triangle);
        double dist = glm::length(sp.point - prev_point);
        double cos_l = glm::dot(sp.geometric_normal, ray.direction);
        w = power_heuristic(prev_pdf, lights_.pdf_emitter(e, dist, cos_l));
      }
      add(beta * sh.emission * w);
    }
    if (bounces >= s_.max_bounces) break;

    // The frame: normals face the arriving ray, except on volume
    // boundaries, where the BSDF needs to know inside (wo.z < 0) from outside.
    Vec3 ng = sp.geometric_normal, ns = sh.normal;
    if (!front && !sh.volume) {
      ng = -ng;
      ns = -ns;
    }
    Frame frame = shading_frame(ns, sh.tangent);
    GltfBsdf bsdf(sh.bsdf);
    Vertex v{sp.point, ng, frame, frame.to_local(-ray.direction), &bsdf, &sp, ray.origin};
    if (!bsdf.is_delta()) add(beta * direct(v, seq, c));

    double u_lobe = seq.next_1d();
    Vec2 u = seq.next_2d();
    BsdfSample bs;
    if (!bsdf.sample(v.wo, u_lobe, u, bs)) break;
    Vec3 wi = frame.to_world(bs.wi);
    bool arrived_above = glm::dot(-ray.direction, ng) > 0.0;
    bool transmitted = (glm::dot(wi, ng) > 0.0) != arrived_above;
    // A sample on the other side of the geometric surface than the shading
    // frame meant has leaked through the interpolated normal: drop it.
    if (transmitted != ((bs.wi.z > 0.0) != (v.wo.z > 0.0))) break;
    switch (bs.lobe) {
      case Lobe::Diffuse: if (++diffuse > s_.max_diffuse) return L; break;
      case Lobe::Glossy:
      case Lobe::Specular: if (++glossy > s_.max_glossy) return L; break;
      case Lobe::Transmission: if (++transmission > s_.max_transmission) return L; break;
    }
    ++bounces;
    beta *= bs.weight;
    if (!is_finite(beta) || !(max_component(beta) > 0.0)) break;
    prev_delta = bs.delta;
    prev_pdf = bs.pdf;
    prev_point = sp.point;
    if (transmitted && sh.volume) sigma = front ? sh.sigma_a : Color(0.0);

    if (bounces > s_.rr_min_depth) {
      double q = std::max(0.05, 1.0 - max_component(beta));
      if (seq.next_1d() < q) break;
      beta /= 1.0 - q;
    }
    kind = transmitted ? RayKind::Refracted : RayKind::Reflected;
    ray.origin = offset_origin(sp, wi, ray.origin);
    ray.direction = wi;
    seg_tmax = kInfinity;
    if (transmitted) ++c.refracted; else ++c.reflected;
  }
  return L;
}

}  // namespace lucent
