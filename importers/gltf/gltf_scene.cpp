// The glTF scene graph: scene selection, node transforms (matrix or TRS)
// composed down the hierarchy, one ObjectDesc per node placing a mesh
// (instancing), cameras (perspective, orthographic, or a default framing the
// scene's bounds down -Z), KHR_lights_punctual lights converted to Cycles'
// radiometric units (see gltf_importer.h) and the environment.
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "importers/gltf/gltf_internal.h"

namespace lucent::gltf {

namespace {

// Deepest node hierarchy walked (the walk recurses once per level).
constexpr size_t kMaxNodeDepth = 256;  // 1000 overflowed the stack under ASan (make test-asan)

struct CameraUse {
  int camera;
  Mat4 world;
};

struct Walker {
  const Context& ctx;
  SceneDesc& out;
  MaterialTable materials;
  std::vector<int> mesh_map;  // glTF mesh -> SceneDesc mesh (-2: not yet, -1: no triangles)
  std::vector<CameraUse> cameras;
  std::vector<bool> on_path;
  size_t depth = 0;  // nodes on the path from the root
  int light_nodes = 0;

  Walker(const Context& c, SceneDesc& o)
      : ctx(c),
        out(o),
        materials(c, o),
        mesh_map(c.model.meshes.size(), -2),
        on_path(c.model.nodes.size(), false) {}

  int mesh(int index, const std::string& path) {
    if (index < 0 || size_t(index) >= ctx.model.meshes.size())
      ctx.fail(path, "mesh " + std::to_string(index) + " does not exist (the file has " +
                         std::to_string(ctx.model.meshes.size()) + ")");
    int& slot = mesh_map[size_t(index)];
    if (slot == -2) {
      MeshDesc md = convert_mesh(ctx, index, materials);
      if (md.indices.empty()) {
        slot = -1;
      } else {
        out.meshes.push_back(std::move(md));
        slot = int(out.meshes.size()) - 1;
      }
    }
    return slot;
  }

