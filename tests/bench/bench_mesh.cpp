// bench_mesh: mesh ray throughput, Lucent against a bare Embree program, on
// the same rays and the same threads (issue 6: Lucent's nearest-hit query on
// meshes must reach at least 80% of a bare rtcIntersect1 loop).
//
// The mesh is generated: a bumpy sphere of about --triangles triangles. The
// rays are the camera rays of a pinhole camera looking at it (--width x
// --height) and as many secondary rays: from each camera hit a cosine-random
// bounce off the surface, from each miss a random ray through the sphere's
// ball. Each set is traced by
//   bare      one Embree scene (RTC_SCENE_FLAG_ROBUST, as Lucent), one
//             triangle geometry, rtcIntersect1 in a TBB loop over float rays;
//   lucent    Scene::intersect on a Scene built from a SceneDesc that holds
//             the mesh (the first, cheap phase the integrators call);
//   surface   Scene::intersect then Scene::surface (the full surface data).
// Repeats are interleaved (bare, lucent, surface, bare, ...); the figures are
// medians. Output: a table on stdout and, with --json FILE, a JSON record.
// Exit 0, or 1 when the two disagree on the number of hits, 2 on bad usage.
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/scene/scene.h"

namespace lucent {
namespace {

struct Options {
  long triangles = 1000000;
  int width = 1024, height = 1024;
  int threads = 2;
  int repeats = 5;
  std::string json;
};

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<uint32_t> indices;
};

// A sphere of radius about 1 with bumps, as a latitude-longitude grid of
// rings x segments quads (two triangles each; the poles are fans of a shared
// vertex, so the mesh is closed).
Mesh bumpy_sphere(long triangles) {
  int rings = std::max(4, int(std::sqrt(double(triangles) / 4.0)));
  int segments = std::max(8, int(double(triangles) / (2.0 * rings)));
  Mesh m;
  auto radius = [](double theta, double phi) {
    return 1.0 + 0.04 * std::sin(9.0 * theta) * std::sin(11.0 * phi) +
           0.01 * std::sin(57.0 * phi + 3.0 * theta);
  };
  m.positions.push_back(Vec3(0.0, radius(0.0, 0.0), 0.0));  // north pole
  for (int r = 1; r < rings; ++r) {
    double theta = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      double phi = 2.0 * M_PI * s / segments;
      Vec3 d(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      m.positions.push_back(radius(theta, phi) * d);
    }
  }
  m.positions.push_back(Vec3(0.0, -radius(M_PI, 0.0), 0.0));  // south pole
  uint32_t south = uint32_t(m.positions.size() - 1);
  auto at = [&](int r, int s) { return uint32_t(1 + (r - 1) * segments + (s % segments)); };
  auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  for (int s = 0; s < segments; ++s) tri(0, at(1, s + 1), at(1, s));
  for (int r = 1; r < rings - 1; ++r)
    for (int s = 0; s < segments; ++s) {
      tri(at(r, s), at(r, s + 1), at(r + 1, s));
      tri(at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
    }
  for (int s = 0; s < segments; ++s) tri(south, at(rings - 1, s), at(rings - 1, s + 1));
  for (const Vec3& p : m.positions) m.normals.push_back(glm::normalize(p));
  return m;
}

// Deterministic per-index random numbers (splitmix64), in [0, 1).
double random01(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
}

Vec3 random_unit(uint64_t& state) {
  double z = 2.0 * random01(state) - 1.0, a = 2.0 * M_PI * random01(state);
  double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vec3(r * std::cos(a), r * std::sin(a), z);
}

// ---- The bare Embree program ----------------------------------------------
struct Bare {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  explicit Bare(const Mesh& m) {
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
    for (size_t k = 0; k < m.positions.size(); ++k)
      for (int c = 0; c < 3; ++c) v[3 * k + c] = float(m.positions[k][c]);
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.indices.size() / 3));
    std::copy(m.indices.begin(), m.indices.end(), t);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
  }
  ~Bare() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  // Traces one ray; true on a hit, with t and the geometric normal.
  bool trace(const Ray& ray, float& t, Vec3* ng) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = float(ray.origin.x);
    rh.ray.org_y = float(ray.origin.y);
    rh.ray.org_z = float(ray.origin.z);
    rh.ray.dir_x = float(ray.direction.x);
    rh.ray.dir_y = float(ray.direction.y);
    rh.ray.dir_z = float(ray.direction.z);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = FLT_MAX;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.flags = 0;
    rh.ray.time = 0.0f;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    t = rh.ray.tfar;
    if (ng) *ng = Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    return true;
  }
};

