// The demo file writer and reader: round trip, layout, atomic write, damaged files.

#include "bench/demos/demo_file.h"

#include <gtest/gtest.h>
#include <H5Cpp.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace mb::bench;

namespace {

// Entries of a folder (the file and any temporary file left beside it).
int filesIn(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

fs::path tempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("mb_bench_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

EpisodeRecord syntheticEpisode(uint64_t seed, int n, int h = 12, int w = 16, bool two_cameras = true) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  EpisodeRecord ep;
  ep.seed = seed;
  std::vector<std::string> cams = two_cameras ? std::vector<std::string>{"corner", "wrist"} : std::vector<std::string>{"corner"};
  cv::RNG cv_rng(seed + 1);
  for (const auto& cam : cams)
    for (int t = 0; t < n; ++t) {
      cv::Mat img(h, w, CV_8UC3);
      cv_rng.fill(img, cv::RNG::UNIFORM, 0, 256);
      img.at<cv::Vec3b>(0, 0) = cv::Vec3b(static_cast<uchar>(t), static_cast<uchar>(seed), cam == "wrist" ? 1 : 0);
      ep.images[cam].push_back(img);
    }
  auto fill = [&](auto& m, int rows, int cols) {
    m.resize(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  };
  fill(ep.proprio, n, 9);
  fill(ep.object_state, n, 7);
  fill(ep.actions, n, 4);
  ep.rewards.resize(n);
  for (int t = 0; t < n; ++t) ep.rewards[t] = static_cast<float>(t == n - 1);
  ep.dones.assign(n, 0);
  ep.dones.back() = 1;
  ep.states.resize(n, 23);
  for (Eigen::Index i = 0; i < ep.states.size(); ++i) ep.states.data()[i] = u(rng) * 1e-3 + i;
  return ep;
}

DemoFileInfo syntheticInfo() {
  DemoFileInfo info;
  info.env = "metaworld/drawer-close";
  info.view = "no-robot";
  info.marker = true;
  info.env_args = R"({"env_name":"metaworld/drawer-close","type":"motionbench","env_kwargs":{"image_width":16}})";
  return info;
}

void expectSameImages(const std::vector<cv::Mat>& a, const std::vector<cv::Mat>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t t = 0; t < a.size(); ++t) {
    ASSERT_EQ(a[t].size(), b[t].size());
    ASSERT_EQ(a[t].type(), b[t].type());
    EXPECT_EQ(cv::norm(a[t], b[t], cv::NORM_INF), 0) << "frame " << t;
  }
}

void expectSameEpisode(const EpisodeRecord& a, const EpisodeRecord& b) {
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.images.size(), b.images.size());
  for (const auto& [cam, frames] : a.images) {
    ASSERT_TRUE(b.images.count(cam)) << cam;
    expectSameImages(frames, b.images.at(cam));
  }
  EXPECT_EQ(a.proprio, b.proprio);
  EXPECT_EQ(a.object_state, b.object_state);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.dones, b.dones);
  EXPECT_EQ(a.states, b.states);
}

std::string readStringAttr(const H5::H5Object& o, const char* name) {
  H5::Attribute a = o.openAttribute(name);
  std::string s;
  a.read(a.getStrType(), s);
  return s;
}

int64_t readIntAttr(const H5::H5Object& o, const char* name) {
  int64_t v = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_INT64, &v);
  return v;
}

std::vector<hsize_t> dimsOf(const H5::DataSet& d) {
  H5::DataSpace s = d.getSpace();
  std::vector<hsize_t> dims(s.getSimpleExtentNdims());
  s.getSimpleExtentDims(dims.data());
  return dims;
}

}  // namespace

TEST(DemoFile, RoundTrip) {
  fs::path dir = tempDir("roundtrip");
  std::string path = (dir / "demos.hdf5").string();
  std::vector<EpisodeRecord> eps = {syntheticEpisode(7, 5), syntheticEpisode(9, 3), syntheticEpisode(12, 1)};
  {
    DemoWriter writer(path, syntheticInfo());
    for (const auto& ep : eps) writer.add(ep);
    EXPECT_EQ(writer.episodes(), 3);
    EXPECT_EQ(writer.samples(), 9);
    writer.commit();
    // Every HDF5 object of the file is closed once committed.
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE | H5F_OBJ_DATASET | H5F_OBJ_GROUP | H5F_OBJ_ATTR), 0);
  }
  EXPECT_TRUE(fs::exists(path));
  EXPECT_EQ(filesIn(dir), 1) << "a temporary file was left";

  DemoReader reader(path);
  EXPECT_EQ(reader.info().env, "metaworld/drawer-close");
  EXPECT_EQ(reader.info().view, "no-robot");
  EXPECT_TRUE(reader.info().marker);
  EXPECT_EQ(reader.info().env_args, syntheticInfo().env_args);
  EXPECT_EQ(reader.info().total, 9);
  ASSERT_EQ(reader.numEpisodes(), 3);
  EXPECT_EQ(reader.cameras(), (std::vector<std::string>{"corner", "wrist"}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(reader.numSamples(k), eps[k].size());
    EXPECT_EQ(reader.seed(k), eps[k].seed);
    expectSameEpisode(eps[k], reader.episode(k));
    expectSameImages(eps[k].images.at("wrist"), reader.images(k, "wrist"));
    EXPECT_EQ(reader.actions(k), eps[k].actions);
  }
  fs::remove_all(dir);
}

