// Image-folder BTFs: scanning and validating Bonn/UTIA-named folders, reading views, writing folders.
#include "btf/image_folder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <regex>
#include <set>

#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "io/image_io.hpp"
#include "core/parallel_for.hpp"

namespace fs = std::filesystem;

namespace vkbtf {

namespace {

constexpr unsigned kThreads = 2;

using AngleKey = std::pair<int, int>;  // integer degrees (θ, φ), φ in [0, 360), φ = 0 at the pole

bool is_image_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".exr" || e == ".hdr";
}

std::optional<long> field(const std::string& name, const std::regex& re) {
  std::smatch m;
  if (!std::regex_search(name, m, re)) return std::nullopt;
  if (m[1].length() > 6) return std::nullopt;
  return std::stol(m[1].str());
}

AngleKey key_of(const fs::path& file, long theta, long phi, const char* what) {
  if (theta > 90) throw file_error(file, std::string(what) + " θ " + std::to_string(theta) + " is outside [0, 90]");
  int p = static_cast<int>(phi % 360);
  if (theta == 0) p = 0;
  return {static_cast<int>(theta), p};
}

std::string describe(const AngleKey& k) {
  return "(θ " + std::to_string(k.first) + ", φ " + std::to_string(k.second) + ")";
}

DirectionSet make_set(const std::set<AngleKey>& keys) {
  std::vector<Direction> dirs;
  for (const auto& k : keys) dirs.push_back({static_cast<double>(k.first), static_cast<double>(k.second)});
  DirectionSet named("from file names", dirs);
  for (const auto& builtin : {bonn81(), test13()})
    if (builtin == named) return DirectionSet(builtin.name(), dirs);
  return named;
}

struct Found {
  AngleKey view, light;
  fs::path path;
};

void collect(const fs::path& dir, int depth, std::vector<Found>& out) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const auto& p : entries) {
    const std::string name = p.filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      if (depth == 0) collect(p, 1, out);
      continue;
    }
    if (!fs::is_regular_file(p, ec)) continue;
    const auto n = parse_image_folder_name(name);
    if (!n) continue;
    out.push_back({key_of(p, n->theta_view, n->phi_view, "view"), key_of(p, n->theta_light, n->phi_light, "light"), p});
  }
}

}  // namespace

std::optional<ImageFolderName> parse_image_folder_name(const std::string& file_name) {
  static const std::regex tl("tl(\\d+)"), pl("pl(\\d+)"), tv("tv(\\d+)"), pv("pv(\\d+)");
  if (!is_image_extension(fs::path(file_name))) return std::nullopt;
  const auto a = field(file_name, tl), b = field(file_name, pl), c = field(file_name, tv), d = field(file_name, pv);
  if (!a || !b || !c || !d) return std::nullopt;
  return ImageFolderName{*a, *b, *c, *d};
}

ImageFolderSource::ImageFolderSource(const fs::path& folder) : folder_(folder) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw file_error(folder, "no such folder");
  if (!fs::is_directory(folder, ec)) throw file_error(folder, "is not a folder");
  std::vector<Found> found;
  try {
    collect(folder, 0, found);
  } catch (const fs::filesystem_error& e) {
    throw file_error(folder, std::string("cannot list the folder (") + e.what() + ")");
  }
  if (found.empty())
    throw file_error(folder, "no images named with tl/pl/tv/pv angles (e.g. tl000_pl000_tv030_pv060.png)");
  std::set<AngleKey> views, lights;
  for (const auto& f : found) views.insert(f.view), lights.insert(f.light);
  info_.views = make_set(views);
  info_.lights = make_set(lights);
  info_.source = folder.string();
  const std::vector<AngleKey> view_list(views.begin(), views.end()), light_list(lights.begin(), lights.end());
  std::map<AngleKey, std::size_t> view_index, light_index;
  for (std::size_t i = 0; i < view_list.size(); ++i) view_index[view_list[i]] = i;
  for (std::size_t i = 0; i < light_list.size(); ++i) light_index[light_list[i]] = i;
  paths_.assign(view_list.size() * light_list.size(), fs::path());
  for (const auto& f : found) {
    fs::path& slot = paths_[view_index[f.view] * light_list.size() + light_index[f.light]];
    if (!slot.empty())
      throw file_error(folder, "two images for view " + describe(f.view) + " light " + describe(f.light) + ": " +
                                   slot.string() + " and " + f.path.string());
    slot = f.path;
  }
  std::size_t missing = 0;
  std::string first_missing;
  for (std::size_t v = 0; v < view_list.size(); ++v)
    for (std::size_t l = 0; l < light_list.size(); ++l)
      if (paths_[v * light_list.size() + l].empty() && missing++ == 0)
        first_missing = "view " + describe(view_list[v]) + " light " + describe(light_list[l]);
  if (missing > 0)
    throw file_error(folder, "missing image for " + first_missing +
                                 (missing > 1 ? " (" + std::to_string(missing) + " images missing in all)" : ""));
  const Image first = read_image_file(paths_[0]);
  info_.width = first.width;
  info_.height = first.height;
}

