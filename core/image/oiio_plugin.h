// The OpenImageIO plugin (liblucent_oiio.so), loaded with dlopen on first use
// so that no Lucent process links OpenImageIO at start-up. Looked for in
// $LUCENT_PLUGIN_DIR when that is set (and only there), otherwise next to the
// executable or shared library that holds this code, then in ../lib from it.
#pragma once

#include <string>

#include "core/image/oiio_plugin_abi.h"

namespace lucent {

// The plugin's entry table, loaded once per process (thread-safe). Throws
// lucent::Error with a reason (no "cannot read" prefix) naming the plugin
// file, where it was looked for, and `what_for` ("for .exr files").
const LucentOiioApi& oiio_plugin(const std::string& what_for);

// The plugin's file name, "liblucent_oiio.so".
const char* oiio_plugin_file_name();

}  // namespace lucent
