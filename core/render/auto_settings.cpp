// `--auto` (see auto_settings.h). Each decision looks at the scene
// description, or renders a small pilot image through the built scene, and
// states its evidence. The pilots cost about 1/16 of one sample per pixel
// (Whitted) or 1/16 of 16 samples per pixel (path tracer).
#include "core/render/auto_settings.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/render/integrator_choice.h"
#include "core/scene/scene.h"

namespace lucent {

namespace {

std::string num(double v, int precision = 3) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

bool layers_reflect(const std::vector<TextureDesc>& layers) {
  for (const TextureDesc& t : layers) {
    if (t.finish.reflects()) return true;
    for (const TextureMapEntry& e : t.map)
      if (layers_reflect(e.layers)) return true;
  }
  return false;
}

// The materials that spawn mirror rays, in any layer or texture map (for a
// physically based one: metallic or transmissive).
int reflective_materials(const SceneDesc& d) {
  int n = 0;
  auto visit = [&](const MaterialDesc& m) {
    if (m.pbr) n += m.pbr->metallic > 0.0 || m.pbr->transmission > 0.0;
    else n += layers_reflect(texture_layers(m));
  };
  for (const MaterialDesc& m : d.materials) visit(m);
  visit(d.default_material);
  return n;
}

size_t triangle_count(const SceneDesc& d) {
  size_t n = 0;
  for (const MeshDesc& m : d.meshes) n += m.indices.size() / 3;
  return n;
}

// POV-Ray's antialias colour distance on linear colours encoded by x^(1/2.5)
// (its default +AG2.5): |dr| + |dg| + |db|.
double aa_distance(const glm::vec4& a, const glm::vec4& b) {
  auto enc = [](float v) { return std::pow(std::max(v, 0.0f), 1.0f / 2.5f); };
  return std::fabs(enc(a.r) - enc(b.r)) + std::fabs(enc(a.g) - enc(b.g)) +
         std::fabs(enc(a.b) - enc(b.b));
}

// The fraction of a pilot's pixels that differ from their left or upper
// neighbour by at least `threshold`.
double contrast_fraction(const Film& f, double threshold) {
  size_t differing = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const glm::vec4& c = f.get(x, y);
      bool d = (x > 0 && aa_distance(c, f.get(x - 1, y)) >= threshold) ||
               (y > 0 && aa_distance(c, f.get(x, y - 1)) >= threshold);
      if (d) ++differing;
    }
  return double(differing) / double(f.pixels().size());
}

RenderSettings pilot_settings(const RenderSettings& s) {
  RenderSettings p = s;
  p.width = std::max(1, s.width / 4);
  p.height = std::max(1, s.height / 4);
  p.progress = nullptr;
  p.on_pass = nullptr;
  p.progressive = false;
  p.aovs = nullptr;
  p.aa = AaSettings{};
  return p;
}

AutoDecision whitted_antialiasing(const Scene& scene, RenderSettings& s, const AutoTuning& tuning) {
  RenderSettings p = pilot_settings(s);
  p.integrator = IntegratorKind::Whitted;
  Film pilot = render_built(scene, p);
  double fraction = contrast_fraction(pilot, tuning.aa_threshold);
  std::string evidence = "a " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                         " pilot has " + num(100.0 * fraction, 2) +
                         "% of its pixels differing from a neighbour by >= " + num(tuning.aa_threshold);
  if (fraction == 0.0) {
    s.aa = AaSettings{};
    return {"antialiasing", "none (one sample at each pixel centre)",
            evidence + ": no edges or textures that alias"};
  }
  AaSettings aa;
  aa.mode = AaSettings::Mode::Adaptive;
  aa.method = tuning.aa_method;
  aa.threshold = tuning.aa_threshold;
  aa.depth = tuning.aa_depth;
  aa.jitter = false;
  aa.gamma = s.aa.gamma;
  aa.block_size = s.aa.block_size;
  s.aa = aa;
  return {"antialiasing",
          "adaptive, method " + std::to_string(aa.method) + ", threshold " + num(aa.threshold) +
              ", depth " + std::to_string(aa.depth),
          evidence + "; supersampling only the pixels that differ from a neighbour (method " +
              std::to_string(aa.method) + " at this threshold sits on the bench's error-against-time "
              "front for the SDL suite; see AutoTuning)"};
}

AutoDecision whitted_depth(const SceneDesc& desc, const Scene& scene, RenderSettings& s, bool given) {
  const int level = s.max_depth > 0 ? s.max_depth : desc.globals.max_trace_level;
  if (given) return {"recursion depth", std::to_string(level), "asked for (--max-depth)"};
  const int reflective = reflective_materials(desc);
  if (reflective == 0 && scene.all_opaque() && !desc.globals.radiosity.enabled) {
    s.max_depth = 1;
    return {"recursion depth", "1",
            "no material reflects or lets light through: every ray ends at its first hit, so "
            "max_trace_level " + std::to_string(desc.globals.max_trace_level) + " is never reached"};
  }
  return {"recursion depth", std::to_string(level) + " (the scene's max_trace_level)",
          std::to_string(reflective) + " reflective material(s)" +
              (scene.all_opaque() ? "" : ", transparency") + "; adc_bailout " +
              num(desc.globals.adc_bailout) + " already ends each ray whose weight cannot change a pixel"};
}

// Path tracer samples: two pilots with different seeds estimate the noise of
// one sample per pixel; the count is the power of two that brings the
// expected relative MSE to the target.
AutoDecision path_samples(const Scene& scene, RenderSettings& s, const AutoTuning& tuning) {
  constexpr int kPilotSpp = 16;
  RenderSettings p = pilot_settings(s);
  p.integrator = IntegratorKind::Path;
  p.spp = kPilotSpp;
  p.seed = s.seed * 2 + 1;
  Film a = render_built(scene, p);
  p.seed = s.seed * 2 + 2;
  Film b = render_built(scene, p);
  double noise = 0.0, signal = 0.0;
  for (size_t i = 0; i < a.pixels().size(); ++i)
    for (int c = 0; c < 3; ++c) {
      double x = a.pixels()[i][c], y = b.pixels()[i][c];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      noise += 0.5 * (x - y) * (x - y);  // the variance of one pilot's pixel
      double m = 0.5 * (x + y);
      signal += m * m;
    }
  double rel_one = signal > 0.0 ? noise * kPilotSpp / signal : 0.0;  // at 1 sample per pixel
  double wanted = rel_one / tuning.path_target_rel_mse;
  int spp = tuning.path_min_spp;
  while (spp < wanted && spp < tuning.path_max_spp) spp *= 2;
  s.spp = spp;
  return {"samples per pixel", std::to_string(spp),
          "two " + std::to_string(p.width) + "x" + std::to_string(p.height) + " pilots at " +
              std::to_string(kPilotSpp) + " spp measure a relative MSE of " + num(rel_one) +
              " at 1 spp; " + std::to_string(spp) + " spp brings it to " + num(rel_one / spp) +
              " (target " + num(tuning.path_target_rel_mse) + ", bounds " +
              std::to_string(tuning.path_min_spp) + " to " + std::to_string(tuning.path_max_spp) + ")"};
}

AutoDecision path_depths(const SceneDesc& desc, const RenderSettings& s, bool given) {
  const PathSettings& p = s.path;
  std::string limits = std::to_string(p.max_bounces) + " total, " + std::to_string(p.max_diffuse) +
                       " diffuse, " + std::to_string(p.max_glossy) + " glossy, " +
                       std::to_string(p.max_transmission) + " transmission, " +
                       std::to_string(p.max_transparent) + " transparent";
  if (given) return {"bounce limits", limits, "asked for"};
  bool transmits = false;
  for (const MaterialDesc& m : desc.materials)
    if (m.pbr && (m.pbr->transmission > 0.0 || m.pbr->alpha_mode != PbrMaterialDesc::AlphaMode::Opaque))
      transmits = true;
  return {"bounce limits", limits + " (Cycles' defaults)",
          std::string("Russian roulette from bounce ") + std::to_string(p.rr_min_depth) +
              " ends paths that carry little, so deeper limits cost little" +
              (transmits ? "" : "; no material transmits, so the transmission and transparent limits are never reached")};
}

void describe_fixed(const SceneDesc& desc, std::vector<AutoDecision>& out) {
  size_t tris = triangle_count(desc);
  out.push_back({"acceleration",
                 "Embree, robust mode; build quality high for the " +
                     std::to_string(desc.objects.size()) + " object(s), medium inside the " +
                     std::to_string(desc.meshes.size()) + " mesh(es) (" + std::to_string(tris) + " triangles)",
                 "a high-quality top level is cheap for a few objects; medium is Embree's default for "
                 "meshes (measured on 1M triangles: high builds about 40% slower and traces no faster)"});
  out.push_back({"shapes", "analytic",
                 "spheres, quadrics, tori, blobs and the other POV-Ray shapes are intersected exactly; "
                 "nothing is tessellated for rendering (tessellation is only for glTF export)"});
  out.push_back({"passes", "colour only",
                 "depth, normal and albedo passes are computed only when a host asks for them"});
}

}  // namespace

