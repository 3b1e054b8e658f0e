#include "encoder/datasets/clip_dataset.h"

#include "common/input_file.h"
#include "common/temp_file.h"

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mb {

namespace {

constexpr const char* kFormat = "motionbench-clips";
constexpr int kVersion = 1;

std::string clipPath(const std::string& dir, const std::string& id) { return (fs::path(dir) / "clips" / (id + ".h5")).string(); }

void writeDataset(H5::H5File& f, const std::string& name, const H5::PredType& type, const std::vector<hsize_t>& dims,
                  const void* data, bool compress) {
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DSetCreatPropList props;
  H5Pset_obj_track_times(props.getId(), false);  // no creation time: the same clip, the same bytes
  if (compress && dims[0] > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = 1;
    props.setChunk(static_cast<int>(chunk.size()), chunk.data());
    props.setDeflate(4);
  }
  H5::DataSet ds = f.createDataSet(name, type, space, props);
  ds.write(data, type);
}

// Reads dataset `name` of `file`. Deflate, the only filter the writer uses, expands data at most
// 1032 times, so a dataset claiming more than 1032 bytes per byte of the file (plus 4 KiB), or a
// dimension above INT_MAX, has a damaged header; it is refused before anything is allocated.
template <typename T>
std::vector<T> readDataset(const H5::H5File& f, const std::string& name, const H5::PredType& type,
                           std::vector<hsize_t>& dims, const std::string& file) {
  if (!f.nameExists(name)) throw std::runtime_error(file + ": dataset '" + name + "' is missing");
  H5::DataSet ds = f.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  dims.assign(space.getSimpleExtentNdims(), 0);
  space.getSimpleExtentDims(dims.data());
  std::error_code ec;
  const uintmax_t file_bytes = fs::file_size(file, ec);
  const uint64_t limit = (ec ? 0 : static_cast<uint64_t>(file_bytes)) * 1032 + 4096;
  uint64_t n = 1, bytes = sizeof(T);
  for (hsize_t d : dims) {
    if (d > static_cast<hsize_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error(file + ": dataset '" + name + "' has a dimension of " + std::to_string(d) + " (damaged)");
    if (__builtin_mul_overflow(bytes, static_cast<uint64_t>(d), &bytes) || bytes > limit)
      throw std::runtime_error(file + ": dataset '" + name + "' claims more data than a file of " +
                               std::to_string(file_bytes) + " bytes can hold (damaged)");
    n *= d;  // at most bytes / sizeof(T)
  }
  std::vector<T> out(n);
  if (n) ds.read(out.data(), type);
  return out;
}

void writeStringAttr(H5::H5File& f, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, std::max<size_t>(1, value.size()));
  f.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value.c_str());
}

std::string readStringAttr(const H5::H5File& f, const std::string& name, const std::string& file) {
  if (!f.attrExists(name)) throw std::runtime_error(file + ": attribute '" + name + "' is missing");
  H5::Attribute a = f.openAttribute(name);
  std::string value;
  a.read(a.getStrType(), value);
  return value;
}

void writeDoubleAttr(H5::H5File& f, const std::string& name, double value) {
  f.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR)).write(H5::PredType::NATIVE_DOUBLE, &value);
}

double readDoubleAttr(const H5::H5File& f, const std::string& name, const std::string& file) {
  if (!f.attrExists(name)) throw std::runtime_error(file + ": attribute '" + name + "' is missing");
  double v = 0;
  f.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

}  // namespace

void Clip::validate(const std::string& where) const {
  const size_t n = static_cast<size_t>(frames);
  const size_t image = static_cast<size_t>(height) * width * 3;
  if (frames <= 0 || height <= 0 || width <= 0) throw std::runtime_error(where + ": clip '" + id + "' has no frames");
  if (keypoints <= 0) throw std::runtime_error(where + ": clip '" + id + "' has no hand keypoints");
  if (rgb.size() != n * image) throw std::runtime_error(where + ": clip '" + id + "': frames do not match N x H x W x 3");
  if (!rgb_no_hand.empty() && rgb_no_hand.size() != n * image)
    throw std::runtime_error(where + ": clip '" + id + "': hand-removed frames do not match the frames");
  if (points.size() != n * keypoints * 3)
    throw std::runtime_error(where + ": clip '" + id + "': points are not N x " + std::to_string(keypoints) + " x 3");
  if (contact.size() != n) throw std::runtime_error(where + ": clip '" + id + "': contact flags are not one per frame");
  if (verb_class < 0) throw std::runtime_error(where + ": clip '" + id + "' has no verb class");
  for (size_t f = 0; f < n; ++f) {
    if (!contact[f]) continue;
    for (size_t k = 0; k < static_cast<size_t>(keypoints) * 3; ++k)
      if (!std::isfinite(points[f * keypoints * 3 + k]))
        throw std::runtime_error(where + ": clip '" + id + "' frame " + std::to_string(f) +
                                 ": a contact frame has a non-finite hand point");
  }
}

