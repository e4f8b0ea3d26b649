// OpenImageIO as a lazily loaded plugin (core/image/oiio_plugin.h): no Lucent
// executable or liblucent links libOpenImageIO (read from the ELF dynamic
// sections), EXR/HDR/TIFF/JPEG still read and write through the plugin, from
// files and from memory, a header too big is refused before the plugin
// allocates, and a missing plugin gives an error that names the
// file, the plugin and the format (LUCENT_PLUGIN_DIR pointed at an empty folder).
#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "core/base/error.h"
#include "core/base/memory_budget.h"
#include "core/image/decoded_image.h"
#include "core/image/image_io.h"
#include "tests/image/image_test_util.h"

namespace lucent {
namespace {

using test::ScratchDir;
using test::shell_quote;

// `size` bytes of `in` from `offset` (fewer at the end of the file).
std::string read_at(std::ifstream& in, uint64_t offset, uint64_t size) {
  std::string out(size, '\0');
  in.clear();
  in.seekg(std::streamoff(offset));
  in.read(out.data(), std::streamsize(size));
  out.resize(size_t(std::max<std::streamsize>(in.gcount(), 0)));
  return out;
}

// The DT_NEEDED entries of a 64-bit ELF file (empty when it is not one). Only
// the header, the section table, the dynamic section and its string table are
// read: the sanitizer build's executables are hundreds of MiB.
std::vector<std::string> needed_libraries(const std::string& path) {
  std::vector<std::string> out;
  std::ifstream in(path, std::ios::binary);
  std::string head = read_at(in, 0, sizeof(Elf64_Ehdr));
  if (head.size() < sizeof(Elf64_Ehdr) || head.compare(0, 4, ELFMAG) != 0 ||
      head[EI_CLASS] != ELFCLASS64)
    return out;
  Elf64_Ehdr eh;
  std::memcpy(&eh, head.data(), sizeof(eh));
  if (eh.e_shentsize < sizeof(Elf64_Shdr)) return out;
  std::string table = read_at(in, eh.e_shoff, uint64_t(eh.e_shnum) * eh.e_shentsize);
  auto section = [&](size_t i) {
    Elf64_Shdr sh{};
    size_t at = i * eh.e_shentsize;
    if (at + sizeof(sh) <= table.size()) std::memcpy(&sh, table.data() + at, sizeof(sh));
    return sh;
  };
  for (size_t i = 0; i < eh.e_shnum; ++i) {
    Elf64_Shdr dyn = section(i);
    if (dyn.sh_type != SHT_DYNAMIC) continue;
    std::string entries = read_at(in, dyn.sh_offset, dyn.sh_size);
    Elf64_Shdr str = section(dyn.sh_link);
    std::string names = read_at(in, str.sh_offset, str.sh_size);
    for (size_t at = 0; at + sizeof(Elf64_Dyn) <= entries.size(); at += sizeof(Elf64_Dyn)) {
      Elf64_Dyn d;
      std::memcpy(&d, entries.data() + at, sizeof(d));
      if (d.d_tag == DT_NULL) break;
      if (d.d_tag == DT_NEEDED && d.d_un.d_val < names.size())
        out.emplace_back(names.c_str() + d.d_un.d_val);
    }
  }
  return out;
}

bool needs_oiio(const std::vector<std::string>& needed) {
  for (const std::string& lib : needed)
    if (lib.rfind("libOpenImageIO", 0) == 0) return true;
  return false;
}

bool needs_oiio(const std::string& path) { return needs_oiio(needed_libraries(path)); }

const test::fs::path kBuild = LUCENT_BINARY_DIR;

TEST(OiioPlugin, NoExecutableOrLiblucentLinksOpenImageIO) {
  // The plugin itself must link it: this proves the ELF reading sees NEEDED entries.
  std::string plugin = (kBuild / "lib" / "liblucent_oiio.so").string();
  ASSERT_TRUE(test::fs::exists(plugin)) << plugin << " is not built";
  EXPECT_TRUE(needs_oiio(plugin)) << "the plugin does not link libOpenImageIO";
  EXPECT_FALSE(needed_libraries(plugin).empty());

  EXPECT_FALSE(needs_oiio("/proc/self/exe")) << "this test executable links libOpenImageIO";
  size_t checked = 0;
  for (const auto& entry : test::fs::directory_iterator(kBuild / "bin")) {
    if (!entry.is_regular_file()) continue;
    std::vector<std::string> needed = needed_libraries(entry.path().string());
    if (needed.empty()) continue;
    EXPECT_FALSE(needs_oiio(needed)) << entry.path() << " links libOpenImageIO";
    ++checked;
  }
  EXPECT_GE(checked, 2u);  // at least lucent and this test
  for (const char* lib : {"liblucent.so.0"}) {
    test::fs::path p = kBuild / "lib" / lib;
    if (!test::fs::exists(p)) continue;  // the C ABI library is not built
    EXPECT_FALSE(needed_libraries(p.string()).empty()) << p;
    EXPECT_FALSE(needs_oiio(p.string())) << p << " links libOpenImageIO";
  }
}

Image gradient(int w, int h) {
  Image img(w, h, 4, 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.set(x, y, float(x) / float(w - 1), float(y) / float(h - 1), 0.25f, 1.0f);
  return img;
}

TEST(OiioPlugin, OtherFormatsReadAndWriteThroughThePlugin) {
  ScratchDir dir("plugin_formats");
  Image img = gradient(17, 9);
  ImageWriteOptions exact;
  exact.half_float = false;
  write_image(dir.file("a.exr"), img, exact);
  Image exr = read_image(dir.file("a.exr"));
  ASSERT_EQ(exr.width, 17);
  for (size_t i = 0; i < img.pixels.size(); ++i) ASSERT_EQ(exr.pixels[i], img.pixels[i]) << i;

  write_image(dir.file("a.hdr"), img);
  Image hdr = read_image(dir.file("a.hdr"));
  EXPECT_NEAR(hdr.at(8, 4, 0), 0.5, 0.5 / 128);  // RGBE: 8-bit mantissa

  ImageWriteOptions deep;
  deep.bits = 16;
  write_image(dir.file("a.tiff"), img, deep);
  Image tif = read_image(dir.file("a.tiff"));
  EXPECT_NEAR(tif.at(8, 4, 0), quantize(srgb_encode(0.5f), 65535) / 65535.0, 1e-7);

  write_image(dir.file("a.jpg"), img);
  Image jpg = read_image(dir.file("a.jpg"));
  EXPECT_NEAR(jpg.at(8, 4, 0), srgb_encode(0.5f), 0.03);  // lossy

  // Misnamed files go by their signature: a JPEG named .png, a PNG named .tif.
  test::fs::copy_file(dir.file("a.jpg"), dir.file("jpeg.png"));
  EXPECT_EQ(read_image(dir.file("jpeg.png")).pixels, jpg.pixels);
  write_image(dir.file("b.png"), img);
  test::fs::copy_file(dir.file("b.png"), dir.file("png.tif"));
  EXPECT_EQ(read_image(dir.file("png.tif")).pixels, read_image(dir.file("b.png")).pixels);

  // From memory (glTF's embedded images): the same values as from the file.
  for (const char* name : {"a.jpg", "a.exr"}) {
    std::string bytes = test::read_bytes(dir.file(name));
    DecodedImage mem = decode_image_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                           bytes.size(), test::fs::path(name).extension());
    DecodedImage file = decode_image_file(dir.file(name));
    ASSERT_EQ(mem.value_count(), file.value_count()) << name;
    EXPECT_EQ(mem.ints, file.ints) << name;
    EXPECT_EQ(mem.floats, file.floats) << name;
    EXPECT_GT(mem.value_count(), 0u) << name;
  }
}

// The plugin hands the header's size to the core before it allocates: a
// forged 200000x200000 HDR is refused by the side limit, and a 4000x4000 one
// by a 1 MiB budget, from a file and from memory alike. Were the check after
// the decode, the first would be a 480 GB malloc (ASan reports it as an
// error) and the second a read error of the truncated pixel data.
TEST(OiioPlugin, AHeaderTooBigIsRefusedBeforeItsPixelsAreAllocated) {
  ScratchDir dir("plugin_header_check");
  auto hdr = [&](const char* name, int side) {
    std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(side) + " +X " +
                        std::to_string(side) + "\n" + std::string(64, '\x02');
    std::string path = dir.file(name);
    test::write_bytes(path, bytes);
    return std::make_pair(path, bytes);
  };
  auto [huge, huge_bytes] = hdr("huge.hdr", 200000);
  try {
    decode_image_file(huge);
    FAIL() << "a 200000x200000 header was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.hdr: the image is 200000x200000, more than the limit of "
                                         "65536 pixels per side (kMaxTextureSide)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(decode_image_memory(reinterpret_cast<const unsigned char*>(huge_bytes.data()),
                                   huge_bytes.size(), ".hdr"),
               Error);

