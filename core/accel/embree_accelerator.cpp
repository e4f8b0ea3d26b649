// The Accelerator on Embree 3: user geometry for bounded analytic solids,
// instanced triangle meshes, and a linear list for unbounded solids.
#include <embree3/rtcore.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/accel/accelerator.h"
#include "core/base/error.h"
#include "core/base/memory_budget.h"

namespace lucent {

namespace {

// Our per-query state travels with Embree's context: callbacks cast back to it.
struct QueryContext {
  RTCIntersectContext rtc;
  const Ray* ray;
  RayKind kind;
  double tmax;
  bool opaque_only;
  AccelHit* best;
  int best_order;  // AccelSolid::order of the solid that made `best` (-1: none yet)
  const struct AccelState* state;
};

// Scenes of at most this many bounded solids and no meshes skip Embree: a
// loop over their boxes in double costs less than a BVH traversal and its
// user-geometry callbacks (whitted_classic has two).
constexpr size_t kLinearMaxSolids = 8;

struct AccelState {
  std::vector<AccelSolid> bounded;
  std::vector<Bounds> bounded_boxes;  // padded as for Embree; used by the linear path
  bool linear = false;
  std::vector<AccelSolid> unbounded;
  std::vector<AccelMeshInstance> instances;
  std::vector<int> instance_of_geom_id;  // top-level geomID -> instance index (or -1)
  unsigned solid_geom_id = RTC_INVALID_GEOMETRY_ID;
};

// The nearest visible crossing of one solid with t in (0, tmax), if any.
bool nearest_solid_hit(const AccelSolid& s, const Ray& ray, double tmax, RayKind kind,
                       SurfaceHit& out) {
  if (s.invisible_to & ray_kind_bit(kind)) return false;
  return s.solid->intersect_nearest(ray, 0.0, tmax, out);
}

// A solid's bounds padded by a relative margin, so a float box, or the slab
// test's rounding, always contains the double solid.
Bounds padded_box(const Bounds& b) {
  Vec3 pad = (glm::abs(b.lo) + glm::abs(b.hi)) * 1e-6 + 1e-30;
  return {b.lo - pad, b.hi + pad};
}

void solid_bounds(const RTCBoundsFunctionArguments* args) {
  auto* state = static_cast<const AccelState*>(args->geometryUserPtr);
  Bounds b = state->bounded[args->primID].solid->bounds();
  // Pad by a relative margin so the float box always contains the double solid.
  Vec3 pad = (glm::abs(b.lo) + glm::abs(b.hi)) * 1e-6 + 1e-30;
  RTCBounds* o = args->bounds_o;
  o->lower_x = std::nextafter(float(b.lo.x - pad.x), -FLT_MAX);
  o->lower_y = std::nextafter(float(b.lo.y - pad.y), -FLT_MAX);
  o->lower_z = std::nextafter(float(b.lo.z - pad.z), -FLT_MAX);
  o->upper_x = std::nextafter(float(b.hi.x + pad.x), FLT_MAX);
  o->upper_y = std::nextafter(float(b.hi.y + pad.y), FLT_MAX);
  o->upper_z = std::nextafter(float(b.hi.z + pad.z), FLT_MAX);
}

void solid_intersect(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  auto* rayhit = reinterpret_cast<RTCRayHit*>(args->rayhit);
  const AccelSolid& s = ctx->state->bounded[args->primID];
  // Coincident surfaces of two entries (the same t, exactly) go to the one
  // declared first, whichever order Embree offers them in: a solid declared
  // before the best hit so far may also take a hit at exactly its t.
  double best = ctx->best->t;
  bool earlier = ctx->best_order < 0 || s.order < ctx->best_order;
  double limit = earlier && best < kInfinity ? std::nextafter(best, kInfinity) : best;
  double tmax = std::min(limit, std::min(ctx->tmax, double(rayhit->ray.tfar)));
  SurfaceHit hit;
  if (!nearest_solid_hit(s, *ctx->ray, tmax, ctx->kind, hit)) return;
  if (hit.t == best && !earlier) return;
  ctx->best->t = hit.t;
  ctx->best->object = s.object;
  ctx->best_order = s.order;
  ctx->best->solid_hit = hit;
  ctx->best->instance = -1;
  // Round up so Embree keeps offering candidates that might still be closer in double.
  rayhit->ray.tfar = std::nextafter(float(hit.t), FLT_MAX);
  rayhit->hit.geomID = args->geomID;
  rayhit->hit.primID = args->primID;
  rayhit->hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void solid_occluded(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<const QueryContext*>(args->context);
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  const AccelSolid& s = ctx->state->bounded[args->primID];
  if (ctx->opaque_only && s.see_through) return;
  SurfaceHit hit;
  if (nearest_solid_hit(s, *ctx->ray,
                        std::min(ctx->tmax, double(ray->tfar)), ctx->kind, hit))
    ray->tfar = -FLT_MAX;
}

// Rejects triangle hits on instances that are invisible to this kind of ray.
void mesh_visibility_filter(const RTCFilterFunctionNArguments* args) {
  if (!args->valid[0]) return;
  auto* ctx = reinterpret_cast<const QueryContext*>(args->context);
  unsigned inst_geom = RTCHitN_instID(args->hit, args->N, 0, 0);
  const auto& map = ctx->state->instance_of_geom_id;
  if (inst_geom >= map.size() || map[inst_geom] < 0) return;
  const AccelMeshInstance& inst = ctx->state->instances[map[inst_geom]];
  if (inst.invisible_to & ray_kind_bit(ctx->kind)) args->valid[0] = 0;
}

void embree_error(void*, RTCError code, const char* message) {
  // Out of memory is reported as an error by the accelerator (the budget's message).
  if (code == RTC_ERROR_OUT_OF_MEMORY) return;
  std::fprintf(stderr, "lucent: embree error %d: %s\n", int(code), message ? message : "");
}

// Embree maps each ray into an instance's space with the inverse of its
// transform, and aborts (an assertion in Debian's libembree3) when that ray is
// not finite. So an instance whose linear part is singular or nearly so (a
// zero scale, which Blender uses to hide objects; a projective C ABI matrix
// whose affine part is flat) is left out of the render instead of ending the
// process. (Cycles would show an instance flattened along one axis as a
// sheet; Lucent shows nothing there.) Found by fuzz_capi
// (tests/fuzz/regressions/fuzz_capi/singular-instance-matrix).
bool instance_traceable(const Mat4& to_world) {
  glm::dmat3 a(to_world);
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(a[c][r]));
  for (int r = 0; r < 3; ++r)
    if (!(std::abs(to_world[3][r]) <= 1e18)) return false;
  if (!(largest > 0.0 && largest <= 1e18)) return false;
  double det = glm::determinant(a / largest);
  if (!(std::abs(det) > 1e-12)) return false;
  glm::dmat3 inv = glm::inverse(a);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!(std::abs(inv[c][r]) <= 1e12)) return false;
  return true;
}

// Embree's memory monitor: its allocations are charged to the scene-building
// budget, and one that would exceed it is refused (Embree then fails the
// build with RTC_ERROR_OUT_OF_MEMORY). Called from Embree's threads.
bool embree_memory(void* user, ssize_t bytes, bool post) {
  auto* budget = static_cast<MemoryBudget*>(user);
  if (bytes <= 0) {
    budget->release(uint64_t(-bytes));
    return true;
  }
  return budget->try_charge(uint64_t(bytes), post);
}

}  // namespace

