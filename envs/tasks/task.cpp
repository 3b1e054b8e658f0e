#include "envs/tasks/task.h"

#include <cmath>
#include <stdexcept>

namespace mb {

Task::~Task() = default;

void Task::finalize(std::shared_ptr<Scene> scene, std::vector<Camera> cameras) {
  scene_ = std::move(scene);
  cameras_ = std::move(cameras);
  if (robots_.size() > 0) info_.action_dim = robots_.actionSize();
  world_ = std::make_unique<World>(scene_);
  initial_state_ = world_->state();
}

void Task::setRenderOptions(const RenderOptions& options, bool enabled) {
  if (options.width <= 0 || options.height <= 0 || options.width > 8192 || options.height > 8192)
    throw std::invalid_argument("image size must be between 1 and 8192 pixels, got " + std::to_string(options.width) +
                                "x" + std::to_string(options.height));
  render_options_ = options;
  render_enabled_ = enabled;
}

const Camera& Task::camera(const std::string& name) const {
  for (const Camera& c : cameras_)
    if (c.name == name) return c;
  std::string known;
  for (const Camera& c : cameras_) known += (known.empty() ? "" : ", ") + c.name;
  throw std::invalid_argument("task " + info_.id + " has no camera '" + name + "' (cameras: " + known + ")");
}

void Task::applyAction(const Eigen::VectorXd& action) { robots_.apply(*world_, action); }

std::vector<Eigen::Vector3d> Task::markerPoints() const { return robots_.graspPoints(*world_); }

Renderer& Task::renderer() {
  if (!renderer_) renderer_ = std::make_unique<Renderer>(scene_);
  return *renderer_;
}

cv::Mat Task::render(const std::string& camera_name) {
  return renderer().rgb(*world_, camera(camera_name), render_options_, markerPoints());
}

Observation Task::observe() {
  Observation o;
  if (render_enabled_)
    for (const std::string& name : info_.cameras) o.images[name] = render(name);
  o.proprio = proprio();
  o.object_state = objectState();
  return o;
}

Observation Task::reset(uint64_t seed) {
  world_->setState(initial_state_);
  std::mt19937_64 rng(seed);
  resetTask(rng);
  env_steps_ = 0;
  success_count_ = 0;
  return observe();
}

StepResult Task::step(const Eigen::VectorXd& action) {
  if (action.size() != info_.action_dim)
    throw std::invalid_argument(info_.id + ": action has " + std::to_string(action.size()) + " entries, expected " +
                                std::to_string(info_.action_dim));
  for (int i = 0; i < action.size(); ++i)
    if (!std::isfinite(action[i]))
      throw std::invalid_argument(info_.id + ": action entry " + std::to_string(i) + " is not finite");
  // Entries outside [-1, 1] are clipped, as in the original suites' Box action spaces.
  const Eigen::VectorXd a = action.cwiseMax(-1.0).cwiseMin(1.0);
  for (int r = 0; r < info_.action_repeat && env_steps_ < info_.horizon; ++r) {
    applyAction(a);
    world_->step(substepsPerEnvStep());
    ++env_steps_;
  }
  StepResult result;
  result.success = successPredicate();
  if (result.success) ++success_count_;
  result.reward = reward();
  result.terminated = episodeSuccess();
  result.truncated = !result.terminated && env_steps_ >= info_.horizon;
  result.info["env_steps"] = env_steps_;
  result.info["success_steps"] = success_count_;
  result.observation = observe();
  return result;
}

}  // namespace mb
