// Feature cache reuse and invalidation, .npy files, image folders, demonstration files and
// `bench embed`.

#include "encoder/feature_cache.h"
#include "encoder/hash.h"
#include "encoder/image_io.h"
#include "encoder/npy.h"
#include "fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace mb {
namespace {

namespace fs = std::filesystem;
using test::fixtures;
using test::testOptions;

// A fresh folder under the fixtures, removed at the end of the test.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& name) {
    path = fixtures().file(name + "_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

TEST(Hasher, DependsOnBytesNotOnSplits) {
  Hasher a, b, c;
  a.update("abcdefghijklmnopq", 17);
  b.update("abc", 3);
  b.update("defghijklm", 10);
  b.update("nopq", 4);
  c.update("abcdefghijklmnopr", 17);
  EXPECT_EQ(a.hex(), b.hex());
  EXPECT_NE(a.hex(), c.hex());
  EXPECT_EQ(a.hex().size(), 32u);
}

TEST(FeatureCache, ReusesAndInvalidates) {
  TempDir dir("cache");
  FeatureCache cache(dir.path);
  auto enc = makeEncoder("resnet18:random@32", testOptions());
  const ImagesView images = fixtures().images.view();
  const Features first = cache.getOrCompute(*enc, images);
  EXPECT_EQ(cache.misses(), 1);
  const Features again = cache.getOrCompute(*enc, images);
  EXPECT_EQ(cache.hits(), 1);
  EXPECT_EQ(maxAbsDifference(first, again), 0.0);
  EXPECT_EQ(maxAbsDifference(first, enc->encode(images)), 0.0);

  // Another image set, precision, input size or weights: new entries.
  cache.getOrCompute(*enc, images.slice(0, 1));
  cache.getOrCompute(*makeEncoder("resnet18:random@32", testOptions(Backend::automatic, Precision::bf16)), images);
  cache.getOrCompute(*makeEncoder("resnet18:random@40", testOptions()), images);
  cache.getOrCompute(*makeEncoder("resnet18:random:1@32", testOptions()), images);
  EXPECT_EQ(cache.misses(), 5);
  EXPECT_EQ(cache.hits(), 1);

  // A new cache object on the same folder reuses the entries.
  FeatureCache reopened(dir.path);
  EXPECT_EQ(maxAbsDifference(reopened.getOrCompute(*enc, images), first), 0.0);
  EXPECT_EQ(reopened.hits(), 1);
}

TEST(FeatureCache, DetectsDamagedEntries) {
  TempDir dir("cache_damage");
  FeatureCache cache(dir.path);
  auto enc = makeEncoder("resnet18:random@32", testOptions());
  const ImagesView images = fixtures().images.view();
  const Features first = cache.getOrCompute(*enc, images);
  const std::string entry = cache.path(FeatureCache::key(*enc, images));
  ASSERT_TRUE(fs::exists(entry));

  {  // flip one feature byte
    std::fstream f(entry, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(entry) - 7));
    f.put('\x5a');
  }
  EXPECT_EQ(maxAbsDifference(cache.getOrCompute(*enc, images), first), 0.0);
  EXPECT_EQ(cache.damaged(), 1);
  EXPECT_EQ(maxAbsDifference(cache.getOrCompute(*enc, images), first), 0.0);
  EXPECT_EQ(cache.hits(), 1);  // the rewritten entry is good again

  fs::resize_file(entry, fs::file_size(entry) / 2);  // truncate
  EXPECT_EQ(maxAbsDifference(cache.getOrCompute(*enc, images), first), 0.0);
  EXPECT_EQ(cache.damaged(), 2);
  std::ofstream(entry, std::ios::trunc) << "garbage";
  EXPECT_EQ(maxAbsDifference(cache.getOrCompute(*enc, images), first), 0.0);
  EXPECT_EQ(cache.damaged(), 3);
}

TEST(Npy, NumPyReadsWhatWeWrite) {
  TempDir dir("npy");
  Features f;
  f.rows = 3;
  f.dim = 5;
  for (int i = 0; i < 15; ++i) f.values.push_back(0.5f * i - 1);
  const std::string path = dir.path + "/x.npy";
  writeNpy(path, f);
  EXPECT_EQ(maxAbsDifference(readNpy(path), f), 0.0);
  std::string out;
  ASSERT_EQ(test::run(test::python() + " -c \"import numpy as np; a = np.load('" + path +
                          "'); print(a.dtype, a.shape, a[2, 4])\"",
                      &out),
            0)
      << out;
  EXPECT_NE(out.find("float32 (3, 5) 6.0"), std::string::npos) << out;
  std::ofstream(dir.path + "/bad.npy") << "not numpy";
  EXPECT_THROW(readNpy(dir.path + "/bad.npy"), std::runtime_error);
}

TEST(ImageIo, FolderInNameOrder) {
  const auto files = listImageFiles(fixtures().file("pngs"));
  ASSERT_EQ(files.size(), 2u);
  EXPECT_LT(files[0], files[1]);
  const Images im = loadImageFiles(files);
  EXPECT_EQ(im.count, 2);
  EXPECT_EQ(im.pixels, fixtures().images.pixels);  // PNG is lossless
  EXPECT_EQ(loadImageFiles(files, 32).width, 32);
  EXPECT_THROW(listImageFiles(fixtures().file("nope")), std::runtime_error);
}

// The message loadImageFiles throws for `files`, or "".
std::string loadError(const std::vector<std::string>& files) {
  try {
    loadImageFiles(files);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A 40000 x 40000 PNG gave OpenCV's bare assertion "pixels <= CV_IO_MAX_IMAGE_PIXELS"; the size
// in the header is checked before decoding, and every failure names the file.
TEST(ImageIo, HugeOrDamagedImageIsAnErrorNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("mb_images_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream((dir / name).string(), std::ios::binary) << bytes;
    return (dir / name).string();
  };
  // PNG signature and IHDR: 40000 x 40000, 8-bit RGB.
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR", 8) +
                          std::string("\0\0\x9c\x40\0\0\x9c\x40\x08\x02\0\0\0", 13) + std::string(4, '\0');
  std::string f = write("huge.png", png);
  std::string e = loadError({f});
  EXPECT_NE(e.find("image " + f + ": header declares 40000 x 40000 pixels"), std::string::npos) << e;
  // JPEG start of frame (SOF0): 40000 rows, 40000 columns.
  f = write("huge.jpg", std::string("\xff\xd8\xff\xc0\0\x11\x08\x9c\x40\x9c\x40\x03", 12) + std::string(15, '\0'));
  e = loadError({f});
  EXPECT_NE(e.find("image " + f + ": header declares 40000 x 40000 pixels"), std::string::npos) << e;
  // A PNG of a plausible size whose pixel data is missing.
  std::string small = png;
  small[18] = small[22] = 0;
  small[19] = small[23] = 8;
  f = write("cut.png", small);
  e = loadError({f});
  EXPECT_NE(e.find("image " + f + ": cannot be decoded"), std::string::npos) << e;
  f = write("text.png", "not an image");
  e = loadError({f});
  EXPECT_NE(e.find("image " + f + ": not a PNG or JPEG file"), std::string::npos) << e;
  fs::create_directory(dir / "folder.png");
  e = loadError({(dir / "folder.png").string()});
  EXPECT_NE(e.find("image " + (dir / "folder.png").string() + ": is a folder"), std::string::npos) << e;
  fs::remove_all(dir);
}

// A header claiming more rows than the file holds was allocated first (std::bad_alloc or a length
// error); a folder named as the file gave basic_filebuf's "Is a directory".
TEST(Npy, ShapeBeyondTheFileAndFoldersAreErrorsNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("mb_npy_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "a.npy").string();
  writeNpy(path, Features{std::vector<float>(6, 1.f), 2, 3});
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto at = bytes.find("(2, 3)");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 6, "(4000000000000, 3)");
  bytes.erase(at + 21, 12);  // 12 of the padding spaces after "), }": the header keeps its length
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    readNpy(path);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("npy file " + path + ": shape[0] '4000000000000' is outside"), std::string::npos) << e.what();
  }
  bytes.replace(at, 18, "(400000000000, 3) ");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  try {
    readNpy(path);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs more than the 24 data bytes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readNpy(dir.string()), std::runtime_error);
  try {
    readNpy(dir.string());
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("npy file " + dir.string() + ": is a folder"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// `bench perf encoder`'s raw input: the first images of a file of whole images; a folder, a short
// file or a partial image is an error naming the file (the read was unchecked and left zeros).
TEST(ImageIo, RawImagesAreReadWholeAndFoldersAreErrorsNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("mb_raw_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "images_4.u8").string();
  std::string bytes(3 * 4 * 4 * 3, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i % 251);
  std::ofstream(path, std::ios::binary) << bytes;
  const Images two = readRawImages(path, 2, 4);
  EXPECT_EQ(two.count, 2);
  EXPECT_EQ(two.height, 4);
  ASSERT_EQ(two.pixels.size(), 2u * 4 * 4 * 3);
  EXPECT_TRUE(std::equal(two.pixels.begin(), two.pixels.end(), bytes.begin(),
                         [](std::uint8_t a, char b) { return a == static_cast<std::uint8_t>(b); }));
  const auto error = [](const std::string& p, int count, int size) {
    try {
      readRawImages(p, count, size);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error(path, 4, 4).find("raw images " + path + ": 144 bytes, not a whole number of at least 4 images"),
            std::string::npos) << error(path, 4, 4);
  EXPECT_NE(error(path, 1, 5).find("raw images " + path + ": 144 bytes"), std::string::npos) << error(path, 1, 5);
  EXPECT_NE(error(dir.string(), 1, 4).find("raw images " + dir.string() + ": is a folder, not a file"), std::string::npos)
      << error(dir.string(), 1, 4);
  fs::remove_all(dir);
}

TEST(ImageIo, DemonstrationFile) {
  const std::string path = fixtures().file("demos.hdf5");
  EXPECT_EQ(demoNames(path), (std::vector<std::string>{"demo_0", "demo_5"}));
  EXPECT_EQ(demoCameras(path), (std::vector<std::string>{"agentview", "eye_in_hand"}));
  const Images a = loadDemoImages(path, "demo_0", "agentview"), b = loadDemoImages(path, "demo_5", "agentview");
  ASSERT_EQ(a.count + b.count, 2);
  std::vector<std::uint8_t> both = a.pixels;
  both.insert(both.end(), b.pixels.begin(), b.pixels.end());
  EXPECT_EQ(both, fixtures().images.pixels);
  try {
    loadDemoImages(path, "demo_0", "joint_pos");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("demo_0/obs/joint_pos_image"), std::string::npos) << e.what();
  }
  EXPECT_THROW(demoNames(fixtures().file("imagenet18.pth")), std::runtime_error);
}

TEST(BenchEmbed, FolderAndDemonstrationFileGiveTheEncodersFeatures) {
  TempDir dir("embed");
  const std::string spec = "imagenet=" + fixtures().file("imagenet18.pth") + "@64";
  const std::string bench = std::string(MB_BENCH_EXE) + " embed --threads 2 --encoder " + spec;
  std::string out;
  ASSERT_EQ(test::run(bench + " --images " + fixtures().file("pngs") + " --out " + dir.path + "/a.npy", &out), 0) << out;
  ASSERT_EQ(test::run(bench + " --images " + fixtures().file("demos.hdf5") + " --camera agentview --cache " + dir.path +
                          "/cache --out " + dir.path + "/b.npy",
                      &out),
            0)
      << out;
  const Features want = readNpy(fixtures().file("imagenet18_ref.npy"));  // torchvision on the same images
  EXPECT_LE(maxAbsDifference(readNpy(dir.path + "/a.npy"), want), 1e-4);
  EXPECT_LE(maxAbsDifference(readNpy(dir.path + "/b.npy"), want), 1e-4);

  // Several cameras and no --camera, a bad checkpoint: exit status 1 with a clear message.
  EXPECT_EQ(test::run(bench + " --images " + fixtures().file("demos.hdf5") + " --out " + dir.path + "/c.npy", &out), 1);
  EXPECT_NE(out.find("--camera"), std::string::npos) << out;
  EXPECT_EQ(test::run(std::string(MB_BENCH_EXE) + " embed --encoder imagenet=" + fixtures().file("bad_truncated.pth") +
                          " --images " + fixtures().file("pngs") + " --out " + dir.path + "/d.npy",
                      &out),
            1);
  EXPECT_NE(out.find("bad_truncated.pth"), std::string::npos) << out;
  // A failed run leaves no output that loads, and no temporary file.
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/c.npy"));
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/c.npy.tmp"));
  EXPECT_FALSE(std::filesystem::exists(dir.path + "/d.npy"));

  // --out naming the input is refused, and the input stays as it was.
  const std::string input = dir.path + "/demos.hdf5";
  std::filesystem::copy_file(fixtures().file("demos.hdf5"), input);
  const auto size = std::filesystem::file_size(input);
  EXPECT_EQ(test::run(bench + " --images " + input + " --camera agentview --out " + dir.path + "/./demos.hdf5", &out), 1);
  EXPECT_NE(out.find("is the --images input"), std::string::npos) << out;
  EXPECT_EQ(std::filesystem::file_size(input), size);
  EXPECT_EQ(demoNames(input), (std::vector<std::string>{"demo_0", "demo_5"}));
}

}  // namespace
}  // namespace mb
