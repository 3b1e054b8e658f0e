// `torchscript=PATH` encoders: TorchScript modules exported by Python (traced ResNet-18 and
// ViT-B/16, a scripted CNN with control flow) give Python's embeddings; modules that fail on the
// probe input or return the wrong thing are errors naming the file and the shapes.

#include "encoder/encoder.h"
#include "encoder/npy.h"
#include "fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mb {
namespace {

using test::fixtures;
using test::testOptions;

/// max |a - b| over max |b|: the error relative to the reference's scale.
double relativeError(const Features& a, const Features& b) {
  double scale = 0;
  for (float v : b.values) scale = std::max(scale, static_cast<double>(std::abs(v)));
  return maxAbsDifference(a, b) / std::max(scale, 1e-30);
}

std::string spec(const std::string& name, int size = 64) {
  return "torchscript=" + fixtures().file(name + ".pt") + "@" + std::to_string(size);
}

std::string errorOf(const std::string& s) {
  try {
    makeEncoder(s, testOptions())->encode(fixtures().images.view());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct ModuleCase {
  std::string name;
  std::int64_t dim;
};

void PrintTo(const ModuleCase& c, std::ostream* os) { *os << c.name; }

class TorchScript : public ::testing::TestWithParam<ModuleCase> {};

TEST_P(TorchScript, MatchesPythonOnTheSameImages) {
  const ModuleCase& c = GetParam();
  auto enc = makeEncoder(spec(c.name), testOptions());
  EXPECT_EQ(enc->name(), "torchscript");
  EXPECT_EQ(enc->embeddingSize(), c.dim);
  EXPECT_EQ(enc->inputSize(), 64);
  const Features f = enc->encode(fixtures().images.view());
  const Features ref = readNpy(fixtures().file(c.name + "_ref.npy"));
  ASSERT_EQ(f.rows, ref.rows);
  ASSERT_EQ(f.dim, ref.dim);
  EXPECT_LE(relativeError(f, ref), 1e-4) << enc->backendName();
}

INSTANTIATE_TEST_SUITE_P(Modules, TorchScript,
                         ::testing::Values(ModuleCase{"ts_resnet18", 512}, ModuleCase{"ts_vit_b16", 768},
                                           ModuleCase{"ts_scripted", 16}),
                         [](const auto& info) { return info.param.name; });

TEST(TorchScriptEncoder, BatchSizeDoesNotChangeFeaturesAndRunsAreIdentical) {
  EncoderOptions one = testOptions();
  one.batch_size = 1;
  const Features a = makeEncoder(spec("ts_resnet18"), testOptions())->encode(fixtures().images.view());
  const Features b = makeEncoder(spec("ts_resnet18"), one)->encode(fixtures().images.view());
  const Features c = makeEncoder(spec("ts_resnet18"), testOptions())->encode(fixtures().images.view());
  EXPECT_LE(relativeError(a, b), 1e-5);
  EXPECT_EQ(a.values, c.values);
}

TEST(TorchScriptEncoder, Bf16StaysWithinCosine099OfFp32) {
  const Features fp32 = makeEncoder(spec("ts_resnet18"), testOptions())->encode(fixtures().images.view());
  const Features bf16 =
      makeEncoder(spec("ts_resnet18"), testOptions(Backend::automatic, Precision::bf16))->encode(fixtures().images.view());
  EXPECT_GE(minRowCosine(fp32, bf16), 0.99);
}

TEST(TorchScriptEncoder, FingerprintFollowsTheFileAndTheInputSize) {
  const std::string r18 = makeEncoder(spec("ts_resnet18"), testOptions())->fingerprint();
  EXPECT_EQ(r18, makeEncoder(spec("ts_resnet18"), testOptions())->fingerprint());
  EXPECT_NE(r18, makeEncoder(spec("ts_resnet18", 48), testOptions())->fingerprint());
  EXPECT_NE(r18, makeEncoder(spec("ts_scripted"), testOptions())->fingerprint());
}

TEST(TorchScriptEncoder, ResizesImagesToItsInputSize) {
  auto enc = makeEncoder(spec("ts_scripted", 32), testOptions());
  const Features f = enc->encode(fixtures().images.view());
  EXPECT_EQ(f.rows, 2);
  EXPECT_EQ(f.dim, 16);
}

TEST(TorchScriptEncoder, BadModulesAreErrorsNamingTheFileAndShapes) {
  struct Bad {
    std::string name, expected;
  };
  for (const Bad& b : {Bad{"ts_bad_tuple", "not a tensor"}, Bad{"ts_bad_rank", "returned shape (2, 3, 64)"},
                       Bad{"ts_bad_nonfinite", "non-finite"}, Bad{"ts_bad_channels", "failed"}}) {
    const std::string msg = errorOf(spec(b.name));
    EXPECT_NE(msg.find(b.name + ".pt"), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.expected), std::string::npos) << msg;
    EXPECT_NE(msg.find("input (2, 3, 64, 64)"), std::string::npos) << msg;
  }
}

TEST(TorchScriptEncoder, AFileThatIsNotTorchScriptIsAnError) {
  const std::string msg = errorOf("torchscript=" + fixtures().file("imagenet18.pth"));
  EXPECT_NE(msg.find("imagenet18.pth is not a TorchScript archive"), std::string::npos) << msg;
  const std::string missing = errorOf("torchscript=" + fixtures().file("absent.pt"));
  EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
}

}  // namespace
}  // namespace mb
