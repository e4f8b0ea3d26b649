// Finding and dlopening liblucent_oiio.so (see oiio_plugin.h). The outcome,
// the table or the reason it could not be had, is decided once per process.
#include "core/image/oiio_plugin.h"

#include <dlfcn.h>
#include <link.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#include "core/base/error.h"

namespace lucent {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPluginName = "liblucent_oiio.so";

// The file of the executable or shared library that holds this function.
std::string own_binary() {
  Dl_info info{};
  struct link_map* map = nullptr;
  if (::dladdr1(reinterpret_cast<void*>(&own_binary), &info, reinterpret_cast<void**>(&map),
                RTLD_DL_LINKMAP) != 0 &&
      map && map->l_name && map->l_name[0] != '\0')
    return map->l_name;
  // The main program has an empty name in the link map.
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

struct Loaded {
  const LucentOiioApi* api = nullptr;
  std::string near;                // the binary the search started from
  bool from_env = false;           // LUCENT_PLUGIN_DIR named the one folder
  std::vector<std::string> looked;  // the folders searched
  std::string failure;             // why a found plugin did not load
};

const LucentOiioApi* try_open(const fs::path& file, Loaded& out) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return nullptr;
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed
  if (!handle) {
    const char* e = ::dlerror();
    out.failure = file.string() + " does not load: " + (e ? e : "unknown dlopen error");
    return nullptr;
  }
  auto entry = reinterpret_cast<LucentOiioEntry>(::dlsym(handle, LUCENT_OIIO_ENTRY_SYMBOL));
  const LucentOiioApi* api = entry ? entry() : nullptr;
  if (!api || api->abi_version != LUCENT_OIIO_ABI_VERSION ||
      api->struct_size < sizeof(LucentOiioApi)) {
    out.failure = file.string() + " is not a Lucent OpenImageIO plugin of this version";
    return nullptr;
  }
  return api;
}

Loaded load() {
  Loaded out;
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("LUCENT_PLUGIN_DIR"); env && *env) {
    dirs.emplace_back(env);
    out.from_env = true;
  } else {
    out.near = own_binary();
    if (!out.near.empty()) {
      fs::path here = fs::path(out.near).parent_path();
      dirs.push_back(here);
      dirs.push_back(here / ".." / "lib");
      std::error_code ec;
      fs::path real = fs::canonical(out.near, ec).parent_path();
      if (!ec && real != here) {
        dirs.push_back(real);
        dirs.push_back(real / ".." / "lib");
      }
    }
  }
  for (const fs::path& d : dirs) {
    out.looked.push_back(d.lexically_normal().string());
    out.api = try_open(d / kPluginName, out);
    if (out.api || !out.failure.empty()) break;
  }
  return out;
}

}  // namespace

const char* oiio_plugin_file_name() {
  return kPluginName;
}

const LucentOiioApi& oiio_plugin(const std::string& what_for) {
  static std::once_flag once;
  static Loaded loaded;
  std::call_once(once, [] { loaded = load(); });
  if (loaded.api) return *loaded.api;
  std::string why;
  if (!loaded.failure.empty()) {
    why = "the OpenImageIO plugin " + loaded.failure;
  } else {
    std::string places;
    for (size_t i = 0; i < loaded.looked.size(); ++i)
      places += (i ? ", " : "") + loaded.looked[i];
    why = std::string("the OpenImageIO plugin ") + kPluginName + " was not found ";
    if (loaded.from_env)
      why += "in LUCENT_PLUGIN_DIR=" + places;
    else
      why += "next to " + (loaded.near.empty() ? std::string("this program") : loaded.near) +
             " (looked in " + (places.empty() ? std::string("no folder") : places) +
             "; LUCENT_PLUGIN_DIR names its folder)";
  }
  throw Error(why + "; it is needed " + what_for);
}

}  // namespace lucent