  void light(int node, const Mat4& world) {
    const tinygltf::Node& n = ctx.model.nodes[size_t(node)];
    auto it = n.extensions.find("KHR_lights_punctual");
    if (it == n.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return;
    std::string path = at("nodes", size_t(node)) + ".extensions.KHR_lights_punctual.light";
    const tinygltf::Value& v = it->second.Get("light");
    int index = v.IsNumber() ? int(v.GetNumberAsDouble()) : -1;
    if (index < 0 || size_t(index) >= ctx.model.lights.size())
      ctx.fail(path, "light " + std::to_string(index) + " does not exist (the file has " +
                         std::to_string(ctx.model.lights.size()) + ")");
    const tinygltf::Light& gl = ctx.model.lights[size_t(index)];
    std::string json_light = "extensions.KHR_lights_punctual.lights[" + std::to_string(index) + "]";
    require_finite(ctx, json_light + ".color", gl.color);
    require_finite(ctx, json_light, {gl.intensity, gl.range, gl.spot.innerConeAngle, gl.spot.outerConeAngle});
    PhysicalLightDesc l;
    l.name = gl.name;
    l.loc = ctx.loc();
    Color color(1.0);
    if (gl.color.size() == 3) color = {gl.color[0], gl.color[1], gl.color[2]};
    l.intensity = color * (gl.intensity / kGltfWattsToLumens);
    l.position = Vec3(world * Vec4(0.0, 0.0, 0.0, 1.0));
    Vec3 dir = Vec3(world * Vec4(0.0, 0.0, -1.0, 0.0));
    double len = glm::length(dir);
    l.direction = len > 0.0 ? dir / len : Vec3(0.0, 0.0, -1.0);
    std::string lpath = at("extensions.KHR_lights_punctual.lights", size_t(index));
    if (gl.type == "point") {
      l.kind = PhysicalLightDesc::Kind::Point;
    } else if (gl.type == "spot") {
      l.kind = PhysicalLightDesc::Kind::Spot;
      l.inner_cone = gl.spot.innerConeAngle;
      l.outer_cone = gl.spot.outerConeAngle;
      if (!(l.inner_cone >= 0.0 && l.inner_cone < l.outer_cone && l.outer_cone <= kPi / 2.0 + 1e-9))
        ctx.fail(lpath + ".spot",
                 "cone angles must satisfy 0 <= innerConeAngle < outerConeAngle <= pi/2");
    } else if (gl.type == "directional") {
      l.kind = PhysicalLightDesc::Kind::Directional;
    } else {
      ctx.fail(lpath + ".type", "unknown light type '" + gl.type + "'");
    }
    // glTF lights are points; a radius may travel in the light's extras as
    // `radius` or `blender_radius` (metres; a Blender light's soft size kept
    // as a custom property by the exporter's export_extras), making a point
    // or spot a sphere light with soft shadows.
    for (const char* key : {"radius", "blender_radius"}) {
      if (!gl.extras.IsObject() || !gl.extras.Has(key)) continue;
      const tinygltf::Value& r = gl.extras.Get(key);
      double radius = r.IsNumber() ? r.GetNumberAsDouble() : -1.0;
      if (!(radius >= 0.0) || !std::isfinite(radius))
        ctx.fail(lpath + ".extras." + key, "a light radius must be a non-negative number");
      if (l.kind != PhysicalLightDesc::Kind::Directional) l.radius = radius;
    }
    out.physical_lights.push_back(l);
    ++light_nodes;
  }

  void node(int index, const Mat4& parent, const std::string& path) {
    if (index < 0 || size_t(index) >= ctx.model.nodes.size())
      ctx.fail(path, "node " + std::to_string(index) + " does not exist (the file has " +
                         std::to_string(ctx.model.nodes.size()) + ")");
    std::string npath = at("nodes", size_t(index));
    if (on_path[size_t(index)]) ctx.fail(npath, "the node hierarchy has a cycle through this node");
    on_path[size_t(index)] = true;
    // The walk recurses: a chain of many thousand nodes would overflow the stack.
    if (++depth > kMaxNodeDepth)
      ctx.fail(npath,
               "the node hierarchy is more than " + std::to_string(kMaxNodeDepth) + " levels deep");
    const tinygltf::Node& n = ctx.model.nodes[size_t(index)];
    Mat4 world = parent * node_matrix(ctx, index);
    if (n.mesh >= 0) {
      int m = mesh(n.mesh, npath + ".mesh");
      if (m >= 0) {
        ObjectDesc obj;
        obj.name = n.name.empty() ? npath : n.name;
        obj.shape = MeshRefDesc{m};
        try {
          obj.transform = Transform::from_matrix(world);
          obj.loc = ctx.loc();
          out.objects.push_back(std::move(obj));
        } catch (const Error&) {
          ctx.warn(npath + ": singular transform (a zero scale); its mesh is not placed");
        }
      }
      if (n.skin >= 0)
        ctx.warn(npath + ": skinning is ignored (the mesh is placed in its bind pose)");
    }
    if (n.camera >= 0) {
      if (size_t(n.camera) >= ctx.model.cameras.size())
        ctx.fail(npath + ".camera", "camera " + std::to_string(n.camera) + " does not exist");
      cameras.push_back({n.camera, world});
    }
    light(index, world);
    for (size_t k = 0; k < n.children.size(); ++k)
      node(n.children[k], world, npath + at(".children", k));
    on_path[size_t(index)] = false;
    --depth;
  }
};

CameraDesc camera_from(const Context& ctx, const CameraUse& use) {
  const tinygltf::Camera& c = ctx.model.cameras[size_t(use.camera)];
  std::string path = at("cameras", size_t(use.camera));
  CameraDesc d;
  d.loc = ctx.loc();
  d.location = Vec3(use.world * Vec4(0.0, 0.0, 0.0, 1.0));
  Vec3 fwd = Vec3(use.world * Vec4(0.0, 0.0, -1.0, 0.0));
  Vec3 up = Vec3(use.world * Vec4(0.0, 1.0, 0.0, 0.0));
  if (glm::length(fwd) == 0.0) ctx.fail(path, "the camera's node has a singular transform");
  fwd = glm::normalize(fwd);
  up -= fwd * glm::dot(fwd, up);
  if (glm::length(up) == 0.0) ctx.fail(path, "the camera's node has a singular transform");
  up = glm::normalize(up);
  Vec3 right = glm::cross(fwd, up);  // glTF cameras: +X right, +Y up, looking down -Z
  d.direction = fwd;
  double render_aspect = double(ctx.opts.image_width) / double(ctx.opts.image_height);
  if (c.type == "orthographic") {
    d.kind = CameraDesc::Kind::Orthographic;
    if (c.orthographic.xmag == 0.0 || c.orthographic.ymag == 0.0)
      ctx.fail(path + ".orthographic", "xmag and ymag must not be zero");
    d.up = up * (2.0 * std::abs(c.orthographic.ymag));
    d.right = right * (2.0 * std::abs(c.orthographic.xmag));
  } else if (c.type == "perspective") {
    double yfov = c.perspective.yfov;
    if (!(yfov > 0.0 && yfov < kPi))
      ctx.fail(path + ".perspective.yfov", "yfov must be in (0, pi)");
    double aspect = c.perspective.aspectRatio > 0.0 ? c.perspective.aspectRatio : render_aspect;
    double h = 2.0 * std::tan(yfov / 2.0);
    d.up = up * h;
    d.right = right * (h * aspect);
  } else {
    ctx.fail(path + ".type", "unknown camera type '" + c.type + "'");
  }
  return d;
}

// A camera looking down -Z at the scene's bounds, as glTF viewers frame a
// model: a 45 degree vertical field of view, far enough back that the
// bounding sphere fits the narrower of the two fields of view.
CameraDesc default_camera(const Context& ctx, const SceneDesc& out) {
  Bounds b;
  for (const ObjectDesc& o : out.objects) {
    const MeshDesc& m = out.meshes[size_t(std::get<MeshRefDesc>(o.shape).mesh)];
    for (const Vec3& p : m.positions) b.extend(o.transform.point(p));
  }
  Vec3 center(0.0);
  double radius = 1.0;
  if (!b.empty()) {
    center = (b.lo + b.hi) * 0.5;
    radius = std::max(glm::length(b.hi - b.lo) * 0.5, 1e-6);
  }
  double aspect = double(ctx.opts.image_width) / double(ctx.opts.image_height);
  double yfov = kPi / 4.0;
  double half_min = std::min(std::atan(std::tan(yfov / 2.0) * aspect), yfov / 2.0);
  double dist = radius / std::sin(half_min);
  CameraDesc d;
  d.loc = ctx.loc();
  d.location = center + Vec3(0.0, 0.0, dist);
  d.direction = {0.0, 0.0, -1.0};
  double h = 2.0 * std::tan(yfov / 2.0);
  d.up = {0.0, h, 0.0};
  d.right = {h * aspect, 0.0, 0.0};
  return d;
}

}  // namespace

Mat4 node_matrix(const Context& ctx, int node) {
  const tinygltf::Node& n = ctx.model.nodes[size_t(node)];
  std::string path = at("nodes", size_t(node));
  require_finite(ctx, path + ".matrix", n.matrix);
  require_finite(ctx, path + ".translation", n.translation);
  require_finite(ctx, path + ".rotation", n.rotation);
  require_finite(ctx, path + ".scale", n.scale);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) ctx.fail(path + ".matrix", "a matrix has 16 numbers");
    Mat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[size_t(c * 4 + r)];  // column-major
    return m;
  }
  Mat4 t(1.0), r(1.0), s(1.0);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) ctx.fail(path + ".translation", "a translation has 3 numbers");
    t[3] = Vec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) ctx.fail(path + ".rotation", "a rotation has 4 numbers");
    glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // (w, x, y, z)
    double len = glm::length(q);
    if (!(len > 0.0)) ctx.fail(path + ".rotation", "a rotation quaternion must not be zero");
    r = glm::mat4_cast(q / len);
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) ctx.fail(path + ".scale", "a scale has 3 numbers");
    s[0][0] = n.scale[0];
    s[1][1] = n.scale[1];
    s[2][2] = n.scale[2];
  }
  return t * r * s;
}

