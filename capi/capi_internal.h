// What the C ABI's source files share: the handle structs behind the opaque
// types, the per-thread last error, the device's error callback, and the
// guards that turn exceptions into status codes.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstddef>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

// The library exports the 0.2 init functions (lucent.h declares them inline for callers).
#define LUCENT_BUILDING_LIBRARY 1
#include "capi/include/lucent.h"
#include "core/base/error.h"
#include "core/base/memory_budget.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "importers/pov/pov_diagnostics.h"

namespace lucent::capi {

// Live-object counts for lucent_live_counts: a Live<K> member counts its
// owner from construction to destruction, so every way an object is made or
// freed (failed creations included) is counted.
enum class LiveKind { Device, Scene, Render, Export, Snapshot, Count };
inline std::atomic<uint64_t> g_live[size_t(LiveKind::Count)];

template <LiveKind K>
struct Live {
  Live() { g_live[size_t(K)].fetch_add(1, std::memory_order_relaxed); }
  Live(const Live&) : Live() {}
  Live& operator=(const Live&) { return *this; }
  ~Live() { g_live[size_t(K)].fetch_sub(1, std::memory_order_relaxed); }
};

// What a device handle stands for; scenes and renders share it, so it lives
// as long as the last of them.
struct DeviceState {
  int threads = 0;  // 0: all cores
  std::atomic<uint64_t> memory_limit{0};  // bytes for scene building (set at creation)
  LucentErrorFn error_fn = nullptr;
  void* error_user = nullptr;
  Live<LiveKind::Device> live;
};

}  // namespace lucent::capi

struct LucentDevice {
  std::shared_ptr<lucent::capi::DeviceState> state;
};

namespace lucent::capi {

// A physically based material may own derived images (metallic and roughness
// combined, alpha folded into the base colour); its TextureRefs name scene
// textures by index, and its own images by kOwnImage + k.
constexpr int kOwnImage = 1 << 30;
struct MaterialRecord {
  MaterialDesc desc;
  std::vector<std::shared_ptr<const ImageDesc>> own;
};

struct InstanceRecord {
  int mesh = -1;
  Transform transform;
};

// What renders of one scene state share: the SceneDesc and, built on first
// use by a run, the render-ready Scene (Embree BVH). An edit other than the
// camera makes the scene start a new snapshot; a camera edit keeps it, so a
// viewport that only moves the camera never rebuilds geometry.
class Snapshot {
 public:
  // `budget`: charged with what the scene holds; the build charges it further.
  Snapshot(std::shared_ptr<const SceneDesc> desc, std::shared_ptr<MemoryBudget> budget);
  ~Snapshot();  // waits for a build under way
  const SceneDesc& desc() const { return *desc_; }
  const std::shared_ptr<const SceneDesc>& desc_ptr() const { return desc_; }
  // The built scene for `camera`, built once on a thread of its own so that
  // `cancel` is answered at once (null then; the build goes on into the
  // cache). A scene with POV-Ray solids is rebuilt when the eye moves
  // (Whitted's interiors at the eye depend on it); `built_now` says whether
  // this call waited for a build. A failed build throws its error.
  std::shared_ptr<const Scene> scene_for(const CameraDesc& camera, const std::atomic<bool>& cancel,
                                         bool* built_now);

 private:
  std::shared_ptr<const SceneDesc> desc_;
  std::shared_ptr<MemoryBudget> budget_;
  bool eye_dependent_ = false;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  std::thread builder_;
  bool building_ = false;
  std::exception_ptr error_;
  std::shared_ptr<const Scene> built_;
  Vec3 built_eye_{0.0};
  Live<LiveKind::Snapshot> live_;
};

}  // namespace lucent::capi

struct LucentScene {
  std::shared_ptr<lucent::capi::DeviceState> device;
  // Everything outside the tables: the camera, the world, and what a loaded
  // file has besides meshes, materials, images and physical lights (its
  // objects name meshes by table index, which equals the file's index).
  lucent::SceneDesc base;
  int world_texture = -1;  // the world's texture (-1: none)
  std::shared_ptr<const lucent::ImageDesc> world_decoded;  // an sRGB world texture, decoded
  // The tables; an index is an id, a null / empty entry a removed one.
  std::vector<lucent::capi::MaterialRecord> materials;
  std::vector<std::shared_ptr<const lucent::ImageDesc>> textures;
  std::vector<std::shared_ptr<const lucent::MeshDesc>> meshes;
  std::vector<std::optional<lucent::capi::InstanceRecord>> instances;
  std::vector<std::optional<lucent::PhysicalLightDesc>> lights;

