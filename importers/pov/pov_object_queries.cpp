// SDL functions that ask about a declared object's geometry: trace(),
// inside(), min_extent() and max_extent(); and vturbulence(). The object is
// flattened into a one-object scene and built render-ready once (cached per
// object), so the answers come from the same intersection code that renders.
#include "core/base/error.h"
#include "core/materials/noise.h"
#include "core/scene/scene.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

struct ObjectProbe {
  std::unique_ptr<Scene> scene;
};

namespace {

// POV-Ray's extent of an unbounded object: +-BOUND_HUGE / 2.
constexpr double kHugeExtent = 1e10;

double clamp_extent(double x) { return std::max(-kHugeExtent, std::min(kHugeExtent, x)); }

}  // namespace

const ObjectProbe& Parser::probe_for(const std::shared_ptr<const PovObject>& o, const SourceLoc& loc) {
  auto it = probes_.find(o.get());
  if (it != probes_.end()) return *it->second.second;
  SceneDesc desc;
  desc.camera = resolve_pov_camera(PovCameraParams{});
  desc.default_material = default_material_;
  std::map<const MeshDesc*, int> meshes;
  ObjectDesc d = flatten(*o, meshes, desc);
  d.flags = ObjectFlags{};  // no_image and friends do not hide it from trace()
  desc.objects.push_back(std::move(d));
  auto probe = std::make_shared<ObjectProbe>();
  try {
    probe->scene = Scene::build(desc);
  } catch (const Error& e) {
    fail(loc, std::string("cannot prepare the object for this query: ") + e.what());
  }
  probes_[o.get()] = {o, probe};
  return *probe;
}

bool Parser::try_object_query(const Token& t, Value& out) {
  const std::string& n = t.text;
  if (n != "trace" && n != "inside" && n != "min_extent" && n != "max_extent" && n != "vturbulence")
    return false;
  expect_sym("(", ("after " + n).c_str());
  if (n == "vturbulence") {
    double lambda = parse_float();
    expect_sym(",", "in vturbulence()");
    double omega = parse_float();
    expect_sym(",", "in vturbulence()");
    double octaves = parse_float();
    expect_sym(",", "in vturbulence()");
    Vec3 p = parse_vector();
    expect_sym(")", "after vturbulence()");
    OctaveParams o;
    o.lambda = lambda;
    o.omega = omega;
    o.octaves = std::max(1, std::min(int(octaves), 10));
    out = Value::vector(vector_turbulence(p, o));
    return true;
  }
  Token at = peek();
  Value obj = parse_rvalue();
  if (obj.kind != Value::Kind::Object)
    fail(at.loc, n + "() needs an object identifier, found a " + std::string(kind_name(obj.kind)));
  const ObjectProbe& probe = probe_for(obj.object, t.loc);
  if (n == "min_extent" || n == "max_extent") {
    expect_sym(")", ("after " + n + "()").c_str());
    Bounds b = probe.scene->objects().empty() ? Bounds{} : probe.scene->object_bounds(0);
    Vec3 p = b.empty() ? Vec3(0.0) : (n == "min_extent" ? b.lo : b.hi);
    out = Value::vector(Vec3(clamp_extent(p.x), clamp_extent(p.y), clamp_extent(p.z)));
    return true;
  }
  expect_sym(",", ("in " + n + "()").c_str());
  Vec3 p = parse_vector();
  if (n == "inside") {
    expect_sym(")", "after inside()");
    bool in = !probe.scene->objects().empty() && probe.scene->inside_object(0, p);
    out = Value::number(in ? 1.0 : 0.0);
    return true;
  }
  expect_sym(",", "in trace()");
  Vec3 dir = parse_vector();
  Token normal_var;
  if (accept_sym(",")) {
    normal_var = next();
    if (normal_var.kind != TokenKind::Ident) fail(normal_var.loc, "expected an identifier for trace()'s normal");
  }
  expect_sym(")", "after trace()");
  Vec3 hit_point(0.0), normal(0.0);
  double len = glm::length(dir);
  if (len > 0.0 && !probe.scene->objects().empty()) {
    Ray ray{p, dir / len};
    AccelHit hit;
    if (probe.scene->intersect(ray, kInfinity, RayKind::Camera, hit)) {
      SurfacePoint sp = probe.scene->surface(ray, hit);
      hit_point = sp.point;
      normal = sp.normal;
    }
  }
  if (normal_var.kind == TokenKind::Ident) declare(normal_var.text, Value::vector(normal), false, normal_var.loc);
  out = Value::vector(hit_point);
  return true;
}

}  // namespace lucent::pov
