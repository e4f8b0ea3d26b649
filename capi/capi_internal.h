// What the C ABI's source files share: the handle structs behind the opaque
// types, the per-thread last error, the device's error callback, and the
// guards that turn exceptions into status codes.
#pragma once

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "capi/include/lucent.h"
#include "core/base/error.h"
#include "core/base/memory_budget.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "importers/pov/pov_diagnostics.h"

namespace lucent::capi {

// What a device handle stands for; scenes and renders share it, so it lives
// as long as the last of them.
struct DeviceState {
  int threads = 0;  // 0: all cores
  std::atomic<uint64_t> memory_limit{0};  // bytes for scene building (set at creation)
  LucentErrorFn error_fn = nullptr;
  void* error_user = nullptr;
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
  // The bytes the tables hold (meshes, textures, materials' own images).
  uint64_t data_bytes() const;
  // A memory budget with the device's limit, already charged with data_bytes().
  std::shared_ptr<lucent::MemoryBudget> budget() const;

  // Held by on_scene() around every call on the scene: edits, render
  // creation and export may come from different threads.
  mutable std::mutex mutex;

 private:
  mutable std::shared_ptr<lucent::capi::Snapshot> snapshot_;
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

// Shared by the source files (each defined where its comment says).
CameraDesc camera_desc(const LucentCamera& c);              // capi_camera.cpp
LucentStatus check_camera(const LucentCamera* c);           // capi_camera.cpp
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
