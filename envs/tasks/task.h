#pragma once
// The Gymnasium-like interface every task offers, and the episode loop they share.
// A task composes a scene from an arena, a list of robots (each with its base pose and its own
// controller: task_robots.h) and objects, keeps references to them, samples its initial state
// from a seed, checks success, and scripts an expert over privileged state.

#include "envs/physics/world.h"
#include "envs/renderer/camera.h"
#include "envs/renderer/renderer.h"
#include "envs/renderer/view.h"
#include "envs/tasks/task_robots.h"

#include <Eigen/Core>
#include <map>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

namespace mb {

/// Fixed facts of a task (each suite's reference facts are in docs/: validity.md, metaworld.md, kitchen.md).
struct TaskInfo {
  std::string id;                    ///< "suite/name"
  std::string suite;                 ///< metaworld, robosuite or kitchen
  std::string robot;                 ///< robot name(s), e.g. "sawyer"
  std::vector<std::string> cameras;  ///< cameras rendered into observations
  int horizon = 0;                   ///< episode length in env steps
  int action_repeat = 1;             ///< env steps per policy step
  int action_dim = 0;                ///< the robots' action sizes summed (set by finalize)
  int success_steps = 0;             ///< the episode succeeds once the predicate held on more than this many policy steps
  double env_step_seconds = 0;       ///< simulated time of one env step (s)
  /// Raised whenever the task's dynamics, expert or observations change, so that demonstrations
  /// cached by an older revision are not reused.
  int revision = 1;
};

/// What the policy sees after reset or a step.
struct Observation {
  std::map<std::string, cv::Mat> images;  ///< per camera: RGB (CV_8UC3) in the task's view; empty if rendering is off
  /// Robot state, per suite (each suite's proprio() says its layout): end-effector position (m,
  /// world) and, where the task turns the hand, its orientation as continuous features; gripper
  /// opening (m); joint positions (rad).
  Eigen::VectorXd proprio;
  /// Privileged task state (positions in m, world frame; joint values; symmetric orientations as
  /// sin/cos features), what the privileged-state upper bound sees beside proprio.
  Eigen::VectorXd object_state;
};

struct StepResult {
  Observation observation;
  double reward = 0;
  bool success = false;      ///< the task's predicate holds now
  bool terminated = false;   ///< the episode succeeded (episode success rule)
  bool truncated = false;    ///< the horizon was reached
  std::map<std::string, double> info;
};

class Task {
 public:
  virtual ~Task();
  const TaskInfo& info() const { return info_; }

  /// Rendering options for observations; `enabled = false` skips rendering altogether.
  void setRenderOptions(const RenderOptions& options, bool enabled = true);
  const RenderOptions& renderOptions() const { return render_options_; }

  /// Starts an episode: restores the initial state, samples object and goal placement from `seed`.
  Observation reset(uint64_t seed);
  /// Applies `action` (size info().action_dim, entries in [-1, 1]) for action_repeat env steps.
  /// Throws std::invalid_argument for a wrong size or a non-finite entry.
  StepResult step(const Eigen::VectorXd& action);
  /// The scripted expert's action for the current state (privileged information).
  virtual Eigen::VectorXd expertAction() = 0;

  /// Policy steps of an episode: ceil(horizon / action_repeat).
  int maxPolicySteps() const { return (info_.horizon + info_.action_repeat - 1) / info_.action_repeat; }
  /// Whether the episode succeeded so far (episode success rule).
  bool episodeSuccess() const { return success_count_ > info_.success_steps; }

  const World& world() const { return *world_; }
  World& world() { return *world_; }
  const Scene& scene() const { return *scene_; }
  const Camera& camera(const std::string& name) const;
  const std::vector<Camera>& cameras() const { return cameras_; }
  /// World points (m) of the end effector(s) where the marker is drawn: by default the grasp
  /// frame of every robot.
  virtual std::vector<Eigen::Vector3d> markerPoints() const;
  /// The task's robots and their controllers, in action order.
  const TaskRobots& robots() const { return robots_; }
  /// Renders camera `name` with the current options (RGB).
  cv::Mat render(const std::string& camera_name);
  Renderer& renderer();

 protected:
  /// Called by subclasses' constructors once the scene and cameras are complete; sets
  /// info_.action_dim to the robots' action size.
  void finalize(std::shared_ptr<Scene> scene, std::vector<Camera> cameras);

  // The steps every task implements.
  virtual void resetTask(std::mt19937_64& rng) = 0;        ///< place objects and goals; robot to its start
  /// Sets actuator targets for one env step; by default each robot's controller reads its slice.
  virtual void applyAction(const Eigen::VectorXd& action);
  virtual int substepsPerEnvStep() const = 0;
  virtual bool successPredicate() const = 0;
  virtual double reward() const { return successPredicate() ? 1.0 : 0.0; }
  virtual Eigen::VectorXd proprio() const = 0;
  virtual Eigen::VectorXd objectState() const = 0;

  Observation observe();

  TaskInfo info_;
  TaskRobots robots_;  ///< added while the scene is built, before finalize
  std::shared_ptr<Scene> scene_;
  std::unique_ptr<World> world_;
  std::vector<Camera> cameras_;
  SimState initial_state_;

 private:
  RenderOptions render_options_;
  bool render_enabled_ = true;
  std::unique_ptr<Renderer> renderer_;
  int env_steps_ = 0;
  int success_count_ = 0;
};

}  // namespace mb
