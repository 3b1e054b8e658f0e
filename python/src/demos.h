#pragma once
// A `bench demos` HDF5 file as numpy arrays, read with the C++ DemoReader (bench/demos/demo_file.h).

#include <pybind11/pybind11.h>

#include <string>

namespace mb::python {

namespace py = pybind11;

/// The file at `path` as a dict: the file's attributes (env, view, marker, env_args, total) and
/// "demos", a list with one dict per episode: seed, obs {"<camera>_image": (N, H, W, 3) uint8,
/// "proprio": (N, P) float32, "object_state": (N, S) float32}, actions (N, A) float32, rewards
/// (N,) float32, dones (N,) uint8 and states (N, D) float64. Without `images` the image arrays are
/// left out. Throws std::runtime_error naming the file and the problem (RuntimeError in Python).
py::dict loadDemos(const std::string& path, bool images);

/// Adds _core.load_demos to `m`.
void bindDemos(py::module_& m);

}  // namespace mb::python