TEST(DemoFile, SameContentGivesSameBytes) {
  fs::path dir = tempDir("bytes");
  auto write = [&](const std::string& name) {
    std::string path = (dir / name).string();
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(5, 4));
    writer.add(syntheticEpisode(6, 2));
    writer.commit();
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string a = write("a.hdf5");
  std::string b = write("b.hdf5");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "files with the same content differ in bytes (modification times?)";
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(DemoFile, LayoutMatchesRobomimic) {
  fs::path dir = tempDir("layout");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(3, 4, 12, 16, false));
    writer.add(syntheticEpisode(4, 6, 12, 16, false));
    writer.commit();
  }
  H5::Exception::dontPrint();
  H5::H5File file(path, H5F_ACC_RDONLY);
  H5::Group data = file.openGroup("data");
  EXPECT_EQ(readStringAttr(data, "env"), "metaworld/drawer-close");
  EXPECT_EQ(readStringAttr(data, "view"), "no-robot");
  EXPECT_EQ(readIntAttr(data, "marker"), 1);
  EXPECT_EQ(readIntAttr(data, "total"), 10);
  EXPECT_FALSE(readStringAttr(data, "env_args").empty());
  EXPECT_EQ(data.getNumObjs(), 2u);
  for (int k = 0; k < 2; ++k) {
    const int n = k == 0 ? 4 : 6;
    H5::Group demo = data.openGroup("demo_" + std::to_string(k));
    EXPECT_EQ(readIntAttr(demo, "num_samples"), n);
    EXPECT_EQ(readIntAttr(demo, "seed"), 3 + k);
    const hsize_t N = n;
    H5::DataSet img = demo.openDataSet("obs/corner_image");
    EXPECT_EQ(dimsOf(img), (std::vector<hsize_t>{N, 12, 16, 3}));
    EXPECT_EQ(img.getDataType(), H5::PredType::STD_U8LE);
    H5::DSetCreatPropList plist = img.getCreatePlist();
    EXPECT_EQ(plist.getLayout(), H5D_CHUNKED);
    hsize_t chunk[4];
    ASSERT_EQ(plist.getChunk(4, chunk), 4);
    EXPECT_EQ(std::vector<hsize_t>(chunk, chunk + 4), (std::vector<hsize_t>{1, 12, 16, 3}));
    ASSERT_GE(plist.getNfilters(), 1);
    unsigned flags = 0, cd[8];
    size_t ncd = 8;
    char fname[64];
    unsigned config = 0;
    EXPECT_EQ(plist.getFilter(0, flags, ncd, cd, sizeof fname, fname, config), H5Z_FILTER_DEFLATE);

    EXPECT_EQ(dimsOf(demo.openDataSet("obs/proprio")), (std::vector<hsize_t>{N, 9}));
    EXPECT_EQ(demo.openDataSet("obs/proprio").getDataType(), H5::PredType::IEEE_F32LE);
    EXPECT_EQ(dimsOf(demo.openDataSet("obs/object_state")), (std::vector<hsize_t>{N, 7}));
    EXPECT_EQ(demo.openDataSet("obs/object_state").getDataType(), H5::PredType::IEEE_F32LE);
    EXPECT_EQ(dimsOf(demo.openDataSet("actions")), (std::vector<hsize_t>{N, 4}));
    EXPECT_EQ(demo.openDataSet("actions").getDataType(), H5::PredType::IEEE_F32LE);
    EXPECT_EQ(dimsOf(demo.openDataSet("rewards")), (std::vector<hsize_t>{N}));
    EXPECT_EQ(demo.openDataSet("rewards").getDataType(), H5::PredType::IEEE_F32LE);
    EXPECT_EQ(dimsOf(demo.openDataSet("dones")), (std::vector<hsize_t>{N}));
    EXPECT_EQ(demo.openDataSet("dones").getDataType(), H5::PredType::STD_U8LE);
    EXPECT_EQ(dimsOf(demo.openDataSet("states")), (std::vector<hsize_t>{N, 23}));
    EXPECT_EQ(demo.openDataSet("states").getDataType(), H5::PredType::IEEE_F64LE);
    std::vector<uint8_t> dones(n);
    demo.openDataSet("dones").read(dones.data(), H5::PredType::NATIVE_UINT8);
    for (int t = 0; t < n; ++t) EXPECT_EQ(dones[t], t == n - 1 ? 1 : 0);
  }
  file.close();
  fs::remove_all(dir);
}

