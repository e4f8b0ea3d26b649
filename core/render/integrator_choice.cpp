// The integrator choice (see integrator_choice.h).
#include "core/render/integrator_choice.h"

#include "core/scene/scene.h"
#include "core/scene/scene_features.h"

namespace lucent {

IntegratorChoice choose_integrator(const SceneDesc& d, IntegratorKind requested) {
  return choose_integrator(path_tracing_features(d), d.globals, requested);
}

IntegratorChoice choose_integrator(const Scene& scene, IntegratorKind requested) {
  return choose_integrator(scene.path_features(), scene.globals(), requested);
}

IntegratorChoice choose_integrator(const std::vector<std::string>& features, const GlobalSettings& g,
                                   IntegratorKind requested) {
  IntegratorChoice c;
  c.features = features;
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
    if (g.radiosity.enabled)
      c.features.push_back("radiosity { }: diffuse interreflection by Monte Carlo gathering inside "
                           "the Whitted integrator (recursion_limit " +
                           std::to_string(g.radiosity.recursion_limit) + ", brightness " +
                           feature_number(g.radiosity.brightness) + "); the specular part stays Whitted");
    return c;
  }
  c.kind = IntegratorKind::Path;
  c.summary = "path: the scene needs light transport Whitted cannot show (" + c.features.front() +
              (c.features.size() > 1 ? ", and " + std::to_string(c.features.size() - 1) + " more" : "") + ")";
  return c;
}

}  // namespace lucent
