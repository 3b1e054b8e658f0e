#pragma once
// One task as a Python environment: the C++ half of motionbench.Env (motionbench/env.py adds the
// Gymnasium API on top). Stepping, resetting and rendering run without the GIL, under this
// environment's own mutex, so that environments step in parallel threads (each Task owns its World
// and its Renderer's OSMesa context) while one environment is never stepped by two threads at once.

#include "arrays.h"
#include "envs/tasks/task.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>

namespace mb::python {

class Env {
 public:
  /// Builds task `task_id` rendering `view` ("full" or "no-robot") with the marker if `mark`, at
  /// size x size pixels (8..4096, bench's --size range), or no images at all if `images` is
  /// false. Throws std::invalid_argument for an unknown id, view or size (the C++ messages).
  Env(const std::string& task_id, const std::string& view, bool mark, int size, bool images);

  /// The task's fixed facts and the observation sizes, as a dict.
  py::dict info() const;
  /// Starts the episode of `seed` (the same episode as the C++ Task::reset(seed), bench demos
  /// --seed and bench run's evaluation seeds): (observation dict, info dict).
  py::tuple reset(uint64_t seed);
  /// One policy step with `action` (1-D, action_dim entries, clipped to [-1, 1]):
  /// (observation, reward, terminated, truncated, info). A wrong size or a non-finite entry raises
  /// ValueError with Task::step's message.
  py::tuple step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action);
  /// The scripted expert's action for the current state (action_dim float64 values).
  py::array_t<double> expertAction();
  /// An RGB image (height, width, 3 uint8) of camera `camera` ("" for the task's first observation
  /// camera) in the environment's view, of the current state.
  py::array_t<uint8_t> render(const std::string& camera);
  /// SimState::flatten() of the current state (the `states` rows of a demonstration file).
  py::array_t<double> simState();
  /// Task::episodeSuccess(): whether the current episode has succeeded (bench run's rule).
  bool episodeSuccess();

 private:
  /// The observation as a dict: "<camera>_image" (H, W, 3) uint8 per camera, "proprio" and
  /// "object_state" float64, sharing memory with the C++ observation.
  static py::dict observationDict(Observation&& obs);

  std::unique_ptr<Task> task_;
  std::mutex mutex_;  ///< held while the task is used without the GIL
  bool images_ = true;
  int size_ = 224;
  int proprio_dim_ = 0, object_state_dim_ = 0;
};

/// Adds class _core.Env to `m`.
void bindEnv(py::module_& m);

}  // namespace mb::python
