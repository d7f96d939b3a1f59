// vkbtf.open and the Material class: sizes, direction arrays, images and, for compressed files,
// the per-view mean, eigen-textures and weights as arrays.
#include "material.hpp"

#include <tuple>

#include <vkbtf/compress/open_input.hpp>
#include <vkbtf/core/error.hpp>
#include <vkbtf/synth/tileset_file.hpp>

namespace vkbtf::python {

Material::Material(const std::string& path, bool render_only) : path_(path) {
  if (render_only || synth::is_tile_set_file(path) || is_compressed_file(path)) {
    file_ = app::open_material_file(path);
    kind_ = file_.is_tile_set() ? "tileset" : "compressed";
    return;
  }
  const BtfFileKind kind = detect_btf_kind(path);
  raw_ = open_btf_input(path);
  kind_ = kind == BtfFileKind::ImageFolder ? "images" : kind == BtfFileKind::Pvf ? "pvf" : "dfmf";
}

int Material::width() const {
  if (raw_) return raw_->info().width;
  return file_.tiles ? file_.tiles->header().exemplar_width : file_.compressed->info().width;
}
int Material::height() const {
  if (raw_) return raw_->info().height;
  return file_.tiles ? file_.tiles->header().exemplar_height : file_.compressed->info().height;
}
const DirectionSet& Material::views() const { return raw_ ? raw_->info().views : file_.views(); }
const DirectionSet& Material::lights() const { return raw_ ? raw_->info().lights : file_.lights(); }
py::object Material::components() const {
  if (raw_) return py::none();
  return py::int_(file_.components());
}

Image Material::image(const Direction& view, const Direction& light, int width, int height,
                      std::optional<std::uint64_t> seed) {
  if (raw_) {
    if (width != 0) throw file_error(path_, "--size applies to tile sets only; this is not one");
    const std::size_t v = app::match_direction(views(), view, path_, "view");
    const std::size_t l = app::match_direction(lights(), light, path_, "light");
    return raw_->read_image(v, l);
  }
  app::DecompressRequest r;
  r.view = view;
  r.light = light;
  r.width = width;
  r.height = height;
  r.seed = seed.value_or(0);
  r.seed_given = seed.has_value();
  r.out = "size";
  return app::decompress_image(file_, r);
}

const CompressedBtf& Material::compressed() const {
  if (!file_.compressed) throw file_error(path_, "is a " + kind_ + ", not a vkbtf compressed BTF");
  return *file_.compressed;
}

std::size_t Material::view_index(const py::object& view) const {
  if (py::isinstance<py::int_>(view)) {
    const auto i = view.cast<long long>();
    if (i < 0 || static_cast<std::size_t>(i) >= views().size())
      throw Error("view index " + std::to_string(i) + " is out of range 0.." + std::to_string(views().size() - 1));
    return static_cast<std::size_t>(i);
  }
  const auto d = view.cast<std::pair<double, double>>();
  return app::match_direction(views(), Direction{d.first, d.second}, path_, "view");
}

CompressedBtf::ViewBasis Material::basis(std::size_t view) { return compressed().read_view(view); }

namespace {

py::array_t<double> direction_array(const DirectionSet& set) {
  py::array_t<double> a({static_cast<py::ssize_t>(set.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < set.size(); ++i) {
    m(i, 0) = set[i].theta_deg;
    m(i, 1) = set[i].phi_deg;
  }
  return a;
}

Direction direction_of(const py::object& o) {
  const auto d = o.cast<std::pair<double, double>>();
  return {d.first, d.second};
}

}  // namespace

void bind_material(py::module_& m) {
  py::class_<Material>(m, "Material", "A BTF opened by vkbtf.open: raw images, a compressed BTF or a tile set.")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("path", &Material::path)
      .def_property_readonly("kind", &Material::kind, "images | dfmf | pvf | compressed | tileset")
      .def_property_readonly("width", &Material::width)
      .def_property_readonly("height", &Material::height)
      .def_property_readonly(
          "views", [](const Material& s) { return direction_array(s.views()); },
          "(V, 2) float64: (theta, phi) of every view in degrees")
      .def_property_readonly(
          "lights", [](const Material& s) { return direction_array(s.lights()); },
          "(L, 2) float64: (theta, phi) of every light in degrees")
      .def_property_readonly("components", &Material::components, "C, or None for raw data")
      .def(
          "image",
          [](Material& s, const py::object& view, const py::object& light, const py::object& size,
             const py::object& seed) {
            const Direction v = direction_of(view), l = direction_of(light);
            int w = 0, h = 0;
            if (!size.is_none()) std::tie(w, h) = size.cast<std::pair<int, int>>();
            std::optional<std::uint64_t> given;
            if (!seed.is_none()) given = seed.cast<std::uint64_t>();
            Image image = without_gil(py::none(), [&] {
              std::lock_guard lock(s.mutex());
              return s.image(v, l, w, h, given);
            });
            return image_array(std::move(image));
          },
          py::arg("view"), py::arg("light"), py::arg("size") = py::none(), py::arg("seed") = py::none(),
          "float32 (H, W, 3) linear radiance at sampled (theta, phi) directions, row 0 on top: what "
          "`vkbtf decompress` writes (a tile set: its tiling of size=(w, h), seed= as --seed)")
      .def(
          "mean",
          [](Material& s, const py::object& view) {
            const std::size_t v = s.view_index(view);
            Image mean = without_gil(py::none(), [&] {
              std::lock_guard lock(s.mutex());
              return s.basis(v).mean;
            });
            return image_array(std::move(mean));
          },
          py::arg("view"), "float32 (H, W, 3): the view's mean image (a view index or (theta, phi))")
      .def(
          "eigen_textures",
          [](Material& s, const py::object& view) {
            const std::size_t v = s.view_index(view);
            CompressedBtf::ViewBasis basis = without_gil(py::none(), [&] {
              std::lock_guard lock(s.mutex());
              return s.basis(v);
            });
            const py::ssize_t c = static_cast<py::ssize_t>(basis.eigen.size());
            const py::ssize_t h = basis.mean.height, w = basis.mean.width;
            std::vector<float> all;
            all.reserve(static_cast<std::size_t>(c * h * w * 3));
            for (const Image& e : basis.eigen) all.insert(all.end(), e.rgb.begin(), e.rgb.end());
            return vector_array(std::move(all), {c, h, w, 3});
          },
          py::arg("view"), "float32 (C, H, W, 3): the view's eigen-textures, as stored")
      .def_property_readonly(
          "weights",
          [](py::object self) {
            const Material& s = self.cast<const Material&>();
            const CompressedBtf& c = s.compressed();
            const std::vector<float>& w = c.weights();
            const py::ssize_t shape[3] = {static_cast<py::ssize_t>(s.views().size()),
                                          static_cast<py::ssize_t>(s.lights().size()), c.components()};
            // A read-only view of the file's weights, kept alive by the material.
            py::array_t<float> a({shape[0], shape[1], shape[2]}, w.data(), self);
            a.attr("setflags")(py::arg("write") = false);
            return a;
          },
          "float32 (V, L, C): the weights beta(view, light, k) (read-only, no copy)")
      .def("__repr__", [](const Material& s) {
        return "<vkbtf.Material " + s.kind() + " '" + s.path() + "' " + std::to_string(s.width()) + "x" +
               std::to_string(s.height()) + ", " + std::to_string(s.views().size()) + " views x " +
               std::to_string(s.lights().size()) + " lights>";
      });
  m.def(
      "open", [](const std::string& path) { return std::make_unique<Material>(path); }, py::arg("path"),
      "Opens an image folder, a Bonn .btf (DFMF or PVF), a vkbtf compressed .exr or a tile set.");
}

}  // namespace vkbtf::python
