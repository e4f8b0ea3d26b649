// Helpers shared by the image-layer tests: a scratch folder that cleans up after
// itself, whole-file reads, a minimal PNG chunk lister and a shell runner.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/image/image.h"

namespace lucent::test {

namespace fs = std::filesystem;

// A fresh folder under the build tree (or /tmp), removed with its contents.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    fs::path base = fs::path(LUCENT_BINARY_DIR) / "test_scratch";
    std::error_code ec;
    fs::create_directories(base, ec);
    if (ec) base = fs::temp_directory_path();
    for (const fs::path& root : {base, fs::temp_directory_path()}) {
      std::string templ = (root / (tag + "-XXXXXX")).string();
      std::vector<char> buf(templ.begin(), templ.end());
      buf.push_back('\0');
      if (::mkdtemp(buf.data()) != nullptr) {
        path_ = buf.data();
        return;
      }
    }
    throw std::runtime_error("cannot create a scratch folder for " + tag);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Names of the entries in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

struct PngChunk {
  std::string type;
  std::string data;
};

// The chunks of a PNG file in order (empty if the signature is wrong).
inline std::vector<PngChunk> png_chunks(const std::string& bytes) {
  std::vector<PngChunk> chunks;
  if (bytes.size() < 8 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return chunks;
  size_t p = 8;
  while (p + 12 <= bytes.size()) {
    uint32_t n = 0;
    for (int i = 0; i < 4; ++i) n = (n << 8) | uint8_t(bytes[p + size_t(i)]);
    if (p + 12 + n > bytes.size()) break;
    chunks.push_back({bytes.substr(p + 4, 4), bytes.substr(p + 8, n)});
    p += 12 + n;
  }
  return chunks;
}

inline const PngChunk* find_chunk(const std::vector<PngChunk>& chunks, const std::string& type) {
  for (const PngChunk& c : chunks)
    if (c.type == type) return &c;
  return nullptr;
}

inline uint32_t be32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) v = (v << 8) | uint8_t(s[at + i]);
  return v;
}

// Runs `command` through the shell; returns its exit status (-1 if it did not exit).
inline int run_shell(const std::string& command) {
  int status = std::system(command.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

inline bool have_program(const std::string& name) {
  return run_shell("command -v " + name + " >/dev/null 2>&1") == 0;
}

// Single-quotes `s` for the shell.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// A w x h RGBA image of 8-bit-exact values (k / 255) from a fixed seed.
inline Image random_8bit_image(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(0, 255);
  Image img(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = float(dist(rng)) / 255.0f;
  return img;
}

}  // namespace lucent::test
