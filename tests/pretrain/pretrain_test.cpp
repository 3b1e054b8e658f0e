// Pretraining on synthetic clips: every objective lowers its loss, the motion encoder predicts
// held-out hand motion well below the mean-motion baseline, an interrupted and resumed run equals an
// uninterrupted one, bad input is a clear error, and the exported backbone loads as motion=PATH.

#include "encoder/datasets/clip_dataset.h"
#include "encoder/encoder.h"
#include "encoder/pretrain/pretrain.h"
#include "envs/synth/synth_clip.h"
#include "tests/process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace mb {
namespace {

// A synthetic clip dataset of `clips` clips (seeds seed..), made once and shared by the test
// processes (written under a private name, then renamed into place). A dataset left by an earlier
// build is reused only when its first clip equals the one this build makes: the clip generator
// changed (lighting and textures) without the folder's name, and a stale folder trained on other
// images than a clean machine's.
std::string synthDataset(const std::string& name, int clips, int frames, std::uint64_t seed) {
  const fs::path dir = fs::temp_directory_path() / ("mb_pretrain_data_v1_" + name);
  SynthOptions o;
  o.frames = frames;
  o.size = 64;
  if (fs::exists(dir / "dataset.json")) {
    const ClipDataset ds = ClipDataset::open(dir.string());
    if (static_cast<int>(ds.index().clips.size()) == clips) {
      const Clip cached = ds.read(ds.index().clips[0]), made = makeSynthClip(seed, 0, o);
      if (cached.rgb == made.rgb && cached.points == made.points) return dir.string();
    }
    fs::remove_all(dir);
  }
  const fs::path tmp = dir.string() + ".tmp" + std::to_string(::getpid());
  fs::remove_all(tmp);
  ClipDataset ds = ClipDataset::create(tmp.string(), synthKeypoints(), synthVerbs());
  for (int i = 0; i < clips; ++i) ds.write(makeSynthClip(seed + i, i % 8, o));
  std::error_code ec;
  fs::rename(tmp, dir, ec);
  if (ec) fs::remove_all(tmp);  // another process made it first
  return dir.string();
}

// Optimizer steps of the held-out motion test.
constexpr int kMotionSteps = 200;

std::string trainSet() { return synthDataset("train", 48, 12, 0); }
std::string heldOutSet() { return synthDataset("heldout", 16, 12, 1000); }
std::string smallSet() { return synthDataset("small", 8, 8, 500); }

class Pretrain : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("mb_pretrain_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  PretrainOptions tiny(Objective objective, const std::string& out) const {
    PretrainOptions o;
    o.objective = objective;
    o.backbone = "resnet18";
    o.data = smallSet();
    o.out = (dir_ / out).string();
    o.size = 32;
    o.batch = 8;
    o.steps = 25;
    o.seed = 3;
    o.threads = 1;
    // SGD (MoCo v2) and LARS (VICReg) take larger rates than Adam.
    o.lr = objective == Objective::mocov2 ? 0.05 : objective == Objective::vicreg ? 2.0 : 1e-3;
    o.checkpoint_every = 0;
    o.moco_queue = 64;
    o.vicreg_expander = 256;
    o.head_hidden = 128;
    o.plot = false;
    return o;
  }

  fs::path dir_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PretrainObjective, NamesRoundTripAndUnknownIsAnError) {
  for (const char* name : {"motion", "action", "mocov2", "vicreg", "vip", "r3m"})
    EXPECT_EQ(to_string(parseObjective(name)), name);
  try {
    parseObjective("mocov3");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown objective 'mocov3'"), std::string::npos) << e.what();
  }
}

class EveryObjective : public Pretrain, public ::testing::WithParamInterface<Objective> {};

// The objective's loss on fixed batches (same samples and augmentations) is lower after 25 steps
// than at initialization. MoCo starts from nearly collinear features (loss at chance) and needs
// more steps to leave them: 100 steps of 16, momentum 0.9, a queue of 16. With oneDNN, OpenBLAS
// and ATen capped to AVX512, AVX2, AVX and SSE4.1 kernels (docs/reliability.md) the smallest fall
// was VICReg's, 23.02 -> 21.74..22.23, then MoCo's, 2.71 -> 2.37..2.51.
TEST_P(EveryObjective, LossFallsOnFixedBatches) {
  PretrainOptions o = tiny(GetParam(), "enc.pt");
  const int steps = GetParam() == Objective::mocov2 ? 100 : 25;
  if (GetParam() == Objective::mocov2) {
    o.batch = 16;
    o.lr = 0.03;
    o.moco_momentum = 0.9;
    o.moco_queue = 16;
  }
  o.steps = 0;
  pretrain(o);
  fs::copy_file(o.out + ".state", (dir_ / "init.state"));
  o.steps = steps;
  o.resume = true;
  const PretrainResult r = pretrain(o);
  ASSERT_EQ(r.losses.size(), static_cast<std::size_t>(steps));
  EXPECT_EQ(r.start_step, 0);
  const double before = objectiveLoss((dir_ / "init.state").string(), o.data, 4, 99);
  const double after = objectiveLoss(r.state, o.data, 4, 99);
  EXPECT_LT(after, before) << to_string(GetParam());
  // Evaluation is deterministic and does not change the state.
  EXPECT_EQ(objectiveLoss(r.state, o.data, 4, 99), after);
  std::printf("%s: fixed-batch loss %.5g -> %.5g after %d steps (%.2f steps/s)\n", to_string(GetParam()).c_str(), before,
              after, steps, r.steps_per_second);
  // Every objective's backbone is a project checkpoint.
  const auto enc = makeEncoder("motion=" + o.out);
  EXPECT_EQ(enc->embeddingSize(), 512);
  EXPECT_EQ(enc->inputSize(), 32);
}