  // The snapshot of the current state, made when a render needs it (a cache:
  // const). Call these inside on_scene(), which holds `mutex`.
  std::shared_ptr<lucent::capi::Snapshot> snapshot() const;
  std::shared_ptr<const lucent::SceneDesc> desc() const { return snapshot()->desc_ptr(); }
  // Called by every edit except the camera's.
  void edited() { snapshot_.reset(); }
  // The bytes the tables hold (meshes, textures, materials' own images);
  // `with_textures` false: the meshes' only (a snapshot copies those; it shares
  // the images' pixel buffers).
  uint64_t data_bytes(bool with_textures = true) const;
  // A memory budget with the device's limit, already charged with data_bytes().
  std::shared_ptr<lucent::MemoryBudget> budget() const;

  // Held by on_scene() around every call on the scene: edits, render
  // creation and export may come from different threads.
  mutable std::mutex mutex;

 private:
  mutable std::shared_ptr<lucent::capi::Snapshot> snapshot_;
  lucent::capi::Live<lucent::capi::LiveKind::Scene> live_;
};

struct LucentRender {
  std::shared_ptr<lucent::capi::DeviceState> device;
  std::shared_ptr<lucent::capi::Snapshot> snapshot;
  lucent::CameraDesc camera;  // the scene's camera when the render was created
  lucent::RenderSettings settings;
  uint32_t passes = 0;
  LucentPassFn pass_fn = nullptr;
  void* pass_user = nullptr;
  std::atomic<bool> cancel{false};
  std::atomic<bool> running{false};
  std::atomic<std::thread::id> run_thread{};  // the thread in lucent_render_run
  bool release_in_run = false;                // released by a callback of the run
  std::atomic<double> done{0.0};
  std::atomic<int32_t> samples{0};
  mutable std::mutex pixels_mutex;
  std::vector<float> pixels;  // RGBA, row 0 at the bottom (guarded by pixels_mutex)
  lucent::AovBuffers aovs;
  std::atomic<const char*> integrator{""};  // a string literal
  double build_seconds = 0.0;                // the last run's scene build (0: reused)
  lucent::capi::Live<lucent::capi::LiveKind::Render> live;
};