TEST(DemoFile, AbandonedWriteLeavesNoFile) {
  fs::path dir = tempDir("abandon");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(1, 3));
    EXPECT_TRUE(fs::exists(writer.tempPath())) << writer.tempPath();
    EXPECT_NE(writer.tempPath().find(path + ".tmp." + std::to_string(::getpid()) + "."), std::string::npos);
    EXPECT_FALSE(fs::exists(path));
    // No commit: as when an exception leaves the command.
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_EQ(filesIn(dir), 0) << "the temporary file was left";
  fs::remove_all(dir);
}

// Two writers of one file (two `bench demos --out F` at once) each have their own temporary file,
// created exclusively: neither truncates nor deletes the other's, and the last commit wins whole.
TEST(DemoFile, WritersOfOneFileHaveTheirOwnTemporaryFiles) {
  fs::path dir = tempDir("two");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter a(path, syntheticInfo()), b(path, syntheticInfo());
    EXPECT_NE(a.tempPath(), b.tempPath());
    a.add(syntheticEpisode(1, 3));
    b.add(syntheticEpisode(2, 4));
    b.add(syntheticEpisode(3, 2));
    a.commit();
    EXPECT_EQ(DemoReader(path).numEpisodes(), 1);
    EXPECT_TRUE(fs::exists(b.tempPath()));
    b.commit();
  }
  EXPECT_EQ(DemoReader(path).numEpisodes(), 2);
  EXPECT_EQ(filesIn(dir), 1);
  fs::remove_all(dir);
}

TEST(DemoFile, FailedWriteKeepsExistingFile) {
  fs::path dir = tempDir("keep");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(1, 3));
    writer.commit();
  }
  const auto size_before = fs::file_size(path);
  try {
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(2, 4));
    EpisodeRecord bad = syntheticEpisode(3, 4);
    bad.actions.resize(2, 4);  // rows disagree
    EXPECT_THROW(writer.add(bad), std::invalid_argument);
    EpisodeRecord other = syntheticEpisode(4, 4);
    other.proprio.resize(4, 3);  // columns differ from the first episode
    EXPECT_THROW(writer.add(other), std::invalid_argument);
    throw std::runtime_error("simulated failure before commit");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(filesIn(dir), 1) << "a temporary file was left";
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(fs::file_size(path), size_before);
  DemoReader reader(path);
  EXPECT_EQ(reader.numEpisodes(), 1);
  EXPECT_EQ(reader.seed(0), 1u);
  fs::remove_all(dir);
}

TEST(DemoFile, UnwritableDestinationThrowsNamingTheFile) {
  fs::path dir = tempDir("unwritable");
  fs::path blocker = dir / "not_a_dir";
  std::ofstream(blocker) << "x";
  std::string path = (blocker / "demos.hdf5").string();
  try {
    DemoWriter writer(path, syntheticInfo());
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("demos.hdf5"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(DemoFile, ReaderNamesMissingDataset) {
  fs::path dir = tempDir("missing");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter writer(path, syntheticInfo());
    writer.add(syntheticEpisode(1, 3));
    writer.add(syntheticEpisode(2, 3));
    writer.commit();
  }
  {
    H5::H5File file(path, H5F_ACC_RDWR);
    file.unlink("data/demo_1/actions");
  }
  {
    DemoReader reader(path);
    EXPECT_NO_THROW(reader.episode(0));
    try {
      reader.episode(1);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      std::string what = e.what();
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find("data/demo_1/actions"), std::string::npos) << what;
    }
    try {
      reader.actions(1);
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("missing dataset 'data/demo_1/actions'"), std::string::npos) << e.what();
    }
  }
  {
    H5::H5File file(path, H5F_ACC_RDWR);
    file.unlink("data/demo_1");
  }
  try {
    DemoReader r(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    // total no longer matches the demos' samples.
    EXPECT_NE(std::string(e.what()).find("total"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(DemoFile, ReaderRejectsTruncatedAndForeignFiles) {
  fs::path dir = tempDir("truncated");
  std::string path = (dir / "demos.hdf5").string();
  {
    DemoWriter writer(path, syntheticInfo());
    for (int k = 0; k < 3; ++k) writer.add(syntheticEpisode(k, 8, 32, 32));
    writer.commit();
  }
  const auto size = fs::file_size(path);
  fs::resize_file(path, size / 2);
  try {
    DemoReader reader(path);
    for (int k = 0; k < reader.numEpisodes(); ++k) reader.episode(k);
    FAIL() << "expected an exception for a truncated file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::string text = (dir / "text.hdf5").string();
  std::ofstream(text) << "not an HDF5 file\n";
  try {
    DemoReader reader(text);
    FAIL() << "expected an exception for a non-HDF5 file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
  EXPECT_THROW(DemoReader((dir / "absent.hdf5").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(DemoFile, RejectsEmptyEpisode) {
  fs::path dir = tempDir("empty");
  DemoWriter writer((dir / "d.hdf5").string(), syntheticInfo());
  EpisodeRecord empty;
  EXPECT_THROW(writer.add(empty), std::invalid_argument);
  fs::remove_all(dir);
}
