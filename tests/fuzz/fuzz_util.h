// Shared by the fuzz targets: a temporary folder per process (the sandbox the
// importers are confined to), emptied before each input and removed at exit.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace lucent::fuzz {

// The process's folder, made on first use under $TMPDIR (or /tmp).
inline const std::string& sandbox() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/lucent-fuzz-XXXXXX";
    if (!mkdtemp(templ.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::string made = std::filesystem::canonical(templ).string();
    static std::string to_remove;
    to_remove = made;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(to_remove, ec);
    });
    return made;
  }();
  return dir;
}

// Empties the sandbox (files an earlier input wrote with #write, say).
inline void clear_sandbox() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(sandbox(), ec))
    std::filesystem::remove_all(e.path(), ec);
}

// Writes `size` bytes to sandbox()/name and returns the path.
inline std::string write_input(const std::string& name, const uint8_t* data, size_t size) {
  std::string path = sandbox() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

}  // namespace lucent::fuzz