  auto [big, big_bytes] = hdr("big.hdr", 4000);
  MemoryBudgetScope scope(std::make_shared<MemoryBudget>(uint64_t(1) << 20, "--max-memory"));
  try {
    decode_image_file(big);
    FAIL() << "a 4000x4000 float image fitted a 1 MiB budget";
  } catch (const MemoryLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("big.hdr: scene building needs about"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(a 4000x4000 image), more than the memory budget of 1.0 MiB"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(decode_image_memory(reinterpret_cast<const unsigned char*>(big_bytes.data()),
                                   big_bytes.size(), ".hdr"),
               MemoryLimitError);
}

// The CLI in a process of its own (the plugin is looked for once per process).
class PluginCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::fs::exists(lucent_)) GTEST_SKIP() << lucent_ << " is not built";
    test::fs::create_directories(dir_.path() / "empty");
  }
  // Renders the 4x3 demo into `out`; the exit status, stderr in err.txt.
  int render(const std::string& plugin_dir, const std::string& out) const {
    std::string env = plugin_dir.empty() ? "" : "LUCENT_PLUGIN_DIR=" + shell_quote(plugin_dir) + " ";
    return test::run_shell("cd " + shell_quote(dir_.path().string()) + " && " + env +
                           shell_quote(lucent_) + " render --demo --width 4 --height 3 -o " +
                           shell_quote(out) + " > out.txt 2> err.txt");
  }
  std::string err() const { return test::read_bytes(dir_.file("err.txt")); }

  std::string lucent_ = (kBuild / "bin" / "lucent").string();
  ScratchDir dir_{"plugin_cli"};
};