// ---- The rays -------------------------------------------------------------
std::vector<Ray> camera_rays(int w, int h) {
  std::vector<Ray> rays;
  rays.reserve(size_t(w) * size_t(h));
  Vec3 eye(0.3, 0.4, 3.2);
  Vec3 forward = glm::normalize(-eye), right = glm::normalize(glm::cross(forward, Vec3(0, 1, 0)));
  Vec3 up = glm::cross(right, forward);
  double half = std::tan(0.5 * 45.0 * M_PI / 180.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sx = (2.0 * (x + 0.5) / w - 1.0) * half * w / h,
             sy = (1.0 - 2.0 * (y + 0.5) / h) * half;
      rays.push_back(Ray{eye, glm::normalize(forward + sx * right + sy * up)});
    }
  return rays;
}

// From each camera hit a cosine-distributed bounce (offset off the surface);
// from each miss a random ray through the ball of radius 1.1.
std::vector<Ray> secondary_rays(const Bare& bare, const std::vector<Ray>& camera) {
  std::vector<Ray> out(camera.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, camera.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i < r.end(); ++i) {
                        uint64_t state = 0x1234567ull + i * 0x9E3779B97F4A7C15ull;
                        float t;
                        Vec3 ng;
                        if (bare.trace(camera[i], t, &ng)) {
                          Vec3 n = glm::normalize(ng);
                          if (glm::dot(n, camera[i].direction) > 0.0) n = -n;
                          Vec3 p = camera[i].at(double(t)) + 1e-4 * n;
                          Vec3 d = glm::normalize(n + random_unit(state));  // cosine about n
                          out[i] = Ray{p, d};
                        } else {
                          Vec3 o = 3.0 * random_unit(state),
                               target = 1.1 * std::cbrt(random01(state)) * random_unit(state);
                          out[i] = Ray{o, glm::normalize(target - o)};
                        }
                      }
                    });
  return out;
}

// ---- Timing ---------------------------------------------------------------
struct Pass {
  double seconds = 0.0;
  uint64_t hits = 0;
  double t_sum = 0.0;  // a checksum of the hit distances
};

template <class Trace>
Pass timed(const std::vector<Ray>& rays, Trace trace) {
  std::atomic<uint64_t> hits{0};
  std::vector<double> sums((rays.size() + 4095) / 4096, 0.0);
  auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      uint64_t h = 0;
                      double s = 0.0;
                      for (size_t i = r.begin(); i < r.end(); ++i) {
                        double t;
                        if (trace(rays[i], t)) {
                          ++h;
                          s += t;
                        }
                      }
                      hits += h;
                      sums[r.begin() / 4096] += s;
                    });
  Pass p;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.hits = hits;
  for (double s : sums) p.t_sum += s;
  return p;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Row {
  std::string rays;
  size_t count = 0;
  Pass bare, lucent, surface;
  double bare_s = 0, lucent_s = 0, surface_s = 0;  // medians
};

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--help" || a == "-h") return false;
    if (a == "--triangles" && (v = value()))
      o.triangles = std::atol(v);
    else if (a == "--width" && (v = value()))
      o.width = std::atoi(v);
    else if (a == "--height" && (v = value()))
      o.height = std::atoi(v);
    else if (a == "--threads" && (v = value()))
      o.threads = std::atoi(v);
    else if (a == "--repeats" && (v = value()))
      o.repeats = std::atoi(v);
    else if (a == "--json" && (v = value()))
      o.json = v;
    else {
      std::fprintf(stderr, "bench_mesh: unknown or incomplete option '%s'\n", a.c_str());
      return false;
    }
  }
  if (o.triangles < 8 || o.width < 1 || o.height < 1 || o.threads < 1 || o.repeats < 1) {
    std::fprintf(
        stderr, "bench_mesh: --triangles >= 8, and --width, --height, --threads, --repeats >= 1\n");
    return false;
  }
  return true;
}

