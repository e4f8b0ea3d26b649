// The C ABI's textures and materials: image textures from files (PNG by
// libpng, other formats by the OpenImageIO plugin; kept in the file's
// precision) or the caller's pixels (row 0 at the bottom, flipped to
// ImageDesc's top row first; floats that are exactly 8-bit values kept as
// bytes), the physically based material with its texture slots mapped onto
// glTF's (metallic and roughness combined into one image, G = roughness,
// B = metallic; a separate alpha texture folded into the base colour's
// alpha), and the POV-Ray finish material for Whitted.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "capi/capi_internal.h"
#include "core/image/decoded_image.h"

namespace {

using lucent::ImageDesc;
using lucent::capi::BadArgument;
using lucent::capi::fail;
using lucent::capi::finite;
using lucent::capi::kBad;
using lucent::capi::kOwnImage;
using lucent::capi::on_scene;
using lucent::capi::vec3;
using ImagePtr = std::shared_ptr<const ImageDesc>;

// Channel `c` (clamped to the image's last) of the texel nearest to (u, v) in [0, 1)^2.
float nearest(const ImageDesc& im, double u, double v, int c) {
  int x = std::min(im.width - 1, int(u * im.width));
  int y = std::min(im.height - 1, int(v * im.height));
  c = std::min(c, im.channels - 1);
  return im.pixels[(size_t(y) * size_t(im.width) + size_t(x)) * size_t(im.channels) + size_t(c)];
}

// A new image of `like`'s size whose texel (x, y) is f(u, v) per channel,
// with u, v the texel centre in [0, 1); 8-bit when every value is one an
// 8-bit image holds (the channels of 8-bit sources), float otherwise.
template <class F>
ImagePtr make_image(const ImageDesc& like, int channels, const std::string& name, bool linear, F&& f) {
  auto im = std::make_shared<ImageDesc>();
  im->name = name;
  im->width = like.width;
  im->height = like.height;
  im->channels = channels;
  im->linear = linear;
  std::vector<float> values(size_t(like.width) * size_t(like.height) * size_t(channels));
  for (int y = 0; y < like.height; ++y)
    for (int x = 0; x < like.width; ++x) {
      double u = (x + 0.5) / like.width, v = (y + 0.5) / like.height;
      float* o = &values[(size_t(y) * size_t(like.width) + size_t(x)) * size_t(channels)];
      f(x, y, u, v, o);
    }
  im->pixels = lucent::ImagePixels::narrowed(std::move(values));
  return im;
}

const ImageDesc* texture(const LucentScene& s, int32_t id, const char* field) {
  if (id == -1) return nullptr;
  if (id < 0 || size_t(id) >= s.textures.size())
    throw BadArgument(std::string("material.") + field + " is " + std::to_string(id) + ", but the scene has " +
                      std::to_string(s.textures.size()) + " textures (-1: none)");
  return s.textures[size_t(id)].get();
}

// LucentPbrMaterial -> a material record (checked).
lucent::capi::MaterialRecord pbr_record(const LucentScene& s, const LucentPbrMaterial* given) {
  LucentPbrMaterial copy;  // the caller's struct, as this library's
  if (std::string bad = lucent::capi::copy_in(given, copy, "material"); !bad.empty()) throw BadArgument(bad);
  const LucentPbrMaterial* m = &copy;
  std::string bad = lucent::capi::not_finite(
      "material", {{"base_color", m->base_color, 4}, {"emission", m->emission, 3}, {"metallic", &m->metallic},
                   {"roughness", &m->roughness}, {"emission_strength", &m->emission_strength},
                   {"transmission", &m->transmission}, {"ior", &m->ior}, {"alpha_cutoff", &m->alpha_cutoff},
                   {"specular", &m->specular}, {"normal_strength", &m->normal_strength}});
  if (!bad.empty()) throw BadArgument(bad);
  if (m->emission_strength < 0.0f || m->emission[0] < 0.0f || m->emission[1] < 0.0f || m->emission[2] < 0.0f)
    throw BadArgument("material emission must not be negative");
  if (m->base_color[0] < 0.0f || m->base_color[1] < 0.0f || m->base_color[2] < 0.0f)
    throw BadArgument("material.base_color must not be negative");
  if (m->specular < 0.0f) throw BadArgument("material.specular must not be negative");
  if (!(m->ior > 0.0f)) throw BadArgument("material.ior must be > 0");
  if (!lucent::capi::in(m->alpha_mode, 0, 2)) throw BadArgument("material.alpha_mode must be 0, 1 or 2");
  const ImageDesc* base = texture(s, m->base_color_texture, "base_color_texture");
  const ImageDesc* metal = texture(s, m->metallic_texture, "metallic_texture");
  const ImageDesc* rough = texture(s, m->roughness_texture, "roughness_texture");
  const ImageDesc* normal = texture(s, m->normal_texture, "normal_texture");
  const ImageDesc* emit = texture(s, m->emission_texture, "emission_texture");
  const ImageDesc* alpha = texture(s, m->alpha_texture, "alpha_texture");

  lucent::capi::MaterialRecord r;
  auto p = std::make_shared<lucent::PbrMaterialDesc>();
  p->base_color = lucent::Vec4(m->base_color[0], m->base_color[1], m->base_color[2],
                               std::clamp(m->base_color[3], 0.0f, 1.0f));
  p->metallic = std::clamp(double(m->metallic), 0.0, 1.0);
  p->roughness = std::clamp(double(m->roughness), 0.0, 1.0);
  p->emissive = vec3(m->emission);
  p->emissive_strength = m->emission_strength;
  p->transmission = std::clamp(double(m->transmission), 0.0, 1.0);
  p->ior = m->ior;
  p->specular = m->specular;
  p->double_sided = m->double_sided != 0;
  p->alpha_mode = static_cast<lucent::PbrMaterialDesc::AlphaMode>(m->alpha_mode);
  p->alpha_cutoff = m->alpha_cutoff;
  if (base) p->base_color_tex.image = m->base_color_texture;
  if (alpha && m->alpha_texture != m->base_color_texture) {
    // Fold the alpha texture's first channel into the base colour's alpha
    // (at the base colour texture's size; nearest where sizes differ).
    const ImageDesc& like = base ? *base : *alpha;
    r.own.push_back(make_image(like, 4, "base colour with alpha", base ? base->linear : false,
                               [&](int, int, double u, double v, float* o) {
                                 for (int c = 0; c < 3; ++c) o[c] = base ? nearest(*base, u, v, c) : 1.0f;
                                 if (base && base->channels < 3) o[1] = o[2] = o[0];
                                 o[3] = nearest(*alpha, u, v, 0) * (base && base->channels == 4 ? nearest(*base, u, v, 3) : 1.0f);
                               }));
    p->base_color_tex.image = kOwnImage + int(r.own.size() - 1);
  }
  if (metal || rough) {
    // One metallicRoughness image: G = roughness, B = metallic; a factor is 1
    // where its texture is given (the texture replaces the constant).
    const ImageDesc& like = rough ? *rough : *metal;
    r.own.push_back(make_image(like, 3, "metallic-roughness", true, [&](int, int, double u, double v, float* o) {
      o[0] = 1.0f;
      o[1] = rough ? nearest(*rough, u, v, 0) : 1.0f;
      o[2] = metal ? nearest(*metal, u, v, 0) : 1.0f;
    }));
    p->metallic_roughness_tex.image = kOwnImage + int(r.own.size() - 1);
    if (metal) p->metallic = 1.0;
    if (rough) p->roughness = 1.0;
  }
  if (normal) {
    p->normal_tex.image = m->normal_texture;
    p->normal_tex.strength = m->normal_strength;
  }
  if (emit) p->emissive_tex.image = m->emission_texture;
  r.desc.pbr = p;
  return r;
}

lucent::capi::MaterialRecord pov_record(const LucentPovMaterial* given) {
  LucentPovMaterial copy;  // the caller's struct, as this library's
  if (std::string bad = lucent::capi::copy_in(given, copy, "material"); !bad.empty()) throw BadArgument(bad);
  const LucentPovMaterial* m = &copy;
  std::string bad = lucent::capi::not_finite(
      "material", {{"color", m->color, 3}, {"filter", &m->filter}, {"transmit", &m->transmit},
                   {"ambient", &m->ambient}, {"diffuse", &m->diffuse}, {"brilliance", &m->brilliance},
                   {"phong", &m->phong}, {"phong_size", &m->phong_size}, {"specular", &m->specular},
                   {"roughness", &m->roughness}, {"reflection", &m->reflection}, {"ior", &m->ior}});
  if (!bad.empty()) throw BadArgument(bad);
  if (!(m->ior > 0.0f)) throw BadArgument("material.ior must be > 0");
  if (!(m->roughness > 0.0f)) throw BadArgument("material.roughness must be > 0");
  lucent::capi::MaterialRecord r;
  lucent::MaterialDesc& d = r.desc;
  d.pigment = lucent::PigmentDesc::solid(vec3(m->color), m->filter, m->transmit);
  d.finish.ambient = lucent::Color(m->ambient);
  d.finish.diffuse = m->diffuse;
  d.finish.brilliance = m->brilliance;
  d.finish.phong = m->phong;
  d.finish.phong_size = m->phong_size;
  d.finish.specular = m->specular;
  d.finish.roughness = m->roughness;
  d.finish.reflection_min = d.finish.reflection_max = lucent::Color(m->reflection);
  if (m->metallic) {
    d.finish.metallic = 1.0;
    d.finish.reflection_metallic = 1.0;
  }
  d.interior.ior = m->ior;
  return r;
}

// Decodes an image file (at most 4 channels), top row first. PNG alpha is
// straight; other formats keep OpenImageIO's default (premultiplied).
ImagePtr read_image_file(const std::string& path, bool linear) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error("cannot open texture '" + path + "'");
  lucent::DecodedImage d;
  try {
    d = lucent::decode_image_file(path, false, true);
  } catch (const lucent::Error& e) {
    std::string m = e.what(), prefix = "cannot read " + path + ": ";
    if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
    throw std::runtime_error("cannot read texture '" + path + "': " + m);
  }
  auto im = std::make_shared<ImageDesc>();
  im->name = path;
  im->width = d.width;
  im->height = d.height;
  im->linear = linear;
  if (d.width <= 0 || d.height <= 0 || d.channels <= 0)
    throw std::runtime_error("cannot read texture '" + path + "': unsupported image layout");
  lucent::keep_channels(d, 4);
  im->channels = d.channels;
  // The values in the file's precision: 8-bit stays 8-bit, 16-bit 16-bit.
  if (d.bits == 32) {
    for (float& v : d.floats)
      if (!std::isfinite(v)) v = 0.0f;  // an .exr's NaN or Inf
    im->pixels = std::move(d.floats);
  } else if (d.bits == 16) {
    im->pixels = std::move(d.ints);
  } else {
    im->pixels = std::move(d.bytes);
  }
  return im;
}

}  // namespace