struct Accelerator::Impl {
  std::shared_ptr<MemoryBudget> budget;  // outlives the device (its frees are reported)
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<RTCScene> mesh_scenes;
  AccelState state;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    for (RTCScene s : mesh_scenes) rtcReleaseScene(s);
    if (device) rtcReleaseDevice(device);
  }

  void check(const char* what) {
    RTCError e = rtcGetDeviceError(device);
    if (e == RTC_ERROR_OUT_OF_MEMORY && budget) budget->check_refused("Embree's BVH");
    if (e == RTC_ERROR_OUT_OF_MEMORY)
      throw Error(std::string("out of memory: embree failed to ") + what);
    if (e != RTC_ERROR_NONE) throw Error(std::string("embree failed to ") + what + " (error " +
                                         std::to_string(int(e)) + ")");
  }
};

Accelerator::Accelerator(std::vector<AccelSolid> solids, std::vector<AccelMesh> meshes,
                         std::vector<AccelMeshInstance> instances)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.device = rtcNewDevice(nullptr);
  if (!m.device) throw Error("cannot create the Embree device");
  rtcSetDeviceErrorFunction(m.device, embree_error, nullptr);
  m.budget = current_memory_budget();
  if (m.budget) rtcSetDeviceMemoryMonitorFunction(m.device, embree_memory, m.budget.get());
  m.scene = rtcNewScene(m.device);
  rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);

  for (const AccelSolid& s : solids) {
    if (s.solid->bounds().finite()) m.state.bounded.push_back(s);
    else m.state.unbounded.push_back(s);
  }
  m.state.instances = std::move(instances);
  m.state.linear = meshes.empty() && m.state.instances.empty() &&
                   m.state.bounded.size() <= kLinearMaxSolids;
  for (const AccelSolid& s : m.state.bounded)
    m.state.bounded_boxes.push_back(padded_box(s.solid->bounds()));

  if (!m.state.bounded.empty()) {
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(m.state.bounded.size()));
    rtcSetGeometryUserData(g, &m.state);
    rtcSetGeometryBoundsFunction(g, solid_bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, solid_intersect);
    rtcSetGeometryOccludedFunction(g, solid_occluded);
    rtcCommitGeometry(g);
    m.state.solid_geom_id = rtcAttachGeometry(m.scene, g);
    rtcReleaseGeometry(g);
  }

  // One Embree scene per mesh; a mesh whose instances may be invisible to some
  // rays gets the visibility filter.
  std::vector<bool> needs_filter(meshes.size(), false);
  for (const AccelMeshInstance& inst : m.state.instances)
    if (inst.invisible_to) needs_filter.at(size_t(inst.mesh)) = true;
  for (size_t i = 0; i < meshes.size(); ++i) {
    const auto& pos = *meshes[i].positions;
    const auto& idx = *meshes[i].indices;
    RTCScene ms = rtcNewScene(m.device);
    // Robust mode: Embree's watertight triangle test, so rays aimed exactly at
    // shared edges and vertices never slip between triangles
    // (tests/render/test_stability_watertight.cpp: without it about 1% of such
    // rays leaked).
    rtcSetSceneFlags(ms, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float), pos.size()));
    if (!v) {
      rtcReleaseGeometry(g);
      rtcReleaseScene(ms);
      m.check("allocate a mesh's vertices");
      throw Error("embree could not allocate a mesh's vertices");
    }
    for (size_t k = 0; k < pos.size(); ++k) {
      v[3 * k + 0] = float(pos[k].x);
      v[3 * k + 1] = float(pos[k].y);
      v[3 * k + 2] = float(pos[k].z);
    }
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), idx.size() / 3));
    if (!t) {
      rtcReleaseGeometry(g);
      rtcReleaseScene(ms);
      m.check("allocate a mesh's triangles");
      throw Error("embree could not allocate a mesh's triangles");
    }
    for (size_t k = 0; k < idx.size(); ++k) t[k] = idx[k];
    if (needs_filter[i]) {
      rtcSetGeometryIntersectFilterFunction(g, mesh_visibility_filter);
      rtcSetGeometryOccludedFilterFunction(g, mesh_visibility_filter);
    }
    rtcCommitGeometry(g);
    rtcAttachGeometry(ms, g);
    rtcReleaseGeometry(g);
    m.mesh_scenes.push_back(ms);
    rtcCommitScene(ms);
    m.check("build a mesh's BVH");
  }
  for (size_t i = 0; i < m.state.instances.size(); ++i) {
    const AccelMeshInstance& inst = m.state.instances[i];
    if (!instance_traceable(inst.to_world)) continue;
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, m.mesh_scenes.at(size_t(inst.mesh)));
    float xf[16];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) xf[c * 4 + r] = float(inst.to_world[c][r]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, xf);
    rtcCommitGeometry(g);
    unsigned id = rtcAttachGeometry(m.scene, g);
    rtcReleaseGeometry(g);
    if (m.state.instance_of_geom_id.size() <= id) m.state.instance_of_geom_id.resize(id + 1, -1);
    m.state.instance_of_geom_id[id] = int(i);
  }
  rtcCommitScene(m.scene);
  m.check("build the scene");
}

