// libFuzzer target: the C ABI (capi/include/lucent.h) driven by the input as
// a sequence of calls. Each call takes its arguments from the bytes that
// follow its opcode: handles picked from those created so far or null (a
// released handle is forgotten, never passed again), indices and counts arbitrary, floats arbitrary
// bit patterns (NaN and Inf included) or small "nice" values. The only rule
// the driver keeps is the one the ABI cannot check: every pointer it passes
// is valid for the size it claims (arrays are allocated at the claimed
// length, or null). Renders are at most 8x8 pixels with a few samples, so an
// input runs in milliseconds. Every handle still alive at the end is
// released, in an order the input picks, so LeakSanitizer sees real leaks.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "capi/include/lucent.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

// Reads the input front to back; past its end every read gives zeros.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  bool done() const { return n_ == 0; }
  uint8_t u8() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t(u8()) << (8 * i);
    return v;
  }
  // Mostly small values near the valid range, sometimes any 32-bit value.
  int32_t index() {
    uint8_t k = u8();
    if (k < 200) return int32_t(k % 12) - 1;  // -1 .. 10
    if (k < 250) return int32_t(u32());
    return k == 250 ? std::numeric_limits<int32_t>::min() : std::numeric_limits<int32_t>::max();
  }
  float f32() {
    static const float kNice[] = {0.0f,  1.0f,   -1.0f, 0.5f,  2.0f,   10.0f, -10.0f, 1e-6f,
                                  1e30f, -1e30f, 0.1f,  3.14f, 100.0f, 1.5f,  0.25f,  -0.0f};
    uint8_t k = u8();
    if (k < 192) return kNice[k % 16];
    if (k < 200) return std::numeric_limits<float>::quiet_NaN();
    if (k < 208)
      return k & 1 ? std::numeric_limits<float>::infinity()
                   : -std::numeric_limits<float>::infinity();
    uint32_t bits = u32();
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  // A count: usually 0..15, sometimes up to 255.
  size_t count() {
    uint8_t k = u8();
    return k < 224 ? k % 16 : u8();
  }
  std::string text(size_t max) {
    size_t len = u8() % (max + 1);
    std::string s;
    for (size_t i = 0; i < len && !done(); ++i) s.push_back(char(u8()));
    return s;
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

// Handles created so far; a released one becomes null (so it is never used
// again: the ABI cannot detect a dangling pointer).
template <class T>
struct Slots {
  std::vector<T*> v;
  T* pick(Bytes& in) {
    uint8_t k = in.u8();
    if (v.empty() || k == 255) return nullptr;
    return v[k % v.size()];
  }
  size_t pick_index(Bytes& in) { return v.empty() ? 0 : in.u8() % v.size(); }
};

struct State {
  Slots<LucentDevice> devices;
  Slots<LucentScene> scenes;
  Slots<LucentRender> renders;
  Slots<LucentExport> exports;
  int runs = 0;
  std::atomic<int> error_calls{0};
  // Callbacks run on render worker threads (progress and pass may overlap).
  std::atomic<int> progress_calls{0};
  std::atomic<LucentRender*> running{nullptr};
  int cancel_after = 0;
};

void on_error(void* user, LucentStatus, const char* message) {
  auto* s = static_cast<State*>(user);
  ++s->error_calls;
  if (message) (void)std::strlen(message);
}

void on_progress(void* user, double, int32_t) {
  auto* s = static_cast<State*>(user);
  LucentRender* r = s->running.load();
  if (++s->progress_calls == s->cancel_after && r) lucent_render_cancel(r);
  if (r) lucent_render_poll(r, nullptr, nullptr, nullptr);
}

void on_pass(void* user, int32_t, const float* rgba, int32_t width, int32_t height) {
  auto* s = static_cast<State*>(user);
  // Touch the first and last pixel the callback claims to give.
  if (rgba && width > 0 && height > 0) {
    volatile float a = rgba[0];
    volatile float b = rgba[size_t(width) * size_t(height) * 4 - 1];
    (void)a;
    (void)b;
  }
  ++s->progress_calls;
}

// struct_size: usually right, sometimes smaller (an older host) or zero.
uint32_t struct_size(Bytes& in, uint32_t real) {
  uint8_t k = in.u8();
  if (k < 240) return real;
  return k == 240 ? 0 : uint32_t(in.u8()) % (real + 1);
}

void fill_floats(Bytes& in, float* out, size_t n) {
  for (size_t i = 0; i < n; ++i) out[i] = in.f32();
}

// A mesh whose every array is allocated at the largest length any domain
// value could ask for, so a wrong domain reads nothing out of bounds.
struct MeshArrays {
  std::vector<float> positions, normals, uvs, tangents, colors;
  std::vector<uint32_t> indices, loops;
  std::vector<int32_t> materials;
  LucentMeshData data{};

  void build(Bytes& in) {
    size_t nv = in.count(), nt = in.count(), nl = in.count();
    uint8_t flags = in.u8();
    positions.resize(nv * 3);
    fill_floats(in, positions.data(), positions.size());
    indices.resize(nt * 3);
    for (uint32_t& i : indices) {
      uint8_t k = in.u8();
      i = k < 240 ? (nv ? k % nv : k) : in.u32();
    }
    loops.resize(nt * 3);
    for (uint32_t& i : loops) i = in.u8() < 240 ? (nl ? in.u8() % nl : 0) : in.u32();
    materials.resize(nt);
    for (int32_t& m : materials) m = in.index();
    size_t most = std::max({nv, nt * 3, nl, size_t(1)});
    auto attr = [&](std::vector<float>& v, int comps, uint8_t bit, const float*& ptr,
                    int32_t& dom) {
      if (!(flags & bit)) return;
      v.resize(most * size_t(comps));
      fill_floats(in, v.data(), std::min<size_t>(v.size(), 64));
      ptr = v.data();
      uint8_t d = in.u8();
      dom = d < 240 ? d % 3 : int32_t(in.u32());
    };
    data.struct_size = struct_size(in, sizeof(LucentMeshData));
    data.positions = (flags & 0x80) ? nullptr : positions.data();
    data.vertex_count = nv;
    data.indices = (flags & 0x40) ? nullptr : indices.data();
    data.triangle_count = nt;
    data.materials = (flags & 0x20) ? materials.data() : nullptr;
    data.loop_indices = (flags & 0x10) ? loops.data() : nullptr;
    data.loop_count = nl;
    attr(normals, 3, 0x01, data.normals, data.normals_domain);
    attr(uvs, 2, 0x02, data.uvs, data.uvs_domain);
    attr(tangents, 4, 0x04, data.tangents, data.tangents_domain);
    attr(colors, 4, 0x08, data.colors, data.colors_domain);
  }
};

void pbr_material(Bytes& in, LucentPbrMaterial& m) {
  lucent_pbr_material_init(&m);
  m.struct_size = struct_size(in, sizeof m);
  int n = in.u8() % 8;
  for (int i = 0; i < n; ++i) {
    switch (in.u8() % 18) {
      case 0:
        fill_floats(in, m.base_color, 4);
        break;
      case 1:
        m.metallic = in.f32();
        break;
      case 2:
        m.roughness = in.f32();
        break;
      case 3:
        fill_floats(in, m.emission, 3);
        m.emission_strength = in.f32();
        break;
      case 4:
        m.transmission = in.f32();
        m.ior = in.f32();
        break;
      case 5:
        m.double_sided = in.index();
        break;
      case 6:
        m.alpha_mode = in.index();
        m.alpha_cutoff = in.f32();
        break;
      case 7:
        m.specular = in.f32();
        break;
      case 8:
        m.base_color_texture = in.index();
        break;
      case 9:
        m.metallic_texture = in.index();
        break;
      case 10:
        m.roughness_texture = in.index();
        break;
      case 11:
        m.normal_texture = in.index();
        m.normal_strength = in.f32();
        break;
      case 12:
        m.emission_texture = in.index();
        break;
      case 13:
        m.alpha_texture = in.index();
        break;
      default:
        break;
    }
  }
}

void light(Bytes& in, LucentLight& l) {
  l = LucentLight{};
  l.kind = in.index();
  fill_floats(in, l.position, 3);
  fill_floats(in, l.direction, 3);
  fill_floats(in, l.intensity, 3);
  l.radius = in.f32();
  l.angle = in.f32();
  l.inner_cone = in.f32();
  l.outer_cone = in.f32();
  fill_floats(in, l.axis_u, 3);
  fill_floats(in, l.size, 2);
  l.spot_falloff = in.index();
  l.camera_invisible = in.index();
}

void camera(Bytes& in, LucentCamera& c) {
  lucent_camera_init(&c);
  c.struct_size = struct_size(in, sizeof c);
  int n = in.u8() % 8;
  for (int i = 0; i < n; ++i) {
    switch (in.u8() % 12) {
      case 0:
        c.kind = in.index();
        break;
      case 1:
        fill_floats(in, c.position, 3);
        break;
      case 2:
        fill_floats(in, c.forward, 3);
        break;
      case 3:
        fill_floats(in, c.up, 3);
        break;
      case 4:
        c.aspect = in.f32();
        c.yfov = in.f32();
        break;
      case 5:
        c.focal_length = in.f32();
        c.sensor_width = in.f32();
        c.sensor_height = in.f32();
        break;
      case 6:
        c.sensor_fit = in.index();
        c.ortho_scale = in.f32();
        break;
      case 7:
        c.shift_x = in.f32();
        c.shift_y = in.f32();
        break;
      case 8:
        c.clip_start = in.f32();
        c.clip_end = in.f32();
        break;
      case 9:
        c.aperture_radius = in.f32();
        c.focus_distance = in.f32();
        break;
      default:
        break;
    }
  }
}

// Settings: small valid sizes (so a run is cheap) or values the ABI must refuse.
void settings(Bytes& in, LucentRenderSettings& s) {
  lucent_render_settings_init(&s);
  s.struct_size = struct_size(in, sizeof s);
  uint8_t k = in.u8();
  auto dim = [&](uint8_t v) -> int32_t {
    if (v < 240) return 1 + v % 8;
    static const int32_t kBad[] = {0, -1, 65537, std::numeric_limits<int32_t>::max(),
                                   std::numeric_limits<int32_t>::min()};
    return kBad[v % 5];
  };
  s.width = dim(in.u8());
  s.height = dim(in.u8());
  uint8_t sp = in.u8();
  s.samples = sp < 240 ? 1 + sp % 4 : (sp & 1 ? 0 : -5);
  s.integrator = k & 1 ? in.index() : int32_t(k % 3);
  uint8_t b = in.u8();
  s.max_bounces = b < 240 ? b % 6 : int32_t(in.u32());
  s.max_diffuse = in.u8() % 4;
  s.max_glossy = in.u8() % 4;
  s.max_transmission = in.u8() % 6;
  s.max_transparent = in.u8() % 6;
  if (k & 2) s.clamp_indirect = double(in.f32());
  uint8_t t = in.u8();
  s.threads = t < 200 ? 1 : (t < 250 ? int32_t(t % 3) - 1 : int32_t(in.u32()));
  s.seed = in.u32();
  s.progressive = k & 4 ? in.index() : 0;
  s.passes = k & 8 ? in.u32() : uint32_t(in.u8() % 16);
}

void scene_op(Bytes& in, State& st, int op) {
  LucentScene* sc = st.scenes.pick(in);
  int32_t out = -7;
  switch (op) {
    case 0: {
      LucentCamera c;
      camera(in, c);
      lucent_scene_set_camera(sc, in.u8() == 255 ? nullptr : &c);
      break;
    }
    case 1: {  // texture from pixels: the buffer holds what the size claims, or is null
      int32_t w = in.index(), h = in.index(), ch = in.index();
      bool small = w > 0 && h > 0 && ch > 0 && w <= 4096 && h <= 4096 && ch <= 4096;
      int64_t want = small ? int64_t(w) * h * ch : (w > 0 && h > 0 && ch > 0 ? INT64_MAX : 0);
      std::vector<float> px(want > 0 && want <= 4096 ? size_t(want) : 1);
      fill_floats(in, px.data(), std::min<size_t>(px.size(), 32));
      bool null_pixels = want > 4096 || in.u8() == 255;
      lucent_scene_add_texture_pixels(sc, null_pixels ? nullptr : px.data(), w, h, ch, in.index(),
                                      in.u8() == 255 ? nullptr : &out);
      break;
    }
    case 2: {  // texture from a file: the input's next bytes as a PNG (or a missing file)
      std::string bytes = in.text(255);
      std::string path = lucent::fuzz::write_input(
          "tex.png", reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
      if (in.u8() == 255) path = lucent::fuzz::sandbox() + "/missing.png";
      lucent_scene_add_texture_file(sc, in.u8() == 254 ? nullptr : path.c_str(), in.index(), &out);
      break;
    }
    case 3: {
      LucentPbrMaterial m;
      pbr_material(in, m);
      lucent_scene_add_material(sc, in.u8() == 255 ? nullptr : &m, &out);
      break;
    }
    case 4: {
      LucentPovMaterial m;
      lucent_pov_material_init(&m);
      m.struct_size = struct_size(in, sizeof m);
      if (in.u8() & 1) {
        fill_floats(in, m.color, 3);
        m.filter = in.f32(), m.transmit = in.f32(), m.ambient = in.f32(), m.diffuse = in.f32();
        m.brilliance = in.f32(), m.phong = in.f32(), m.phong_size = in.f32();
        m.specular = in.f32(), m.roughness = in.f32(), m.reflection = in.f32();
        m.metallic = in.index(), m.ior = in.f32();
      }
      lucent_scene_add_pov_material(sc, &m, in.u8() == 255 ? nullptr : &out);
      break;
    }
    case 5: {
      LucentPbrMaterial m;
      int32_t idx = in.index();
      pbr_material(in, m);
      lucent_scene_update_material(sc, idx, &m);
      break;
    }
    case 6: {
      MeshArrays mesh;
      mesh.build(in);
      lucent_scene_add_mesh(sc, in.u8() == 255 ? nullptr : &mesh.data, &out);
      break;
    }
    case 7: {
      int32_t idx = in.index();
      MeshArrays mesh;
      mesh.build(in);
      lucent_scene_update_mesh(sc, idx, &mesh.data);
      break;
    }
    case 8:
      lucent_scene_remove_mesh(sc, in.index());
      break;
    case 9:
    case 10: {
      int32_t idx = in.index();
      float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
      if (in.u8() & 1) fill_floats(in, m, 16);
      bool null_matrix = in.u8() == 255;
      if (op == 9)
        lucent_scene_add_instance(sc, idx, null_matrix ? nullptr : m, &out);
      else
        lucent_scene_set_instance_matrix(sc, idx, null_matrix ? nullptr : m);
      break;
    }
    case 11:
      lucent_scene_remove_instance(sc, in.index());
      break;
    case 12: {
      LucentLight l;
      light(in, l);
      lucent_scene_add_light(sc, &l, in.u8() & 1 ? nullptr : &out);
      break;
    }
    case 13: {
      int32_t idx = in.index();
      LucentLight l;
      light(in, l);
      lucent_scene_update_light(sc, idx, &l);
      break;
    }
    case 14:
      lucent_scene_remove_light(sc, in.index());
      break;
    case 15: {
      float c[3];
      fill_floats(in, c, 3);
      lucent_scene_set_world(sc, in.u8() == 255 ? nullptr : c, in.f32());
      break;
    }
    case 16: {
      float r[9];
      fill_floats(in, r, 9);
      int32_t tex = in.index();
      float strength = in.f32();
      lucent_scene_set_world_texture(sc, tex, strength, in.u8() & 1 ? nullptr : r);
      break;
    }
    default:
      break;
  }
}

// A small scene file, from the input or one of a few fixed ones.
void load_file(Bytes& in, State& st) {
  static const char* const kScenes[] = {
      "camera { location <0,0,-3> look_at 0 }\nlight_source { <5,5,-5> rgb 1 }\n"
      "sphere { 0, 1 pigment { rgb <1,0,0> } }\n",
      "#declare R = 0.5;\nbox { -R, R pigment { checker } rotate 30*y }\nplane { y, -1 }\n"
      "light_source { <2,4,-3> rgb 1 }\n",
      "torus { 1, 0.3 finish { reflection 0.5 } }\ncylinder { -y, y, 0.2 }\n",
  };
  uint8_t k = in.u8();
  std::string path;
  if (k % 4 < 3) {
    path = lucent::fuzz::sandbox() + "/scene.pov";
    std::string text = kScenes[k % 4];
    lucent::fuzz::write_input("scene.pov", reinterpret_cast<const uint8_t*>(text.data()),
                              text.size());
  } else {  // the input's next bytes as a glTF file (glTF cannot write files)
    std::string bytes = in.text(255);
    path = lucent::fuzz::write_input("scene.gltf", reinterpret_cast<const uint8_t*>(bytes.data()),
                                     bytes.size());
  }
  LucentScene* sc = nullptr;
  int32_t w = in.u8() < 250 ? 8 : in.index(), h = in.u8() < 250 ? 8 : in.index();
  LucentStatus s = lucent_scene_load_file(st.devices.pick(in), path.c_str(), w, h,
                                          in.u8() == 255 ? nullptr : &sc);
  if (s == LUCENT_OK && sc) st.scenes.v.push_back(sc);
}

void render_op(Bytes& in, State& st, int op) {
  switch (op) {
    case 0: {
      LucentRenderSettings s;
      settings(in, s);
      LucentRender* r = nullptr;
      bool null_settings = in.u8() == 255;
      if (lucent_render_create(st.scenes.pick(in), null_settings ? nullptr : &s, &r) == LUCENT_OK &&
          r)
        st.renders.v.push_back(r);
      break;
    }
    case 1: {
      LucentRender* r = st.renders.pick(in);
      if (st.runs >= 4) break;  // bounded cost per input
      ++st.runs;
      uint8_t k = in.u8();
      if (k & 1) lucent_render_set_pass_callback(r, on_pass, &st);
      st.running = r;
      st.cancel_after = st.progress_calls.load() + in.u8() % 8;
      lucent_render_run(r, k & 2 ? on_progress : nullptr, &st);
      st.running = nullptr;
      break;
    }
    case 2:
      lucent_render_cancel(st.renders.pick(in));
      break;
    case 3: {
      double done = 0;
      int32_t samples = 0, running = 0;
      uint8_t k = in.u8();
      lucent_render_poll(st.renders.pick(in), k & 1 ? &done : nullptr, k & 2 ? &samples : nullptr,
                         k & 4 ? &running : nullptr);
      break;
    }
    case 4:
    case 5: {  // pixels into a buffer of exactly the claimed length
      LucentRender* r = st.renders.pick(in);
      int32_t pass = op == 5 ? in.index() : 0;
      size_t n = in.u8() < 128 ? size_t(in.u8()) * 4 : size_t(in.u32() % 65536);
      std::vector<float> buf(std::max<size_t>(n, 1));
      bool null_buf = in.u8() == 255;
      if (op == 4)
        lucent_render_read_pixels(r, null_buf ? nullptr : buf.data(), n);
      else
        lucent_render_read_pass(r, pass, null_buf ? nullptr : buf.data(), n);
      break;
    }
    case 6: {
      const char* s = lucent_render_integrator(st.renders.pick(in));
      if (s) (void)std::strlen(s);
      (void)lucent_pass_channels(in.index());
      break;
    }
    case 7: {
      size_t i = st.renders.pick_index(in);
      if (!st.renders.v.empty()) {
        lucent_render_release(st.renders.v[i]);
        st.renders.v.erase(st.renders.v.begin() + long(i));
      }
      break;
    }
    default:
      break;
  }
}

void export_op(Bytes& in, State& st, int op) {
  switch (op) {
    case 0: {
      LucentExport* e = nullptr;
      int32_t detail = in.u8() < 240 ? 1 + in.u8() % 2 : in.index();
      if (lucent_scene_export(st.scenes.pick(in), detail, in.u8() == 255 ? nullptr : &e) ==
              LUCENT_OK &&
          e)
        st.exports.v.push_back(e);
      break;
    }
    case 1: {
      LucentExport* e = st.exports.pick(in);
      int32_t n = -1;
      lucent_export_object_count(e, in.u8() == 255 ? nullptr : &n);
      LucentExportObject o;
      if (lucent_export_object(e, in.index(), &o) == LUCENT_OK) {
        if (o.name) (void)std::strlen(o.name);
        volatile float touch = 0;  // the last element each array claims to have
        if (o.vertex_count)
          touch = o.positions[o.vertex_count * 3 - 1] + o.normals[o.vertex_count * 3 - 1];
        if (o.triangle_count) touch = float(o.indices[o.triangle_count * 3 - 1]);
        (void)touch;
      }
      lucent_export_warning_count(e, &n);
      const char* w = lucent_export_warning(e, in.index());
      if (w) (void)std::strlen(w);
      LucentCamera c;
      lucent_export_camera(e, in.u8() == 255 ? nullptr : &c);
      lucent_export_light_count(e, &n);
      LucentLight l;
      lucent_export_light(e, in.index(), &l);
      break;
    }
    case 2: {
      size_t i = st.exports.pick_index(in);
      if (!st.exports.v.empty()) {
        lucent_export_release(st.exports.v[i]);
        st.exports.v.erase(st.exports.v.begin() + long(i));
      }
      break;
    }
    default:
      break;
  }
}

template <class T>
void release_one(Slots<T>& slots, size_t i, void (*release)(T*)) {
  release(slots.v[i]);
  slots.v.erase(slots.v.begin() + long(i));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lucent::fuzz::clear_sandbox();
  Bytes in(data, size);
  State st;
  for (int ops = 0; ops < 256 && !in.done(); ++ops) {
    uint8_t op = in.u8();
    switch (op % 40) {
      case 0: {
        LucentDevice* d = nullptr;
        uint8_t t = in.u8();
        int32_t threads = t < 200 ? 1 : (t < 250 ? int32_t(t % 4) - 1 : int32_t(in.u32()));
        if (lucent_device_create(threads, in.u8() == 255 ? nullptr : &d) == LUCENT_OK && d)
          st.devices.v.push_back(d);
        break;
      }
      case 1:
        lucent_device_set_error_callback(st.devices.pick(in), in.u8() & 1 ? on_error : nullptr,
                                         &st);
        break;
      case 2:
        if (!st.devices.v.empty())
          release_one(st.devices, st.devices.pick_index(in), lucent_device_release);
        break;
      case 3: {
        LucentScene* sc = nullptr;
        if (lucent_scene_create(st.devices.pick(in), in.u8() == 255 ? nullptr : &sc) == LUCENT_OK &&
            sc)
          st.scenes.v.push_back(sc);
        break;
      }
      case 4:
        if (!st.scenes.v.empty())
          release_one(st.scenes, st.scenes.pick_index(in), lucent_scene_release);
        break;
      case 5:
        load_file(in, st);
        break;
      case 6: {
        const char* e = lucent_last_error();
        if (e) (void)std::strlen(e);
        (void)lucent_version();
        uint8_t k = in.u8();  // the init calls with null must refuse, not crash
        if (k & 1) lucent_render_settings_init(nullptr);
        if (k & 2) lucent_camera_init(nullptr);
        if (k & 4) lucent_pbr_material_init(nullptr);
        if (k & 8) lucent_pov_material_init(nullptr);
        break;
      }
      default:
        if (op % 40 < 24)
          scene_op(in, st, op % 40 - 7);  // 7..23: 17 scene edits
        else if (op % 40 < 32)
          render_op(in, st, op % 40 - 24);
        else if (op % 40 < 35)
          export_op(in, st, op % 40 - 32);
        break;
    }
  }
  // Release everything left, in an order the input's last byte picks.
  uint8_t order = size ? data[size - 1] : 0;
  for (int step = 0; step < 4; ++step) {
    switch ((order >> (2 * step)) & 3) {
      case 0:
        while (!st.renders.v.empty())
          release_one(st.renders, st.renders.v.size() - 1, lucent_render_release);
        break;
      case 1:
        while (!st.exports.v.empty()) release_one(st.exports, 0, lucent_export_release);
        break;
      case 2:
        while (!st.scenes.v.empty()) release_one(st.scenes, 0, lucent_scene_release);
        break;
      default:
        while (!st.devices.v.empty())
          release_one(st.devices, st.devices.v.size() - 1, lucent_device_release);
        break;
    }
  }
  while (!st.renders.v.empty()) release_one(st.renders, 0, lucent_render_release);
  while (!st.exports.v.empty()) release_one(st.exports, 0, lucent_export_release);
  while (!st.scenes.v.empty()) release_one(st.scenes, 0, lucent_scene_release);
  while (!st.devices.v.empty()) release_one(st.devices, 0, lucent_device_release);
  return 0;
}