INSTANTIATE_TEST_SUITE_P(All, EveryObjective,
                         ::testing::Values(Objective::motion, Objective::action, Objective::mocov2, Objective::vicreg,
                                           Objective::vip, Objective::r3m),
                         [](const auto& info) { return to_string(info.param); });

// Trained on 48 synthetic clips, the motion encoder's predictions of P_m - P_n on 16 held-out clips
// are well below the error of predicting the mean motion; the exported backbone loads through the
// registry and differs from the initialization.
TEST_F(Pretrain, MotionEncoderBeatsMeanMotionOnHeldOutClips) {
  PretrainOptions o = tiny(Objective::motion, "motion.pt");
  o.data = trainSet();
  o.steps = kMotionSteps;
  o.batch = 16;
  o.head_hidden = 512;
  o.plot = true;
  const PretrainResult r = pretrain(o);
  const MotionEvaluation ev = evaluateMotion(r.state, heldOutSet());
  std::printf("held-out motion RMSE %.3f cm, mean-motion baseline %.3f cm, no-motion %.3f cm, MSE ratio %.3f, %lld pairs, "
              "%.2f steps/s\n",
              100 * std::sqrt(ev.mse), 100 * std::sqrt(ev.mean_mse), 100 * std::sqrt(ev.zero_mse), ev.mse / ev.mean_mse,
              static_cast<long long>(ev.pairs), r.steps_per_second);
  EXPECT_GT(ev.pairs, 100);
  // Which kernels oneDNN and OpenBLAS pick depends on the CPU (and the thread count), and with them
  // the order of every sum: the trained network differs in its last bits from the first step, and a
  // short run ends where those bits steer it, as another seed would. At 110 steps the MSE ratio to
  // the mean-motion baseline ranged over 0.60-0.86 (seeds 3-6; seed 3 under AVX512, AVX2, AVX and
  // SSE4.1 kernels, 1 and 2 threads), 0.04 from the bound of 0.9 then; at 200 steps it is 0.63-0.70
  // for seed 3 on the four kernel sets and 0.61 for seed 5, 0.15 below this bound at the least
  // (docs/reliability.md, "Training outcomes on other CPUs").
  EXPECT_LT(ev.mse, 0.85 * ev.mean_mse);
  // Files: CSV with one line per step, the PNG, the encoder checkpoint.
  const std::string csv = slurp(r.loss_csv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), kMotionSteps + 1);
  EXPECT_EQ(csv.rfind("step,loss\n1,", 0), 0u);
  ASSERT_FALSE(r.loss_png.empty()) << r.plot_warning;
  EXPECT_EQ(slurp(r.loss_png).substr(1, 3), "PNG");
  const auto trained = makeEncoder("motion=" + r.checkpoint);
  EXPECT_EQ(trained->name(), "motion");
  EXPECT_EQ(trained->embeddingSize(), 512);
  EXPECT_EQ(trained->inputSize(), 32);
  const Clip clip = ClipDataset::open(heldOutSet()).read(ClipDataset::open(heldOutSet()).index().clips[0]);
  const ImagesView frames{clip.rgb.data(), 2, clip.height, clip.width};
  const auto random = makeEncoder("resnet18:random:3@32");
  EXPECT_GT(maxAbsDifference(trained->encode(frames), random->encode(frames)), 1e-3);
  // The head predicts motion from consecutive frames: K x 3 per pair.
  const std::vector<float> motion = predictMotion(r.state, clip.rgb.data(), 3, clip.height, clip.width);
  EXPECT_EQ(motion.size(), 2u * 27 * 3);
}

// A run stopped at step 10 (last checkpoint at step 8) and resumed to step 12 gives exactly the
// losses and the checkpoint of an uninterrupted 12-step run (weights, optimizer, RNG, MoCo queue,
// motion statistics).
class Resume : public Pretrain, public ::testing::WithParamInterface<Objective> {};

