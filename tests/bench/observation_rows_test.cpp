// Training and evaluation compose the same input row from the same step: the demonstration path
// (features.h: episodeEmbeddings, demoInputs) and the rollout path (evaluate.h: EvalInputs) over one
// two-camera episode, for the visual policy with +Temp and proprio and for the state policy.

#include "bench/pipeline/evaluate.h"
#include "bench/pipeline/features.h"

#include <gtest/gtest.h>

#include <cstring>

namespace mb::bench {
namespace {

// A deterministic stand-in encoder: per image, the mean of each channel and a position-weighted
// sum, so every camera and step gets distinct values whatever the batch.
class ChannelEncoder : public Encoder {
 public:
  std::string name() const override { return "channels"; }
  std::int64_t embeddingSize() const override { return 4; }
  int inputSize() const override { return 8; }
  const EncoderOptions& options() const override { return options_; }
  std::string fingerprint() const override { return "channels"; }
  std::string backendName() const override { return "test"; }
  Features encode(const ImagesView& images) override {
    Features f;
    f.rows = images.count;
    f.dim = 4;
    for (int64_t i = 0; i < images.count; ++i) {
      const uint8_t* p = images.data + i * images.imageBytes();
      double sum[3] = {0, 0, 0}, weighted = 0;
      for (int64_t k = 0; k < images.height * images.width; ++k) {
        for (int c = 0; c < 3; ++c) sum[c] += p[3 * k + c];
        weighted += static_cast<double>(k % 7) * p[3 * k];
      }
      const double pixels = static_cast<double>(images.height * images.width);
      for (int c = 0; c < 3; ++c) f.values.push_back(static_cast<float>(sum[c] / pixels));
      f.values.push_back(static_cast<float>(weighted / pixels));
    }
    return f;
  }

 private:
  EncoderOptions options_;
};

constexpr int kSteps = 6, kSide = 5;

// Step t of camera c: pixels that differ by step, camera, position and channel.
cv::Mat frame(int t, int c) {
  cv::Mat m(kSide, kSide, CV_8UC3);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x)
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(17 * t + 5 * x + 50 * c),
                                        static_cast<uint8_t>(3 * y + 40 * c + t), static_cast<uint8_t>(x * y + 9 * t));
  return m;
}

struct Episode {
  TaskInfo info;
  std::vector<Observation> observations;
  DemoSet demos;
};

Episode twoCameraEpisode() {
  Episode ep;
  ep.info.id = "test/two-cameras";
  ep.info.cameras = {"left", "right"};
  ep.info.action_dim = 2;
  DemoSteps d;
  d.steps = kSteps;
  d.state_dim = 3;
  d.proprio_dim = 2;
  d.action_dim = 2;
  for (int t = 0; t < kSteps; ++t) {
    Observation o;
    o.images["left"] = frame(t, 0);
    o.images["right"] = frame(t, 1);
    o.object_state = Eigen::Vector3d(0.1 * t, -0.2 * t, 1.0 + t);
    o.proprio = Eigen::Vector2d(0.5 - t, 0.25 * t);
    for (int i = 0; i < 3; ++i) d.state.push_back(static_cast<float>(o.object_state[i]));
    for (int i = 0; i < 2; ++i) d.proprio.push_back(static_cast<float>(o.proprio[i]));
    d.actions.insert(d.actions.end(), {0.f, 0.f});
    ep.observations.push_back(std::move(o));
  }
  ep.demos.episodes.push_back(d);
  ep.demos.seeds.push_back(0);
  return ep;
}

// Training rows and evaluation rows of every step, and checks they are equal.
void expectSameRows(const RunConfig& config, bool state) {
  const Episode ep = twoCameraEpisode();
  ChannelEncoder encoder;
  const policy::ObservationSpec spec = observationSpec(config, state);

  std::vector<std::vector<float>> embeddings;
  int64_t embed_dim = 0;
  if (!state) {
    std::vector<std::vector<cv::Mat>> per_camera(2);
    for (const Observation& o : ep.observations)
      for (size_t c = 0; c < 2; ++c) per_camera[c].push_back(o.images.at(ep.info.cameras[c]));
    embeddings.push_back(episodeEmbeddings(encoder, nullptr, {toImages(per_camera[0]), toImages(per_camera[1])}));
    embed_dim = cameraLayout(encoder, ep.info).embedDim();
    ASSERT_EQ(embed_dim, 8);
  }
  const std::vector<policy::DemoData> training = demoInputs(spec, ep.demos, embeddings, embed_dim);
  const int64_t dim = spec.inputDim(embed_dim, 3, 2);
  ASSERT_EQ(training[0].inputs.size(), static_cast<size_t>(kSteps * dim));

  EvalSetup setup;
  setup.encoder = state ? nullptr : &encoder;
  setup.spec = spec;
  EvalInputs evaluation(setup, ep.info, 1);
  for (int t = 0; t < kSteps; ++t) {
    const std::vector<float> row = evaluation.rows({0}, {&ep.observations[t]}, {t == 0});
    ASSERT_EQ(row.size(), static_cast<size_t>(dim));
    EXPECT_EQ(0, std::memcmp(row.data(), training[0].inputs.data() + t * dim, dim * sizeof(float))) << "step " << t;
  }
}

TEST(ObservationRows, TrainingAndEvaluationRowsOfAStepAreIdentical) {
  RunConfig visual;
  visual.temporal = true;
  visual.proprio = true;
  expectSameRows(visual, false);
  RunConfig single;
  expectSameRows(single, false);
  expectSameRows(RunConfig{}, true);
}

TEST(ObservationRows, EachCameraHasItsPlaceInTheStepEmbedding) {
  const Episode ep = twoCameraEpisode();
  ChannelEncoder encoder;
  const std::vector<float> both = stepEmbeddings(encoder, ep.info, {&ep.observations[2], &ep.observations[4]});
  ASSERT_EQ(both.size(), 16u);
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 2; ++c) {
      const Features alone = encoder.encode(toImages({ep.observations[2 + 2 * i].images.at(ep.info.cameras[c])}).view());
      for (int k = 0; k < 4; ++k) EXPECT_EQ(both[i * 8 + c * 4 + k], alone.values[k]) << i << " " << c << " " << k;
    }
  const policy::CameraLayout layout{2, 4};
  std::vector<float> steps(8, 0.f);
  const float camera_rows[4] = {1, 2, 3, 4};
  EXPECT_THROW(layout.place(2, camera_rows, 1, steps.data()), std::out_of_range);
}

}  // namespace
}  // namespace mb::bench