// glTF's node hierarchy is a forest: every node has at most one parent and a
// scene's roots are nobody's children, each listed once. Without this check a
// file whose nodes list the next one twice, 60 deep, would place 2^60 copies.
void check_single_parents(const Context& ctx, const std::vector<int>& roots,
                          const std::string& root_path) {
  const tinygltf::Model& m = ctx.model;
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const std::vector<int>& ch = m.nodes[i].children;
    for (size_t k = 0; k < ch.size(); ++k) {
      if (ch[k] < 0 || size_t(ch[k]) >= m.nodes.size()) continue;  // the walk names it
      int& p = parent[size_t(ch[k])];
      if (p >= 0)
        ctx.fail(at("nodes", i) + at(".children", k),
                 "node " + std::to_string(ch[k]) + " is already a child of " +
                     at("nodes", size_t(p)) + " (a glTF node has at most one parent)");
      p = int(i);
    }
  }
  std::vector<bool> listed(m.nodes.size(), false);
  for (size_t k = 0; k < roots.size(); ++k) {
    if (roots[k] < 0 || size_t(roots[k]) >= m.nodes.size()) continue;
    size_t r = size_t(roots[k]);
    if (parent[r] >= 0) {
      // Up the (single) parents: back at r is a cycle, else r is not a root.
      int up = parent[r];
      for (size_t steps = 0; up >= 0 && size_t(up) != r && steps < m.nodes.size(); ++steps)
        up = parent[size_t(up)];
      if (up >= 0 && size_t(up) == r)
        ctx.fail(at("nodes", r), "the node hierarchy has a cycle through this node");
      ctx.fail(at(root_path, k), "node " + std::to_string(r) + " is a child of " +
                                     at("nodes", size_t(parent[r])) + ", not a root");
    }
    if (listed[r]) ctx.fail(at(root_path, k), "node " + std::to_string(r) + " is listed twice");
    listed[r] = true;
  }
}

