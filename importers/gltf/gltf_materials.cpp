// glTF materials to MaterialDesc::pbr: pbrMetallicRoughness, normal,
// occlusion and emissive textures, alpha modes, doubleSided,
// KHR_materials_transmission/_ior/_volume/_emissive_strength and
// KHR_texture_transform; samplers' wraps and filters; images decoded from
// files, data: URIs and GLB bufferViews (tinygltf hands over the encoded
// bytes): PNG by libpng, other formats by the OpenImageIO plugin
// (core/image/decoded_image.h). Only what the chosen scene uses is converted.
#include "importers/gltf/gltf_internal.h"

namespace lucent::gltf {

namespace {

const tinygltf::Value* ext_object(const tinygltf::ExtensionMap& ext, const std::string& name) {
  auto it = ext.find(name);
  return it != ext.end() && it->second.IsObject() ? &it->second : nullptr;
}

double number(const tinygltf::Value* obj, const char* key, double fallback) {
  if (!obj || !obj->Has(key)) return fallback;
  const tinygltf::Value& v = obj->Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// A numeric array of `n` entries, or `fallback`.
std::vector<double> numbers(const tinygltf::Value* obj, const char* key,
                            std::vector<double> fallback) {
  if (!obj || !obj->Has(key)) return fallback;
  const tinygltf::Value& v = obj->Get(key);
  if (!v.IsArray() || v.ArrayLen() != fallback.size()) return fallback;
  for (size_t i = 0; i < fallback.size(); ++i)
    if (v.Get(int(i)).IsNumber()) fallback[i] = v.Get(int(i)).GetNumberAsDouble();
  return fallback;
}

TextureWrap wrap_mode(int w) {
  if (w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return TextureWrap::ClampToEdge;
  if (w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return TextureWrap::MirroredRepeat;
  return TextureWrap::Repeat;
}

// No mipmaps: the NEAREST_MIPMAP_* minification filters sample nearest.
TextureFilter filter_mode(int f) {
  if (f == TINYGLTF_TEXTURE_FILTER_NEAREST || f == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
      f == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR)
    return TextureFilter::Nearest;
  return TextureFilter::Linear;
}

std::string extension_for(const std::string& mime) {
  if (mime == "image/png") return ".png";
  if (mime == "image/jpeg") return ".jpg";
  if (mime == "image/webp") return ".webp";
  if (mime == "image/ktx2") return ".ktx2";
  return "";
}

}  // namespace

ImageDesc decode_image(const std::vector<unsigned char>& bytes, const std::string& mime_type,
                       const std::string& name) {
  if (bytes.empty()) throw Error("image " + name + " is empty");
  // PNG bytes go to libpng; otherwise the extension picks OpenImageIO's reader.
  std::string ext = extension_for(mime_type);
  if (ext.empty()) {
    std::string lower;
    for (char c : name) lower += char(std::tolower(static_cast<unsigned char>(c)));
    size_t dot = lower.rfind('.');
    if (dot != std::string::npos && lower.find('/', dot) == std::string::npos)
      ext = lower.substr(dot);
  }
  if (ext.empty() && bytes.size() > 3 && bytes[0] == 0x89 && bytes[1] == 'P') ext = ".png";
  if (ext.empty() && bytes.size() > 2 && bytes[0] == 0xFF && bytes[1] == 0xD8) ext = ".jpg";
  DecodedImage decoded;
  try {
    decoded = decode_image_memory(bytes.data(), bytes.size(), ext, true, true);  // values as stored
  } catch (const Error& e) {
    throw Error("cannot decode image " + name + ": " + e.what());
  }
  ImageDesc img;
  img.name = name;
  img.width = decoded.width;
  img.height = decoded.height;
  img.channels = decoded.channels;
  if (img.width <= 0 || img.height <= 0 || img.channels <= 0)
    throw Error("cannot decode image " + name + ": unsupported image layout");
  img.pixels = stored_pixels(std::move(decoded));
  return img;
}

ImagePixels stored_pixels(DecodedImage&& d) {
  if (d.bits == 32) return ImagePixels(std::move(d.floats));
  if (d.bits == 16) return ImagePixels(std::move(d.ints));
  if (!d.bytes.empty() || d.ints.empty()) return ImagePixels(std::move(d.bytes));
  return ImagePixels(std::vector<uint8_t>(d.ints.begin(), d.ints.end()));
}

int MaterialTable::image(int index, const std::string& path) {
  const tinygltf::Model& m = ctx_.model;
  if (index < 0 || size_t(index) >= m.images.size())
    ctx_.fail(path, "image " + std::to_string(index) + " does not exist (the file has " +
                        std::to_string(m.images.size()) + ")");
  if (images_.empty()) images_.assign(m.images.size(), -2);
  if (images_[size_t(index)] != -2) return images_[size_t(index)];
  const tinygltf::Image& gi = m.images[size_t(index)];
  std::string name = !gi.uri.empty() && gi.uri.rfind("data:", 0) != 0 ? gi.uri
                     : gi.bufferView >= 0 ? "bufferView " + std::to_string(gi.bufferView)
                                          : std::string("data:");
  ImageDesc img;
  try {
    img = decode_image(gi.image, gi.mimeType, name);
  } catch (const Error& e) {
    ctx_.fail(at("images", size_t(index)), e.what());
  }
  img.loc = ctx_.loc();
  out_.images.push_back(std::move(img));
  images_[size_t(index)] = int(out_.images.size()) - 1;
  return images_[size_t(index)];
}

TextureRef MaterialTable::texture_ref(int texture, int texcoord, const tinygltf::ExtensionMap& ext,
                                      const std::string& path) {
  const tinygltf::Model& m = ctx_.model;
  TextureRef ref;
  if (texture < 0) return ref;
  if (size_t(texture) >= m.textures.size())
    ctx_.fail(path + ".index", "texture " + std::to_string(texture) +
                                   " does not exist (the file has " +
                                   std::to_string(m.textures.size()) + ")");
  const tinygltf::Texture& t = m.textures[size_t(texture)];
  std::string tpath = at("textures", size_t(texture));
  if (t.source < 0) {
    ctx_.warn(tpath +
              ": no source image Lucent can read (only PNG/JPEG-style sources); texture ignored");
    return ref;
  }
  ref.image = image(t.source, tpath + ".source");
  if (t.sampler >= 0) {
    if (size_t(t.sampler) >= m.samplers.size())
      ctx_.fail(tpath + ".sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
    const tinygltf::Sampler& s = m.samplers[size_t(t.sampler)];
    ref.wrap_s = wrap_mode(s.wrapS);
    ref.wrap_t = wrap_mode(s.wrapT);
    ref.mag_filter = filter_mode(s.magFilter);
    ref.min_filter = filter_mode(s.minFilter);
  }
  ref.texcoord = texcoord;
  if (const tinygltf::Value* tt = ext_object(ext, "KHR_texture_transform")) {
    std::vector<double> off = numbers(tt, "offset", {0.0, 0.0});
    std::vector<double> sc = numbers(tt, "scale", {1.0, 1.0});
    ref.offset = {off[0], off[1]};
    ref.scale = {sc[0], sc[1]};
    ref.rotation = number(tt, "rotation", 0.0);
    if (tt->Has("texCoord")) ref.texcoord = int(number(tt, "texCoord", texcoord));
  }
  if (ref.texcoord < 0 || ref.texcoord > 1) {
    ctx_.warn(path + ": texCoord " + std::to_string(ref.texcoord) +
              " is not supported (only 0 and 1); using 0");
    ref.texcoord = 0;
  }
  return ref;
}

TextureRef MaterialTable::texture(const tinygltf::TextureInfo& info, const std::string& path) {
  return texture_ref(info.index, info.texCoord, info.extensions, path);
}

int MaterialTable::normal_texcoord(int index) const {
  if (index < 0 || size_t(index) >= ctx_.model.materials.size()) return -1;
  const tinygltf::NormalTextureInfo& n = ctx_.model.materials[size_t(index)].normalTexture;
  if (n.index < 0) return -1;
  int set = n.texCoord;
  if (const tinygltf::Value* tt = ext_object(n.extensions, "KHR_texture_transform"))
    set = int(number(tt, "texCoord", set));
  return set;
}

int MaterialTable::material(int index, const std::string& path) {
  const tinygltf::Model& m = ctx_.model;
  if (index < 0) {  // glTF's default material: white, metallic 1, roughness 1
    if (default_material_ < 0) {
      MaterialDesc md;
      md.name = "glTF default material";
      md.pigment = PigmentDesc::solid(Color(1.0));
      auto pbr = std::make_shared<PbrMaterialDesc>();
      pbr->loc = ctx_.loc();
      md.pbr = pbr;
      md.loc = ctx_.loc();
      default_material_ = out_.add_material(std::move(md));
    }
    return default_material_;
  }
  if (size_t(index) >= m.materials.size())
    ctx_.fail(path, "material " + std::to_string(index) + " does not exist (the file has " +
                        std::to_string(m.materials.size()) + ")");
  if (materials_.empty()) materials_.assign(m.materials.size(), -2);
  if (materials_[size_t(index)] != -2) return materials_[size_t(index)];

  const tinygltf::Material& gm = m.materials[size_t(index)];
  std::string mp = at("materials", size_t(index));
  auto pbr = std::make_shared<PbrMaterialDesc>();
  const tinygltf::PbrMetallicRoughness& mr = gm.pbrMetallicRoughness;
  require_finite(ctx_, mp + ".pbrMetallicRoughness.baseColorFactor", mr.baseColorFactor);
  require_finite(ctx_, mp + ".pbrMetallicRoughness", {mr.metallicFactor, mr.roughnessFactor});
  require_finite(ctx_, mp + ".emissiveFactor", gm.emissiveFactor);
  require_finite(ctx_, mp, {gm.normalTexture.scale, gm.occlusionTexture.strength, gm.alphaCutoff});
  if (mr.baseColorFactor.size() == 4)
    pbr->base_color = {mr.baseColorFactor[0], mr.baseColorFactor[1], mr.baseColorFactor[2],
                       mr.baseColorFactor[3]};
  pbr->base_color_tex = texture(mr.baseColorTexture, mp + ".pbrMetallicRoughness.baseColorTexture");
  pbr->metallic = mr.metallicFactor;
  pbr->roughness = mr.roughnessFactor;
  pbr->metallic_roughness_tex =
      texture(mr.metallicRoughnessTexture, mp + ".pbrMetallicRoughness.metallicRoughnessTexture");
  const tinygltf::NormalTextureInfo& nt = gm.normalTexture;
  pbr->normal_tex = texture_ref(nt.index, nt.texCoord, nt.extensions, mp + ".normalTexture");
  pbr->normal_tex.strength = nt.scale;
  const tinygltf::OcclusionTextureInfo& ot = gm.occlusionTexture;
  pbr->occlusion_tex = texture_ref(ot.index, ot.texCoord, ot.extensions, mp + ".occlusionTexture");
  pbr->occlusion_tex.strength = ot.strength;
  if (gm.emissiveFactor.size() == 3)
    pbr->emissive = {gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]};
  pbr->emissive_tex = texture(gm.emissiveTexture, mp + ".emissiveTexture");
  if (gm.alphaMode == "MASK")
    pbr->alpha_mode = PbrMaterialDesc::AlphaMode::Mask;
  else if (gm.alphaMode == "BLEND")
    pbr->alpha_mode = PbrMaterialDesc::AlphaMode::Blend;
  else if (gm.alphaMode != "OPAQUE" && !gm.alphaMode.empty())
    ctx_.fail(mp + ".alphaMode", "unknown alphaMode '" + gm.alphaMode + "'");
  pbr->alpha_cutoff = gm.alphaCutoff;
  pbr->double_sided = gm.doubleSided;

  if (const tinygltf::Value* e = ext_object(gm.extensions, "KHR_materials_emissive_strength"))
    pbr->emissive_strength = number(e, "emissiveStrength", 1.0);
  if (const tinygltf::Value* e = ext_object(gm.extensions, "KHR_materials_ior"))
    pbr->ior = number(e, "ior", 1.5);
  if (const tinygltf::Value* e = ext_object(gm.extensions, "KHR_materials_transmission")) {
    pbr->transmission = number(e, "transmissionFactor", 0.0);
    if (e->Has("transmissionTexture")) {
      const tinygltf::Value& t = e->Get("transmissionTexture");
      int tex = t.Has("index") && t.Get("index").IsNumber()
                    ? int(t.Get("index").GetNumberAsDouble())
                    : -1;
      int set = t.Has("texCoord") && t.Get("texCoord").IsNumber()
                    ? int(t.Get("texCoord").GetNumberAsDouble())
                    : 0;
      tinygltf::ExtensionMap text;
      if (t.Has("extensions") && t.Get("extensions").IsObject())
        for (const std::string& k : t.Get("extensions").Keys())
          text[k] = t.Get("extensions").Get(k);
      pbr->transmission_tex = texture_ref(
          tex, set, text, mp + ".extensions.KHR_materials_transmission.transmissionTexture");
    }
  }
  if (const tinygltf::Value* e = ext_object(gm.extensions, "KHR_materials_volume")) {
    pbr->thickness = number(e, "thicknessFactor", 0.0);
    pbr->attenuation_distance = number(e, "attenuationDistance", kInfinity);
    std::vector<double> c = numbers(e, "attenuationColor", {1.0, 1.0, 1.0});
    pbr->attenuation_color = {c[0], c[1], c[2]};
  }
  pbr->loc = ctx_.loc();

  MaterialDesc md;
  md.name = gm.name.empty() ? "material " + std::to_string(index) : gm.name;
  // A plain stand-in colour for integrators that do not read `pbr`.
  md.pigment = PigmentDesc::solid(Color(pbr->base_color));
  md.loc = ctx_.loc();
  md.pbr = pbr;
  materials_[size_t(index)] = out_.add_material(std::move(md));
  return materials_[size_t(index)];
}

}  // namespace lucent::gltf
