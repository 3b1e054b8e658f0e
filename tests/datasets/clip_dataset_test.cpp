// The clip format round trip, the EPIC-KITCHENS importer on a small fixture written here, and each
// kind of bad data rejected with the file (and line) named.

#include "encoder/datasets/clip_dataset.h"
#include "encoder/datasets/epic_import.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mb {
namespace {

constexpr int K = 4;

std::string frameName(int index, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "frame_%010d.%s", index, ext);
  return buf;
}

/// An EPIC-KITCHENS-like fixture: video P01_01 with frames 1..12, two annotated segments.
class EpicFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mb_epic_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "rgb" / "P01" / "P01_01");
    fs::create_directories(root_ / "hands" / "P01" / "P01_01");
    for (int i = 1; i <= 12; ++i) {
      cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10 * i, 100, 200));
      cv::imwrite((root_ / "rgb" / "P01" / "P01_01" / frameName(i, "jpg")).string(), img);
      writeHands(i, K, i % 2 == 0, false);
    }
    std::ofstream csv(root_ / "train.csv");
    csv << "narration_id,participant_id,video_id,narration_timestamp,start_timestamp,stop_timestamp,start_frame,"
           "stop_frame,narration,verb,verb_class,noun,noun_class,all_nouns,all_noun_classes\n";
    csv << "P01_01_0,P01,P01_01,00:00:01.00,00:00:01.00,00:00:02.00,1,6,open drawer,open,3,drawer,8,\"['drawer']\",[8]\n";
    csv << "P01_01_1,P01,P01_01,00:00:02.00,00:00:02.00,00:00:03.00,7,12,\"take cup, quickly\",take,0,cup,13,\"['cup']\",[13]\n";
  }
  void TearDown() override { fs::remove_all(root_); }

  void writeHands(int frame, int points, bool contact, bool null_point) {
    std::ofstream j(root_ / "hands" / "P01" / "P01_01" / frameName(frame, "json"));
    j << "{\"hands\": [{\"side\": \"right\", \"contact\": " << (contact ? "true" : "false") << ", \"keypoints_3d\": [";
    for (int k = 0; k < points; ++k) {
      if (k) j << ", ";
      if (null_point && k == 1)
        j << "[0.1, null, 0.5]";
      else
        j << "[" << 0.01 * k << ", " << 0.02 * frame << ", 0.5]";
    }
    j << "]}]}\n";
  }

  EpicImportOptions options() const {
    EpicImportOptions o;
    o.rgb_root = (root_ / "rgb").string();
    o.annotations_csv = (root_ / "train.csv").string();
    o.hands_root = (root_ / "hands").string();
    o.out_dir = (root_ / "out").string();
    o.keypoints = K;
    o.size = 32;
    return o;
  }

  std::string errorOf(const EpicImportOptions& o) {
    try {
      importEpicKitchens(o);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_;
};

TEST_F(EpicFixture, ImportsSegmentsAsClips) {
  EXPECT_EQ(importEpicKitchens(options()), 2);
  const ClipDataset d = ClipDataset::open((root_ / "out").string());
  ASSERT_EQ(d.index().clips.size(), 2u);
  EXPECT_EQ(d.index().keypoints, K);
  ASSERT_GE(d.index().verbs.size(), 4u);
  EXPECT_EQ(d.index().verbs[3], "open");
  EXPECT_EQ(d.index().verbs[0], "take");
  const Clip c = d.read("P01_01_1");
  EXPECT_EQ(c.frames, 6);
  EXPECT_EQ(c.height, 32);
  EXPECT_EQ(c.width, 32);
  EXPECT_EQ(c.verb, "take");
  EXPECT_EQ(c.verb_class, 0);
  EXPECT_EQ(c.contact[1], 1);  // frame 8
  EXPECT_EQ(c.contact[0], 0);  // frame 7
  EXPECT_FLOAT_EQ(c.points[1 * K * 3 + 1], 0.02f * 8);
  EXPECT_EQ(c.source, "epic-kitchens:P01_01:7-12");
}

TEST_F(EpicFixture, MissingFrameNamesTheFile) {
  fs::remove(root_ / "rgb" / "P01" / "P01_01" / frameName(9, "jpg"));
  const std::string e = errorOf(options());
  EXPECT_NE(e.find(frameName(9, "jpg")), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
}

TEST_F(EpicFixture, WrongKeypointCountNamesTheFile) {
  writeHands(4, K + 1, true, false);
  const std::string e = errorOf(options());
  EXPECT_NE(e.find(frameName(4, "json")), std::string::npos) << e;
  EXPECT_NE(e.find("expected " + std::to_string(K)), std::string::npos) << e;
}

TEST_F(EpicFixture, NanPointNamesTheFile) {
  writeHands(5, K, true, true);
  const std::string e = errorOf(options());
  EXPECT_NE(e.find(frameName(5, "json")), std::string::npos) << e;
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

TEST_F(EpicFixture, UnknownVerbNamesTheCsvLine) {
  EpicImportOptions o = options();
  o.verbs = {"open", "close"};
  const std::string e = errorOf(o);
  EXPECT_NE(e.find("train.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown verb 'take'"), std::string::npos) << e;
}

// Rows that would write outside the dataset, over another clip, or index a verb table with a
// negative or huge class, and numbers that are no numbers, are errors naming the CSV line and field.
TEST_F(EpicFixture, HostileRowsNameTheCsvLine) {
  const std::string header = [&] {
    std::ifstream in(root_ / "train.csv");
    std::string h;
    std::getline(in, h);
    return h;
  }();
  auto withSecondRow = [&](const std::string& row) {
    std::ofstream csv(root_ / "train.csv");
    csv << header << "\n"
        << "P01_01_0,P01,P01_01,00:00:01.00,00:00:01.00,00:00:02.00,1,6,open drawer,open,3,drawer,8,\"['drawer']\",[8]\n"
        << row << "\n";
  };
  const std::string tail = ",P01,P01_01,00:00:02.00,00:00:02.00,00:00:03.00,7,12,take cup,take,0,cup,13,\"['cup']\",[13]";
  for (const std::string id : {"../../x", "/tmp/x", ".."}) {
    withSecondRow(id + tail);
    const std::string e = errorOf(options());
    EXPECT_NE(e.find("train.csv:3"), std::string::npos) << e;
    EXPECT_NE(e.find("not a plain name"), std::string::npos) << e;
  }
  withSecondRow("P01_01_0" + tail);
  std::string e = errorOf(options());
  EXPECT_NE(e.find("repeats line 2"), std::string::npos) << e;
  withSecondRow("P01_01_1,P01,P01_01,00:00:02.00,00:00:02.00,00:00:03.00,7,12,take cup,take,-4,cup,13,\"['cup']\",[13]");
  e = errorOf(options());
  EXPECT_NE(e.find("verb_class '-4' is outside 0..65535"), std::string::npos) << e;
  // A class of 2^31-1 asked for a vocabulary of 2^31 names; text after the number was ignored.
  for (const std::string bad : {"2147483647", "99999999999", "3x", "", "1e3"}) {
    withSecondRow("P01_01_1,P01,P01_01,00:00:02.00,00:00:02.00,00:00:03.00,7,12,take cup,take," + bad +
                  ",cup,13,\"['cup']\",[13]");
    e = errorOf(options());
    EXPECT_NE(e.find("train.csv:3: verb_class '" + bad + "'"), std::string::npos) << e;
  }
  withSecondRow("P01_01_1,P01,P01_01,00:00:02.00,00:00:02.00,00:00:03.00,7,4294967296,take cup,take,0,cup,13,\"['cup']\",[13]");
  e = errorOf(options());
  EXPECT_NE(e.find("train.csv:3: stop_frame '4294967296' is outside 1..2147483647"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(root_ / "out" / "dataset.json")) << "a dataset was written from a bad CSV";
}

// A folder named as the CSV or as a hand result was read as a stream ("basic_filebuf::underflow").
TEST_F(EpicFixture, FolderForAFileIsAnErrorNamingIt) {
  EpicImportOptions o = options();
  o.annotations_csv = (root_ / "rgb").string();
  std::string e = errorOf(o);
  EXPECT_NE(e.find("annotations file " + o.annotations_csv + ": is a folder"), std::string::npos) << e;
  const fs::path hand = root_ / "hands" / "P01" / "P01_01" / frameName(3, "json");
  fs::remove(hand);
  fs::create_directory(hand);
  e = errorOf(options());
  EXPECT_NE(e.find("hand result " + hand.string() + ": is a folder"), std::string::npos) << e;
}

TEST_F(EpicFixture, MissingColumnIsAnError) {
  std::ofstream(root_ / "train.csv") << "narration_id,participant_id,video_id\nP01_01_0,P01,P01_01\n";
  const std::string e = errorOf(options());
  EXPECT_NE(e.find("no column 'start_frame'"), std::string::npos) << e;
}

TEST(ClipDataset, RoundTripAndDamagedFile) {
  const fs::path dir = fs::temp_directory_path() / ("mb_clips_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ClipDataset d = ClipDataset::create(dir.string(), 2, {"push", "pull"});
  Clip c;
  c.id = "c0";
  c.verb = "pull";
  c.verb_class = 1;
  c.source = "test";
  c.fps = 10;
  c.frames = 3;
  c.height = 4;
  c.width = 5;
  c.keypoints = 2;
  c.rgb.assign(3 * 4 * 5 * 3, 7);
  c.rgb_no_hand.assign(3 * 4 * 5 * 3, 9);
  c.points = {0, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1, 1, NAN, NAN, NAN, NAN, NAN, NAN};
  c.contact = {1, 1, 0};
  d.write(c);
  const Clip r = ClipDataset::open(dir.string()).read("c0");
  EXPECT_EQ(r.rgb, c.rgb);
  EXPECT_EQ(r.rgb_no_hand, c.rgb_no_hand);
  EXPECT_EQ(r.contact, c.contact);
  EXPECT_EQ(r.verb, "pull");
  EXPECT_TRUE(std::isnan(r.points[12]));
  // A contact frame with a NaN point is rejected on write.
  Clip bad = c;
  bad.contact = {1, 1, 1};
  EXPECT_THROW(d.write(bad), std::runtime_error);
  // A truncated file is a clear error naming it.
  const fs::path file = dir / "clips" / "c0.h5";
  fs::resize_file(file, fs::file_size(file) / 2);
  try {
    ClipDataset::open(dir.string()).read("c0");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("c0.h5"), std::string::npos) << e.what();
  }
  // Starting a new dataset over an existing one is refused; its index keeps its clip.
  try {
    ClipDataset::create(dir.string(), 2, {"push", "pull"});
    FAIL() << "created over an existing dataset";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a clip dataset"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ClipDataset::open(dir.string()).index().clips.size(), 1u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mb
