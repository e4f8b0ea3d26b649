// Reading an image as POV-Ray height_field heights; see height_map.h.
#include "core/image/height_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "core/base/error.h"
#include "core/image/decoded_image.h"

namespace lucent {

HeightMap read_height_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("cannot read " + path + ": no such file");
  // PNG straight (libpng); other formats as OpenImageIO presented them before.
  DecodedImage d = decode_image_file(path, false);
  int w = d.width, h = d.height, nch = d.channels;
  if (w < 2 || h < 2 || nch <= 0)
    throw Error("cannot read " + path + ": a height field needs an image of at least 2x2 pixels");
  // Integer images are read as stored and turned into floats the way
  // POV-Ray's image classes do (value / max in single precision), so the
  // truncated heights come out the same to the unit.
  // Read in place (no float copy of the whole image).
  const bool u8 = d.bits == 8;
  const float max = u8 ? 255.0f : 65535.0f;
  auto at = [&](size_t i) { return d.bits == 32 ? d.floats[i] : float(d.ints[i]) / max; };
  const bool gray = nch <= 2;
  const bool deep_bits = !u8;  // more than 8 bits per channel
  HeightMap m;
  m.width = w;
  m.height = h;
  m.values.resize(size_t(w) * size_t(h));
  for (size_t i = 0; i < m.values.size(); ++i) {
    const size_t first = i * size_t(nch);
    const float p[3] = {at(first), nch > 1 ? at(first + 1) : 0.0f, nch > 2 ? at(first + 2) : 0.0f};
    float v;
    if (gray) {
      v = p[0] * 65535.0f;
    } else if (deep_bits) {
      v = (0.297f * p[0] + 0.589f * p[1] + 0.114f * p[2]) * 65535.0f;  // POV-Ray's GREY_SCALE3
    } else {
      v = float((double(p[0]) * 256.0 + double(p[1])) * 255.0);
    }
    m.values[i] = std::floor(std::max(0.0f, std::min(v, 65535.0f)));
  }
  return m;
}

}  // namespace lucent
