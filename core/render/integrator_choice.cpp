// The integrator choice (see integrator_choice.h).
#include "core/render/integrator_choice.h"

#include <set>
#include <sstream>

namespace lucent {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// What needs the path tracer, one line per kind of feature (first example named).
std::vector<std::string> path_features(const SceneDesc& d) {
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
                          num(p.metallic) + ")");
    if (p.roughness > 0.0)
      note("glossy", "glossy reflection: " + name + " has roughness " + num(p.roughness));
    if (p.transmission > 0.0)
      note("transmission", "physically based transmission: " + name + " (transmission " +
                               num(p.transmission) + ", ior " + num(p.ior) + ")");
    if (max_component(p.emission()) > 0.0)
      note("emission", "emissive meshes act as area lights: " + name);
    if (p.alpha_mode == PbrMaterialDesc::AlphaMode::Blend)
      note("blend", "stochastic transparency: " + name + " uses alphaMode BLEND");
  }
  if (!d.environment.empty()) note("env", "environment light (image-based or constant)");
  for (const PhysicalLightDesc& l : d.physical_lights) {
    note("physical", "physical lights in radiometric units (inverse-square falloff): '" + l.name + "'");
    bool area = l.kind == PhysicalLightDesc::Kind::Rectangle || l.kind == PhysicalLightDesc::Kind::Disk;
    if (l.radius > 0.0 || l.angle > 0.0 || area) note("soft", "soft light: '" + l.name + "' has a size");
  }
  return out;
}

}  // namespace

IntegratorChoice choose_integrator(const SceneDesc& d, IntegratorKind requested) {
  IntegratorChoice c;
  c.features = path_features(d);
  if (requested == IntegratorKind::Whitted) {
    c.kind = IntegratorKind::Whitted;
    c.summary = "whitted (asked for)";
    return c;
  }
  if (requested == IntegratorKind::Path) {
    c.kind = IntegratorKind::Path;
    c.summary = "path (asked for)";
    return c;
  }
  if (c.features.empty()) {
    c.kind = IntegratorKind::Whitted;
    c.summary = "whitted: the scene needs only what Whitted ray tracing gives (POV-Ray finishes, "
                "point, spot, parallel and area lights, perfect reflection and refraction)";
    c.features.push_back("no physically based materials, environment or physical lights");
    if (d.globals.radiosity.enabled)
      c.features.push_back("radiosity { }: diffuse interreflection by Monte Carlo gathering inside "
                           "the Whitted integrator (recursion_limit " +
                           std::to_string(d.globals.radiosity.recursion_limit) + ", brightness " +
                           num(d.globals.radiosity.brightness) + "); the specular part stays Whitted");
    return c;
  }
  c.kind = IntegratorKind::Path;
  c.summary = "path: the scene needs light transport Whitted cannot show (" + c.features.front() +
              (c.features.size() > 1 ? ", and " + std::to_string(c.features.size() - 1) + " more" : "") + ")";
  return c;
}

}  // namespace lucent
