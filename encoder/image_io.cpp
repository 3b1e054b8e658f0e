#include "encoder/image_io.h"

#include "common/image_file.h"
#include "common/input_file.h"

#include <H5Cpp.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mb {
namespace fs = std::filesystem;

std::vector<std::string> listImageFiles(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("image folder " + dir + ": not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg") files.push_back(e.path().string());
  }
  if (ec) throw std::runtime_error("image folder " + dir + ": " + ec.message());
  if (files.empty()) throw std::runtime_error("image folder " + dir + ": no .png, .jpg or .jpeg files");
  std::sort(files.begin(), files.end());
  return files;
}

Images readRawImages(const std::string& path, int count, int size) {
  const std::string name = "raw images " + path + ": ";
  if (count < 0 || size <= 0) throw std::invalid_argument(name + "bad count or size");
  const std::uintmax_t image = static_cast<std::uintmax_t>(size) * size * 3;
  const std::uintmax_t bytes = requireRegularFile(path, "raw images");
  if (bytes % image != 0 || bytes / image < static_cast<std::uintmax_t>(count))
    throw std::runtime_error(name + std::to_string(bytes) + " bytes, not a whole number of at least " +
                             std::to_string(count) + " images of " + std::to_string(size) + " x " +
                             std::to_string(size) + " x 3 bytes");
  Images im;
  im.count = count;
  im.height = im.width = size;
  im.pixels.resize(static_cast<std::size_t>(count * image));
  std::ifstream in(path, std::ios::binary);
  if (!in || !in.read(reinterpret_cast<char*>(im.pixels.data()), static_cast<std::streamsize>(im.pixels.size())))
    throw std::runtime_error(name + "cannot read " + std::to_string(im.pixels.size()) + " bytes");
  return im;
}

static cv::Mat resize_mat(const cv::Mat& src, int size) {
  if (src.cols == size && src.rows == size) return src;
  cv::Mat dst;
  const bool shrink = src.cols > size || src.rows > size;
  cv::resize(src, dst, cv::Size(size, size), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  return dst;
}

Images loadImageFiles(const std::vector<std::string>& files, int size) {
  Images out;
  for (const auto& f : files) {
    const cv::Mat bgr = readImageFile(f, "image");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    if (size > 0) rgb = resize_mat(rgb, size);
    if (out.count == 0) {
      out.height = rgb.rows;
      out.width = rgb.cols;
      out.pixels.reserve(files.size() * rgb.total() * 3);
    } else if (rgb.rows != out.height || rgb.cols != out.width) {
      throw std::runtime_error("image " + f + ": " + std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows) +
                               " differs from the first image's " + std::to_string(out.width) + "x" +
                               std::to_string(out.height) + " (pass a size to resize them)");
    }
    if (!rgb.isContinuous()) rgb = rgb.clone();
    out.pixels.insert(out.pixels.end(), rgb.data, rgb.data + rgb.total() * 3);
    ++out.count;
  }
  return out;
}

Images resizeImages(const ImagesView& images, int size) {
  Images out;
  out.count = images.count;
  out.height = out.width = size;
  out.pixels.resize(static_cast<std::size_t>(images.count) * size * size * 3);
  for (std::int64_t i = 0; i < images.count; ++i) {
    cv::Mat src(static_cast<int>(images.height), static_cast<int>(images.width), CV_8UC3,
                const_cast<std::uint8_t*>(images.data + i * images.imageBytes()));
    cv::Mat dst(size, size, CV_8UC3, out.pixels.data() + i * out.view().imageBytes());
    const bool shrink = images.width > size || images.height > size;
    cv::resize(src, dst, cv::Size(size, size), 0, 0, shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
  }
  return out;
}

namespace {

[[noreturn]] void h5fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("demonstration file " + path + ": " + what);
}

H5::H5File open_h5(const std::string& path) {
  H5::Exception::dontPrint();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) h5fail(path, "no such file");
  try {
    return H5::H5File(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    h5fail(path, "not a readable HDF5 file (" + e.getDetailMsg() + ")");
  }
}

std::vector<std::string> members(const H5::Group& g) {
  std::vector<std::string> out;
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) out.push_back(g.getObjnameByIdx(i));
  return out;
}

}  // namespace

std::vector<std::string> demoNames(const std::string& path) {
  H5::H5File file = open_h5(path);
  std::vector<std::pair<long, std::string>> demos;
  try {
    if (!file.nameExists("data")) h5fail(path, "no 'data' group (expected data/demo_K/obs/<camera>_image)");
    for (const auto& name : members(file.openGroup("data"))) {
      if (name.rfind("demo_", 0) != 0) continue;
      char* end = nullptr;
      const long k = std::strtol(name.c_str() + 5, &end, 10);
      demos.emplace_back(*end ? -1 : k, name);
    }
  } catch (const H5::Exception& e) {
    h5fail(path, e.getDetailMsg());
  }
  if (demos.empty()) h5fail(path, "no data/demo_K groups");
  std::sort(demos.begin(), demos.end());
  std::vector<std::string> out;
  for (auto& d : demos) out.push_back(d.second);
  return out;
}

std::vector<std::string> demoCameras(const std::string& path) {
  const auto demos = demoNames(path);
  H5::H5File file = open_h5(path);
  std::vector<std::string> cams;
  try {
    const std::string obs = "data/" + demos.front() + "/obs";
    if (!file.nameExists(obs)) h5fail(path, "no group " + obs);
    const std::string suffix = "_image";
    for (const auto& name : members(file.openGroup(obs))) {
      if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        cams.push_back(name.substr(0, name.size() - suffix.size()));
      }
    }
  } catch (const H5::Exception& e) {
    h5fail(path, e.getDetailMsg());
  }
  if (cams.empty()) h5fail(path, "no <camera>_image datasets in data/" + demos.front() + "/obs");
  std::sort(cams.begin(), cams.end());
  return cams;
}

Images loadDemoImages(const std::string& path, const std::string& demo, const std::string& camera) {
  H5::H5File file = open_h5(path);
  const std::string name = "data/" + demo + "/obs/" + camera + "_image";
  Images out;
  try {
    if (!file.nameExists("data/" + demo + "/obs") || !file.nameExists(name)) h5fail(path, "no dataset " + name);
    H5::DataSet ds = file.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 4) h5fail(path, name + " has rank " + std::to_string(space.getSimpleExtentNdims()) + ", expected 4 (N x H x W x 3)");
    hsize_t dims[4];
    space.getSimpleExtentDims(dims);
    if (dims[3] != 3) h5fail(path, name + " has " + std::to_string(dims[3]) + " channels, expected 3 (RGB)");
    if (ds.getTypeClass() != H5T_INTEGER || ds.getIntType().getSize() != 1 || ds.getIntType().getSign() != H5T_SGN_NONE) {
      h5fail(path, name + " is not uint8");
    }
    out.count = static_cast<std::int64_t>(dims[0]);
    out.height = static_cast<std::int64_t>(dims[1]);
    out.width = static_cast<std::int64_t>(dims[2]);
    out.pixels.resize(static_cast<std::size_t>(out.count * out.view().imageBytes()));
    if (out.count > 0) ds.read(out.pixels.data(), H5::PredType::NATIVE_UINT8);
  } catch (const H5::Exception& e) {
    h5fail(path, name + ": " + e.getDetailMsg());
  }
  return out;
}

}  // namespace mb
