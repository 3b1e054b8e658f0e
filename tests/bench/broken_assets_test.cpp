// Broken assets reach the user as a clear error naming the file, with exit status 1: a copy of
// assets/ with one URDF made malformed or one mesh removed is pointed to by MB_ASSETS.

#include "tests/process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using mb::testing::ProcessRun;

ProcessRun benchWithAssets(const fs::path& assets, const std::string& args) {
  return mb::testing::runBench(args, "MB_ASSETS='" + assets.string() + "' ");
}

class BrokenAssets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_broken_assets_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy(fs::path(MB_SOURCE_DIR) / "assets", dir_ / "assets", fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path assets() const { return dir_ / "assets"; }
  fs::path dir_;
};

TEST_F(BrokenAssets, MalformedUrdfNamesTheFile) {
  std::ofstream(assets() / "objects" / "drawer.urdf") << "<robot name=\"drawer\"><link name=\"cabinet\">";
  const ProcessRun run = benchWithAssets(assets(), "render --task metaworld/drawer-close --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("drawer.urdf"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("invalid URDF"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing is written on error";
}

TEST_F(BrokenAssets, MissingMeshNamesTheMesh) {
  // The Sawyer's visuals are generated meshes; remove one that its URDF names.
  const fs::path urdf = assets() / "robots" / "sawyer.urdf";
  std::ifstream in(urdf);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("filename=\"");
  ASSERT_NE(at, std::string::npos);
  const size_t start = at + 10, end = text.find('"', start);
  const std::string mesh = text.substr(start, end - start);
  ASSERT_TRUE(fs::remove(urdf.parent_path() / mesh)) << mesh;
  const ProcessRun run = benchWithAssets(assets(), "demos --task metaworld/drawer-close --episodes 1 --out '" +
                                                (dir_ / "d.hdf5").string() + "'");
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find(fs::path(mesh).filename().string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("sawyer.urdf"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("no such file"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "d.hdf5"));
}

}  // namespace
