// vkbtf.compress, render, synthesize and tile: the CLI's commands with its options as keyword
// arguments, through the application layer (engine/app), results as arrays and report dicts.
#include <cmath>
#include <memory>

#include <pybind11/stl.h>

#include <vkbtf/app/arguments.hpp>
#include <vkbtf/app/compress_command.hpp>
#include <vkbtf/app/render_command.hpp>
#include <vkbtf/compress/open_input.hpp>
#include <vkbtf/compress/pca.hpp>
#include <vkbtf/core/error.hpp>
#include <vkbtf/core/progress.hpp>
#include <vkbtf/gpu/compute_backend.hpp>
#include "material.hpp"
#include <vkbtf/synth/compressed_features.hpp>
#include <vkbtf/synth/synthesize.hpp>
#include <vkbtf/synth/tiling_output.hpp>

namespace vkbtf::python {

namespace {

// A numpy BTF (V, L, H, W, 3) float32 with its direction arrays, as a dataset.
class ArraySource : public BtfSource {
 public:
  ArraySource(py::array_t<float, py::array::c_style | py::array::forcecast> data, const py::object& views,
              const py::object& lights)
      : data_(std::move(data)) {
    if (data_.ndim() != 5 || data_.shape(4) != 3)
      throw Error("compress: a numpy source must have shape (V, L, H, W, 3), got " + shape_text());
    if (views.is_none() || lights.is_none())
      throw Error(
          "compress: a numpy source needs views= and lights= ((V, 2) and (L, 2) arrays of theta, phi in degrees)");
    info_.views = DirectionSet("views", directions(views, data_.shape(0), "views"));
    info_.lights = DirectionSet("lights", directions(lights, data_.shape(1), "lights"));
    info_.height = static_cast<int>(data_.shape(2));
    info_.width = static_cast<int>(data_.shape(3));
    info_.source = "numpy array " + shape_text();
    VKBTF_CHECK(info_.width > 0 && info_.height > 0, "compress: the numpy source's images are empty");
  }
  [[nodiscard]] const BtfInfo& info() const override { return info_; }
  [[nodiscard]] std::vector<Image> read_view(std::size_t view) override {
    std::vector<Image> images;
    for (std::size_t l = 0; l < info_.lights.size(); ++l) images.push_back(read_image(view, l));
    return images;
  }
  [[nodiscard]] Image read_image(std::size_t view, std::size_t light) override {
    Image image(info_.width, info_.height);
    const float* first = data_.data(static_cast<py::ssize_t>(view), static_cast<py::ssize_t>(light), 0, 0, 0);
    std::copy(first, first + image.rgb.size(), image.rgb.begin());
    return image;
  }

