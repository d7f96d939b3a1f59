// The extension module vkbtf._vkbtf: the error classes, the process-wide validation count and the
// bindings of materials and commands (the Python package vkbtf wraps them, python/vkbtf/).
#include "bindings.hpp"
#include <vkbtf/core/error.hpp>
#include <vkbtf/core/progress.hpp>
#include <vkbtf/gpu/context.hpp>
#include <vkbtf/io/image_io.hpp>
#include <vkbtf/vkbtf_version.hpp>

PYBIND11_MODULE(_vkbtf, m) {
  namespace py = pybind11;
  using namespace vkbtf::python;
  m.doc() = "vkbtf: per-view PCA compression, Wang-tile synthesis and rendering of BTFs (Vulkan)";
  // The classes live as long as the process (the translator below refers to them).
  static PyObject* const error = PyErr_NewException("vkbtf.Error", PyExc_RuntimeError, nullptr);
  static PyObject* const usage = PyErr_NewException("vkbtf.UsageError", error, nullptr);
  m.add_object("Error", py::handle(error));
  m.add_object("UsageError", py::handle(usage));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UsageError& e) {
      PyErr_SetString(usage, e.what());
    } catch (const vkbtf::Error& e) {
      PyErr_SetString(error, e.what());
    }
  });
  m.attr("__version__") = vkbtf::kVersion;
  m.def(
      "validation_messages", [] { return vkbtf::gpu::ValidationLog::process_count(); },
      "Vulkan validation messages this process has seen (VKBTF_VALIDATION=1 turns the layer on)");
  m.def("set_quiet", &vkbtf::Progress::set_quiet, py::arg("quiet"), "Silence the progress lines on stderr");
  m.def(
      "read_image",
      [](const std::string& path) {
        vkbtf::Image image = without_gil(py::none(), [&] { return vkbtf::read_image_file(path); });
        return image_array(std::move(image));
      },
      py::arg("path"),
      "An image file (PNG, JPEG, OpenEXR, Radiance HDR) as float32 (H, W, 3) linear RGB, row 0 on top");
  bind_material(m);
  bind_commands(m);
}
