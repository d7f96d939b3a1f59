// Summaries of a compressed file for people and scripts (`vkbtf info FILE`), the cheap content
// check used to recognise a compressed file, and what is wrong with an OpenEXR file that does not open.
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "compress/compressed_file.hpp"
#include "compress/compressed_layout.hpp"
#include "compress/layer_parts.hpp"
#include "core/error.hpp"

namespace vkbtf {
namespace {

nlohmann::json directions_json(const DirectionSet& set) {
  nlohmann::json list = nlohmann::json::array();
  for (const Direction& d : set) list.push_back({d.theta_deg, d.phi_deg});
  return {{"name", set.name()}, {"count", set.size()}, {"theta_phi_deg", list}};
}

std::size_t total_dropped(const CompressedBtf& f) {
  std::size_t n = 0;
  for (std::size_t v = 0; v < f.info().views.size(); ++v) n += static_cast<std::size_t>(f.dropped(v));
  return n;
}

bool error_known(const CompressedBtf& f) {
  for (std::size_t v = 0; v < f.info().views.size(); ++v)
    if (f.view_energy(v) > 0) return true;
  return false;
}

}  // namespace

std::string CompressedBtf::summary_json() const {
  nlohmann::json j;
  j["kind"] = compressed_layout::kKind;
  j["format_version"] = format_version();
  j["path"] = path().string();
  j["width"] = info().width;
  j["height"] = info().height;
  j["views"] = directions_json(info().views);
  j["lights"] = directions_json(info().lights);
  j["components"] = components();
  j["storage"] = to_string(storage());
  j["source"] = info().source;
  j["settings"] = header().settings;
  j["dropped_components"] = total_dropped(*this);
  if (error_known(*this)) j["relative_error"] = relative_error();
  else j["relative_error"] = nullptr;
  // Paths and sources need not be UTF-8 (a file name is bytes): invalid bytes become U+FFFD.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string CompressedBtf::summary_text() const {
  char b[512];
  std::string s;
  std::snprintf(b, sizeof b, "%s: vkbtf compressed BTF, format version %d\n", path().c_str(), format_version());
  s += b;
  std::snprintf(b, sizeof b, "  size        %d x %d texels, %zu views (%s) x %zu lights (%s)\n", info().width,
                info().height, info().views.size(), info().views.name().c_str(), info().lights.size(),
                info().lights.name().c_str());
  s += b;
  std::snprintf(b, sizeof b, "  components  %d, storage %s, %zu dropped\n", components(), to_string(storage()).c_str(),
                total_dropped(*this));
  s += b;
  s += "  source      " + info().source + "\n";
  s += "  settings    " + header().settings + "\n";
  if (error_known(*this)) {
    std::snprintf(b, sizeof b, "  error       %.4f %% relative (linear, ||X - X^||_F / ||X||_F)\n",
                  100 * relative_error());
    s += b;
  } else {
    s += "  error       unknown (not recorded in this file)\n";
  }
  auto list = [&](const char* label, const DirectionSet& set) {
    s += label;
    for (std::size_t i = 0; i < set.size(); ++i) {
      std::snprintf(b, sizeof b, "%s(%g, %g)", i ? " " : "", set[i].theta_deg, set[i].phi_deg);
      s += b;
    }
    s += "\n";
  };
  list("  views       (theta, phi) deg: ", info().views);
  list("  lights      (theta, phi) deg: ", info().lights);
  return s;
}

bool is_compressed_file(const std::filesystem::path& path) {
  try {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    Imf::MultiPartInputFile file(path.c_str());
    const auto* kind = file.header(0).findTypedAttribute<Imf::StringAttribute>(compressed_layout::kAttrKind);
    return kind && kind->value() == compressed_layout::kKind;
  } catch (...) {
    return false;
  }
}

std::string openexr_damage(const std::filesystem::path& path) {
  try {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return {};
    std::ifstream f(path, std::ios::binary);
    unsigned char magic[4] = {0, 0, 0, 0};
    f.read(reinterpret_cast<char*>(magic), 4);
    if (f.gcount() != 4 || magic[0] != 0x76 || magic[1] != 0x2f || magic[2] != 0x31 || magic[3] != 0x01) return {};
    (void)open_multipart_input(path);
    return {};
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    return path.string() + ": not a readable OpenEXR file: " + e.what();
  }
}

}  // namespace vkbtf