 private:
  std::string shape_text() const {
    std::string s = "(";
    for (py::ssize_t i = 0; i < data_.ndim(); ++i) s += (i ? ", " : "") + std::to_string(data_.shape(i));
    return s + ")";
  }
  static std::vector<Direction> directions(const py::object& o, py::ssize_t count, const char* what) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
    if (!a || a.ndim() != 2 || a.shape(1) != 2 || a.shape(0) != count)
      throw Error(std::string("compress: ") + what + "= must be a (" + std::to_string(count) +
                  ", 2) array of (theta, phi) in degrees");
    std::vector<Direction> d;
    for (py::ssize_t i = 0; i < count; ++i) d.push_back({a.at(i, 0), a.at(i, 1)});
    return d;
  }
  py::array_t<float, py::array::c_style | py::array::forcecast> data_;
  BtfInfo info_;
};

std::string path_of(const py::object& o) {
  if (py::isinstance<Material>(o)) return o.cast<const Material&>().path();
  return py::str(o).cast<std::string>();  // str or os.PathLike (str() of a pathlib.Path is its path)
}

py::object json_dict(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

std::string number_text(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A keyword given as a tuple of numbers or as the CLI's text, as the CLI's text.
std::string numbers_text(const py::object& o) {
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  std::string s;
  for (const py::handle item : o) s += (s.empty() ? "" : ",") + number_text(item.cast<double>());
  return s;
}

void check_argument(const std::string& problem, const char* name) {
  if (!problem.empty()) throw UsageError(std::string(name) + ": " + problem);
}

}  // namespace

void bind_commands(py::module_& m) {
  m.def(
      "_compress",
      [](const py::object& source, const std::string& out, int components, const std::string& storage,
         const std::string& backend, bool verify, const py::object& views, const py::object& lights,
         const py::object& progress) {
        if (std::filesystem::path(out).extension() != ".exr")
          throw file_error(out, "the compressed file is OpenEXR: give a .exr path");
        std::unique_ptr<BtfSource> input;
        std::string name;
        if (py::isinstance<py::array>(source)) {
          auto floats = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(source);
          if (!floats) throw py::error_already_set();
          input = std::make_unique<ArraySource>(std::move(floats), views, lights);
          name = "array";
        } else {
          name = path_of(source);
          input = open_btf_input(name);
        }
        const CompressReport report = without_gil(
            progress, [&] { return app::compress_source(*input, name, out, components, backend, storage, verify); });
        return json_dict(report.to_json());
      },
      py::arg("source"), py::arg("out"), py::arg("components"), py::arg("storage"), py::arg("backend"),
      py::arg("verify"), py::arg("views"), py::arg("lights"), py::arg("progress"));

  m.def(
      "_render",
      [](const py::object& material, const py::dict& options, bool alpha, const py::object& progress) {
        app::RenderOptions o;
        o.quiet = true;
        std::unique_ptr<Material> opened;
        const Material* mat = nullptr;
        if (py::isinstance<Material>(material)) {
          mat = &material.cast<const Material&>();
        } else {
          opened = std::make_unique<Material>(path_of(material), true);
          mat = opened.get();
        }
        if (!mat->renderable())
          throw file_error(mat->path(), "not a vkbtf compressed BTF or tile set (vkbtf.kind = compressed | tileset)");
        o.material = mat->path();
        for (const auto& [key_handle, value] : options) {
          const std::string key = py::str(key_handle);
          if (value.is_none()) continue;
          if (key == "mesh") o.mesh = path_of(py::reinterpret_borrow<py::object>(value));
          else if (key == "mapping") o.mapping = value.cast<std::string>();
          else if (key == "size") {
            const auto wh = value.cast<std::pair<long long, long long>>();
            o.size = std::to_string(wh.first) + "x" + std::to_string(wh.second);
            check_argument(app::check_render_size(o.size), "size");
          } else if (key == "camera") {
            o.camera = numbers_text(py::reinterpret_borrow<py::object>(value));
            check_argument(app::check_render_camera(o.camera), "camera");
          } else if (key == "target") {
            o.target = numbers_text(py::reinterpret_borrow<py::object>(value));
            check_argument(app::check_render_numbers(o.target, 3, 3), "target");
          } else if (key == "lights") {
            for (const py::handle l : value) {
              o.lights.push_back(numbers_text(py::reinterpret_borrow<py::object>(l)));
              check_argument(app::check_render_light(o.lights.back()), "lights");
            }
          } else if (key == "view") {
            o.view = numbers_text(py::reinterpret_borrow<py::object>(value));
            check_argument(app::check_render_numbers(o.view, 2, 2), "view");
          } else if (key == "uv_scale") o.uv_scale = value.cast<double>();
          else if (key == "uv_rotate") o.uv_rotate = value.cast<double>();
          else if (key == "nearest_mip_level") o.nearest_mip_level = value.cast<bool>();
          else if (key == "shading") o.shading = value.cast<std::string>();
          else if (key == "light_blend") o.light_blend = value.cast<std::string>();
          else if (key == "texture_space") o.texture_space = value.cast<bool>();
          else if (key == "env") o.env = path_of(py::reinterpret_borrow<py::object>(value));
          else if (key == "env_intensity") {
            o.env_intensity = value.cast<double>();
            if (!(o.env_intensity >= 0.0) || !std::isfinite(o.env_intensity))
              throw UsageError("env_intensity: a finite number >= 0, got " + std::to_string(o.env_intensity));
          } else if (key == "env_rotate") {
            o.env_rotate = value.cast<double>();
            if (!std::isfinite(o.env_rotate)) throw UsageError("env_rotate: not a finite number");
          } else if (key == "env_lights") {
            o.env_lights = value.cast<int>();
            if (o.env_lights < 1 || o.env_lights > 1024)
              throw UsageError("env_lights: 1 … 1024, got " + std::to_string(o.env_lights));
          } else throw py::type_error("render() got an unexpected keyword argument '" + key + "'");
        }
        if (o.shading != "deferred" && o.shading != "forward")
          throw UsageError("shading: deferred | forward, got '" + o.shading + "'");
        if (o.light_blend != "cosine" && o.light_blend != "paper")
          throw UsageError("light_blend: cosine | paper, got '" + o.light_blend + "'");
        app::check_render_lights(o);
        Image image = without_gil(progress, [&] {
          std::lock_guard lock(mat->mutex());
          const std::vector<render::EnvironmentLight> env_lights = app::environment_lights_of(o);
          auto ctx = gpu::Context::create();
          const render::MaterialGpu gpu_material = app::upload_material(*ctx, mat->file());
          return app::render_material(*ctx, mat->file(), gpu_material, o, env_lights).image;
        });
        return image_array(std::move(image), alpha);
      },
      py::arg("material"), py::arg("options"), py::arg("alpha"), py::arg("progress"));

  m.def(
      "_synthesize",
      [](const py::object& source, const std::string& out, const py::dict& options, const py::object& progress) {
        synth::SynthesizeOptions s;  // the engine's defaults, what the CLI starts from
        for (const auto& [key_handle, value] : options) {
          const std::string key = py::str(key_handle);
          if (value.is_none()) continue;
          if (key == "tile_size") s.tile_size = value.cast<int>();
          else if (key == "overlap") s.overlap = value.cast<int>();
          else if (key == "epsilon") s.epsilon = value.cast<double>();
          else if (key == "tries") s.tries = value.cast<int>();
          else if (key == "seed") s.seed = value.cast<std::uint64_t>();
          else if (key == "feather") s.feather = value.cast<int>();
          else if (key == "interiors") s.interiors = value.cast<bool>();
          else if (key == "interior_tries") s.interior_tries = value.cast<int>();
          else if (key == "edge_strip_tolerance") s.edge_strip_tolerance = value.cast<double>();
          else if (key == "view_weights") s.view_weights = synth::view_weighting_from_string(value.cast<std::string>());
          else if (key == "backend") s.backend = gpu::compute_backend_from_string(value.cast<std::string>());
          else if (key == "pictures") s.pictures = value.cast<bool>();
          else throw py::type_error("synthesize() got an unexpected keyword argument '" + key + "'");
        }
        const std::string input = path_of(source);
        const synth::SynthesisReport report =
            without_gil(progress, [&] { return synth::synthesize_tile_set(input, out, s); });
        return json_dict(report.to_json());
      },
      py::arg("source"), py::arg("out"), py::arg("options"), py::arg("progress"));

  m.def(
      "_tile",
      [](const py::object& source, const std::string& out, std::pair<int, int> size, const py::object& seed,
         const py::object& progress) {
        const std::string input = path_of(source);
        const std::optional<std::uint64_t> given =
            seed.is_none() ? std::nullopt : std::optional<std::uint64_t>(seed.cast<std::uint64_t>());
        const std::size_t bytes = without_gil(progress, [&] {
          const synth::TileSet tiles(input);
          synth::check_tiling_size(out, size.first, size.second);
          Progress bar("tile", tiles.view_count(), "views");
          return synth::write_tiling(tiles, size.first, size.second, given.value_or(tiles.seed()), out, &bar);
        });
        return bytes;
      },
      py::arg("source"), py::arg("out"), py::arg("size"), py::arg("seed"), py::arg("progress"));
}

}  // namespace vkbtf::python
