// Compares two frames as 8-bit RGB, every pixel (alpha is not compared: a window has none):
// usage: ffl_image_diff REFERENCE TEST [--heatmap OUT.png] [--edges]. Each is a PNG or a binary
// PPM. --edges: for frames from two rasterisers (see on_an_edge).
// `ffl_image_diff --size IMAGE` prints its WxH.
// Prints the largest difference in 8-bit levels and the pixels more than one level apart;
// exits 0 when none is, 1 otherwise, 2 for unreadable input or different sizes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "render/render.h"

namespace {

std::string read_ppm(const std::string& path, ffl::Image& image) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int max_value = 0;
  in >> magic >> image.width >> image.height >> max_value;
  in.get();
  if (!in || magic != "P6" || max_value != 255 || image.width < 1 || image.height < 1) return "not a binary 8-bit PPM";
  std::string bytes(static_cast<size_t>(image.width) * image.height * 3, '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return "truncated PPM";
  image.rgba.assign(static_cast<size_t>(image.width) * image.height * 4, 1.0f);
  for (int y = 0; y < image.height; ++y)  // PPM is top row first, ffl images bottom row first
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c)
        image.rgba[(static_cast<size_t>(image.height - 1 - y) * image.width + x) * 4 + c] =
            static_cast<unsigned char>(bytes[(static_cast<size_t>(y) * image.width + x) * 3 + c]) / 255.0f;
  return {};
}

std::string read_image(const std::string& path, ffl::Image& image) {
  const bool png = path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0;
  return png ? ffl::read_png(path, image) : read_ppm(path, image);
}

int level(float v) { return static_cast<int>(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f)); }

}  // namespace

// With --edges, a pixel more than one level off is put down to rasterisation, not lighting, when it
// lies on an edge of the picture, where two rasterisers' sub-pixel rules legitimately differ:
// - one image covers it and the other does not (alpha), or a neighbour is uncovered in either
//   (a silhouette); only where the reference has coverage at all: a window's frame has no alpha,
//   and a test image's empty pixels must then match the window's background;
// - the reference has the test's colour (within one level) at a neighbouring pixel (an edge
//   drawn one pixel away);
// - either image changes by more than kEdgeLevels to a neighbouring pixel (a crease, an
//   occluding edge, a crack between patches or a line; a smooth surface changes by a few levels
//   a pixel).
constexpr int kEdgeLevels = 8;
bool on_an_edge(const ffl::Image& ref, const ffl::Image& test, int x, int y, bool coverage) {
  const size_t p = static_cast<size_t>(y) * ref.width + x;
  if (coverage && (ref.rgba[p * 4 + 3] > 0) != (test.rgba[p * 4 + 3] > 0)) return true;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if (qx < 0 || qy < 0 || qx >= ref.width || qy >= ref.height || (dx == 0 && dy == 0)) continue;
      const size_t q = static_cast<size_t>(qy) * ref.width + qx;
      if (coverage && (ref.rgba[q * 4 + 3] == 0 || test.rgba[q * 4 + 3] == 0)) return true;
      int to_test = 0, jump = 0;
      for (int c = 0; c < 3; ++c) {
        to_test = std::max(to_test, std::abs(level(ref.rgba[q * 4 + c]) - level(test.rgba[p * 4 + c])));
        jump = std::max({jump, std::abs(level(ref.rgba[q * 4 + c]) - level(ref.rgba[p * 4 + c])),
                         std::abs(level(test.rgba[q * 4 + c]) - level(test.rgba[p * 4 + c]))});
      }
      if (to_test <= 1 || jump > kEdgeLevels) return true;
    }
  return false;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--size") {
    ffl::Image image;
    if (const std::string e = read_image(argv[2], image); !e.empty()) {
      std::cerr << argv[2] << ": " << e << "\n";
      return 2;
    }
    std::printf("%dx%d\n", image.width, image.height);
    return 0;
  }
  std::vector<std::string> files;
  std::string heatmap;
  bool edges = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--heatmap" && i + 1 < argc) heatmap = argv[++i];
    else if (arg == "--edges") edges = true;
    else files.push_back(arg);
  }
  if (files.size() != 2) {
    std::cerr << "usage: ffl_image_diff REFERENCE TEST [--heatmap OUT.png] [--edges]\n";
    return 2;
  }
  ffl::Image a, b;
  for (auto [path, image] : {std::pair{files[0], &a}, std::pair{files[1], &b}})
    if (const std::string e = read_image(path, *image); !e.empty()) {
      std::cerr << path << ": " << e << "\n";
      return 2;
    }
  if (a.width != b.width || a.height != b.height) {
    std::cerr << "sizes differ: " << a.width << "x" << a.height << " and " << b.width << "x" << b.height << "\n";
    return 2;
  }
  bool coverage = false;  // the reference marks pixels it did not draw (alpha 0)
  for (size_t p = 0; p < a.rgba.size() / 4 && !coverage; ++p) coverage = a.rgba[p * 4 + 3] == 0;
  int worst = 0;
  size_t over = 0, at_edges = 0, worst_x = 0, worst_y = 0;
  ffl::Image heat{a.width, a.height, std::vector<float>(a.rgba.size(), 1.0f)};
  for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(level(a.rgba[p * 4 + c]) - level(b.rgba[p * 4 + c])));
    for (int c = 0; c < 3; ++c) heat.rgba[p * 4 + c] = std::fmin(1.0f, d / 4.0f);
    const int x = static_cast<int>(p % a.width), y = static_cast<int>(p / a.width);
    if (d > 1 && edges && on_an_edge(a, b, x, y, coverage)) {
      ++at_edges;
      continue;
    }
    if (d > 1) ++over;
    if (d > worst) worst = d, worst_x = x, worst_y = y;
  }
  std::printf("max %d levels at (%zu, %zu), %zu of %zu pixels more than one level apart", worst, worst_x, worst_y, over,
              a.rgba.size() / 4);
  if (edges) std::printf(" (and %zu on edges: silhouettes, creases, occlusions)", at_edges);
  std::printf("\n");
  if (!heatmap.empty())
    if (const std::string e = ffl::write_png(heat, heatmap); !e.empty()) std::cerr << e << "\n";
  return over == 0 ? 0 : 1;
}
