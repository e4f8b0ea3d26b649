// glTF meshes to MeshDesc: every triangle primitive of a mesh (triangles,
// strips and fans, indexed or not) concatenated into one vertex/index list
// with a material per triangle. Attributes: POSITION, NORMAL, TANGENT,
// TEXCOORD_0/1, COLOR_0. A primitive without normals in a mesh whose other
// primitives have them is un-indexed and given its face normals (flat, as
// glTF asks); a mesh with no normals at all leaves them empty (the Scene
// shades it flat). Tangents are generated (Lengyel) where a material has a
// normal texture and the primitive gives none.
#include <array>

#include "importers/gltf/gltf_internal.h"

namespace lucent::gltf {

namespace {

struct Primitive {
  std::vector<Vec3> positions, normals;
  std::vector<Vec2> uvs[2];
  std::vector<Vec4> tangents, colors;
  std::vector<uint32_t> indices;  // triangle list
  int material = -1;              // SceneDesc material
  int normal_texcoord = -1;       // of the glTF material
};

bool is_triangles(int mode) {
  return mode == -1 || mode == 4 || mode == 5 || mode == 6;
}

AccessorData attribute(const Context& ctx, const tinygltf::Primitive& p, const std::string& name,
                       const std::string& path, std::initializer_list<int> components, size_t count,
                       bool count_known) {
  std::string apath = path + ".attributes." + name;
  AccessorData d = read_accessor(ctx, p.attributes.at(name), apath);
  bool ok = false;
  for (int c : components) ok = ok || c == d.components;
  if (!ok)
    ctx.fail(apath, "accessor has " + std::to_string(d.components) +
                        " components per element, which " + name + " cannot have");
  if (count_known && d.count != count)
    ctx.fail(apath, "has " + std::to_string(d.count) + " elements but POSITION has " +
                        std::to_string(count));
  return d;
}

// Triangle list of a primitive from its (possibly implicit) index sequence.
std::vector<uint32_t> triangulate(const std::vector<uint32_t>& seq, int mode) {
  std::vector<uint32_t> out;
  size_t n = seq.size();
  if (mode == 5) {  // strip: triangle i is (i, i+1, i+2), every second one flipped
    for (size_t i = 0; i + 2 < n; ++i) {
      if (i % 2 == 0)
        out.insert(out.end(), {seq[i], seq[i + 1], seq[i + 2]});
      else
        out.insert(out.end(), {seq[i + 1], seq[i], seq[i + 2]});
    }
  } else if (mode == 6) {  // fan around the first vertex
    for (size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {seq[i], seq[i + 1], seq[0]});
  } else {
    out.assign(seq.begin(), seq.begin() + long(n - n % 3));
  }
  return out;
}

Primitive read_primitive(const Context& ctx, const tinygltf::Primitive& p, const std::string& path,
                         MaterialTable& materials) {
  Primitive out;
  if (!p.attributes.count("POSITION")) ctx.fail(path, "the primitive has no POSITION attribute");
  AccessorData pos = attribute(ctx, p, "POSITION", path, {3}, 0, false);
  size_t n = pos.count;
  if (n > size_t(UINT32_MAX)) ctx.fail(path, "too many vertices");
  out.positions.resize(n);
  for (size_t i = 0; i < n; ++i) out.positions[i] = {pos.at(i, 0), pos.at(i, 1), pos.at(i, 2)};
  if (p.attributes.count("NORMAL")) {
    AccessorData d = attribute(ctx, p, "NORMAL", path, {3}, n, true);
    out.normals.resize(n);
    for (size_t i = 0; i < n; ++i) {
      Vec3 v{d.at(i, 0), d.at(i, 1), d.at(i, 2)};
      double len = glm::length(v);
      out.normals[i] = len > 0.0 ? v / len : v;
    }
  }
  for (int set = 0; set < 2; ++set) {
    std::string name = "TEXCOORD_" + std::to_string(set);
    if (!p.attributes.count(name)) continue;
    AccessorData d = attribute(ctx, p, name, path, {2}, n, true);
    out.uvs[set].resize(n);
    for (size_t i = 0; i < n; ++i) out.uvs[set][i] = {d.at(i, 0), d.at(i, 1)};
  }
  if (p.attributes.count("TANGENT")) {
    AccessorData d = attribute(ctx, p, "TANGENT", path, {4}, n, true);
    out.tangents.resize(n);
    for (size_t i = 0; i < n; ++i) {
      Vec3 t{d.at(i, 0), d.at(i, 1), d.at(i, 2)};
      double len = glm::length(t);
      out.tangents[i] = Vec4(len > 0.0 ? t / len : t, d.at(i, 3) < 0.0 ? -1.0 : 1.0);
    }
  }
  if (p.attributes.count("COLOR_0")) {
    AccessorData d = attribute(ctx, p, "COLOR_0", path, {3, 4}, n, true);
    out.colors.resize(n);
    for (size_t i = 0; i < n; ++i)
      out.colors[i] = {d.at(i, 0), d.at(i, 1), d.at(i, 2), d.components == 4 ? d.at(i, 3) : 1.0};
  }
  std::vector<uint32_t> seq;
  if (p.indices >= 0) {
    seq = read_indices(ctx, p.indices, path + ".indices", n);
  } else {
    seq.resize(n);
    for (size_t i = 0; i < n; ++i) seq[i] = uint32_t(i);
  }
  int mode = p.mode < 0 ? 4 : p.mode;
  out.indices = triangulate(seq, mode);
  out.material = materials.material(p.material, path + ".material");
  out.normal_texcoord = materials.normal_texcoord(p.material);
  if (!p.targets.empty()) ctx.warn(path + ": morph targets are ignored (the base shape is used)");
  return out;
}

// Gives every triangle its own three vertices with the face normal.
void unindex_flat(Primitive& p) {
  Primitive flat;
  flat.material = p.material;
  flat.normal_texcoord = p.normal_texcoord;
  for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
    std::array<uint32_t, 3> v = {p.indices[t], p.indices[t + 1], p.indices[t + 2]};
    Vec3 n =
        glm::cross(p.positions[v[1]] - p.positions[v[0]], p.positions[v[2]] - p.positions[v[0]]);
    double len = glm::length(n);
    n = len > 0.0 ? n / len : Vec3(0.0, 0.0, 1.0);
    for (uint32_t i : v) {
      flat.indices.push_back(uint32_t(flat.positions.size()));
      flat.positions.push_back(p.positions[i]);
      flat.normals.push_back(n);
      for (int s = 0; s < 2; ++s)
        if (!p.uvs[s].empty()) flat.uvs[s].push_back(p.uvs[s][i]);
      if (!p.tangents.empty()) flat.tangents.push_back(p.tangents[i]);
      if (!p.colors.empty()) flat.colors.push_back(p.colors[i]);
    }
  }
  p = std::move(flat);
}

}  // namespace