Accelerator::~Accelerator() = default;

size_t Accelerator::solid_count() const {
  return impl_->state.bounded.size() + impl_->state.unbounded.size();
}


namespace {

void init_context(QueryContext& ctx, const Ray& ray, double tmax, RayKind kind, AccelHit* best,
                  const AccelState* state) {
  rtcInitIntersectContext(&ctx.rtc);
  ctx.ray = &ray;
  ctx.kind = kind;
  ctx.tmax = tmax;
  ctx.opaque_only = false;
  ctx.best = best;
  ctx.best_order = -1;
  ctx.state = state;
}

void init_ray(RTCRay& r, const Ray& ray, double tmax) {
  r.org_x = float(ray.origin.x);
  r.org_y = float(ray.origin.y);
  r.org_z = float(ray.origin.z);
  r.dir_x = float(ray.direction.x);
  r.dir_y = float(ray.direction.y);
  r.dir_z = float(ray.direction.z);
  r.tnear = 0.0f;
  r.tfar = tmax < double(FLT_MAX) ? std::nextafter(float(tmax), FLT_MAX) : FLT_MAX;
  r.mask = 0xFFFFFFFFu;
  r.flags = 0;
  r.time = 0.0f;
}

// Embree asserts (and aborts) on a ray whose float origin or direction is
// not finite or beyond its FLT_LARGE (1.8e18); such a ray, which a NaN
// normal or an overflowing transform can make, hits nothing.
bool traceable(const Ray& ray, double tmax) {
  constexpr double kLarge = 1e18;
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(ray.origin[i]) <= kLarge) || !(std::abs(ray.direction[i]) <= kLarge)) return false;
  return !std::isnan(tmax);
}

}  // namespace

