// libFuzzer target: importEpicKitchens on an arbitrary annotations CSV, over a fixed frame tree
// (P01/P01_01, frames 1..3 of 8 x 8 px with 4-point hand results) into a fresh output folder.

#include "encoder/datasets/epic_import.h"
#include "tests/fuzz/fuzz_input.h"

#include <H5Cpp.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <exception>
#include <filesystem>
#include <string>

namespace {

std::string frameName(int index, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "frame_%010d.%s", index, ext);
  return buf;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  H5::Exception::dontPrint();
  const std::filesystem::path& dir = mb::fuzz::scratchDir();
  std::filesystem::create_directories(dir / "rgb/P01/P01_01");
  for (int i = 1; i <= 3; ++i) {
    cv::Mat frame(8, 8, CV_8UC3, cv::Scalar(40 * i, 80, 200 - 40 * i));
    cv::imwrite((dir / "rgb/P01/P01_01" / frameName(i, "jpg")).string(), frame);
    std::string hands = R"({"hands": [{"contact": )" + std::string(i == 2 ? "true" : "false") +
                        R"(, "keypoints_3d": [[0,0,0.5],[0.01,0,0.5],[0,0.01,0.5],[0.01,0.01,0.5]]}]})";
    mb::fuzz::writeInput(reinterpret_cast<const uint8_t*>(hands.data()), hands.size(),
                         "hands/P01/P01_01/" + frameName(i, "json"));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path& dir = mb::fuzz::scratchDir();
  mb::EpicImportOptions o;
  o.annotations_csv = mb::fuzz::writeInput(data, size, "annotations.csv");
  o.rgb_root = (dir / "rgb").string();
  o.hands_root = (dir / "hands").string();
  o.out_dir = (dir / "out").string();
  o.keypoints = 4;
  try {
    (void)mb::importEpicKitchens(o);
  } catch (const std::exception&) {
  }
  std::error_code ec;
  std::filesystem::remove_all(dir / "out", ec);
  return 0;
}