TEST_P(Resume, EqualsUninterruptedRun) {
  PretrainOptions a = tiny(GetParam(), "a.pt");
  a.steps = 12;
  a.batch = 4;
  const PretrainResult ra = pretrain(a);
  PretrainOptions b = a;
  b.out = (dir_ / "b.pt").string();
  b.checkpoint_every = 4;
  EXPECT_THROW(pretrain(b, [](int step, int, float) {
                 if (step == 10) throw std::runtime_error("interrupted");
               }),
               std::runtime_error);
  EXPECT_TRUE(fs::exists(b.out + ".state"));
  EXPECT_FALSE(fs::exists(b.out)) << "an interrupted run left its encoder file, as if finished";
  b.resume = true;
  const PretrainResult rb = pretrain(b);
  EXPECT_EQ(rb.start_step, 8);
  EXPECT_EQ(ra.losses, rb.losses);
  EXPECT_EQ(slurp(ra.checkpoint), slurp(rb.checkpoint));
  // Other settings cannot resume that state.
  b.lr *= 2;
  b.steps = 14;
  try {
    pretrain(b);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("other settings"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Objectives, Resume, ::testing::Values(Objective::motion, Objective::mocov2),
                         [](const auto& info) { return to_string(info.param); });

// +Mark changes what the network sees: the same initialization has another loss on marked frames.
TEST_F(Pretrain, MarkDrawsOnTheTrainingFrames) {
  PretrainOptions plain = tiny(Objective::motion, "plain.pt"), marked = tiny(Objective::motion, "marked.pt");
  plain.steps = marked.steps = 0;
  marked.mark = true;
  pretrain(plain);
  pretrain(marked);
  const double a = objectiveLoss(plain.out + ".state", plain.data, 2, 5);
  const double b = objectiveLoss(marked.out + ".state", marked.data, 2, 5);
  EXPECT_NE(a, b);
  EXPECT_EQ(slurp(plain.out), slurp(marked.out));  // same initialization
}

TEST_F(Pretrain, BadDataIsAnErrorNamingTheFile) {
  PretrainOptions o = tiny(Objective::motion, "x.pt");
  o.data = (dir_ / "missing").string();
  try {
    pretrain(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "missing").string()), std::string::npos) << e.what();
  }
  // A damaged clip file is named.
  const fs::path copy = dir_ / "copy";
  fs::copy(smallSet(), copy, fs::copy_options::recursive);
  const std::string id = ClipDataset::open(copy.string()).index().clips[2];
  const fs::path file = copy / "clips" / (id + ".h5");
  fs::resize_file(file, fs::file_size(file) / 2);
  o.data = copy.string();
  try {
    pretrain(o);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(id + ".h5"), std::string::npos) << e.what();
  }
  // A state of another objective is not a motion run.
  PretrainOptions v = tiny(Objective::vicreg, "v.pt");
  v.steps = 0;
  pretrain(v);
  EXPECT_THROW(evaluateMotion(v.out + ".state", smallSet()), std::runtime_error);
  EXPECT_THROW(evaluateMotion((dir_ / "nope.state").string(), smallSet()), std::runtime_error);
}

int runBench(const std::string& args, std::string& output) {
  mb::testing::ProcessRun r = mb::testing::runBench(args);
  output = std::move(r.output);
  return r.status;
}

TEST_F(Pretrain, BenchCommandErrorsAndRun) {
  std::string out;
  EXPECT_EQ(runBench("pretrain --objective mocov3 --backbone resnet18 --data " + smallSet() + " --out " +
                         (dir_ / "a.pt").string(),
                     out),
            1);
  EXPECT_NE(out.find("unknown objective 'mocov3'"), std::string::npos) << out;
  EXPECT_EQ(runBench("pretrain --objective motion --backbone resnet18 --data " + (dir_ / "none").string() + " --out " +
                         (dir_ / "a.pt").string(),
                     out),
            1);
  EXPECT_NE(out.find((dir_ / "none").string()), std::string::npos) << out;
  EXPECT_EQ(runBench("pretrain --objective motion --backbone resnet7 --data " + smallSet() + " --out " +
                         (dir_ / "a.pt").string(),
                     out),
            1);
  EXPECT_NE(out.find("unknown backbone 'resnet7'"), std::string::npos) << out;
  // Zero steps read the loss of a step that never ran (exit 139).
  EXPECT_EQ(runBench("pretrain --objective motion --backbone resnet18 --data " + smallSet() +
                         " --steps 0 --batch 2 --size 32 --no-plot --out " + (dir_ / "z.pt").string(),
                     out),
            1);
  EXPECT_NE(out.find("--steps must be at least 1, got 0"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir_ / "z.pt"));
  ASSERT_EQ(runBench("pretrain --objective action --backbone resnet18 --data " + smallSet() +
                         " --steps 4 --batch 4 --size 32 --no-plot --out " + (dir_ / "act.pt").string(),
                     out),
            0)
      << out;
  EXPECT_NE(out.find("steps/s"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir_ / "act.pt.state"));
  EXPECT_EQ(makeEncoder("motion=" + (dir_ / "act.pt").string())->inputSize(), 32);
}

}  // namespace
}  // namespace mb
