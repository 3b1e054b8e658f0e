// Each task's scripted expert succeeds on at least 98 % of 200 seeds it was not tuned on
// (experts were tuned on seeds 0..99; these are 1000..1199). Rendering is off: the expert reads
// privileged state only.

#include "envs/tasks/registry.h"

#include <gtest/gtest.h>

namespace mb {
namespace {

class ExpertSuccess : public ::testing::TestWithParam<std::string> {};

TEST_P(ExpertSuccess, AtLeast98PercentOf200UnseenSeeds) {
  auto task = makeTask(GetParam());
  task->setRenderOptions(RenderOptions{}, false);
  int successes = 0;
  std::string failed;
  for (uint64_t seed = 1000; seed < 1200; ++seed) {
    task->reset(seed);
    for (int t = 0; t < task->maxPolicySteps(); ++t) {
      const StepResult r = task->step(task->expertAction());
      if (r.terminated || r.truncated) break;
    }
    if (task->episodeSuccess())
      ++successes;
    else
      failed += " " + std::to_string(seed);
  }
  EXPECT_GE(successes, 196) << GetParam() << ": failed seeds:" << failed;
}

INSTANTIATE_TEST_SUITE_P(Tasks, ExpertSuccess, ::testing::ValuesIn(taskIds()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace mb
