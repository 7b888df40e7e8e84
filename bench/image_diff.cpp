// image_diff: per-pixel agreement of two 8-bit RGB images of the same size.
//
//   image_diff A.png B.png [--tolerance N] [--diff OUT.png] [--json] [--list N]
//
// A pixel agrees when every channel differs by at most N levels (default 2 of 255). Prints
// the fraction of agreeing pixels, the largest channel difference, the mean absolute
// difference and a histogram of per-pixel differences; --diff writes |A − B| × 16 (clamped);
// --list N prints the N worst pixels with both values and their 4 neighbours' values, to
// tell an isolated outlier in one image from a shift of an edge.
// Exit status 0 on success (whatever the agreement), 1 on unreadable or mismatched inputs.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "illum/image.h"
#include "illum/io/image_file.h"

namespace {

int usage(const char* argv0) {
  std::fprintf(stderr,
               "usage: %s A.png B.png [--tolerance N] [--diff OUT.png] [--json] [--list N]\n",
               argv0);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string a, b, diffPath;
  int tolerance = 2, list = 0;
  bool json = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--tolerance" && i + 1 < argc) {
      tolerance = std::atoi(argv[++i]);
    } else if (arg == "--diff" && i + 1 < argc) {
      diffPath = argv[++i];
    } else if (arg == "--list" && i + 1 < argc) {
      list = std::atoi(argv[++i]);
    } else if (arg == "--json") {
      json = true;
    } else if (a.empty()) {
      a = arg;
    } else if (b.empty()) {
      b = arg;
    } else {
      return usage(argv[0]);
    }
  }
  if (a.empty() || b.empty() || tolerance < 0) return usage(argv[0]);

  try {
    const illum::Image8 A = illum::readImage8(a), B = illum::readImage8(b);
    if (A.width != B.width || A.height != B.height) {
      std::fprintf(stderr, "image_diff: sizes differ: %dx%d vs %dx%d\n", A.width, A.height, B.width,
                   B.height);
      return 1;
    }
    const std::size_t n = static_cast<std::size_t>(A.width) * A.height;
    // Histogram of the per-pixel maximum channel difference: 0, 1, 2, 3-8, 9-32, >32.
    std::size_t bins[6] = {0, 0, 0, 0, 0, 0};
    std::size_t within = 0;
    std::vector<std::pair<int, std::size_t>> worst;  // (difference, pixel index)
    int maxDiff = 0;
    double sumAbs = 0.0;
    illum::Image8 D{A.width, A.height, std::vector<std::uint8_t>(A.rgb.size())};
    for (std::size_t p = 0; p < n; ++p) {
      int m = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(int(A.rgb[3 * p + c]) - int(B.rgb[3 * p + c]));
        m = std::max(m, d);
        sumAbs += d;
        D.rgb[3 * p + c] = static_cast<std::uint8_t>(std::min(255, 16 * d));
      }
      maxDiff = std::max(maxDiff, m);
      if (m <= tolerance)
        ++within;
      else if (list > 0)
        worst.emplace_back(m, p);
      ++bins[m == 0 ? 0 : m == 1 ? 1 : m == 2 ? 2 : m <= 8 ? 3 : m <= 32 ? 4 : 5];
    }
    const double fraction = n ? double(within) / double(n) : 1.0;
    const double mean = n ? sumAbs / (3.0 * double(n)) : 0.0;
    if (json) {
      std::printf(
          "{\"pixels\": %zu, \"tolerance\": %d, \"within\": %zu, \"fraction\": %.6f, "
          "\"max\": %d, \"mean_abs\": %.6f, \"hist\": {\"0\": %zu, \"1\": %zu, "
          "\"2\": %zu, \"3-8\": %zu, \"9-32\": %zu, \">32\": %zu}}\n",
          n, tolerance, within, fraction, maxDiff, mean, bins[0], bins[1], bins[2], bins[3],
          bins[4], bins[5]);
    } else {
      std::printf("%zu pixels, %.4f%% within %d/255, max difference %d/255, mean |diff| %.4f\n", n,
                  100.0 * fraction, tolerance, maxDiff, mean);
      std::printf(
          "per-pixel max difference: 0: %zu, 1: %zu, 2: %zu, 3-8: %zu, 9-32: %zu, "
          ">32: %zu\n",
          bins[0], bins[1], bins[2], bins[3], bins[4], bins[5]);
    }
    if (list > 0) {
      std::stable_sort(worst.begin(), worst.end(),
                       [](const auto& x, const auto& y) { return x.first > y.first; });
      if (worst.size() > static_cast<std::size_t>(list))
        worst.resize(static_cast<std::size_t>(list));
      const auto rgb = [](const illum::Image8& I, int x, int y) {
        if (x < 0 || y < 0 || x >= I.width || y >= I.height) return std::string("-");
        const std::uint8_t* c = I.at(x, y);
        return std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]);
      };
      for (const auto& [m, p] : worst) {
        const int x = static_cast<int>(p % static_cast<std::size_t>(A.width));
        const int y = static_cast<int>(p / static_cast<std::size_t>(A.width));
        std::printf("(%d,%d) diff %d: A %s [%s %s %s %s] B %s [%s %s %s %s]\n", x, y, m,
                    rgb(A, x, y).c_str(), rgb(A, x - 1, y).c_str(), rgb(A, x + 1, y).c_str(),
                    rgb(A, x, y - 1).c_str(), rgb(A, x, y + 1).c_str(), rgb(B, x, y).c_str(),
                    rgb(B, x - 1, y).c_str(), rgb(B, x + 1, y).c_str(), rgb(B, x, y - 1).c_str(),
                    rgb(B, x, y + 1).c_str());
      }
    }
    if (!diffPath.empty()) illum::writePng(D, diffPath);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "image_diff: %s\n", e.what());
    return 1;
  }
  return 0;
}
