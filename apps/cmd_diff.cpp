// `lucent diff A B`: compares two images and reports error statistics (text or
// JSON), including relative errors of linear HDR images against B as the
// reference, optionally after a box downsample; optionally writes an error
// heatmap, and fails (exit 1) on thresholds.
// Exit codes: 0 ok, 1 a --fail-* test failed, 2 bad arguments or files.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/option_parser.h"
#include "core/image/hdr_metrics.h"
#include "core/image/image_io.h"
#include "core/image/image_metrics.h"

namespace lucent::cli {

namespace {

const char* kDiffUsage =
    "usage: lucent diff A B [options]\n"
    "Compares images A and B (R, G, B values; any format OpenImageIO reads). PSNR and the\n"
    "1/255 thresholds assume 0..1 values; the relative errors take B as the reference and\n"
    "suit linear HDR images (EXR): relative L1 = sum |A-B| / sum |B|, mean relative =\n"
    "mean of |A-B| / (|B| + epsilon), bias = sum A / sum B - 1.\n"
    "  --json                 print the results as one JSON object\n"
    "  --heatmap OUT          write a heatmap of the per-pixel largest error\n"
    "  --heatmap-scale S      error (in 1/255 units) shown as white; default 16\n"
    "  --fail-psnr DB         exit 1 if PSNR < DB (identical images pass)\n"
    "  --fail-fraction F      exit 1 if more than fraction F of the R, G, B values\n"
    "                         differ by more than the threshold\n"
    "  --fail-pixels F        exit 1 if more than fraction F of the pixels have an\n"
    "                         R, G or B value more than the threshold off\n"
    "  --fail-threshold T     the threshold of --fail-fraction and --fail-pixels,\n"
    "                         in 1/255 units; default 1\n"
    "  --block N              box-average N x N pixel squares of A and B first (every\n"
    "                         statistic and the heatmap); default 1\n"
    "  --epsilon E            epsilon of the mean relative error; default 0.01\n"
    "  --fail-relative X      exit 1 if the relative L1 error exceeds X\n"
    "  --fail-mean-relative X exit 1 if the mean relative error exceeds X\n"
    "  --help                 show this help\n"
    "Exit status: 0 ok, 1 a --fail-* test failed, 2 bad arguments or unreadable files.\n";

struct DiffArgs {
  std::string a, b;
  bool json = false;
  std::string heatmap;
  double heatmap_scale = 16.0;
  std::optional<double> fail_psnr;
  std::optional<double> fail_fraction;
  std::optional<double> fail_pixels;
  std::optional<double> fail_threshold;
  int block = 1;
  double epsilon = 0.01;
  std::optional<double> fail_relative;
  std::optional<double> fail_mean_relative;
};

DiffArgs parse_args(const Args& args, bool& help) {
  DiffArgs d;
  std::vector<std::string> positional;
  OptionParser p("lucent diff", args);
  constexpr double kHuge = 1e300;
  while (p.next()) {
    const std::string& opt = p.arg();
    if (opt == "--help" || opt == "-h") {
      help = true;
      return d;
    } else if (opt == "--json") {
      d.json = true;
    } else if (opt == "--heatmap") {
      d.heatmap = p.value();
      if (d.heatmap.empty()) p.fail("--heatmap needs a file name");
    } else if (opt == "--heatmap-scale") {
      d.heatmap_scale = p.double_value(-kHuge, kHuge);
      if (d.heatmap_scale <= 0.0) p.fail("--heatmap-scale must be positive");
    } else if (opt == "--fail-psnr") {
      d.fail_psnr = p.double_value(-kHuge, kHuge);
    } else if (opt == "--fail-fraction") {
      d.fail_fraction = p.double_value(0.0, 1.0);
    } else if (opt == "--fail-pixels") {
      d.fail_pixels = p.double_value(0.0, 1.0);
    } else if (opt == "--fail-threshold") {
      d.fail_threshold = p.double_value(0.0, kHuge);
    } else if (opt == "--block") {
      d.block = p.int_value(1, 4096);
    } else if (opt == "--epsilon") {
      d.epsilon = p.double_value(0.0, kHuge);
      if (d.epsilon <= 0.0) p.fail("--epsilon must be positive");
    } else if (opt == "--fail-relative") {
      d.fail_relative = p.double_value(0.0, kHuge);
    } else if (opt == "--fail-mean-relative") {
      d.fail_mean_relative = p.double_value(0.0, kHuge);
    } else if (opt.size() > 1 && opt[0] == '-') {
      p.fail("unknown option '" + opt + "'");
    } else {
      positional.push_back(opt);
    }
  }
  if (positional.size() != 2)
    p.fail("expected two images (A B), got " + std::to_string(positional.size()));
  if (d.fail_threshold && !d.fail_fraction && !d.fail_pixels)
    p.fail("--fail-threshold only applies with --fail-fraction or --fail-pixels");
  d.a = positional[0];
  d.b = positional[1];
  return d;
}

// Unreadable or unwritable files: reported like a usage error, exit status 2.
[[noreturn]] void file_error(const std::string& message) {
  throw UsageError("lucent diff: " + message);
}

void print_text(const DiffArgs& d, const ImageDiff& r, const RelativeError& rel) {
  auto ch = [](const std::array<double, 3>& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(R %.6f  G %.6f  B %.6f)", v[0], v[1], v[2]);
    return std::string(buf);
  };
  std::printf("A: %s\nB: %s\nsize: %dx%d\n", d.a.c_str(), d.b.c_str(), r.width, r.height);
  std::printf("RMSE:            %.8f\n", r.rmse);
  if (r.psnr)
    std::printf("PSNR:            %.4f dB\n", *r.psnr);
  else
    std::printf("PSNR:            inf (identical)\n");
  std::printf("mean abs error:  %.8f\n", r.mean_abs);
  if (r.max_x >= 0)
    std::printf("max abs error:   %.8f (%.2f/255) at x=%d y=%d\n", r.max_abs, r.max_abs * 255.0,
                r.max_x, r.max_y);
  else
    std::printf("max abs error:   0\n");
  double total = double(r.width) * double(r.height);
  std::printf("differing px:    %lld of %.0f (%.4f%%)\n", (long long)r.differing_pixels, total,
              100.0 * double(r.differing_pixels) / total);
  std::printf("over 1/255:      %.6f %s\n", r.frac_over_1, ch(r.frac_over_1_channels).c_str());
  std::printf("over 2/255:      %.6f %s\n", r.frac_over_2, ch(r.frac_over_2_channels).c_str());
  std::printf("px over 2/255:   %.6f\n", r.pixels_over_2);
  std::printf("SSIM:            %.6f %s\n", r.ssim, ch(r.ssim_channels).c_str());
  if (d.block > 1) std::printf("block:           %d x %d (box-averaged first)\n", d.block, d.block);
  std::printf("relative L1:     %.6f (sum |A-B| / sum |B|)\n", rel.relative_l1);
  std::printf("mean relative:   %.6f (epsilon %g)\n", rel.mean_relative, rel.epsilon);
  std::printf("bias:            %+.6f %s\n", rel.bias, ch(rel.bias_channels).c_str());
  if (rel.non_finite > 0) std::printf("non-finite:      %lld values\n", (long long)rel.non_finite);
}

nlohmann::json to_json(const DiffArgs& d, const ImageDiff& r, const RelativeError& rel) {
  nlohmann::json j;
  j["block"] = d.block;
  j["relative_l1"] =
      std::isfinite(rel.relative_l1) ? nlohmann::json(rel.relative_l1) : nlohmann::json(nullptr);
  j["mean_relative"] = rel.mean_relative;
  j["epsilon"] = rel.epsilon;
  j["bias"] = rel.bias;
  j["bias_channels"] = rel.bias_channels;
  j["non_finite"] = rel.non_finite;
  j["rmse"] = r.rmse;
  j["psnr"] = r.psnr ? nlohmann::json(*r.psnr) : nlohmann::json(nullptr);
  j["mean_abs"] = r.mean_abs;
  j["max_abs"] = r.max_abs;
  j["frac_over_1"] = r.frac_over_1;
  j["frac_over_2"] = r.frac_over_2;
  j["pixels_over_2"] = r.pixels_over_2;
  j["ssim"] = r.ssim;
  j["max_x"] = r.max_x >= 0 ? nlohmann::json(r.max_x) : nlohmann::json(nullptr);
  j["max_y"] = r.max_y >= 0 ? nlohmann::json(r.max_y) : nlohmann::json(nullptr);
  j["differing_pixels"] = r.differing_pixels;
  j["width"] = r.width;
  j["height"] = r.height;
  j["frac_over_1_channels"] = r.frac_over_1_channels;
  j["frac_over_2_channels"] = r.frac_over_2_channels;
  j["ssim_channels"] = r.ssim_channels;
  j["a"] = d.a;
  j["b"] = d.b;
  return j;
}

int run_diff(const DiffArgs& d) {
  Image a, b;
  ImageDiff r;
  RelativeError rel;
  try {
    a = box_downsample(read_image(d.a), d.block);
    b = box_downsample(read_image(d.b), d.block);
    r = compare_images(a, b);
    rel = relative_error(a, b, d.epsilon);
  } catch (const Error& e) {
    file_error(e.what());
  }

  std::vector<std::string> failures;
  if (d.fail_psnr && r.psnr && *r.psnr < *d.fail_psnr) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "PSNR %.4f dB is below %g dB", *r.psnr, *d.fail_psnr);
    failures.push_back(buf);
  }
  if (d.fail_relative && !(rel.relative_l1 <= *d.fail_relative)) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "relative L1 error %.6f exceeds %g", rel.relative_l1,
                  *d.fail_relative);
    failures.push_back(buf);
  }
  if (d.fail_mean_relative && !(rel.mean_relative <= *d.fail_mean_relative)) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "mean relative error %.6f exceeds %g", rel.mean_relative,
                  *d.fail_mean_relative);
    failures.push_back(buf);
  }
  std::optional<double> frac;
  double threshold = d.fail_threshold.value_or(1.0);
  if (d.fail_fraction) {
    frac = fraction_over(a, b, threshold);
    if (*frac > *d.fail_fraction) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "fraction %.6f of values over %g/255 exceeds %g", *frac,
                    threshold, *d.fail_fraction);
      failures.push_back(buf);
    }
  }

  std::optional<double> pixel_frac;
  if (d.fail_pixels) {
    pixel_frac = pixel_fraction_over(a, b, threshold);
    if (*pixel_frac > *d.fail_pixels) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "fraction %.6f of pixels over %g/255 exceeds %g", *pixel_frac,
                    threshold, *d.fail_pixels);
      failures.push_back(buf);
    }
  }

  if (!d.heatmap.empty()) {
    if (same_file(d.heatmap, d.a) || same_file(d.heatmap, d.b))
      file_error("refusing to write the heatmap over an input: " + d.heatmap);
    try {
      write_image(d.heatmap, diff_heatmap(a, b, d.heatmap_scale / 255.0));
    } catch (const Error& e) {
      file_error(e.what());
    }
  }

  if (d.json) {
    nlohmann::json j = to_json(d, r, rel);
    if (frac || pixel_frac) j["fail_threshold"] = threshold;
    if (frac) j["frac_over_threshold"] = *frac;
    if (pixel_frac) j["pixels_over_threshold"] = *pixel_frac;
    if (!d.heatmap.empty()) j["heatmap"] = d.heatmap;
    j["failures"] = failures;
    j["pass"] = failures.empty();
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_text(d, r, rel);
    if (frac) std::printf("over %g/255 (--fail-threshold): %.6f\n", threshold, *frac);
    if (pixel_frac)
      std::printf("pixels over %g/255 (--fail-threshold): %.6f\n", threshold, *pixel_frac);
    if (!d.heatmap.empty())
      std::printf("heatmap:         %s (white = %g/255)\n", d.heatmap.c_str(), d.heatmap_scale);
    for (const std::string& f : failures) std::printf("FAIL: %s\n", f.c_str());
  }
  std::fflush(stdout);
  return failures.empty() ? 0 : 1;
}

}  // namespace

int cmd_diff(const Args& args) {
  try {
    bool help = false;
    DiffArgs d = parse_args(args, help);
    if (help) {
      std::fputs(kDiffUsage, stdout);
      return 0;
    }
    return run_diff(d);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lucent diff: %s\n", e.what());
    return 2;
  }
}

}  // namespace lucent::cli