int run(const Options& o) {
  tbb::global_control allow(tbb::global_control::max_allowed_parallelism, size_t(o.threads));
  Mesh mesh = bumpy_sphere(o.triangles);
  size_t triangles = mesh.indices.size() / 3;
  auto t0 = std::chrono::steady_clock::now();
  Bare bare(mesh);
  double bare_build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SceneDesc desc;
  desc.materials.push_back(MaterialDesc{});
  MeshDesc md;
  md.name = "bumpy_sphere";
  md.positions = mesh.positions;
  md.normals = mesh.normals;
  md.indices = mesh.indices;
  desc.meshes.push_back(std::move(md));
  ObjectDesc obj;
  obj.shape = MeshRefDesc{0};
  obj.material = 0;
  desc.objects.push_back(obj);
  t0 = std::chrono::steady_clock::now();
  std::unique_ptr<Scene> scene = Scene::build(desc);
  double lucent_build =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<Ray> cam = camera_rays(o.width, o.height);
  std::vector<Ray> sec = secondary_rays(bare, cam);
  std::vector<Row> rows(2);
  rows[0].rays = "camera";
  rows[1].rays = "secondary";
  const std::vector<Ray>* sets[2] = {&cam, &sec};
  auto bare_trace = [&](const Ray& r, double& t) {
    float ft;
    bool h = bare.trace(r, ft, nullptr);
    t = double(ft);
    return h;
  };
  auto lucent_trace = [&](const Ray& r, double& t) {
    AccelHit hit;
    bool h = scene->intersect(r, kInfinity, RayKind::Camera, hit);
    t = hit.t;
    return h;
  };
  auto surface_trace = [&](const Ray& r, double& t) {
    AccelHit hit;
    if (!scene->intersect(r, kInfinity, RayKind::Camera, hit)) return false;
    SurfacePoint sp = scene->surface(r, hit);
    t = hit.t + 0.0 * sp.normal.x;  // keep the surface data live
    return true;
  };
  for (int k = 0; k < 2; ++k) {
    Row& row = rows[size_t(k)];
    row.count = sets[k]->size();
    std::vector<double> b, l, s;
    for (int rep = 0; rep < o.repeats; ++rep) {  // interleaved
      // Each repeat rotates which program goes first (cache and clock effects).
      for (int j = 0; j < 3; ++j) {
        int which = (j + rep) % 3;
        if (which == 0) row.bare = timed(*sets[k], bare_trace);
        if (which == 1) row.lucent = timed(*sets[k], lucent_trace);
        if (which == 2) row.surface = timed(*sets[k], surface_trace);
      }
      b.push_back(row.bare.seconds);
      l.push_back(row.lucent.seconds);
      s.push_back(row.surface.seconds);
    }
    row.bare_s = median(b);
    row.lucent_s = median(l);
    row.surface_s = median(s);
  }

  auto mrays = [](size_t n, double s) { return s > 0 ? double(n) / s * 1e-6 : 0.0; };
  std::printf("bench_mesh: %zu triangles, %d threads, median of %d interleaved repeats\n",
              triangles, o.threads, o.repeats);
  std::printf("  build        bare Embree %.3f s, Lucent Scene::build %.3f s\n", bare_build,
              lucent_build);
  std::printf("  %-10s %9s %12s %14s %7s %16s %10s %10s\n", "rays", "count", "bare Mray/s",
              "Lucent Mray/s", "ratio", "+surface Mray/s", "bare hits", "Luc. hits");
  bool agree = true;
  for (const Row& r : rows) {
    double rb = mrays(r.count, r.bare_s), rl = mrays(r.count, r.lucent_s),
           rs = mrays(r.count, r.surface_s);
    std::printf("  %-10s %9zu %12.2f %14.2f %6.1f%% %16.2f %10llu %10llu\n", r.rays.c_str(),
                r.count, rb, rl, 100.0 * rl / rb, rs, (unsigned long long)r.bare.hits,
                (unsigned long long)r.lucent.hits);
    agree = agree && r.bare.hits == r.lucent.hits && r.lucent.hits == r.surface.hits;
  }
  if (!o.json.empty()) {
    std::ofstream js(o.json);
    js << "{\n \"triangles\": " << triangles << ",\n \"threads\": " << o.threads
       << ",\n \"repeats\": " << o.repeats << ",\n \"build_seconds\": {\"bare\": " << bare_build
       << ", \"lucent\": " << lucent_build << "},\n \"rows\": [\n";
    for (size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      char buf[1024];
      std::snprintf(
          buf, sizeof buf,
          "  {\"rays\": \"%s\", \"count\": %zu, \"bare_mrays\": %.6g, \"lucent_mrays\": %.6g, "
          "\"surface_mrays\": %.6g, \"ratio\": %.6g, \"bare_hits\": %llu, \"lucent_hits\": %llu, "
          "\"surface_hits\": %llu, \"bare_t_sum\": %.10g, \"lucent_t_sum\": %.10g}%s\n",
          r.rays.c_str(), r.count, mrays(r.count, r.bare_s), mrays(r.count, r.lucent_s),
          mrays(r.count, r.surface_s), r.bare_s / r.lucent_s, (unsigned long long)r.bare.hits,
          (unsigned long long)r.lucent.hits, (unsigned long long)r.surface.hits, r.bare.t_sum,
          r.lucent.t_sum, i + 1 < rows.size() ? "," : "");
      js << buf;
    }
    js << " ]\n}\n";
    if (!js) {
      std::fprintf(stderr, "bench_mesh: cannot write %s\n", o.json.c_str());
      return 2;
    }
  }
  if (!agree)
    std::fprintf(stderr, "bench_mesh: bare Embree and Lucent disagree on the number of hits\n");
  return agree ? 0 : 1;
}

}  // namespace
}  // namespace lucent

int main(int argc, char** argv) {
  lucent::Options o;
  if (!lucent::parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: bench_mesh [--triangles N (1000000)] [--width W --height H (1024x1024 "
                 "camera rays)]\n"
                 "                  [--threads T (2)] [--repeats R (5)] [--json FILE]\n");
    return 2;
  }
  try {
    return lucent::run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mesh: %s\n", e.what());
    return 2;
  }
}