ClipDataset ClipDataset::create(const std::string& dir, int keypoints, const std::vector<std::string>& verbs) {
  if (keypoints <= 0) throw std::invalid_argument("a clip dataset needs a positive keypoint count");
  if (verbs.empty()) throw std::invalid_argument("a clip dataset needs a verb vocabulary");
  if (fs::exists(fs::path(dir) / "dataset.json"))
    throw std::runtime_error(dir + ": already holds a clip dataset (dataset.json); write a new one to another folder");
  fs::create_directories(fs::path(dir) / "clips");
  ClipDataset d;
  d.dir_ = dir;
  d.index_.keypoints = keypoints;
  d.index_.verbs = verbs;
  d.writeIndex();
  return d;
}

ClipDataset ClipDataset::open(const std::string& dir) {
  const std::string file = (fs::path(dir) / "dataset.json").string();
  if (!fs::exists(file)) throw std::runtime_error(file + ": not found (not a clip dataset folder)");
  requireRegularFile(file, "clip index");
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot be opened");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": not valid JSON: " + e.what());
  }
  if (j.value("format", "") != kFormat) throw std::runtime_error(file + ": 'format' is not \"" + kFormat + "\"");
  if (j.value("version", 0) != kVersion)
    throw std::runtime_error(file + ": unsupported version (this build reads version " + std::to_string(kVersion) + ")");
  ClipDataset d;
  d.dir_ = dir;
  try {
    d.index_.keypoints = j.at("keypoints").get<int>();
    d.index_.verbs = j.at("verbs").get<std::vector<std::string>>();
    d.index_.clips = j.at("clips").get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  if (d.index_.keypoints <= 0) throw std::runtime_error(file + ": 'keypoints' must be positive");
  return d;
}

void ClipDataset::writeIndex() const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["keypoints"] = index_.keypoints;
  j["verbs"] = index_.verbs;
  j["clips"] = index_.clips;
  const fs::path file = fs::path(dir_) / "dataset.json";
  TempFile tmp(file.string());
  const std::string text = j.dump(1) + "\n";
  if (!writeAll(tmp.fd(), text.data(), text.size()))
    throw std::runtime_error(tmp.path() + ": cannot write: " + std::strerror(errno));
  tmp.commit();
}