std::vector<AutoDecision> choose_auto_settings(const SceneDesc& desc, const Scene& scene,
                                               RenderSettings& s, const AutoGiven& given,
                                               const AutoTuning& tuning) {
  std::vector<AutoDecision> out;
  // The render itself makes the same choice again (s.integrator stays as given).
  IntegratorChoice choice = choose_integrator(scene, given.integrator ? s.integrator : IntegratorKind::Auto);
  out.push_back({"integrator", choice.kind == IntegratorKind::Path ? "path" : "whitted", choice.summary});
  if (choice.kind == IntegratorKind::Whitted) {
    if (given.aa) out.push_back({"antialiasing", "as asked", "given on the command line"});
    else out.push_back(whitted_antialiasing(scene, s, tuning));
    out.push_back(whitted_depth(desc, scene, s, given.max_depth));
  } else {
    if (given.spp) out.push_back({"samples per pixel", std::to_string(s.spp), "asked for (--spp)"});
    else out.push_back(path_samples(scene, s, tuning));
    out.push_back(path_depths(desc, s, given.path_depths));
  }
  describe_fixed(desc, out);
  return out;
}

std::vector<AutoDecision> describe_settings(const SceneDesc& desc, const RenderSettings& s) {
  std::vector<AutoDecision> out;
  IntegratorChoice choice = choose_integrator(desc, s.integrator);
  out.push_back({"integrator", choice.kind == IntegratorKind::Path ? "path" : "whitted", choice.summary});
  if (choice.kind == IntegratorKind::Whitted) {
    const AaSettings& aa = s.aa;
    std::string mode = aa.mode == AaSettings::Mode::None         ? "none"
                       : aa.mode == AaSettings::Mode::Stratified ? std::to_string(aa.spp) + " stratified samples"
                       : aa.mode == AaSettings::Mode::Contrast   ? "contrast, threshold " + num(aa.threshold) +
                                                                     ", depth " + std::to_string(aa.depth)
                                                                 : "adaptive, method " + std::to_string(aa.method) +
                                                                       ", threshold " + num(aa.threshold) +
                                                                       ", depth " + std::to_string(aa.depth);
    out.push_back({"antialiasing", mode, "as given (--auto lets Lucent choose)"});
    int level = s.max_depth > 0 ? s.max_depth : desc.globals.max_trace_level;
    out.push_back({"recursion depth", std::to_string(level), "the scene's max_trace_level or --max-depth"});
  } else {
    out.push_back({"samples per pixel", std::to_string(s.spp), "as given (--auto lets Lucent choose)"});
    out.push_back(path_depths(desc, s, true));
  }
  describe_fixed(desc, out);
  return out;
}

}  // namespace lucent
