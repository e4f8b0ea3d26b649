// Height maps for POV-Ray's height_field: an image's pixels as POV-Ray 3.7
// turns them into heights (source/backend/support/imageutil.cpp's rules).
#pragma once

#include <string>
#include <vector>

namespace lucent {

struct HeightMap {
  int width = 0;
  int height = 0;
  // POV-Ray's 16-bit heights, 0..65535, row-major with row 0 the image's top row.
  std::vector<double> values;
};

// Grayscale images: gray * 65535; RGB images of more than 8 bits: their grey
// value * 65535; 8-bit RGB images: red as the high byte and green as the low
// byte, (r * 256 + g) * 255 with r, g in 0..1. Values are truncated to
// integers as POV-Ray's are. A palette image is expanded to RGB on reading
// (as OpenImageIO did), so its heights follow the RGB rule, not POV-Ray's
// index * 256; PNG alpha is read straight. Throws lucent::Error ("cannot read
// <path>: ...").
HeightMap read_height_map(const std::string& path);

}  // namespace lucent