void generate_tangents(MeshDesc& mesh, size_t first_vertex, size_t end_vertex, size_t first_index,
                       size_t end_index, int uv_set) {
  const std::vector<Vec2>& uvs = uv_set == 1 ? mesh.uvs1 : mesh.uvs;
  size_t count = end_vertex - first_vertex;
  std::vector<Vec3> sdir(count, Vec3(0.0)), tdir(count, Vec3(0.0)), face_n(count, Vec3(0.0));
  for (size_t t = first_index; t + 2 < end_index; t += 3) {
    uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    Vec3 e1 = mesh.positions[v[1]] - mesh.positions[v[0]];
    Vec3 e2 = mesh.positions[v[2]] - mesh.positions[v[0]];
    Vec3 fn = glm::cross(e1, e2);
    Vec3 s(0.0), tt(0.0);
    if (uvs.size() == mesh.positions.size()) {
      // glTF's v grows downwards while a normal map's +Y points up the
      // image, so the bitangent follows -v: work in (u, -v).
      Vec2 d1 = uvs[v[1]] - uvs[v[0]], d2 = uvs[v[2]] - uvs[v[0]];
      d1.y = -d1.y;
      d2.y = -d2.y;
      double det = d1.x * d2.y - d2.x * d1.y;
      if (std::abs(det) > 1e-20) {
        double r = 1.0 / det;
        s = (e1 * d2.y - e2 * d1.y) * r;
        tt = (e2 * d1.x - e1 * d2.x) * r;
      }
    }
    for (uint32_t i : v) {
      sdir[i - first_vertex] += s;
      tdir[i - first_vertex] += tt;
      face_n[i - first_vertex] += fn;
    }
  }
  mesh.tangents.resize(mesh.positions.size(), Vec4(1.0, 0.0, 0.0, 1.0));
  for (size_t k = 0; k < count; ++k) {
    size_t i = first_vertex + k;
    Vec3 n = mesh.normals.size() == mesh.positions.size() ? mesh.normals[i] : face_n[k];
    double nl = glm::length(n);
    n = nl > 0.0 ? n / nl : Vec3(0.0, 0.0, 1.0);
    Vec3 t = sdir[k] - n * glm::dot(n, sdir[k]);  // Gram-Schmidt
    double tl = glm::length(t);
    if (tl < 1e-12) {  // no usable uvs: any direction perpendicular to n
      Vec3 a = std::abs(n.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
      t = glm::cross(glm::cross(n, a), n);
      tl = glm::length(t);
    }
    t /= tl;
    double w = glm::dot(glm::cross(n, t), tdir[k]) < 0.0 ? -1.0 : 1.0;
    mesh.tangents[i] = Vec4(t, w);
  }
}

MeshDesc convert_mesh(const Context& ctx, int index, MaterialTable& materials) {
  const tinygltf::Mesh& gm = ctx.model.meshes[size_t(index)];
  std::string path = at("meshes", size_t(index));
  MeshDesc mesh;
  mesh.name = gm.name.empty() ? "mesh " + std::to_string(index) : gm.name;
  mesh.loc = ctx.loc();

  std::vector<Primitive> prims;
  for (size_t k = 0; k < gm.primitives.size(); ++k) {
    const tinygltf::Primitive& p = gm.primitives[k];
    std::string ppath = path + at(".primitives", k);
    if (!is_triangles(p.mode)) {
      if (p.mode < 0 || p.mode > 6) ctx.fail(ppath, "unknown mode " + std::to_string(p.mode));
      ctx.warn(ppath + ": points and lines are not rendered; primitive skipped");
      continue;
    }
    prims.push_back(read_primitive(ctx, p, ppath, materials));
  }
  bool any_normals = false, any_uv[2] = {false, false}, any_colors = false, any_tangents = false;
  for (const Primitive& p : prims) {
    any_normals = any_normals || !p.normals.empty();
    for (int s = 0; s < 2; ++s) any_uv[s] = any_uv[s] || !p.uvs[s].empty();
    any_colors = any_colors || !p.colors.empty();
    any_tangents = any_tangents || !p.tangents.empty() || p.normal_texcoord >= 0;
  }
  for (Primitive& p : prims) {
    if (any_normals && p.normals.empty()) unindex_flat(p);
    size_t base = mesh.positions.size(), ibase = mesh.indices.size();
    if (base + p.positions.size() > size_t(UINT32_MAX)) ctx.fail(path, "too many vertices");
    size_t n = p.positions.size();
    mesh.positions.insert(mesh.positions.end(), p.positions.begin(), p.positions.end());
    if (any_normals) mesh.normals.insert(mesh.normals.end(), p.normals.begin(), p.normals.end());
    for (int s = 0; s < 2; ++s) {
      std::vector<Vec2>& dst = s == 0 ? mesh.uvs : mesh.uvs1;
      if (!any_uv[s]) continue;
      if (p.uvs[s].empty())
        dst.resize(dst.size() + n, Vec2(0.0));
      else
        dst.insert(dst.end(), p.uvs[s].begin(), p.uvs[s].end());
    }
    if (any_colors) {
      if (p.colors.empty())
        mesh.colors.resize(mesh.colors.size() + n, Vec4(1.0));
      else
        mesh.colors.insert(mesh.colors.end(), p.colors.begin(), p.colors.end());
    }
    for (uint32_t i : p.indices) mesh.indices.push_back(uint32_t(base + i));
    mesh.triangle_materials.resize(mesh.indices.size() / 3, p.material);
    if (any_tangents) {
      if (p.tangents.empty()) {
        generate_tangents(mesh, base, base + n, ibase, mesh.indices.size(),
                          p.normal_texcoord == 1 ? 1 : 0);
      } else {
        mesh.tangents.resize(base);
        mesh.tangents.insert(mesh.tangents.end(), p.tangents.begin(), p.tangents.end());
      }
    }
  }
  return mesh;
}

}  // namespace lucent::gltf
