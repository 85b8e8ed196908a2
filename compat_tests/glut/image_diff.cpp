// Compares two frames as 8-bit RGB, every pixel (alpha is not compared: a window has none):
// usage: ffl_image_diff REFERENCE TEST [--heatmap OUT.png]. Each is a PNG or a binary PPM.
// `ffl_image_diff --size IMAGE` prints its WxH.
// Prints the largest difference in 8-bit levels and the pixels more than one level apart;
// exits 0 when none is, 1 otherwise, 2 for unreadable input or different sizes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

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
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--heatmap")) {
    std::cerr << "usage: ffl_image_diff REFERENCE TEST [--heatmap OUT.png]\n";
    return 2;
  }
  ffl::Image a, b;
  for (auto [path, image] : {std::pair{argv[1], &a}, std::pair{argv[2], &b}})
    if (const std::string e = read_image(path, *image); !e.empty()) {
      std::cerr << path << ": " << e << "\n";
      return 2;
    }
  if (a.width != b.width || a.height != b.height) {
    std::cerr << "sizes differ: " << a.width << "x" << a.height << " and " << b.width << "x" << b.height << "\n";
    return 2;
  }
  int worst = 0;
  size_t over = 0, worst_x = 0, worst_y = 0;
  ffl::Image heat{a.width, a.height, std::vector<float>(a.rgba.size(), 1.0f)};
  for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(level(a.rgba[p * 4 + c]) - level(b.rgba[p * 4 + c])));
    for (int c = 0; c < 3; ++c) heat.rgba[p * 4 + c] = std::fmin(1.0f, d / 4.0f);
    if (d > 1) ++over;
    if (d > worst) worst = d, worst_x = p % a.width, worst_y = p / a.width;
  }
  std::printf("max %d levels at (%zu, %zu), %zu of %zu pixels more than one level apart\n", worst, worst_x, worst_y,
              over, a.rgba.size() / 4);
  if (argc == 5)
    if (const std::string e = ffl::write_png(heat, argv[4]); !e.empty()) std::cerr << e << "\n";
  return over == 0 ? 0 : 1;
}
