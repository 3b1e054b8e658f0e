// Parity with torchvision, import of every published checkpoint format, strict errors on bad
// files, determinism and fingerprints of the encoders.

#include "encoder/encoder.h"
#include "encoder/npy.h"
#include "fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace mb {
namespace {

using test::fixtures;
using test::testOptions;

Features reference(const std::string& name) { return readNpy(fixtures().file(name + "_ref.npy")); }

class Parity : public ::testing::TestWithParam<Backend> {};

TEST_P(Parity, ResNet50MatchesTorchvisionInFp32) {
  auto enc = makeEncoder("imagenet=" + fixtures().file("imagenet50.pth") + "@64", testOptions(GetParam()));
  EXPECT_EQ(enc->embeddingSize(), 2048);
  EXPECT_EQ(enc->inputSize(), 64);
  const Features f = enc->encode(fixtures().images.view());
  ASSERT_EQ(f.rows, 2);
  EXPECT_LE(maxAbsDifference(f, reference("imagenet50")), 1e-4) << enc->backendName();
}

TEST_P(Parity, ResNet18MatchesTorchvisionInFp32) {
  auto enc = makeEncoder("imagenet=" + fixtures().file("imagenet18.pth") + "@64", testOptions(GetParam()));
  EXPECT_EQ(enc->embeddingSize(), 512);
  EXPECT_LE(maxAbsDifference(enc->encode(fixtures().images.view()), reference("imagenet18")), 1e-4);
}

TEST_P(Parity, Bf16StaysWithinCosine0999OfFp32) {
  const std::string spec = "imagenet=" + fixtures().file("imagenet50.pth") + "@64";
  const Features fp32 = makeEncoder(spec, testOptions(GetParam()))->encode(fixtures().images.view());
  const Features bf16 = makeEncoder(spec, testOptions(GetParam(), Precision::bf16))->encode(fixtures().images.view());
  EXPECT_GE(minRowCosine(fp32, bf16), 0.999);
}

INSTANTIATE_TEST_SUITE_P(Backends, Parity, ::testing::Values(Backend::automatic, Backend::libtorch),
                         [](const auto& info) { return info.param == Backend::libtorch ? "libtorch" : "auto"; });

struct FormatCase {
  std::string format, file;
  std::int64_t dim;
};

void PrintTo(const FormatCase& c, std::ostream* os) { *os << c.file; }

class Import : public ::testing::TestWithParam<FormatCase> {};

TEST_P(Import, MatchesTorchvisionOnTheSameWeights) {
  const FormatCase& c = GetParam();
  auto enc = makeEncoder(c.format + "=" + fixtures().file(c.file), testOptions());
  EXPECT_EQ(enc->name(), c.format);
  EXPECT_EQ(enc->embeddingSize(), c.dim);
  enc = makeEncoder(c.format + "=" + fixtures().file(c.file) + "@64", testOptions());
  EXPECT_LE(maxAbsDifference(enc->encode(fixtures().images.view()), reference(c.format)), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Formats, Import,
                         ::testing::Values(FormatCase{"r3m", "r3m.pth", 512}, FormatCase{"vip", "vip.pth", 1024},
                                           FormatCase{"mocov2", "mocov2.pth.tar", 512},
                                           FormatCase{"vicreg", "vicreg.pth", 512},
                                           FormatCase{"motion", "motion.pth", 512}),
                         [](const auto& info) { return info.param.format; });

TEST(Import, ProjectCheckpointKeepsItsInputSize) {
  EXPECT_EQ(makeEncoder("motion=" + fixtures().file("motion.pth"), testOptions())->inputSize(), 64);
  EXPECT_EQ(makeEncoder("r3m=" + fixtures().file("r3m.pth"), testOptions())->inputSize(), 224);
}

TEST(Import, SavedProjectCheckpointRoundTrips) {
  auto a = makeEncoder("resnet18:random:3@48", testOptions());
  const std::string path = fixtures().file("roundtrip_" + std::to_string(::getpid()) + ".pth");
  saveEncoderCheckpoint(*a, path);
  auto b = makeEncoder("motion=" + path, testOptions());
  EXPECT_EQ(b->inputSize(), 48);
  EXPECT_EQ(a->fingerprint(), b->fingerprint());
  EXPECT_EQ(maxAbsDifference(a->encode(fixtures().images.view()), b->encode(fixtures().images.view())), 0.0);
  std::string out;
  EXPECT_EQ(test::run(test::python() + " -c \"import torch; d = torch.load('" + path +
                          "'); print(d['arch'], d['input_size'], len(d['backbone']))\"",
                      &out),
            0)
      << out;
  EXPECT_NE(out.find("resnet18 48"), std::string::npos) << out;
  // Every prefix reads the project's format (a backbone bench pretrain made with that objective).
  for (const char* prefix : {"mocov2", "vicreg", "vip", "r3m", "imagenet"}) {
    auto c = makeEncoder(std::string(prefix) + "=" + path, testOptions());
    EXPECT_EQ(c->inputSize(), 48) << prefix;
    EXPECT_EQ(c->embeddingSize(), 512) << prefix;
    EXPECT_EQ(maxAbsDifference(a->encode(fixtures().images.view()), c->encode(fixtures().images.view())), 0.0) << prefix;
  }
  std::filesystem::remove(path);
}

// makeEncoder's message for `spec`, or "" when it does not throw.
std::string errorOf(const std::string& spec) {
  try {
    makeEncoder(spec, testOptions());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct BadCase {
  std::string name, spec_format, file;
  std::vector<std::string> phrases;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

class BadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadFile, IsAClearErrorNamingTheFile) {
  const BadCase& c = GetParam();
  const std::string path = fixtures().file(c.file);
  const std::string msg = errorOf(c.spec_format + "=" + path);
  ASSERT_FALSE(msg.empty()) << "no error for " << c.file;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  for (const auto& p : c.phrases) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadFile,
    ::testing::Values(BadCase{"truncated", "imagenet", "bad_truncated.pth", {"truncated"}},
                      BadCase{"tail_cut", "imagenet", "bad_tail_cut.pth", {"truncated"}},
                      BadCase{"corrupt", "imagenet", "bad_corrupt.pth", {"CRC-32"}},
                      BadCase{"empty", "imagenet", "bad_empty.pth", {"empty"}},
                      BadCase{"garbage", "imagenet", "bad_garbage.pth", {"not a torch.save"}},
                      BadCase{"legacy", "imagenet", "bad_legacy.pth", {"legacy"}},
                      BadCase{"shape", "imagenet", "bad_shape.pth", {"layer2.0.conv1.weight", "[128, 64, 5, 5]", "[128, 64, 3, 3]"}},
                      BadCase{"missing", "imagenet", "bad_missing.pth", {"missing", "layer3.1.bn2.running_var"}},
                      BadCase{"unexpected", "imagenet", "bad_unexpected.pth", {"unexpected", "layer4.1.extra.weight"}},
                      BadCase{"not_a_tensor", "imagenet", "bad_value.pth", {"layer1.0.conv1.weight", "not a tensor"}},
                      BadCase{"nan_weights", "imagenet", "bad_nan.pth", {"conv1.weight", "non-finite"}},
                      BadCase{"inf_bn_statistic", "imagenet", "bad_inf_bn.pth", {"layer2.1.bn1.running_var", "non-finite"}},
                      BadCase{"negative_variance", "imagenet", "bad_negative_var.pth", {"layer3.0.bn2.running_var", "negative"}},
                      BadCase{"no_such_file", "imagenet", "does_not_exist.pth", {"no such file"}},
                      BadCase{"wrong_wrapper", "vip", "r3m.pth", {"'vip'", "'r3m'"}},
                      BadCase{"vip_without_head", "vip", "imagenet18.pth", {"'vip'"}},
                      BadCase{"motion_tag", "motion", "vicreg.pth", {"'format'"}},
                      BadCase{"mocov2_missing_wrapper", "mocov2", "vicreg.pth", {"'state_dict'"}}),
    [](const auto& info) { return info.param.name; });

// Finite weights whose arithmetic overflows give non-finite features: an error, not a policy input.
TEST(Encode, NonFiniteFeaturesAreAnError) {
  auto e = makeEncoder("imagenet=" + fixtures().file("overflow.pth"), testOptions());
  try {
    e->encode(fixtures().images.view());
    FAIL() << "non-finite features were returned";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("non-finite features"), std::string::npos) << err.what();
  }
}

TEST(BadSpec, NamesTheSpecAndTheForms) {
  EXPECT_NE(errorOf("alexnet:random").find("is not one of"), std::string::npos);
  EXPECT_NE(errorOf("resnet19:random").find("unknown ResNet depth 19"), std::string::npos);
  EXPECT_NE(errorOf("clip=/x.pth").find("unknown checkpoint format 'clip'"), std::string::npos);
  // std::stoull's message was "stoull".
  EXPECT_NE(errorOf("resnet18:random:99999999999999999999999")
                .find("encoder spec 'resnet18:random:99999999999999999999999': seed '99999999999999999999999' is above 2^64-1"),
            std::string::npos)
      << errorOf("resnet18:random:99999999999999999999999");
  EXPECT_NE(errorOf("resnet99999999999:random").find("ResNet depth '99999999999' is outside 0..1000"), std::string::npos)
      << errorOf("resnet99999999999:random");
}

TEST(Determinism, SameFeaturesOnEveryRunAndInstance) {
  for (Precision p : {Precision::fp32, Precision::bf16}) {
    auto a = makeEncoder("resnet18:random@64", testOptions(Backend::automatic, p));
    auto b = makeEncoder("resnet18:random@64", testOptions(Backend::automatic, p));
    const Features first = a->encode(fixtures().images.view());
    EXPECT_EQ(maxAbsDifference(first, a->encode(fixtures().images.view())), 0.0) << to_string(p);
    EXPECT_EQ(maxAbsDifference(first, b->encode(fixtures().images.view())), 0.0) << to_string(p);
    EXPECT_EQ(a->fingerprint(), b->fingerprint());
  }
}

TEST(Determinism, BatchSizeDoesNotChangeFeatures) {
  EncoderOptions one = testOptions();
  one.batch_size = 1;
  const Features a = makeEncoder("resnet18:random@64", one)->encode(fixtures().images.view());
  const Features b = makeEncoder("resnet18:random@64", testOptions())->encode(fixtures().images.view());
  EXPECT_LE(maxAbsDifference(a, b), 1e-4);
}

TEST(Fingerprint, ChangesWithWeightsPrecisionAndInputSize) {
  const auto fp = [](const std::string& spec, Precision p = Precision::fp32) {
    return makeEncoder(spec, testOptions(Backend::automatic, p))->fingerprint();
  };
  const std::string base = fp("resnet18:random");
  EXPECT_EQ(base, fp("resnet18:random:0"));
  EXPECT_NE(base, fp("resnet18:random:1"));
  EXPECT_NE(base, fp("resnet18:random", Precision::bf16));
  EXPECT_NE(base, fp("resnet18:random@128"));
  EXPECT_NE(base, fp("resnet34:random"));
  EXPECT_NE(fp("imagenet=" + fixtures().file("imagenet18.pth")), fp("vicreg=" + fixtures().file("vicreg.pth")));
}

TEST(Encode, ResizesImagesOfAnotherSize) {
  auto enc = makeEncoder("resnet18:random@32", testOptions());
  const Features f = enc->encode(fixtures().images.view());  // 64x64 images, shrunk to 32x32
  EXPECT_EQ(f.rows, 2);
  EXPECT_EQ(f.dim, 512);
  EXPECT_EQ(enc->encode(ImagesView{}).rows, 0);
  EXPECT_THROW(enc->encode(ImagesView{nullptr, 3, 8, 8}), std::invalid_argument);
}

}  // namespace
}  // namespace mb
