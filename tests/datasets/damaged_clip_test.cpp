// A clip file whose header claims more data than the file can hold, or a verb class that is no
// index, is an error naming the file, not an allocation of that size (found by tests/fuzz/clip_fuzz.cpp).

#include "encoder/datasets/clip_dataset.h"

#include <gtest/gtest.h>
#include <H5Cpp.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mb {
namespace {

class DamagedClip : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mb_damaged_clip_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ClipDataset d = ClipDataset::create(dir_.string(), 1, {"push"});
    Clip c;
    c.id = "c0";
    c.verb = "push";
    c.verb_class = 0;
    c.source = "test";
    c.fps = 10;
    c.frames = 2;
    c.height = 2;
    c.width = 3;
    c.keypoints = 1;
    c.rgb.assign(2 * 2 * 3 * 3, 5);
    c.points = {0, 0, 1, 0, 0, 1};
    c.contact = {1, 0};
    d.write(c);
    file_ = (dir_ / "clips" / "c0.h5").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The message of reading c0, or "" when it reads.
  std::string readError() const {
    try {
      ClipDataset::open(dir_.string()).read("c0");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  std::string file_;
};

TEST_F(DamagedClip, HugeDatasetIsRefusedBeforeAllocating) {
  {
    H5::H5File f(file_, H5F_ACC_RDWR);
    f.unlink("frames");
    // 2^22 frames of 2^13 x 2^13 px: 800 TiB claimed by chunks never written (the file stays small).
    const hsize_t dims[4] = {hsize_t(1) << 22, 8192, 8192, 3}, chunk[4] = {1, 64, 64, 3};
    H5::DSetCreatPropList props;
    props.setChunk(4, chunk);
    f.createDataSet("frames", H5::PredType::NATIVE_UINT8, H5::DataSpace(4, dims), props);
  }
  ASSERT_LT(fs::file_size(file_), 1u << 20);
  const std::string e = readError();
  EXPECT_NE(e.find(file_), std::string::npos) << e;
  EXPECT_NE(e.find("dataset 'frames' claims more data than a file of"), std::string::npos) << e;
}

TEST_F(DamagedClip, VerbClassThatIsNoIndexIsAnError) {
  for (double bad : {double(NAN), -1.0, 1e300}) {
    {
      H5::H5File f(file_, H5F_ACC_RDWR);
      f.openAttribute("verb_class").write(H5::PredType::NATIVE_DOUBLE, &bad);
    }
    const std::string e = readError();
    EXPECT_NE(e.find(file_), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("attribute 'verb_class' is"), std::string::npos) << bad << ": " << e;
  }
}

}  // namespace
}  // namespace mb