void ClipDataset::write(const Clip& clip) {
  const std::string file = clipPath(dir_, clip.id);
  clip.validate(file);
  if (clip.keypoints != index_.keypoints)
    throw std::runtime_error(file + ": clip has " + std::to_string(clip.keypoints) + " keypoints, the dataset " +
                             std::to_string(index_.keypoints));
  if (clip.verb_class >= static_cast<int>(index_.verbs.size()) || index_.verbs[clip.verb_class] != clip.verb)
    throw std::runtime_error(file + ": verb '" + clip.verb + "' is not class " + std::to_string(clip.verb_class) +
                             " of the dataset's vocabulary");
  // Built in memory (HDF5's core driver) and written out here: HDF5 writing to a full disk failed
  // in its own close, silently from a destructor, and the damaged file was renamed into place.
  TempFile tmp(file);
  std::vector<char> image;
  try {
    H5::Exception::dontPrint();
    H5::FileAccPropList memory;
    memory.setCore(1 << 20, false);
    H5::H5File f(tmp.path(), H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, memory);
    const hsize_t n = clip.frames, h = clip.height, w = clip.width, k = clip.keypoints;
    writeDataset(f, "frames", H5::PredType::NATIVE_UINT8, {n, h, w, 3}, clip.rgb.data(), true);
    if (!clip.rgb_no_hand.empty())
      writeDataset(f, "frames_no_hand", H5::PredType::NATIVE_UINT8, {n, h, w, 3}, clip.rgb_no_hand.data(), true);
    writeDataset(f, "points", H5::PredType::NATIVE_FLOAT, {n, k, 3}, clip.points.data(), false);
    writeDataset(f, "contact", H5::PredType::NATIVE_UINT8, {n}, clip.contact.data(), false);
    writeStringAttr(f, "verb", clip.verb);
    writeStringAttr(f, "source", clip.source);
    writeDoubleAttr(f, "verb_class", clip.verb_class);
    writeDoubleAttr(f, "fps", clip.fps);
    writeDoubleAttr(f, "fx", clip.fx);
    writeDoubleAttr(f, "fy", clip.fy);
    writeDoubleAttr(f, "cx", clip.cx);
    writeDoubleAttr(f, "cy", clip.cy);
    f.flush(H5F_SCOPE_GLOBAL);
    const ssize_t size = H5Fget_file_image(f.getId(), nullptr, 0);
    if (size < 0) throw H5::FileIException("H5Fget_file_image", "cannot get the file's bytes");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(f.getId(), image.data(), image.size()) != size)
      throw H5::FileIException("H5Fget_file_image", "cannot get the file's bytes");
    f.close();
  } catch (const H5::Exception& e) {
    throw std::runtime_error(file + ": cannot write clip: " + e.getDetailMsg());
  }
  if (!writeAll(tmp.fd(), image.data(), image.size()))
    throw std::runtime_error(file + ": cannot write " + tmp.path() + " (removed): " + std::strerror(errno));
  tmp.commit();
  if (std::find(index_.clips.begin(), index_.clips.end(), clip.id) == index_.clips.end()) index_.clips.push_back(clip.id);
  writeIndex();
}

Clip ClipDataset::read(const std::string& id) const {
  const std::string file = clipPath(dir_, id);
  if (!fs::is_regular_file(file)) throw std::runtime_error(file + ": clip file not found");
  Clip c;
  c.id = id;
  try {
    H5::Exception::dontPrint();
    H5::H5File f(file, H5F_ACC_RDONLY);
    std::vector<hsize_t> dims;
    c.rgb = readDataset<std::uint8_t>(f, "frames", H5::PredType::NATIVE_UINT8, dims, file);
    if (dims.size() != 4 || dims[3] != 3) throw std::runtime_error(file + ": 'frames' is not N x H x W x 3");
    c.frames = static_cast<int>(dims[0]);
    c.height = static_cast<int>(dims[1]);
    c.width = static_cast<int>(dims[2]);
    if (f.nameExists("frames_no_hand"))
      c.rgb_no_hand = readDataset<std::uint8_t>(f, "frames_no_hand", H5::PredType::NATIVE_UINT8, dims, file);
    c.points = readDataset<float>(f, "points", H5::PredType::NATIVE_FLOAT, dims, file);
    if (dims.size() != 3 || dims[2] != 3) throw std::runtime_error(file + ": 'points' is not N x K x 3");
    c.keypoints = static_cast<int>(dims[1]);
    c.contact = readDataset<std::uint8_t>(f, "contact", H5::PredType::NATIVE_UINT8, dims, file);
    c.verb = readStringAttr(f, "verb", file);
    c.source = readStringAttr(f, "source", file);
    const double verb_class = readDoubleAttr(f, "verb_class", file);
    if (!(verb_class >= 0 && verb_class <= std::numeric_limits<int>::max()))
      throw std::runtime_error(file + ": attribute 'verb_class' is " + std::to_string(verb_class) + " (not a class index)");
    c.verb_class = static_cast<int>(verb_class);
    c.fps = readDoubleAttr(f, "fps", file);
    c.fx = readDoubleAttr(f, "fx", file);
    c.fy = readDoubleAttr(f, "fy", file);
    c.cx = readDoubleAttr(f, "cx", file);
    c.cy = readDoubleAttr(f, "cy", file);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(file + ": damaged or truncated clip file: " + e.getDetailMsg());
  }
  if (c.keypoints != index_.keypoints)
    throw std::runtime_error(file + ": clip has " + std::to_string(c.keypoints) + " keypoints, the dataset " +
                             std::to_string(index_.keypoints));
  if (c.verb_class < 0 || c.verb_class >= static_cast<int>(index_.verbs.size()) || index_.verbs[c.verb_class] != c.verb)
    throw std::runtime_error(file + ": unknown verb '" + c.verb + "' (not in the dataset's vocabulary)");
  c.validate(file);
  return c;
}

}  // namespace mb
