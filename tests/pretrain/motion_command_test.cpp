// bench motion (Figure 7): a motion checkpoint's predictions along an expert rollout are written
// as a CSV row per policy step and plotted; a checkpoint without its .state head is a clear error.

#include "tests/process.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

int run(const std::string& args) { return mb::testing::runBench(args).status; }

TEST(BenchMotion, PlotsPredictedBesideTrueMotion) {
  const fs::path dir = fs::temp_directory_path() / ("mb_motion_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string clips = (dir / "clips").string(), ckpt = (dir / "m.ckpt").string();
  ASSERT_EQ(run("synth --clips 8 --frames 4 --size 32 --out '" + clips + "'"), 0);
  ASSERT_EQ(run("pretrain --objective motion --backbone resnet18 --data '" + clips +
                "' --steps 2 --batch 2 --size 32 --no-plot --out '" + ckpt + "'"),
            0);
  const fs::path png = dir / "fig7.png";
  ASSERT_EQ(run("motion --task metaworld/drawer-close --encoder motion='" + ckpt + "' --size 32 --out '" +
                png.string() + "'"),
            0);
  EXPECT_TRUE(fs::is_regular_file(png));
  std::ifstream csv(dir / "fig7.csv");
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  EXPECT_GT(rows, 10) << "one row per policy step of the rollout";
  // Without the head (.state) the command names the missing file.
  fs::remove(ckpt + ".state");
  EXPECT_EQ(run("motion --task metaworld/drawer-close --encoder motion='" + ckpt + "' --out '" + (dir / "x.png").string() + "'"), 1);
  EXPECT_EQ(run("motion --task metaworld/drawer-close --encoder resnet18:random --out '" + (dir / "x.png").string() + "'"), 1);
  fs::remove_all(dir);
}

}  // namespace
