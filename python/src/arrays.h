#pragma once
// numpy arrays over C++ buffers without copying: each array holds the C++ object that owns the
// memory (through a capsule), so the values live as long as the array does.

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace mb::python {

namespace py = pybind11;

/// (height, width, 3) uint8 array sharing the pixels of `image` (CV_8UC3, RGB; rows may be
/// padded); throws std::invalid_argument for another type.
py::array_t<uint8_t> imageArray(cv::Mat image);
/// (n,) float64 array taking over the storage of `values`.
py::array_t<double> vectorArray(Eigen::VectorXd values);
/// (n,) float64 array taking over the storage of `values`.
py::array_t<double> vectorArray(std::vector<double> values);
/// (rows, cols) C-ordered array taking over the storage of a row-major matrix.
template <class Scalar>
py::array_t<Scalar> matrixArray(Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values) {
  using M = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  auto* owner = new M(std::move(values));
  py::capsule keep(owner, [](void* p) { delete static_cast<M*>(p); });
  const py::ssize_t cols = owner->cols();
  return py::array_t<Scalar>({static_cast<py::ssize_t>(owner->rows()), cols},
                             {static_cast<py::ssize_t>(cols * sizeof(Scalar)), static_cast<py::ssize_t>(sizeof(Scalar))},
                             owner->data(), keep);
}
/// (n,) array copied from a vector (for small per-step vectors of other types).
template <class Scalar>
py::array_t<Scalar> copyArray(const std::vector<Scalar>& values) {
  py::array_t<Scalar> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

}  // namespace mb::python
