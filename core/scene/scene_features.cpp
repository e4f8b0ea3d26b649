// The path-tracing features of a scene description (see scene_features.h).
#include "core/scene/scene_features.h"

#include <set>
#include <sstream>

namespace lucent {

std::string feature_number(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::vector<std::string> path_tracing_features(const SceneDesc& d) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  auto note = [&](const std::string& key, const std::string& text) {
    if (seen.insert(key).second) out.push_back(text);
  };
  for (const MaterialDesc& m : d.materials) {
    if (!m.pbr) continue;
    const PbrMaterialDesc& p = *m.pbr;
    std::string name = m.name.empty() ? "a material" : "material '" + m.name + "'";
    if (p.metallic < 1.0 && p.transmission < 1.0)
      note("diffuse", "diffuse interreflection: " + name + " has a diffuse part (metallic " +
                          feature_number(p.metallic) + ")");
    if (p.roughness > 0.0)
      note("glossy", "glossy reflection: " + name + " has roughness " + feature_number(p.roughness));
    if (p.transmission > 0.0)
      note("transmission", "physically based transmission: " + name + " (transmission " +
                               feature_number(p.transmission) + ", ior " + feature_number(p.ior) + ")");
    if (max_component(p.emission()) > 0.0)
      note("emission", "emissive meshes act as area lights: " + name);
    if (p.alpha_mode == PbrMaterialDesc::AlphaMode::Blend)
      note("blend", "stochastic transparency: " + name + " uses alphaMode BLEND");
  }
  if (!d.environment.empty()) note("env", "environment light (image-based or constant)");
  for (const PhysicalLightDesc& l : d.physical_lights) {
    note("physical",
         "physical lights in radiometric units (inverse-square falloff): '" + l.name + "'");
    bool area =
        l.kind == PhysicalLightDesc::Kind::Rectangle || l.kind == PhysicalLightDesc::Kind::Disk;
    if (l.radius > 0.0 || l.angle > 0.0 || area)
      note("soft", "soft light: '" + l.name + "' has a size");
  }
  return out;
}

}  // namespace lucent