void convert_scene(const Context& ctx, SceneDesc& out) {
  const tinygltf::Model& m = ctx.model;
  Walker w(ctx, out);
  std::vector<int> roots;
  std::string root_path;
  int scene = ctx.opts.scene >= 0 ? ctx.opts.scene : (m.defaultScene >= 0 ? m.defaultScene : 0);
  if (ctx.opts.scene >= 0 && size_t(ctx.opts.scene) >= m.scenes.size())
    throw Error(ctx.loc(), "--gltf-scene " + std::to_string(ctx.opts.scene) + ": the file has " +
                               std::to_string(m.scenes.size()) + " scenes");
  if (!m.scenes.empty()) {
    if (size_t(scene) >= m.scenes.size())
      ctx.fail("scene", "scene " + std::to_string(scene) + " does not exist (the file has " +
                            std::to_string(m.scenes.size()) + ")");
    roots = m.scenes[size_t(scene)].nodes;
    root_path = at("scenes", size_t(scene)) + ".nodes";
  } else {  // no scenes: every node that is nobody's child
    std::vector<bool> child(m.nodes.size(), false);
    for (const tinygltf::Node& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < m.nodes.size()) child[size_t(c)] = true;
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (!child[i]) roots.push_back(int(i));
    root_path = "nodes";
  }
  check_single_parents(ctx, roots, root_path);
  for (size_t k = 0; k < roots.size(); ++k) w.node(roots[k], Mat4(1.0), at(root_path, k));

  // Camera: --camera N, else the first one the scene places, else a default.
  const CameraUse* use = nullptr;
  if (ctx.opts.camera >= 0) {
    if (size_t(ctx.opts.camera) >= m.cameras.size())
      throw Error(ctx.loc(), "--camera " + std::to_string(ctx.opts.camera) + ": the file has " +
                                 std::to_string(m.cameras.size()) + " cameras");
    for (const CameraUse& c : w.cameras)
      if (c.camera == ctx.opts.camera) {
        use = &c;
        break;
      }
    if (!use)
      throw Error(ctx.loc(), "--camera " + std::to_string(ctx.opts.camera) +
                                 ": no node of the chosen scene places that camera");
  } else if (!w.cameras.empty()) {
    use = &w.cameras.front();
  }
  out.camera = use ? camera_from(ctx, *use) : default_camera(ctx, out);

  // Environment.
  const GltfOptions& o = ctx.opts;
  if (!o.env_file.empty() || o.env_color || w.light_nodes == 0) {
    EnvironmentDesc env;
    env.color = o.env_color ? *o.env_color : Color(1.0);
    env.strength = o.env_strength;
    env.loc = ctx.loc();
    if (!o.env_file.empty()) {
      // Values as stored, in the file's precision (RGB read; alpha ignored).
      DecodedImage img = decode_image_file(o.env_file, true, true);
      keep_channels(img, 4);
      ImageDesc id;
      id.name = o.env_file;
      id.width = img.width;
      id.height = img.height;
      id.channels = img.channels;
      id.pixels = stored_pixels(std::move(img));
      id.loc = SourceLoc{o.env_file, 0, 0};
      out.images.push_back(std::move(id));
      env.image = int(out.images.size()) - 1;
    }
    out.environment.push_back(env);
  }
}

}  // namespace lucent::gltf