bool Accelerator::occluded(const Ray& ray, double tmax, RayKind kind, bool opaque_only) const {
  if (!traceable(ray, tmax)) return false;
  const Impl& m = *impl_;
  SurfaceHit sh;
  if (m.state.linear) {
    for (size_t i = 0; i < m.state.bounded.size(); ++i)
      if (!(opaque_only && m.state.bounded[i].see_through) &&
          ray_meets_bounds(m.state.bounded_boxes[i], ray, 0.0, tmax) &&
          nearest_solid_hit(m.state.bounded[i], ray, tmax, kind, sh))
        return true;
    for (const AccelSolid& s : m.state.unbounded)
      if (!(opaque_only && s.see_through) && nearest_solid_hit(s, ray, tmax, kind, sh))
        return true;
    return false;
  }
  AccelHit unused;
  QueryContext ctx;
  init_context(ctx, ray, tmax, kind, &unused, &m.state);
  ctx.opaque_only = opaque_only;
  RTCRay r;
  init_ray(r, ray, tmax);
  rtcOccluded1(m.scene, &ctx.rtc, &r);
  if (r.tfar < 0.0f) return true;  // Embree found a blocker
  for (const AccelSolid& s : m.state.unbounded)
    if (!(opaque_only && s.see_through) && nearest_solid_hit(s, ray, tmax, kind, sh)) return true;
  return false;
}

bool Accelerator::intersect(const Ray& ray, double tmax, RayKind kind, AccelHit& hit) const {
  hit = AccelHit{};
  if (!traceable(ray, tmax)) return false;
  const Impl& m = *impl_;
  if (m.state.linear) return intersect_linear(ray, tmax, kind, hit);
  QueryContext ctx;
  init_context(ctx, ray, tmax, kind, &hit, &m.state);
  RTCRayHit rh;
  init_ray(rh.ray, ray, tmax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m.scene, &ctx.rtc, &rh);

  bool found = false;
  if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
    if (rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID) {
      int inst = m.state.instance_of_geom_id[rh.hit.instID[0]];
      hit.t = double(rh.ray.tfar);
      hit.object = m.state.instances[size_t(inst)].object;
      hit.instance = inst;
      hit.triangle = rh.hit.primID;
      hit.u = rh.hit.u;
      hit.v = rh.hit.v;
      found = hit.t < tmax;
    } else {
      found = true;  // the solid callback filled `hit`
    }
  }
  if (!found) hit = AccelHit{};
  return intersect_unbounded(ray, tmax, kind, found, hit);
}

bool Accelerator::intersect_linear(const Ray& ray, double tmax, RayKind kind,
                                   AccelHit& hit) const {
  const AccelState& st = impl_->state;
  bool found = false;
  double limit = tmax;
  for (size_t i = 0; i < st.bounded.size(); ++i) {
    if (!ray_meets_bounds(st.bounded_boxes[i], ray, 0.0, limit)) continue;
    SurfaceHit sh;
    if (!nearest_solid_hit(st.bounded[i], ray, limit, kind, sh)) continue;
    hit.t = sh.t;
    hit.object = st.bounded[i].object;
    hit.solid_hit = sh;
    limit = sh.t;
    found = true;
  }
  return intersect_unbounded(ray, tmax, kind, found, hit);
}

bool Accelerator::intersect_unbounded(const Ray& ray, double tmax, RayKind kind, bool found,
                                      AccelHit& hit) const {
  const Impl& m = *impl_;
  // Unbounded solids, as POV-Ray tests its infinite objects after the tree.
  double limit = found ? hit.t : tmax;
  for (const AccelSolid& s : m.state.unbounded) {
    SurfaceHit sh;
    if (nearest_solid_hit(s, ray, limit, kind, sh)) {
      hit = AccelHit{};
      hit.t = sh.t;
      hit.object = s.object;
      hit.solid_hit = sh;
      limit = sh.t;
      found = true;
    }
  }
  return found;
}

}  // namespace lucent
