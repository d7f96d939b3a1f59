// `vkbtf generate`: renders a procedural material for every view and light of a sampling and
// writes an image folder (PNG/EXR) or a Bonn DFMF file, a JSON sidecar and a contact sheet.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "btf/contact_sheet.hpp"
#include "btf/dfmf.hpp"
#include "btf/generator/generator.hpp"
#include "btf/generator/realism.hpp"
#include "btf/image_folder.hpp"
#include "commands.hpp"
#include "core/atomic_output.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "gpu/compute_backend.hpp"
#include "gpu/context.hpp"
#include "io/image_io.hpp"
#include "output_paths.hpp"
#include "vkbtf_version.hpp"

namespace fs = std::filesystem;

namespace vkbtf::cli {

namespace {

nlohmann::json directions_json(const DirectionSet& set) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& d : set) a.push_back({d.theta_deg, d.phi_deg});
  return a;
}

}  // namespace

int run_generate(const GenerateOptions& o) {
  const DirectionSet sampling = sampling_by_name(o.sampling);
  const bool to_btf = o.format == "btf";
  if (!to_btf && !sampling.integer_angles())
    throw Error("--sampling " + o.sampling +
                " has non-integer angles, which image-folder names cannot carry: use --format btf");
  const fs::path out = o.out;
  if (to_btf && out.extension() != ".btf") throw file_error(out, "--format btf writes one file: give a FILE.btf");

  // gpu and auto open a device from the environment; auto then runs the CPU backend on a software one.
  const gpu::ResolvedBackend backend = gpu::resolve(gpu::compute_backend_from_string(o.backend), nullptr);
  const MaterialParams params{o.material, o.seed, o.size, lighting_by_name(o.lighting), o.camera_blur};
  GeneratedBtf source(params, sampling, sampling, backend.choice.backend, backend.device);
  const BtfInfo& info = source.info();

  std::unique_ptr<BtfSink> sink;
  ImageFolderWriter* folder_writer = nullptr;
  if (to_btf) {
    sink = std::make_unique<DfmfWriter>(out, info);
  } else {
    const auto fmt = o.format == "exr"     ? ImageFolderFormat::Exr32
                     : o.format == "png16" ? ImageFolderFormat::Png16
                                           : ImageFolderFormat::Png8;
    auto writer = std::make_unique<ImageFolderWriter>(out, info, fmt);
    folder_writer = writer.get();
    sink = std::move(writer);
  }
  ContactSheet sheet(info);
  NearBlackStats near_black;
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress("generate " + o.material, info.image_count(), "images");
    for (std::size_t v = 0; v < info.views.size(); ++v) {
      const std::vector<Image> images = source.read_view(v);
      sheet.add_view(v, images);
      for (std::size_t l = 0; l < images.size(); ++l)
        if (NearBlackStats::counts(info.lights[l])) near_black.add(images[l]);
      sink->write_view(v, images);
      progress.advance(images.size());
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Folder output: the side files go into the folder's staging area and land with the images.
  const SidecarPaths side = sidecar_paths(folder_writer ? folder_writer->staging_folder() : out, to_btf);
  std::unique_ptr<AtomicOutput> sheet_out;
  if (to_btf) {
    sheet_out = std::make_unique<AtomicOutput>(side.contact_sheet);
    write_png(sheet_out->temp_path(), sheet.image(), 8, 6);
  } else {
    write_png(side.contact_sheet, sheet.image(), 8, 6);
  }
  nlohmann::json j;
  j["kind"] = "vkbtf.generated";
  j["sidecar_version"] = kGeneratorSidecarVersion;
  j["vkbtf_version"] = kVersion;
  j["material"] = o.material;
  j["seed"] = o.seed;
  j["size"] = o.size;
  j["width"] = info.width;
  j["height"] = info.height;
  j["sampling"] = o.sampling;
  j["format"] = o.format;
  j["backend"] = to_string(source.backend());
  j["lighting"] = o.lighting;
  j["camera_blur"] = o.camera_blur;
  j["near_black"] = {
      {"light_theta_deg", {kRealismLightThetaMin, kRealismLightThetaMax}},
      {"images", near_black.images()},
      {"mean_share", near_black.mean()},
      {"max_share", near_black.max()},
      {"definition", "share of texels with linear Rec. 709 luminance < 2 % of the image's 95th percentile"}};
  j["images"] = info.image_count();
  j["seconds"] = seconds;
  j["views"] = directions_json(info.views);
  j["lights"] = directions_json(info.lights);
  j["directions_note"] = "[theta, phi] in degrees, local frame of docs/design.md §2";
  j["contact_sheet"] = {{"file", side.contact_sheet.filename().string()},
                        {"rows_are_views", sheet.views()},
                        {"columns_are_lights", sheet.lights()}};
  const std::string text = j.dump(2) + "\n";
  if (to_btf) {
    sink->finish();
    sheet_out->commit();
    write_file_atomically(side.json, text.data(), text.size());
  } else {
    std::FILE* f = std::fopen(side.json.c_str(), "wb");
    const bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (f && std::fclose(f) != 0) throw file_error(side.json, "write failed");
    if (!ok) throw file_error(side.json, "write failed");
    sink->finish();
  }
  std::printf("generated %s: %zu images of %dx%d in %.1f s (%.1f images/s) -> %s\n", o.material.c_str(),
              info.image_count(), info.width, info.height, seconds, static_cast<double>(info.image_count()) / seconds,
              out.string().c_str());
  if (near_black.images() > 0)
    std::printf(
        "near-black texels (luminance < 2 %% of the 95th percentile) at light θ 60°–75°: mean %.1f %%, "
        "max %.1f %% over %zu images (%s lighting)\n",
        100.0 * near_black.mean(), 100.0 * near_black.max(), near_black.images(), o.lighting.c_str());
  return 0;
}

}  // namespace vkbtf::cli
