// Quality measures: boundary-gradient ratios (of all tile edges and of each), autocorrelation,
// histogram distance.
#include "synth/quality.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vkbtf::synth {

namespace {

void check_image(const ImageView& image, const char* what) {
  VKBTF_CHECK(image.width > 0 && image.height > 0 && image.channels > 0 &&
                  image.values.size() == static_cast<std::size_t>(image.width) * image.height * image.channels,
              what << ": image of " << image.width << "x" << image.height << "x" << image.channels << " holds "
                   << image.values.size() << " values");
}

float value(const ImageView& image, int x, int y, int c) {
  return image.values[(static_cast<std::size_t>(y) * image.width + x) * image.channels + c];
}

}  // namespace

double gradient_magnitude(const ImageView& image, int x, int y) {
  double sum = 0;
  for (int c = 0; c < image.channels; ++c) {
    const double here = value(image, x, y, c);
    const double gx = value(image, x + 1, y, c) - here;
    const double gy = value(image, x, y + 1, c) - here;
    sum += gx * gx + gy * gy;
  }
  return std::sqrt(sum);
}

std::optional<double> boundary_gradient_ratio_if_defined(const ImageView& image, std::span<const unsigned char> mask,
                                                         std::string& why) {
  check_image(image, "boundary-gradient ratio");
  VKBTF_CHECK(mask.size() == static_cast<std::size_t>(image.width) * image.height,
              "boundary-gradient ratio: mask of " << mask.size() << " texels for a " << image.width << "x"
                                                  << image.height << " image");
  double on = 0, off = 0;
  std::size_t n_on = 0, n_off = 0;
  for (int y = 0; y + 1 < image.height; ++y)
    for (int x = 0; x + 1 < image.width; ++x) {
      const double g = gradient_magnitude(image, x, y);
      if (mask[static_cast<std::size_t>(y) * image.width + x]) {
        on += g;
        ++n_on;
      } else {
        off += g;
        ++n_off;
      }
    }
  if (n_on == 0 || n_off == 0) {
    why =
        "the mask covers " + std::to_string(n_on) + " and leaves " + std::to_string(n_off) + " texels with a gradient";
    return std::nullopt;
  }
  const double interior = off / static_cast<double>(n_off);
  if (!(interior > 0)) {
    why = "the texels outside the mask have no gradient";
    return std::nullopt;
  }
  return on / static_cast<double>(n_on) / interior;
}

double boundary_gradient_ratio(const ImageView& image, std::span<const unsigned char> mask) {
  std::string why;
  const std::optional<double> ratio = boundary_gradient_ratio_if_defined(image, mask, why);
  VKBTF_CHECK(ratio.has_value(), "boundary-gradient ratio: " << why);
  return *ratio;
}

