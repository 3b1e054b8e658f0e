// The extension module motionbench._core: environments, task ids and demonstration files.

#include "demos.h"
#include "env.h"
#include "envs/tasks/registry.h"

#include <pybind11/stl.h>

PYBIND11_MODULE(_core, m) {
  m.doc() = "C++ core of the motionbench Python module (use the motionbench package).";
  m.def("tasks", &mb::taskIds, "Every registered task id, sorted.");
  mb::python::bindEnv(m);
  mb::python::bindDemos(m);
}