extern "C" {

LucentStatus lucent_scene_add_texture_file(LucentScene* scene, const char* path, int32_t linear, int32_t* out) {
  return on_scene(scene, [&] {
    if (!path) return fail(kBad, "path is null");
    if (!out) return fail(kBad, "out_texture is null");
    ImagePtr im;
    lucent::MemoryBudgetScope budget(scene->budget());  // the decoder charges it
    try {
      im = read_image_file(path, linear != 0);
    } catch (const lucent::MemoryLimitError&) {
      throw;  // LUCENT_ERROR_OUT_OF_MEMORY
    } catch (const std::runtime_error& e) {
      return fail(LUCENT_ERROR_IO, e.what());
    }
    scene->textures.push_back(std::move(im));
    *out = int32_t(scene->textures.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_texture_pixels(LucentScene* scene, const float* pixels, int32_t width, int32_t height,
                                             int32_t channels, int32_t linear, int32_t* out) {
  return on_scene(scene, [&] {
    if (!pixels) return fail(kBad, "pixels is null");
    if (!out) return fail(kBad, "out_texture is null");
    if (!lucent::capi::in(width, 1, 65536) || !lucent::capi::in(height, 1, 65536))
      return fail(kBad, "texture width and height must be 1 to 65536");
    if (!lucent::capi::in(channels, 1, 4)) return fail(kBad, "texture channels must be 1 to 4");
    scene->budget()->check(uint64_t(width) * uint64_t(height) * uint64_t(channels) * sizeof(float),
                           "a " + std::to_string(width) + "x" + std::to_string(height) + " texture");
    auto im = std::make_shared<ImageDesc>();
    im->name = "pixels";
    im->width = width;
    im->height = height;
    im->channels = channels;
    im->linear = linear != 0;
    const size_t row = size_t(width) * size_t(channels);
    std::vector<float> values(row * size_t(height));
    for (size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(pixels[i])) return fail(kBad, "pixels[" + std::to_string(i) + "] is not finite");
    for (int y = 0; y < height; ++y)  // the caller's row 0 is the bottom
      std::copy(pixels + size_t(height - 1 - y) * row, pixels + size_t(height - y) * row,
                values.begin() + std::ptrdiff_t(size_t(y) * row));
    // An 8-bit image read as floats (Blender's pixels of a PNG) is kept as
    // its bytes, which read back as the same floats; anything else as floats.
    im->pixels = lucent::ImagePixels::narrowed(std::move(values));
    scene->textures.push_back(std::move(im));
    *out = int32_t(scene->textures.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_material(LucentScene* scene, const LucentPbrMaterial* m, int32_t* out_index) {
  return on_scene(scene, [&] {
    scene->materials.push_back(pbr_record(*scene, m));
    scene->edited();
    if (out_index) *out_index = int32_t(scene->materials.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_add_pov_material(LucentScene* scene, const LucentPovMaterial* m, int32_t* out_index) {
  return on_scene(scene, [&] {
    scene->materials.push_back(pov_record(m));
    scene->edited();
    if (out_index) *out_index = int32_t(scene->materials.size() - 1);
    return LUCENT_OK;
  });
}

LucentStatus lucent_scene_update_material(LucentScene* scene, int32_t index, const LucentPbrMaterial* m) {
  return on_scene(scene, [&] {
    if (index < 0 || size_t(index) >= scene->materials.size())
      return fail(kBad, "material " + std::to_string(index) + " does not exist (the scene has " +
                            std::to_string(scene->materials.size()) + ")");
    scene->materials[size_t(index)] = pbr_record(*scene, m);
    scene->edited();
    return LUCENT_OK;
  });
}

}  // extern "C"
