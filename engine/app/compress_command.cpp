// The compress command's work: options from names, the component check, the device, the PCA.
#include "app/compress_command.hpp"

#include <memory>

#include "compress/pca.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "gpu/context.hpp"

namespace vkbtf::app {

CompressReport compress_source(BtfSource& source, const std::filesystem::path& input, const std::filesystem::path& out,
                               int components, const std::string& backend, const std::string& storage, bool verify) {
  CompressOptions opts;
  opts.components = components;
  opts.storage = storage_from_string(storage);
  opts.backend = gpu::compute_backend_from_string(backend);
  opts.verify = verify;
  try {
    check_components(components, source.info().lights.size());
  } catch (const Error& e) {
    throw file_error(input, e.what());
  }
  std::unique_ptr<gpu::Context> ctx;
  if (opts.backend ==
      gpu::ComputeBackend::Gpu) {  // auto opens the device itself, and falls back to the CPU without one
    ctx = gpu::Context::create();
    opts.gpu_context = ctx.get();
  }
  Progress progress("compress", source.info().views.size(), "views");
  return compress_btf_to_file(source, opts, out, &progress);
}

}  // namespace vkbtf::app
