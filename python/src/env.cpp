#include "env.h"

#include "bench/cli/options.h"
#include "envs/tasks/registry.h"

#include <pybind11/stl.h>

#include <stdexcept>

namespace mb::python {

Env::Env(const std::string& task_id, const std::string& view, bool mark, int size, bool images)
    : images_(images), size_(size) {
  RenderOptions options;
  options.view = parseView(view);  // std::invalid_argument naming the value
  options.marker = mark;
  if (size < bench::kMinImageSize || size > bench::kMaxImageSize)
    throw std::invalid_argument("bad image size " + std::to_string(size) + ": size must be in " +
                                std::to_string(bench::kMinImageSize) + ".." + std::to_string(bench::kMaxImageSize));
  options.width = options.height = size;
  task_ = makeTask(task_id);  // std::invalid_argument listing the known ids
  // The state sizes, from a reset without images (reset() starts every episode afresh).
  task_->setRenderOptions(options, false);
  const Observation probe = task_->reset(0);
  proprio_dim_ = static_cast<int>(probe.proprio.size());
  object_state_dim_ = static_cast<int>(probe.object_state.size());
  task_->setRenderOptions(options, images_);
}

py::dict Env::info() const {
  const TaskInfo& i = task_->info();
  const RenderOptions& r = task_->renderOptions();
  py::dict d;
  d["id"] = i.id;
  d["suite"] = i.suite;
  d["robot"] = i.robot;
  d["cameras"] = i.cameras;
  d["horizon"] = i.horizon;
  d["action_repeat"] = i.action_repeat;
  d["action_dim"] = i.action_dim;
  d["success_steps"] = i.success_steps;
  d["env_step_seconds"] = i.env_step_seconds;
  d["revision"] = i.revision;
  d["max_policy_steps"] = task_->maxPolicySteps();
  d["proprio_dim"] = proprio_dim_;
  d["object_state_dim"] = object_state_dim_;
  d["view"] = viewName(r.view);
  d["mark"] = r.marker;
  d["size"] = size_;
  d["images"] = images_;
  return d;
}

py::dict Env::observationDict(Observation&& obs) {
  py::dict d;
  for (auto& [camera, image] : obs.images) d[py::str(camera + "_image")] = imageArray(std::move(image));
  d["proprio"] = vectorArray(std::move(obs.proprio));
  d["object_state"] = vectorArray(std::move(obs.object_state));
  return d;
}

py::tuple Env::reset(uint64_t seed) {
  Observation obs;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    obs = task_->reset(seed);
  }
  py::dict info;
  info["seed"] = seed;
  info["success"] = false;
  return py::make_tuple(observationDict(std::move(obs)), info);
}

py::tuple Env::step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
  if (action.ndim() != 1) {
    std::string shape;
    for (py::ssize_t k = 0; k < action.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(action.shape(k));
    throw std::invalid_argument(task_->info().id + ": action must be a 1-D array of " +
                                std::to_string(task_->info().action_dim) + " values, got shape (" + shape + ")");
  }
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(action.data(), action.shape(0));
  StepResult r;
  bool success = false;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    r = task_->step(a);  // std::invalid_argument for a wrong size or a non-finite entry
    success = task_->episodeSuccess();
  }
  py::dict info;
  info["success"] = success;          // the episode success rule bench run evaluates with
  info["predicate"] = r.success;      // the task's success predicate holds now
  for (const auto& [key, value] : r.info) info[py::str(key)] = static_cast<int64_t>(value);
  return py::make_tuple(observationDict(std::move(r.observation)), r.reward, r.terminated, r.truncated, info);
}

py::array_t<double> Env::expertAction() {
  Eigen::VectorXd a;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    a = task_->expertAction();
  }
  return vectorArray(std::move(a));
}

py::array_t<uint8_t> Env::render(const std::string& camera) {
  cv::Mat image;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    image = task_->render(camera.empty() ? task_->info().cameras.at(0) : camera);
  }
  return imageArray(std::move(image));
}

py::array_t<double> Env::simState() {
  std::vector<double> flat;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    flat = task_->world().state().flatten();
  }
  return vectorArray(std::move(flat));
}

bool Env::episodeSuccess() {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(mutex_);
  return task_->episodeSuccess();
}

void bindEnv(py::module_& m) {
  py::class_<Env>(m, "Env", "One motionbench task (the C++ half of motionbench.Env).")
      .def(py::init<const std::string&, const std::string&, bool, int, bool>(), py::arg("task_id"),
           py::arg("view") = "full", py::arg("mark") = false, py::arg("size") = 224, py::arg("images") = true)
      .def("info", &Env::info, "The task's facts and observation sizes.")
      .def("reset", &Env::reset, py::arg("seed"), "Starts the episode of `seed`: (obs, info).")
      .def("step", &Env::step, py::arg("action"), "One policy step: (obs, reward, terminated, truncated, info).")
      .def("expert_action", &Env::expertAction, "The scripted expert's action now.")
      .def("render", &Env::render, py::arg("camera") = "", "RGB image (H, W, 3) uint8 of the current state.")
      .def("sim_state", &Env::simState, "SimState::flatten() of the current state.")
      .def("episode_success", &Env::episodeSuccess, "Whether the episode has succeeded (bench run's rule).");
}

}  // namespace mb::python
