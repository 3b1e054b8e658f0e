// A full disk while writing demonstrations (issue 17 item 5): HDF5 failed to close the file, its
// clean-up then crashed (exit 139) and FILE.tmp stayed, keeping the disk full. The disk is made
// "full" with a file size limit (RLIMIT_FSIZE) on the child process.

#include "tests/process.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("mb_full_disk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

mb::testing::ProcessRun demosWithFileLimit(const fs::path& out, rlim_t bytes) {
  // 8 episodes at 128 x 128 make a file of more than 1.5 MB.
  return mb::testing::runCommandWithFileLimit(std::string("'") + MB_BENCH_EXE +
                                                  "' demos --task metaworld/drawer-close --episodes 8 --size 128 "
                                                  "--threads 2 --out '" + out.string() + "'",
                                              bytes);
}

TEST(FullDisk, DemoFileThatDoesNotFitIsAnErrorAndLeavesNothing) {
  const fs::path dir = tempDir("grow");
  // The first MiB is written when the file is created; the file fails to grow past it.
  const auto run = demosWithFileLimit(dir / "d.hdf5", 1100000);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("demo file '" + (dir / "d.hdf5").string() + "'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("File too large"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary file was left";
  fs::remove_all(dir);
}

TEST(FullDisk, DemoFileThatCannotBeCreatedIsAnError) {
  const fs::path dir = tempDir("create");
  const auto run = demosWithFileLimit(dir / "d.hdf5", 65536);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find((dir / "d.hdf5").string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("File too large"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary file was left";
  fs::remove_all(dir);
}

TEST(FullDisk, DemoFileWithinTheLimitIsWritten) {
  const fs::path dir = tempDir("fits");
  const auto run = demosWithFileLimit(dir / "d.hdf5", 64 << 20);
  EXPECT_EQ(run.status, 0) << run.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "d.hdf5"));
  fs::remove_all(dir);
}

// Clip files were written by HDF5 and closed in a destructor that only printed its failure, so a
// clip cut short by a full disk was renamed into the dataset; bench synth then aborted (exit 134)
// with its worker threads still running.
TEST(FullDisk, ClipThatDoesNotFitIsAnErrorAndLeavesNoTemporaryFile) {
  const fs::path dir = tempDir("synth");
  const auto run = mb::testing::runCommandWithFileLimit(
      std::string("'") + MB_BENCH_EXE + "' synth --clips 2 --frames 8 --size 64 --threads 1 --out '" + (dir / "c").string() + "'",
      20000);
  EXPECT_EQ(run.status, 1) << run.output;
  EXPECT_NE(run.output.find("File too large"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find((dir / "c" / "clips").string()), std::string::npos) << run.output;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

}  // namespace