const fs::path& ImageFolderSource::image_path(std::size_t view, std::size_t light) const {
  VKBTF_CHECK(view < info_.views.size() && light < info_.lights.size(),
              folder_.string() << ": image (view " << view << ", light " << light << ") is out of range");
  return paths_[view * info_.lights.size() + light];
}

Image ImageFolderSource::read_checked(std::size_t view, std::size_t light) const {
  const fs::path& p = image_path(view, light);
  Image img = read_image_file(p);
  if (img.width != info_.width || img.height != info_.height)
    throw file_error(p, "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", expected " +
                            std::to_string(info_.width) + "x" + std::to_string(info_.height));
  return img;
}

Image ImageFolderSource::read_image(std::size_t view, std::size_t light) { return read_checked(view, light); }

std::vector<Image> ImageFolderSource::read_view(std::size_t view) {
  VKBTF_CHECK(view < info_.views.size(), folder_.string() << ": view " << view << " is out of range");
  std::vector<Image> images(info_.lights.size());
  parallel_for(images.size(), kThreads, [&](std::size_t l) { images[l] = read_checked(view, l); });
  return images;
}

// ---------------------------------------------------------------------------------------------

namespace {
std::string angle3(double deg) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d", static_cast<int>(std::lround(deg)));
  return buf;
}
}  // namespace

std::string ImageFolderWriter::view_folder_name(const Direction& view) {
  return "tv" + angle3(view.theta_deg) + "_pv" + angle3(view.phi_deg);
}

std::string ImageFolderWriter::image_file_name(const Direction& view, const Direction& light,
                                               ImageFolderFormat format) {
  return "tl" + angle3(light.theta_deg) + "_pl" + angle3(light.phi_deg) + "_" + view_folder_name(view) +
         (format == ImageFolderFormat::Exr32 ? ".exr" : ".png");
}

ImageFolderWriter::ImageFolderWriter(fs::path folder, BtfInfo info, ImageFolderFormat format, int png_zlib_level)
    : folder_(std::move(folder)), info_(std::move(info)), format_(format), zlib_level_(png_zlib_level) {
  for (const DirectionSet* set : {&info_.views, &info_.lights}) {
    if (set->size() == 0) throw file_error(folder_, "direction set '" + set->name() + "' is empty");
    if (!set->integer_angles())
      throw file_error(folder_,
                       "direction set '" + set->name() +
                           "' has non-integer angles; image-folder names carry integer degrees (write a .btf instead)");
  }
  if (info_.width <= 0 || info_.height <= 0) throw file_error(folder_, "BTF size is empty");
  VKBTF_CHECK(zlib_level_ >= 0 && zlib_level_ <= 9, folder_.string() << ": zlib level must be 0..9");
  out_ = std::make_unique<AtomicOutput>(folder_, AtomicOutput::Kind::Directory);
  written_.assign(info_.views.size(), false);
}

ImageFolderWriter::~ImageFolderWriter() = default;

void ImageFolderWriter::write_view(std::size_t view, const std::vector<Image>& images) {
  VKBTF_CHECK(!finished_, folder_.string() << ": write_view after finish");
  VKBTF_CHECK(view < info_.views.size(), folder_.string() << ": view " << view << " is out of range");
  VKBTF_CHECK(images.size() == info_.lights.size(), folder_.string() << ": view " << view << " has " << images.size()
                                                                     << " images, expected " << info_.lights.size());
  for (std::size_t l = 0; l < images.size(); ++l) {
    const Image& img = images[l];
    VKBTF_CHECK(img.width == info_.width && img.height == info_.height,
                folder_.string() << ": an image of view " << view << " is " << img.width << "x" << img.height
                                 << ", expected " << info_.width << "x" << info_.height);
    // The readers refuse NaN/Inf, so the writer does not produce it (PNG would hide it as 0).
    for (std::size_t i = 0; i < img.rgb.size(); ++i)
      VKBTF_CHECK(std::isfinite(img.rgb[i]), folder_.string()
                                                 << ": view " << view << " light " << l << " has NaN/Inf at ("
                                                 << (i / 3) % img.width << "," << (i / 3) / img.width << ")");
  }
  const Direction& v = info_.views[view];
  const fs::path dir = out_->temp_path() / view_folder_name(v);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw file_error(dir, "cannot create the folder (" + ec.message() + ")");
  parallel_for(images.size(), kThreads, [&](std::size_t l) {
    const fs::path p = dir / image_file_name(v, info_.lights[l], format_);
    switch (format_) {
      case ImageFolderFormat::Png8: write_png(p, images[l], 8, zlib_level_); break;
      case ImageFolderFormat::Png16: write_png(p, images[l], 16, zlib_level_); break;
      case ImageFolderFormat::Exr32: write_exr(p, images[l], false); break;
    }
  });
  written_[view] = true;
}

const fs::path& ImageFolderWriter::staging_folder() const { return out_->temp_path(); }

void ImageFolderWriter::finish() {
  VKBTF_CHECK(!finished_, folder_.string() << ": finish called twice");
  for (std::size_t v = 0; v < written_.size(); ++v)
    VKBTF_CHECK(written_[v], folder_.string() << ": view " << v << " (θ " << info_.views[v].theta_deg << ", φ "
                                              << info_.views[v].phi_deg << ") was never written");
  out_->commit();
  finished_ = true;
}

}  // namespace vkbtf
