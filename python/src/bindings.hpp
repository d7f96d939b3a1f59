// What the binding files share: numpy arrays over engine images without copies, the GIL released
// around engine work with progress reported to a Python callable, and the registration functions.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <vector>

#include <vkbtf/core/image.hpp>

namespace vkbtf::python {

namespace py = pybind11;

// A bad keyword argument (vkbtf.UsageError, a vkbtf.Error); engine errors are vkbtf::Error (vkbtf.Error).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The image's pixels as a float32 (H, W, 3) array (H, W, 4 with `alpha`: the coverage, 1 where the
// image has none) owning the moved buffer: no copy unless alpha is interleaved.
py::array_t<float> image_array(Image&& image, bool alpha = false);
// A float vector as an array of `shape`, owning the moved buffer.
py::array_t<float> vector_array(std::vector<float>&& values, std::vector<py::ssize_t> shape);

// vkbtf::Progress reporting to `callback` (None: nowhere) while installed: callback(label, done,
// total) from whichever thread advanced, holding the GIL. What the callback raises is kept and
// raised by remove_progress (the engine's work is not interrupted).
void install_progress(const py::object& callback);
void remove_progress(bool rethrow);

// Runs `work` with the GIL released and progress reported to `callback`.
template <class Work>
auto without_gil(const py::object& callback, Work&& work) {
  install_progress(callback);
  struct Guard {
    bool armed = true;
    ~Guard() {
      if (armed) remove_progress(false);
    }
  } guard;
  auto result = [&] {
    py::gil_scoped_release release;
    return work();
  }();
  guard.armed = false;
  remove_progress(true);
  return result;
}

void bind_material(py::module_& m);
void bind_commands(py::module_& m);

}  // namespace vkbtf::python
