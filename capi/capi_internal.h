// What the C ABI's source files share: the handle structs behind the opaque
// types, the per-thread last error, and the guard that turns exceptions into
// status codes.
#pragma once

#include <atomic>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "capi/include/lucent.h"
#include "core/base/error.h"
#include "core/render/renderer.h"
#include "importers/pov/pov_diagnostics.h"

struct LucentScene {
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
  std::shared_ptr<const lucent::SceneDesc> desc;
  lucent::RenderSettings settings;
  std::atomic<bool> cancel{false};
  std::vector<float> pixels;  // RGBA, row 0 at the bottom
  std::string integrator;
};

namespace lucent::capi {

inline std::string& last_error() {
  thread_local std::string message;
  return message;
}

inline LucentStatus fail(LucentStatus status, const std::string& message) {
  last_error() = message;
  return status;
}

inline bool in(int32_t v, int32_t lo, int32_t hi) { return v >= lo && v <= hi; }

// Runs `f`, turning every exception into a status and a message; a
// lucent::Error gives `error_status` (a scene error while loading, a bad
// argument otherwise), with file:line:column and the source line when known.
template <class F>
LucentStatus guarded(LucentStatus error_status, F&& f) {
  try {
    last_error().clear();
    return f();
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

}  // namespace lucent::capi
