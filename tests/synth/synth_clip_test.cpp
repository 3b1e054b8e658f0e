// Synthetic egocentric clips: deterministic, every verb has contact frames with finite hand
// points that project into the image, the hand is really removed from the hand-removed frames,
// and the objects move in them (the motion is readable without the hand).

#include "encoder/datasets/clip_dataset.h"
#include "envs/synth/synth_clip.h"
#include "tests/process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace mb {
namespace {

SynthOptions small(bool draw) {
  SynthOptions o;
  o.frames = 8;
  o.size = 64;
  o.draw_hand = draw;
  return o;
}

TEST(SynthClip, SameSeedGivesIdenticalClips) {
  const Clip a = makeSynthClip(11, 3, small(true));
  const Clip b = makeSynthClip(11, 3, small(true));
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.rgb_no_hand, b.rgb_no_hand);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.contact, b.contact);
  const Clip c = makeSynthClip(12, 3, small(true));
  EXPECT_NE(a.rgb, c.rgb);
}

TEST(SynthClip, LightingAndTexturesVaryWithTheSeed) {
  // The top-left pixel of the first frame is background (sky) or table: over 16 seeds its
  // brightness spreads widely, and within one clip the table's texture varies across rows.
  double lo = 1e9, hi = -1e9;
  int textured = 0;
  for (uint64_t seed = 0; seed < 16; ++seed) {
    const Clip c = makeSynthClip(seed, 0, small(false));
    const double v = c.rgb[0] + c.rgb[1] + c.rgb[2];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    // Bottom row of the first frame (table, in front of the object): distinct colors along it.
    std::set<int> colors;
    const int w = c.width, row = c.height - 1;
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = &c.rgb[(static_cast<size_t>(row) * w + x) * 3];
      colors.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
    if (colors.size() > 4) ++textured;
  }
  EXPECT_GT(hi - lo, 150) << "lighting and background do not vary";
  EXPECT_GE(textured, 4) << "no table texture in 16 clips";
  EXPECT_LE(textured, 15) << "plain tables should occur too";
}

class EveryVerb : public ::testing::TestWithParam<int> {};

TEST_P(EveryVerb, ContactHandPointsAndHandRemoval) {
  const int verb = GetParam();
  const Clip drawn = makeSynthClip(100 + verb, verb, small(true));
  const Clip plain = makeSynthClip(100 + verb, verb, small(false));
  EXPECT_EQ(drawn.verb, synthVerbs()[verb]);
  EXPECT_EQ(drawn.keypoints, 27);
  // Without draw_hand the frames are exactly the hand-removed ones.
  EXPECT_EQ(plain.rgb, drawn.rgb_no_hand);
  EXPECT_TRUE(plain.rgb_no_hand.empty());
  int contact = 0, inside = 0, total = 0;
  size_t hand_pixels = 0;
  const size_t image = size_t(drawn.height) * drawn.width * 3;
  for (int f = 0; f < drawn.frames; ++f) {
    contact += drawn.contact[f];
    for (int k = 0; k < drawn.keypoints; ++k) {
      const float* p = &drawn.points[(size_t(f) * drawn.keypoints + k) * 3];
      ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
      EXPECT_GT(p[2], 0.05f) << "keypoint behind or at the camera";
      const double u = drawn.fx * p[0] / p[2] + drawn.cx, v = drawn.fy * p[1] / p[2] + drawn.cy;
      inside += (u >= 0 && v >= 0 && u < drawn.width && v < drawn.height);
      ++total;
    }
    for (size_t i = 0; i < image; ++i)
      hand_pixels += drawn.rgb[f * image + i] != drawn.rgb_no_hand[f * image + i];
  }
  EXPECT_GE(contact, drawn.frames / 3) << "too few contact frames";
  EXPECT_LT(contact, drawn.frames) << "the approach has no contact";
  EXPECT_GT(inside, 0.8 * total) << "hand points project outside the image";
  EXPECT_GT(hand_pixels, 100u) << "the hand is not drawn in the drawn frames";
  // The manipulated object moves: first and last hand-removed frames differ.
  size_t moved = 0;
  for (size_t i = 0; i < image; ++i) moved += plain.rgb[i] != plain.rgb[(plain.frames - 1) * image + i];
  EXPECT_GT(moved, 20u) << "nothing moves in the hand-removed frames";
}

INSTANTIATE_TEST_SUITE_P(Verbs, EveryVerb, ::testing::Range(0, 8), [](const auto& info) {
  return synthVerbs()[info.param];
});

TEST(SynthClip, KeypointsAgreeWithTheRenderedHand) {
  // The wrist keypoint of the first frame projects onto hand pixels (drawn minus removed).
  const Clip c = makeSynthClip(7, 3, small(true));
  const float* p = &c.points[0];
  const int u = int(c.fx * p[0] / p[2] + c.cx), v = int(c.fy * p[1] / p[2] + c.cy);
  ASSERT_TRUE(u >= 0 && v >= 0 && u < c.width && v < c.height);
  int differing = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = std::clamp(u + dx, 0, c.width - 1), y = std::clamp(v + dy, 0, c.height - 1);
      const size_t i = (size_t(y) * c.width + x) * 3;
      differing += c.rgb[i] != c.rgb_no_hand[i] || c.rgb[i + 1] != c.rgb_no_hand[i + 1];
    }
  EXPECT_GT(differing, 5);
}

TEST(SynthCommand, WritesADatasetOfAllVerbs) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mb_synth_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const mb::testing::ProcessRun run =
      mb::testing::runBench("synth --clips 8 --frames 4 --size 32 --threads 2 --out '" + dir.string() + "'");
  ASSERT_EQ(run.status, 0) << run.output;
  const ClipDataset d = ClipDataset::open(dir.string());
  EXPECT_EQ(d.index().clips.size(), 8u);
  EXPECT_EQ(d.index().verbs, synthVerbs());
  for (int i = 0; i < 8; ++i) EXPECT_EQ(d.read(d.index().clips[i]).verb_class, i);
  // The same command on one thread, more than a second later (HDF5 keeps object times in seconds
  // unless told not to): every file byte-identical.
  ::sleep(2);
  const std::filesystem::path again = dir.string() + "_again";
  std::filesystem::remove_all(again);
  const mb::testing::ProcessRun rerun =
      mb::testing::runBench("synth --clips 8 --frames 4 --size 32 --threads 1 --out '" + again.string() + "'");
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::filesystem::path twin = again / std::filesystem::relative(e.path(), dir);
    EXPECT_TRUE(bytes(e.path()) == bytes(twin)) << e.path().filename() << " differs between two runs";
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(again);
}

}  // namespace
}  // namespace mb
