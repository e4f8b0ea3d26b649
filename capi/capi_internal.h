// What the C ABI's source files share: the handle structs behind the opaque
// types, the per-thread last error, the device's error callback, and the
// guards that turn exceptions into status codes.
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "capi/include/lucent.h"
#include "core/base/error.h"
#include "core/render/renderer.h"
#include "importers/pov/pov_diagnostics.h"

namespace lucent::capi {

// What a device handle stands for; scenes and renders share it, so it lives
// as long as the last of them.
struct DeviceState {
  int threads = 0;  // 0: all cores
  LucentErrorFn error_fn = nullptr;
  void* error_user = nullptr;
};

}  // namespace lucent::capi

struct LucentDevice {
  std::shared_ptr<lucent::capi::DeviceState> state;
};

struct LucentScene {
  std::shared_ptr<lucent::capi::DeviceState> device;
  // Copy on write: a render shares the description it was created with, and
  // an edit after that copies it first (desc_for_edit).
  std::shared_ptr<const lucent::SceneDesc> desc;
  lucent::SceneDesc& desc_for_edit() {
    if (!desc || desc.use_count() > 1)
      desc = std::make_shared<lucent::SceneDesc>(desc ? *desc : lucent::SceneDesc{});
    return const_cast<lucent::SceneDesc&>(*desc);
  }
};

struct LucentRender {
  std::shared_ptr<lucent::capi::DeviceState> device;
  std::shared_ptr<const lucent::SceneDesc> desc;
  lucent::RenderSettings settings;
  uint32_t passes = 0;
  LucentPassFn pass_fn = nullptr;
  void* pass_user = nullptr;
  std::atomic<bool> cancel{false};
  std::atomic<bool> running{false};
  std::atomic<double> done{0.0};
  std::atomic<int32_t> samples{0};
  mutable std::mutex pixels_mutex;
  std::vector<float> pixels;  // RGBA, row 0 at the bottom (guarded by pixels_mutex)
  lucent::AovBuffers aovs;
  std::atomic<const char*> integrator{""};  // a string literal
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
  } catch (const lucent::Error& e) {
    return fail(error_status, e.loc().line > 0 ? lucent::format_pov_diagnostic(e) : std::string(e.what()));
  } catch (const std::bad_alloc&) {
    return fail(LUCENT_ERROR_OUT_OF_MEMORY, "out of memory");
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
  return report(scene->device.get(), guarded(kBad, std::forward<F>(f)));
}

template <class F>
LucentStatus on_render(const LucentRender* render, F&& f) {
  if (!render) return fail(kBad, "render is null");
  return report(render->device.get(), guarded(LUCENT_ERROR_INTERNAL, std::forward<F>(f)));
}

}  // namespace lucent::capi
