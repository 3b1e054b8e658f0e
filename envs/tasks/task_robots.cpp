#include "envs/tasks/task_robots.h"

#include <stdexcept>

namespace mb {

const Robot& TaskRobots::add(Scene& scene, const RobotConfig& config, const ControllerFactory& make) {
  const int offset = actionSize();
  robots_.push_back(std::make_unique<Robot>(scene, config));
  controllers_.push_back(make(*robots_.back()));
  if (!controllers_.back()) throw std::invalid_argument("robot '" + config.name + "' was given no controller");
  offsets_.push_back(offset);
  return *robots_.back();
}

void TaskRobots::apply(World& world, const Eigen::VectorXd& action) const {
  if (action.size() != actionSize())
    throw std::invalid_argument("robot action has " + std::to_string(action.size()) + " entries, expected " +
                                std::to_string(actionSize()));
  for (int i = 0; i < size(); ++i)
    controllers_[i]->apply(world, action.segment(offsets_[i], controllers_[i]->actionSize()));
}

Eigen::VectorXd TaskRobots::compose(const std::function<Eigen::VectorXd(int)>& part) const {
  std::vector<Eigen::VectorXd> parts;
  Eigen::Index n = 0;
  for (int i = 0; i < size(); ++i) {
    parts.push_back(part(i));
    n += parts.back().size();
  }
  Eigen::VectorXd v(n);
  n = 0;
  for (const Eigen::VectorXd& p : parts) {
    v.segment(n, p.size()) = p;
    n += p.size();
  }
  return v;
}

std::vector<Eigen::Vector3d> TaskRobots::graspPoints(const World& world) const {
  std::vector<Eigen::Vector3d> points;
  for (const auto& r : robots_) points.push_back(r->graspPose(world).translation());
  return points;
}

}  // namespace mb
