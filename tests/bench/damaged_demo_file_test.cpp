// A demonstration file whose sample counts or dataset shapes claim more than the file can hold is
// an error naming the file, not an overflow or an allocation of that size (found by
// tests/fuzz/demo_file_fuzz.cpp).

#include "bench/demos/demo_file.h"

#include <gtest/gtest.h>
#include <H5Cpp.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mb::bench {
namespace {

class DamagedDemoFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_damaged_demos_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    file_ = (dir_ / "demos.hdf5").string();
    DemoFileInfo info;
    info.env = "metaworld/drawer-close";
    DemoWriter w(file_, info);
    EpisodeRecord ep;
    const int n = 2;
    for (int t = 0; t < n; ++t) ep.images["corner"].push_back(cv::Mat(2, 3, CV_8UC3, cv::Scalar(t, 1, 2)));
    ep.proprio = RowMatrixf::Zero(n, 2);
    ep.object_state = RowMatrixf::Zero(n, 1);
    ep.actions = RowMatrixf::Zero(n, 4);
    ep.rewards = Eigen::VectorXf::Zero(n);
    ep.dones = {0, 1};
    ep.states = RowMatrixd::Zero(n, 3);
    w.add(ep);
    w.commit();
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The message of opening the file and reading demo_0, or "" when both succeed.
  std::string readError() const {
    try {
      DemoReader r(file_);
      r.episode(0);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string file_;
};

TEST_F(DamagedDemoFile, SampleCountOutOfRangeIsAnError) {
  for (int64_t bad : {std::numeric_limits<int64_t>::max(), int64_t(-3)}) {
    {
      H5::H5File f(file_, H5F_ACC_RDWR);
      f.openGroup("data/demo_0").openAttribute("num_samples").write(H5::PredType::NATIVE_INT64, &bad);
    }
    const std::string e = readError();
    EXPECT_NE(e.find(file_), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("attribute 'num_samples' of group 'data/demo_0' is " + std::to_string(bad)), std::string::npos)
        << e;
  }
}

TEST_F(DamagedDemoFile, HugeDatasetIsRefusedBeforeAllocating) {
  {
    H5::H5File f(file_, H5F_ACC_RDWR);
    H5::Group demo = f.openGroup("data/demo_0");
    demo.unlink("actions");
    // 2 rows of 2^40 floats (8 TiB) in chunks never written: the file stays small.
    const hsize_t dims[2] = {2, hsize_t(1) << 40}, chunk[2] = {1, 1024};
    H5::DSetCreatPropList props;
    props.setChunk(2, chunk);
    demo.createDataSet("actions", H5::PredType::NATIVE_FLOAT, H5::DataSpace(2, dims), props);
  }
  ASSERT_LT(fs::file_size(file_), 1u << 20);
  const std::string e = readError();
  EXPECT_NE(e.find(file_), std::string::npos) << e;
  EXPECT_NE(e.find("dataset 'data/demo_0/actions' claims 8796093022208 bytes, more than a file of"), std::string::npos)
      << e;
}

}  // namespace
}  // namespace mb::bench