std::vector<unsigned char> dilate(std::span<const unsigned char> mask, int width, int height, int radius) {
  VKBTF_CHECK(mask.size() == static_cast<std::size_t>(width) * height && radius >= 0,
              "dilate: mask of " << mask.size() << " texels for " << width << "x" << height << ", radius " << radius);
  std::vector<unsigned char> rows(mask.size(), 0), out(mask.size(), 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (mask[static_cast<std::size_t>(y) * width + x])
        for (int k = std::max(0, x - radius); k <= std::min(width - 1, x + radius); ++k)
          rows[static_cast<std::size_t>(y) * width + k] = 1;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (rows[static_cast<std::size_t>(y) * width + x])
        for (int k = std::max(0, y - radius); k <= std::min(height - 1, y + radius); ++k)
          out[static_cast<std::size_t>(k) * width + x] = 1;
  return out;
}

std::vector<unsigned char> tile_edge_mask(int width, int height, int tile_size, int radius) {
  VKBTF_CHECK(width > 0 && height > 0 && tile_size > 0 && radius >= 0,
              "tile-edge mask: " << width << "x" << height << ", tile " << tile_size << ", radius " << radius);
  auto near_edge = [&](int v, int extent) {
    for (int e = tile_size; e < extent; e += tile_size)
      if (v >= e - radius && v <= e + radius - 1) return true;
    return false;
  };
  std::vector<unsigned char> mask(static_cast<std::size_t>(width) * height, 0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      mask[static_cast<std::size_t>(y) * width + x] = near_edge(x, width) || near_edge(y, height);
  return mask;
}

std::vector<unsigned char> tiling_seam_mask(const TileMap& atlas, std::span<const std::uint32_t> tiling_map, int width,
                                            int height, int radius) {
  VKBTF_CHECK(tiling_map.size() == static_cast<std::size_t>(width) * height,
              "seam mask: tiling map of " << tiling_map.size() << " texels for " << width << "x" << height);
  std::vector<unsigned char> seam(tiling_map.size());
  for (std::size_t i = 0; i < tiling_map.size(); ++i) {
    VKBTF_CHECK(tiling_map[i] < atlas.seam.size(), "seam mask: atlas texel " << tiling_map[i] << " outside the atlas");
    seam[i] = atlas.seam[tiling_map[i]];
  }
  return dilate(seam, width, height, radius);
}

std::vector<TileEdgeFigure> tile_edge_figures(const ImageView& image, int tile_size, int radius) {
  check_image(image, "tile-edge figures");
  const std::vector<unsigned char> away = tile_edge_mask(image.width, image.height, tile_size, radius);
  double interior = 0;
  std::size_t n_interior = 0;
  for (int y = 0; y + 1 < image.height; ++y)
    for (int x = 0; x + 1 < image.width; ++x)
      if (!away[static_cast<std::size_t>(y) * image.width + x]) {
        interior += gradient_magnitude(image, x, y);
        ++n_interior;
      }
  VKBTF_CHECK(n_interior > 0 && interior > 0, "tile-edge figures: no texel with a gradient farther than "
                                                  << radius << " from the edges of tiles of " << tile_size << " in a "
                                                  << image.width << "x" << image.height << " image");
  interior /= static_cast<double>(n_interior);
  // The mean gradient over the texels [x0, x1) × [y0, y1) that have one.
  const auto strip_mean = [&](int x0, int x1, int y0, int y1) {
    double sum = 0;
    std::size_t n = 0;
    for (int y = std::max(0, y0); y < std::min(y1, image.height - 1); ++y)
      for (int x = std::max(0, x0); x < std::min(x1, image.width - 1); ++x) {
        sum += gradient_magnitude(image, x, y);
        ++n;
      }
    return n ? sum / static_cast<double>(n) : 0.0;
  };
  std::vector<TileEdgeFigure> edges;
  for (int e = tile_size; e < image.width; e += tile_size)
    for (int y = 0; y + tile_size <= image.height; y += tile_size)
      edges.push_back({e, y, true, strip_mean(e - radius, e + radius, y, y + tile_size) / interior});
  for (int e = tile_size; e < image.height; e += tile_size)
    for (int x = 0; x + tile_size <= image.width; x += tile_size)
      edges.push_back({x, e, false, strip_mean(x, x + tile_size, e - radius, e + radius) / interior});
  VKBTF_CHECK(!edges.empty(), "tile-edge figures: a " << image.width << "x" << image.height
                                                      << " image holds no interior edge of tiles of " << tile_size);
  std::stable_sort(edges.begin(), edges.end(), [](const TileEdgeFigure& a, const TileEdgeFigure& b) {
    return std::abs(a.gradient_ratio - 1.0) > std::abs(b.gradient_ratio - 1.0);
  });
  return edges;
}

std::vector<TileEdgeFigure> worst_tile_edges(std::span<const TileEdgeFigure> figures, double tolerance,
                                             std::size_t max_count) {
  std::vector<TileEdgeFigure> worst;
  for (const TileEdgeFigure& f : figures)
    if (worst.size() < max_count && (worst.empty() || std::abs(f.gradient_ratio - 1.0) > tolerance)) worst.push_back(f);
  return worst;
}

double autocorrelation(const ImageView& image, int dx, int dy) {
  check_image(image, "autocorrelation");
  VKBTF_CHECK(std::abs(dx) < image.width && std::abs(dy) < image.height,
              "autocorrelation: lag (" << dx << ", " << dy << ") does not fit a " << image.width << "x" << image.height
                                       << " image");
  const int x0 = std::max(0, -dx), x1 = std::min(image.width, image.width - dx);
  const int y0 = std::max(0, -dy), y1 = std::min(image.height, image.height - dy);
  const double n = static_cast<double>(x1 - x0) * (y1 - y0);
  double total = 0;
  int varying = 0;
  for (int c = 0; c < image.channels; ++c) {
    double sa = 0, sb = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        sa += value(image, x, y, c);
        sb += value(image, x + dx, y + dy, c);
      }
    const double ma = sa / n, mb = sb / n;
    double cov = 0, va = 0, vb = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const double a = value(image, x, y, c) - ma, b = value(image, x + dx, y + dy, c) - mb;
        cov += a * b;
        va += a * a;
        vb += b * b;
      }
    if (va <= 0 || vb <= 0) continue;
    total += cov / std::sqrt(va * vb);
    ++varying;
  }
  return varying == 0 ? 1.0 : total / varying;
}

double autocorrelation_at_lag(const ImageView& image, int lag) {
  return 0.5 * (autocorrelation(image, lag, 0) + autocorrelation(image, 0, lag));
}

double histogram_distance(const ImageView& a, const ImageView& b, int bins) {
  check_image(a, "histogram distance");
  check_image(b, "histogram distance");
  VKBTF_CHECK(a.channels == b.channels, "histogram distance: " << a.channels << " channels against " << b.channels);
  VKBTF_CHECK(bins >= 1, "histogram distance: " << bins << " bins");
  double total = 0;
  for (int c = 0; c < a.channels; ++c) {
    float lo = value(a, 0, 0, c), hi = lo;
    for (const ImageView* image : {&a, &b})
      for (std::size_t i = c; i < image->values.size(); i += image->channels) {
        lo = std::min(lo, image->values[i]);
        hi = std::max(hi, image->values[i]);
      }
    auto histogram = [&](const ImageView& image) {
      std::vector<double> h(bins, 0);
      const std::size_t n = image.values.size() / image.channels;
      for (std::size_t i = c; i < image.values.size(); i += image.channels) {
        int bin =
            hi > lo
                ? static_cast<int>((static_cast<double>(image.values[i]) - lo) / (static_cast<double>(hi) - lo) * bins)
                : 0;
        h[std::clamp(bin, 0, bins - 1)] += 1.0 / static_cast<double>(n);
      }
      return h;
    };
    const auto ha = histogram(a), hb = histogram(b);
    double tv = 0;
    for (int i = 0; i < bins; ++i) tv += std::abs(ha[i] - hb[i]);
    total += 0.5 * tv;
  }
  return total / a.channels;
}

}  // namespace vkbtf::synth