namespace lucent::capi {

constexpr LucentStatus kBad = LUCENT_ERROR_INVALID_ARGUMENT;

inline std::string& last_error() {
  thread_local std::string message;
  return message;
}

inline LucentStatus fail(LucentStatus status, const std::string& message) {
  last_error() = message;
  return status;
}

// Thrown by helpers deep inside a call for a bad argument; guarded() turns it
// into LUCENT_ERROR_INVALID_ARGUMENT with its message.
struct BadArgument : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline bool in(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }

inline bool finite(const float* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

inline Vec3 vec3(const float* v) { return Vec3(v[0], v[1], v[2]); }

// A struct's float field (or array of them) for not_finite().
struct FloatField {
  const char* name;
  const float* v;
  size_t n = 1;
};

// "" when every value is finite; else a message naming the first field (and
// index) that is NaN or infinite: "light.position[1] is not finite (NaN)".
inline std::string not_finite(const char* what, std::initializer_list<FloatField> fields) {
  for (const FloatField& f : fields)
    for (size_t i = 0; i < f.n; ++i)
      if (!std::isfinite(f.v[i])) {
        std::string m = what;
        m += '.';
        m += f.name;
        if (f.n > 1) m += '[' + std::to_string(i) + ']';
        m += std::isnan(f.v[i]) ? " is not finite (NaN)" : " is not finite (infinite)";
        return m;
      }
  return "";
}

// Growing structs (lucent.h, "Growing structs"): the sizes each version of
// a struct had, oldest first (the last is the library's sizeof), its name for
// messages, and its defaults (defined with the struct's verbs).
template <class T>
struct AbiStruct;
template <>
struct AbiStruct<LucentRenderSettings> {
  static constexpr const char* name = "LucentRenderSettings";
  static constexpr uint32_t sizes[] = {LUCENT_RENDER_SETTINGS_SIZE_0_2, LUCENT_RENDER_SETTINGS_SIZE_0_3};
  static constexpr const char* versions[] = {"0.2", "0.3"};
};
template <>
struct AbiStruct<LucentCamera> {
  static constexpr const char* name = "LucentCamera";
  static constexpr uint32_t sizes[] = {LUCENT_CAMERA_SIZE_0_2};
  static constexpr const char* versions[] = {"0.2"};
};
template <>
struct AbiStruct<LucentPbrMaterial> {
  static constexpr const char* name = "LucentPbrMaterial";
  static constexpr uint32_t sizes[] = {LUCENT_PBR_MATERIAL_SIZE_0_2};
  static constexpr const char* versions[] = {"0.2"};
};
template <>
struct AbiStruct<LucentPovMaterial> {
  static constexpr const char* name = "LucentPovMaterial";
  static constexpr uint32_t sizes[] = {LUCENT_POV_MATERIAL_SIZE_0_2};
  static constexpr const char* versions[] = {"0.2"};
};
template <>
struct AbiStruct<LucentMeshData> {
  static constexpr const char* name = "LucentMeshData";
  static constexpr uint32_t sizes[] = {LUCENT_MESH_DATA_SIZE_0_2};
  static constexpr const char* versions[] = {"0.2"};
};
template <>
struct AbiStruct<LucentLiveCounts> {
  static constexpr const char* name = "LucentLiveCounts";
  static constexpr uint32_t sizes[] = {LUCENT_LIVE_COUNTS_SIZE_0_3};
  static constexpr const char* versions[] = {"0.3"};
};
static_assert(sizeof(LucentRenderSettings) == LUCENT_RENDER_SETTINGS_SIZE_0_3 &&
              offsetof(LucentRenderSettings, radiosity_samples) == LUCENT_RENDER_SETTINGS_SIZE_0_2);
static_assert(sizeof(LucentCamera) == LUCENT_CAMERA_SIZE_0_2);
static_assert(sizeof(LucentPbrMaterial) == LUCENT_PBR_MATERIAL_SIZE_0_2);
static_assert(sizeof(LucentPovMaterial) == LUCENT_POV_MATERIAL_SIZE_0_2);
static_assert(sizeof(LucentMeshData) == LUCENT_MESH_DATA_SIZE_0_2);
static_assert(sizeof(LucentLiveCounts) == LUCENT_LIVE_COUNTS_SIZE_0_3);

// The library's defaults of each struct (all of its fields; struct_size set to sizeof).
void fill_defaults(LucentRenderSettings& s);  // lucent_capi.cpp
void fill_defaults(LucentCamera& c);          // capi_camera.cpp
void fill_defaults(LucentPbrMaterial& m);     // lucent_capi.cpp
void fill_defaults(LucentPovMaterial& m);     // lucent_capi.cpp
inline void fill_defaults(LucentMeshData& d) {
  d = LucentMeshData{};
  d.struct_size = sizeof(LucentMeshData);
}

// "" when `size` may be a caller's struct_size for T, else why not.
template <class T>
std::string bad_struct_size(uint32_t size, const char* what) {
  using A = AbiStruct<T>;
  const std::string head = std::string(what) + ".struct_size is " + std::to_string(size) + ": ";
  if (size < A::sizes[0])
    return head + "smaller than " + A::name + " ever was (" + std::to_string(A::sizes[0]) + " bytes in " +
           A::versions[0] + "); set it with the init call, or to sizeof(" + A::name + ")";
  if (size > LUCENT_MAX_STRUCT_SIZE)
    return head + "more than LUCENT_MAX_STRUCT_SIZE (" + std::to_string(LUCENT_MAX_STRUCT_SIZE) +
           "): not a struct size";
  if (size >= sizeof(T)) return "";
  std::string known;
  for (size_t i = 0; i < std::size(A::sizes); ++i) {
    if (size == A::sizes[i]) return "";
    known += (i ? ", " : "") + std::to_string(A::sizes[i]) + " (" + A::versions[i] + ")";
  }
  return head + "not a size " + A::name + " had (" + known + ")";
}

// A caller's growing struct read as this library's T: the first
// min(struct_size, sizeof(T)) bytes over T's defaults; a struct_size past
// sizeof(T) is accepted only when every byte past it is zero. "" or the error.
template <class T>
std::string copy_in(const T* in, T& out, const char* what) {
  if (!in) return std::string(what) + " is null";
  uint32_t size = 0;
  std::memcpy(&size, in, sizeof size);
  if (std::string bad = bad_struct_size<T>(size, what); !bad.empty()) return bad;
  fill_defaults(out);
  std::memcpy(&out, in, std::min<size_t>(size, sizeof(T)));
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(in);
  for (size_t i = sizeof(T); i < size; ++i)
    if (bytes[i] != 0)
      return std::string(what) + " is a newer " + AbiStruct<T>::name + " (struct_size " + std::to_string(size) +
             ") with byte " + std::to_string(i) + " not zero: it sets a field this library (version " +
             std::to_string(LUCENT_VERSION / 10000) + "." + std::to_string(LUCENT_VERSION / 100 % 100) +
             ", " + std::to_string(sizeof(T)) + " bytes) does not have; leave it 0 or use a newer liblucent";
  out.struct_size = uint32_t(sizeof(T));
  return "";
}

// Writes `value` into a caller's struct of `size` bytes (checked by
// bad_struct_size): the first min(size, sizeof(T)) bytes, zeros past them,
// and struct_size = size.
template <class T>
void write_struct(const T& value, void* out, uint32_t size) {
  std::memcpy(out, &value, std::min<size_t>(size, sizeof(T)));
  if (size > sizeof(T)) std::memset(static_cast<unsigned char*>(out) + sizeof(T), 0, size - sizeof(T));
  std::memcpy(out, &size, sizeof size);
}

// lucent_*_defaults: T's defaults into the caller's struct of `size` bytes.
// Like the 0.2 init functions, a success leaves lucent_last_error alone (a
// host may fill settings between a failed call and reading its message);
// only building an error message can throw (bad_alloc), caught here.
template <class T>
LucentStatus defaults_into(T* out, uint32_t size, const char* what) noexcept {
  try {
    if (!out) return fail(kBad, std::string(what) + " is null");
    if (std::string bad = bad_struct_size<T>(size, what); !bad.empty()) return fail(kBad, bad);
  } catch (...) {
    return LUCENT_ERROR_OUT_OF_MEMORY;
  }
  T d;
  fill_defaults(d);
  write_struct(d, out, size);
  return LUCENT_OK;
}

// Writes `value` into a caller's struct whose struct_size the caller set.
template <class T>
std::string copy_out(const T& value, T* out, const char* what) {
  if (!out) return std::string(what) + " is null";
  uint32_t size = 0;
  std::memcpy(&size, out, sizeof size);
  if (std::string bad = bad_struct_size<T>(size, what); !bad.empty()) return bad;
  write_struct(value, out, size);
  return "";
}

// Shared by the source files (each defined where its comment says).
CameraDesc camera_desc(const LucentCamera& c);              // capi_camera.cpp
// Checks a caller's camera; `copy` (if given) receives it as this library's LucentCamera.
LucentStatus check_camera(const LucentCamera* c, LucentCamera* copy = nullptr);  // capi_camera.cpp
MeshDesc mesh_desc(const LucentMeshData* m, int material_count);  // capi_mesh.cpp
// Moves a loaded file's meshes, materials, images and lights into the tables.
void adopt(LucentScene& scene, SceneDesc&& desc);           // capi_snapshot.cpp

// Calls the device's error callback for a failed status; returns the status.
inline LucentStatus report(const DeviceState* device, LucentStatus status) {
  if (status != LUCENT_OK && device && device->error_fn)
    device->error_fn(device->error_user, status, last_error().c_str());
  return status;
}

// Runs `f`, turning every exception into a status and a message; a
// lucent::Error gives `error_status` (a scene error while loading, a bad
// argument otherwise), with file:line:column and the source line when known.
template <class F>
LucentStatus guarded(LucentStatus error_status, F&& f) {
  try {
    last_error().clear();
    return f();
  } catch (const BadArgument& e) {
    return fail(kBad, e.what());
  } catch (const lucent::MemoryLimitError& e) {
    return fail(LUCENT_ERROR_OUT_OF_MEMORY, e.what());
  } catch (const lucent::Error& e) {
    return fail(error_status, e.loc().line > 0 ? lucent::format_pov_diagnostic(e) : std::string(e.what()));
  } catch (const std::bad_alloc&) {
    return fail(LUCENT_ERROR_OUT_OF_MEMORY,
                "out of memory: an allocation failed (the machine has less free memory than the "
                "memory budget allows; see lucent_device_set_memory_limit)");
  } catch (const std::exception& e) {
    return fail(LUCENT_ERROR_INTERNAL, e.what());
  } catch (...) {
    return fail(LUCENT_ERROR_INTERNAL, "unknown error");
  }
}

// guarded() for a call on a scene: a null scene is refused, and a failure
// reaches the scene's device's error callback.
template <class F>
LucentStatus on_scene(const LucentScene* scene, F&& f) {
  if (!scene) return fail(kBad, "scene is null");
  LucentStatus status;
  {
    std::lock_guard<std::mutex> lock(scene->mutex);
    status = guarded(kBad, std::forward<F>(f));
  }
  return report(scene->device.get(), status);
}

template <class F>
LucentStatus on_render(const LucentRender* render, F&& f) {
  if (!render) return fail(kBad, "render is null");
  return report(render->device.get(), guarded(LUCENT_ERROR_INTERNAL, std::forward<F>(f)));
}

}  // namespace lucent::capi