TEST_F(PluginCli, MissingPluginNamesTheFileThePluginAndTheFormat) {
  std::string empty = (dir_.path() / "empty").string();
  EXPECT_NE(render(empty, "x.exr"), 0);
  std::string m = err();
  EXPECT_NE(m.find("cannot write x.exr"), std::string::npos) << m;
  EXPECT_NE(m.find("liblucent_oiio.so was not found"), std::string::npos) << m;
  EXPECT_NE(m.find(empty), std::string::npos) << m;
  EXPECT_NE(m.find(".exr files"), std::string::npos) << m;
  EXPECT_EQ(m.find("rendered"), std::string::npos) << "it failed only after rendering:\n" << m;
  EXPECT_FALSE(test::fs::exists(dir_.file("x.exr")));

  // PNG needs no plugin.
  EXPECT_EQ(render(empty, "x.png"), 0) << err();
  EXPECT_EQ(read_image(dir_.file("x.png")).width, 4);

  // The same EXR with the plugin found: by LUCENT_PLUGIN_DIR, and by default (../lib).
  EXPECT_EQ(render((kBuild / "lib").string(), "x.exr"), 0) << err();
  EXPECT_EQ(read_image(dir_.file("x.exr")).height, 3);
  EXPECT_EQ(render("", "y.exr"), 0) << err();
  EXPECT_EQ(read_image(dir_.file("y.exr")).width, 4);
}

TEST_F(PluginCli, MissingPluginOnReadNamesTheFile) {
  ASSERT_EQ(render("", "a.exr"), 0) << err();
  std::string cmd = "cd " + shell_quote(dir_.path().string()) + " && LUCENT_PLUGIN_DIR=" +
                    shell_quote((dir_.path() / "empty").string()) + " " + shell_quote(lucent_) +
                    " diff a.exr a.exr > out.txt 2> err.txt";
  EXPECT_EQ(test::run_shell(cmd), 2);
  std::string m = err();
  EXPECT_NE(m.find("cannot read a.exr"), std::string::npos) << m;
  EXPECT_NE(m.find("liblucent_oiio.so was not found"), std::string::npos) << m;
}

}  // namespace
}  // namespace lucent
