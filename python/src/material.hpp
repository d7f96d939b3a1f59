// The Python material object: any BTF vkbtf reads, opened by path (raw images through the dataset
// interface, a compressed BTF or a tile set through the application layer's MaterialFile).
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <vkbtf/app/material_file.hpp>
#include "bindings.hpp"
#include <vkbtf/btf/dataset.hpp>

namespace vkbtf::python {

class Material {
 public:
  // `render_only`: a compressed BTF or tile set only, opened as `vkbtf render` opens it (its errors).
  explicit Material(const std::string& path, bool render_only = false);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }
  [[nodiscard]] int width() const;
  [[nodiscard]] int height() const;
  [[nodiscard]] const DirectionSet& views() const;
  [[nodiscard]] const DirectionSet& lights() const;
  [[nodiscard]] py::object components() const;
  [[nodiscard]] bool renderable() const { return raw_ == nullptr; }
  [[nodiscard]] const app::MaterialFile& file() const { return file_; }

  // One image as `vkbtf decompress` writes it (raw data: the stored image at the sampled pair).
  [[nodiscard]] Image image(const Direction& view, const Direction& light, int width, int height,
                            std::optional<std::uint64_t> seed);
  [[nodiscard]] std::size_t view_index(const py::object& view) const;
  [[nodiscard]] CompressedBtf::ViewBasis basis(std::size_t view);
  [[nodiscard]] const CompressedBtf& compressed() const;
  std::mutex& mutex() const { return mutex_; }  // the engine's readers are not thread-safe

 private:
  std::string path_, kind_;
  app::MaterialFile file_;
  std::unique_ptr<BtfSource> raw_;
  mutable std::mutex mutex_;
};

}  // namespace vkbtf::python
