#include "arrays.h"

#include <stdexcept>

namespace mb::python {

py::array_t<uint8_t> imageArray(cv::Mat image) {
  if (image.type() != CV_8UC3 || image.dims != 2)
    throw std::invalid_argument("imageArray: expected an RGB image (CV_8UC3), got type " + std::to_string(image.type()));
  auto* owner = new cv::Mat(std::move(image));  // shares the pixels (reference count), copies none
  py::capsule keep(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array_t<uint8_t>({static_cast<py::ssize_t>(owner->rows), static_cast<py::ssize_t>(owner->cols), py::ssize_t{3}},
                              {static_cast<py::ssize_t>(owner->step[0]), py::ssize_t{3}, py::ssize_t{1}}, owner->data, keep);
}

py::array_t<double> vectorArray(Eigen::VectorXd values) {
  auto* owner = new Eigen::VectorXd(std::move(values));
  py::capsule keep(owner, [](void* p) { delete static_cast<Eigen::VectorXd*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owner->size())}, {static_cast<py::ssize_t>(sizeof(double))},
                             owner->data(), keep);
}

py::array_t<double> vectorArray(std::vector<double> values) {
  auto* owner = new std::vector<double>(std::move(values));
  py::capsule keep(owner, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owner->size())}, {static_cast<py::ssize_t>(sizeof(double))},
                             owner->data(), keep);
}

}  // namespace mb::python
