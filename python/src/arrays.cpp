// numpy arrays over engine memory (moved buffers owned by a capsule) and the progress bridge.
#include <memory>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include <vkbtf/core/progress.hpp>

namespace vkbtf::python {

py::array_t<float> vector_array(std::vector<float>&& values, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<float>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  return py::array_t<float>(shape, owned->data(), owner);
}

py::array_t<float> image_array(Image&& image, bool alpha) {
  const py::ssize_t h = image.height, w = image.width;
  if (!alpha) return vector_array(std::move(image.rgb), {h, w, 3});
  std::vector<float> rgba(image.texels() * 4);
  for (std::size_t t = 0; t < image.texels(); ++t) {
    for (int c = 0; c < 3; ++c) rgba[t * 4 + c] = image.rgb[t * 3 + c];
    rgba[t * 4 + 3] = image.alpha.empty() ? 1.0f : image.alpha[t];
  }
  return vector_array(std::move(rgba), {h, w, 4});
}

namespace {
std::mutex g_mutex;
std::optional<py::error_already_set> g_callback_error;
}  // namespace

void install_progress(const py::object& callback) {
  if (callback.is_none()) return;
  // The callable is kept alive by the observer; it is released with the GIL held (remove_progress).
  auto held = std::make_shared<py::object>(callback);
  Progress::set_observer([held](const std::string& label, std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    try {
      (*held)(label, done, total);
    } catch (py::error_already_set& e) {
      std::lock_guard lock(g_mutex);
      if (!g_callback_error) g_callback_error.emplace(std::move(e));
    }
  });
}

void remove_progress(bool rethrow) {
  Progress::set_observer({});
  std::optional<py::error_already_set> error;
  {
    std::lock_guard lock(g_mutex);
    error.swap(g_callback_error);
  }
  if (rethrow && error) throw *error;
}

}  // namespace vkbtf::python
