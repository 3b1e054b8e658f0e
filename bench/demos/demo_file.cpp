#include "bench/demos/demo_file.h"

#include "common/temp_file.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mb::bench {

std::string imageDatasetName(const std::string& camera) { return camera + "_image"; }

namespace {

struct QuietHdf5 {
  QuietHdf5() { H5::Exception::dontPrint(); }
};
void quiet() { static QuietHdf5 once; }

// The operating system's reason recorded on HDF5's error stack ("File too large", "No space left
// on device"), or "" when the failure was not a system call's.
std::string systemReason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* err, void* out) -> herr_t {
        const std::string desc = err->desc ? err->desc : "";
        const std::string key = "error message = '";
        const auto at = desc.find(key);
        auto& r = *static_cast<std::string*>(out);
        if (r.empty() && at != std::string::npos) r = desc.substr(at + key.size(), desc.find('\'', at + key.size()) - at - key.size());
        return 0;
      },
      &reason);
  return reason;
}

std::string h5message(const H5::Exception& e) {
  std::string detail = e.getDetailMsg();
  std::string func = e.getFuncName();
  const std::string reason = systemReason();
  const bool known = reason.empty() || detail.find(reason) != std::string::npos;
  return (func.empty() ? detail : func + ": " + detail) + (known ? "" : " (" + reason + ")");
}

// ---- writing helpers ----

void writeStringAttribute(H5::H5Object& object, const char* name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute attribute = object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  attribute.write(type, value);
}

void writeInt64Attribute(H5::H5Object& object, const char* name, int64_t value) {
  H5::Attribute attribute = object.createAttribute(name, H5::PredType::STD_I64LE, H5::DataSpace(H5S_SCALAR));
  attribute.write(H5::PredType::NATIVE_INT64, &value);
}

void writeUint64Attribute(H5::H5Object& object, const char* name, uint64_t value) {
  H5::Attribute attribute = object.createAttribute(name, H5::PredType::STD_U64LE, H5::DataSpace(H5S_SCALAR));
  attribute.write(H5::PredType::NATIVE_UINT64, &value);
}

// Objects are written without modification times, so that the same content gives the same bytes.
H5::DSetCreatPropList datasetProperties() {
  H5::DSetCreatPropList plist;
  H5Pset_obj_track_times(plist.getId(), false);
  return plist;
}

H5::Group createGroupAt(hid_t parent, const std::string& name) {
  hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  hid_t id = H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw H5::GroupIException("createGroup", "cannot create group '" + name + "'");
  H5::Group group(id);
  // The C++ wrapper may take its own reference; keep exactly one so that closing releases it.
  if (H5Iget_ref(id) > 1) H5Idec_ref(id);
  return group;
}

H5::Group createGroup(const H5::Group& parent, const std::string& name) { return createGroupAt(parent.getId(), name); }

template <class T>
void writeDataset(H5::Group& group, const char* name, const H5::PredType& file_type, const H5::PredType& mem_type,
                  const T* values, std::vector<hsize_t> dims) {
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet dataset = group.createDataSet(name, file_type, space, datasetProperties());
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (count > 0) dataset.write(values, mem_type);
  dataset.close();  // here, so that a failure throws (a destructor would only print it)
}

// ---- reading helpers ----

bool hasAttribute(const H5::H5Object& object, const char* name) { return object.attrExists(name); }

}  // namespace

// ============================== writer ==============================

// The file is built in memory by HDF5's core driver and written out by the writer itself. With
// HDF5 writing to disk, a write that failed (a full disk) left its metadata cache half flushed:
// closing the file, or HDF5's own clean-up at exit, then crashed (SIGSEGV in H5F__close, exit
// 139) and the temporary file stayed. In memory nothing of HDF5's can fail for lack of disk; the
// bytes are the same. The file is held by its C id and closed exactly once.
hid_t createMemoryFile(const std::string& name) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 20, false);  // grows in steps of 1 MiB, no backing file
  const hid_t id = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (id < 0) throw H5::FileIException("H5Fcreate", "cannot create the file in memory");
  return id;
}

// The root group "data" of a new file; closes the file when it cannot be created.
H5::Group createDataGroup(hid_t file) {
  try {
    return createGroupAt(file, "data");
  } catch (...) {
    H5Fclose(file);
    throw;
  }
}

struct DemoWriter::Impl {
  explicit Impl(const std::string& final_path)
      : temp(final_path), file(createMemoryFile(temp.path())), data(createDataGroup(file)) {}
  ~Impl() {
    try {
      data.close();
    } catch (const H5::Exception&) {
    }
    if (file >= 0) H5Fclose(file);
  }
  /// Closes the HDF5 file and writes its bytes to the temporary file, then renames it over the final
  /// path; throws std::runtime_error naming the file and the reason ("No space left on device").
  void commit(const std::string& where) {
    std::vector<char> image;
    try {
      data.close();
      if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw H5::FileIException("H5Fflush", "cannot flush the file");
      const ssize_t size = H5Fget_file_image(file, nullptr, 0);
      if (size < 0) throw H5::FileIException("H5Fget_file_image", "cannot get the file's bytes");
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(file, image.data(), image.size()) != size)
        throw H5::FileIException("H5Fget_file_image", "cannot get the file's bytes");
    } catch (const H5::Exception& e) {
      throw std::runtime_error(where + "cannot finish: " + h5message(e));
    }
    H5Fclose(file);
    file = -1;
    if (!writeAll(temp.fd(), image.data(), image.size()) || !temp.closeFd())
      throw std::runtime_error(where + "cannot write " + temp.path() + " (removed): " + std::strerror(errno));
    temp.commit();
  }
  TempFile temp;
  hid_t file = -1;
  H5::Group data;
  // Shapes fixed by the first episode.
  bool have_shape = false;
  Eigen::Index proprio_cols = 0, object_cols = 0, action_cols = 0, state_cols = 0;
  std::map<std::string, std::pair<int, int>> image_sizes;  // camera -> (height, width)
};

DemoWriter::DemoWriter(std::string path, DemoFileInfo info) : path_(std::move(path)), info_(std::move(info)) {
  quiet();
  if (path_.empty()) throw std::invalid_argument("demo file: empty output path");
  std::error_code ec;
  fs::path parent = fs::path(path_).parent_path();
  if (!parent.empty() && !fs::exists(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw std::runtime_error("cannot create directory '" + parent.string() + "' for '" + path_ + "': " + ec.message());
  }
  if (fs::is_directory(path_, ec)) throw std::runtime_error("cannot write '" + path_ + "': it is a directory");
  try {
    impl_ = std::make_unique<Impl>(path_);  // creates the temporary file; throws naming it
    writeStringAttribute(impl_->data, "env", info_.env);
    writeStringAttribute(impl_->data, "view", info_.view);
    writeInt64Attribute(impl_->data, "marker", info_.marker ? 1 : 0);
    writeStringAttribute(impl_->data, "env_args", info_.env_args);
  } catch (const H5::Exception& e) {
    impl_.reset();
    throw std::runtime_error("cannot create HDF5 file for '" + path_ + "': " + h5message(e));
  }
}

DemoWriter::~DemoWriter() = default;  // Impl removes the temporary file unless committed

std::string DemoWriter::tempPath() const { return impl_ ? impl_->temp.path() : ""; }

void DemoWriter::add(const EpisodeRecord& ep) {
  if (committed_) throw std::logic_error("demo file '" + path_ + "': add() after commit()");
  if (failed_ || !impl_) throw std::runtime_error("demo file '" + path_ + "': an earlier write failed");
  const Eigen::Index n = ep.actions.rows();
  auto bad = [&](const std::string& what) {
    return std::invalid_argument("demo file '" + path_ + "', episode with seed " + std::to_string(ep.seed) + ": " + what);
  };
  if (n <= 0) throw bad("no steps");
  auto checkRows = [&](Eigen::Index rows, const char* name) {
    if (rows != n)
      throw bad(std::string(name) + " has " + std::to_string(rows) + " rows, actions has " + std::to_string(n));
  };
  checkRows(ep.proprio.rows(), "proprio");
  checkRows(ep.object_state.rows(), "object_state");
  checkRows(ep.rewards.size(), "rewards");
  checkRows(static_cast<Eigen::Index>(ep.dones.size()), "dones");
  checkRows(ep.states.rows(), "states");
  for (const auto& [camera, frames] : ep.images) {
    if (camera.empty() || camera.find('/') != std::string::npos) throw bad("bad camera name '" + camera + "'");
    checkRows(static_cast<Eigen::Index>(frames.size()), ("images of camera " + camera).c_str());
    for (const cv::Mat& f : frames) {
      if (f.type() != CV_8UC3) throw bad("images of camera " + camera + " are not CV_8UC3");
      if (f.size() != frames[0].size()) throw bad("images of camera " + camera + " change size");
    }
  }
  Impl& im = *impl_;
  if (im.have_shape) {
    auto checkCols = [&](Eigen::Index cols, Eigen::Index want, const char* name) {
      if (cols != want)
        throw bad(std::string(name) + " has " + std::to_string(cols) + " columns, earlier episodes " + std::to_string(want));
    };
    checkCols(ep.proprio.cols(), im.proprio_cols, "proprio");
    checkCols(ep.object_state.cols(), im.object_cols, "object_state");
    checkCols(ep.actions.cols(), im.action_cols, "actions");
    checkCols(ep.states.cols(), im.state_cols, "states");
    if (ep.images.size() != im.image_sizes.size()) throw bad("cameras differ from earlier episodes");
    for (const auto& [camera, frames] : ep.images) {
      auto it = im.image_sizes.find(camera);
      if (it == im.image_sizes.end()) throw bad("camera " + camera + " is not in earlier episodes");
      if (it->second != std::make_pair(frames[0].rows, frames[0].cols)) throw bad("images of camera " + camera + " differ in size from earlier episodes");
    }
  }

  const std::string name = "demo_" + std::to_string(episodes_);
  try {
    H5::Group demo = createGroup(im.data, name);
    writeInt64Attribute(demo, "num_samples", n);
    writeUint64Attribute(demo, "seed", ep.seed);
    H5::Group obs = createGroup(demo, "obs");
    const hsize_t hn = static_cast<hsize_t>(n);
    for (const auto& [camera, frames] : ep.images) {
      const hsize_t h = frames[0].rows, w = frames[0].cols;
      hsize_t dims[4] = {hn, h, w, 3}, chunk[4] = {1, h, w, 3};
      H5::DSetCreatPropList plist = datasetProperties();
      plist.setChunk(4, chunk);
      plist.setDeflate(4);
      H5::DataSet dataset = obs.createDataSet(imageDatasetName(camera), H5::PredType::STD_U8LE, H5::DataSpace(4, dims), plist);
      H5::DataSpace memory(4, chunk);
      for (hsize_t k = 0; k < hn; ++k) {
        cv::Mat frame = frames[k].isContinuous() ? frames[k] : frames[k].clone();
        H5::DataSpace file_space = dataset.getSpace();
        hsize_t start[4] = {k, 0, 0, 0};
        file_space.selectHyperslab(H5S_SELECT_SET, chunk, start);
        dataset.write(frame.data, H5::PredType::NATIVE_UINT8, memory, file_space);
      }
      dataset.close();
    }
    writeDataset(obs, "proprio", H5::PredType::IEEE_F32LE, H5::PredType::NATIVE_FLOAT, ep.proprio.data(),
                 {hn, static_cast<hsize_t>(ep.proprio.cols())});
    writeDataset(obs, "object_state", H5::PredType::IEEE_F32LE, H5::PredType::NATIVE_FLOAT, ep.object_state.data(),
                 {hn, static_cast<hsize_t>(ep.object_state.cols())});
    writeDataset(demo, "actions", H5::PredType::IEEE_F32LE, H5::PredType::NATIVE_FLOAT, ep.actions.data(),
                 {hn, static_cast<hsize_t>(ep.actions.cols())});
    writeDataset(demo, "rewards", H5::PredType::IEEE_F32LE, H5::PredType::NATIVE_FLOAT, ep.rewards.data(), {hn});
    writeDataset(demo, "dones", H5::PredType::STD_U8LE, H5::PredType::NATIVE_UINT8, ep.dones.data(), {hn});
    writeDataset(demo, "states", H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE, ep.states.data(),
                 {hn, static_cast<hsize_t>(ep.states.cols())});
    obs.close();
    demo.close();
  } catch (const H5::Exception& e) {
    failed_ = true;
    throw std::runtime_error("demo file '" + path_ + "': cannot write data/" + name + ": " + h5message(e));
  }
  if (!im.have_shape) {
    im.have_shape = true;
    im.proprio_cols = ep.proprio.cols();
    im.object_cols = ep.object_state.cols();
    im.action_cols = ep.actions.cols();
    im.state_cols = ep.states.cols();
    for (const auto& [camera, frames] : ep.images) im.image_sizes[camera] = {frames[0].rows, frames[0].cols};
  }
  ++episodes_;
  samples_ += n;
}

void DemoWriter::commit() {
  if (committed_) return;
  if (failed_ || !impl_) throw std::runtime_error("demo file '" + path_ + "': an earlier write failed; not committed");
  try {
    writeInt64Attribute(impl_->data, "total", samples_);
  } catch (const H5::Exception& e) {
    failed_ = true;
    throw std::runtime_error("demo file '" + path_ + "': cannot finish: " + h5message(e));
  }
  try {
    impl_->commit("demo file '" + path_ + "': ");
  } catch (...) {
    failed_ = true;
    impl_.reset();  // removes the temporary file
    throw;
  }
  impl_.reset();
  committed_ = true;
}

// ============================== reader ==============================

struct DemoReader::Impl {
  explicit Impl(const std::string& path) : file(path, H5F_ACC_RDONLY) {}
  H5::H5File file;
  std::unique_ptr<H5::Group> group;
  const H5::Group& data() const { return *group; }
};

namespace {

std::string readStringAttribute(const std::string& path, const H5::H5Object& object, const std::string& where,
                                const char* name) {
  if (!hasAttribute(object, name)) throw std::runtime_error("demo file '" + path + "': " + where + " has no attribute '" + name + "'");
  H5::Attribute attribute = object.openAttribute(name);
  if (attribute.getTypeClass() != H5T_STRING)
    throw std::runtime_error("demo file '" + path + "': attribute '" + name + "' of " + where + " is not a string");
  std::string value;
  attribute.read(attribute.getStrType(), value);
  return value;
}

template <class T>
T readIntAttribute(const std::string& path, const H5::H5Object& object, const std::string& where, const char* name,
                   const H5::PredType& mem_type) {
  if (!hasAttribute(object, name)) throw std::runtime_error("demo file '" + path + "': " + where + " has no attribute '" + name + "'");
  H5::Attribute attribute = object.openAttribute(name);
  if (attribute.getTypeClass() != H5T_INTEGER)
    throw std::runtime_error("demo file '" + path + "': attribute '" + name + "' of " + where + " is not an integer");
  T value{};
  attribute.read(mem_type, &value);
  return value;
}

}  // namespace

DemoReader::DemoReader(const std::string& path) : path_(path) {
  quiet();
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error("demo file '" + path + "' does not exist");
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const H5::Exception& e) {
    throw std::runtime_error("cannot open demo file '" + path + "' (not an HDF5 file, or truncated or damaged): " + h5message(e));
  }
  try {
    if (!impl_->file.nameExists("data")) throw std::runtime_error("demo file '" + path + "' has no group 'data'");
    impl_->group = std::make_unique<H5::Group>(impl_->file.openGroup("data"));
    info_.env = readStringAttribute(path, impl_->data(), "group 'data'", "env");
    info_.view = readStringAttribute(path, impl_->data(), "group 'data'", "view");
    info_.marker = readIntAttribute<int64_t>(path, impl_->data(), "group 'data'", "marker", H5::PredType::NATIVE_INT64) != 0;
    info_.env_args = readStringAttribute(path, impl_->data(), "group 'data'", "env_args");
    info_.total = readIntAttribute<int64_t>(path, impl_->data(), "group 'data'", "total", H5::PredType::NATIVE_INT64);

    std::set<long> indices;
    const hsize_t count = impl_->data().getNumObjs();
    for (hsize_t i = 0; i < count; ++i) {
      std::string name = impl_->data().getObjnameByIdx(i);
      if (name.rfind("demo_", 0) != 0) continue;
      char* end = nullptr;
      long k = std::strtol(name.c_str() + 5, &end, 10);
      if (*end != '\0' || k < 0) throw std::runtime_error("demo file '" + path + "': unexpected group 'data/" + name + "'");
      indices.insert(k);
    }
    const long n = static_cast<long>(indices.size());
    for (long k = 0; k < n; ++k)
      if (!indices.count(k)) throw std::runtime_error("demo file '" + path + "': group 'data/demo_" + std::to_string(k) + "' is missing (demos are not numbered 0.." + std::to_string(n - 1) + ")");
    int64_t sum = 0;
    for (long k = 0; k < n; ++k) {
      const std::string where = "group 'data/demo_" + std::to_string(k) + "'";
      H5::Group demo = impl_->data().openGroup("demo_" + std::to_string(k));
      num_samples_.push_back(readIntAttribute<int64_t>(path, demo, where, "num_samples", H5::PredType::NATIVE_INT64));
      seeds_.push_back(readIntAttribute<uint64_t>(path, demo, where, "seed", H5::PredType::NATIVE_UINT64));
      if (num_samples_.back() < 0 || num_samples_.back() > INT_MAX)
        throw std::runtime_error("demo file '" + path + "': attribute 'num_samples' of " + where + " is " +
                                 std::to_string(num_samples_.back()) + " (must be 0.." + std::to_string(INT_MAX) + ")");
      sum += num_samples_.back();
    }
    if (sum != info_.total)
      throw std::runtime_error("demo file '" + path + "': attribute 'total' is " + std::to_string(info_.total) +
                               " but the demos hold " + std::to_string(sum) + " samples");
    if (n > 0 && impl_->data().nameExists("demo_0/obs")) {
      H5::Group obs = impl_->data().openGroup("demo_0/obs");
      for (hsize_t i = 0; i < obs.getNumObjs(); ++i) {
        std::string name = obs.getObjnameByIdx(i);
        if (name.size() > 6 && name.compare(name.size() - 6, 6, "_image") == 0) cameras_.push_back(name.substr(0, name.size() - 6));
      }
      std::sort(cameras_.begin(), cameras_.end());
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error("demo file '" + path + "' is damaged: " + h5message(e));
  }
}

DemoReader::~DemoReader() = default;

int64_t DemoReader::numSamples(int k) const {
  if (k < 0 || k >= numEpisodes()) throw std::out_of_range("demo file '" + path_ + "': no demo_" + std::to_string(k));
  return num_samples_[k];
}

uint64_t DemoReader::seed(int k) const {
  numSamples(k);
  return seeds_[k];
}

namespace {

// Opens `name` (a path relative to `data`), checks its rank, its leading dimension and its size
// (`element_bytes` per entry once read), returns its dims. Deflate, the only filter the writer
// uses, expands data at most 1032 times, so a dataset claiming more than 1032 bytes per byte of the
// file (plus 4 KiB) has a damaged header; it is refused before anything is allocated for it.
H5::DataSet openChecked(const std::string& file, const H5::Group& data, const std::string& name, int rank,
                        int64_t rows, size_t element_bytes, std::vector<hsize_t>& dims) {
  // Check each level so that a missing group is named precisely.
  std::string sofar;
  size_t pos = 0;
  while (true) {
    size_t slash = name.find('/', pos);
    sofar = name.substr(0, slash);
    if (!data.nameExists(sofar))
      throw std::runtime_error("demo file '" + file + "': missing " + std::string(slash == std::string::npos ? "dataset" : "group") +
                               " 'data/" + sofar + "'");
    if (slash == std::string::npos) break;
    pos = slash + 1;
  }
  H5::DataSet dataset = data.openDataSet(name);
  H5::DataSpace space = dataset.getSpace();
  if (space.getSimpleExtentNdims() != rank)
    throw std::runtime_error("demo file '" + file + "': dataset 'data/" + name + "' has rank " +
                             std::to_string(space.getSimpleExtentNdims()) + ", expected " + std::to_string(rank));
  dims.resize(rank);
  space.getSimpleExtentDims(dims.data());
  if (static_cast<int64_t>(dims[0]) != rows)
    throw std::runtime_error("demo file '" + file + "': dataset 'data/" + name + "' has " + std::to_string(dims[0]) +
                             " rows, num_samples is " + std::to_string(rows));
  std::error_code ec;
  const uintmax_t file_bytes = std::filesystem::file_size(file, ec);
  const uint64_t limit = (ec ? 0 : static_cast<uint64_t>(file_bytes)) * 1032 + 4096;
  uint64_t bytes = element_bytes;
  for (hsize_t d : dims)
    if (__builtin_mul_overflow(bytes, static_cast<uint64_t>(d), &bytes)) bytes = UINT64_MAX;
  if (bytes > limit)
    throw std::runtime_error("demo file '" + file + "': dataset 'data/" + name + "' claims " +
                             (bytes == UINT64_MAX ? std::string("more than 2^64") : std::to_string(bytes)) +
                             " bytes, more than a file of " + std::to_string(file_bytes) + " bytes can hold (damaged)");
  return dataset;
}

template <class Matrix>
Matrix readMatrix(const std::string& file, const H5::Group& data, const std::string& name, int64_t rows,
                  const H5::PredType& mem_type) {
  std::vector<hsize_t> dims;
  H5::DataSet dataset = openChecked(file, data, name, 2, rows, mem_type.getSize(), dims);
  Matrix m(static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
  if (m.size() > 0) dataset.read(m.data(), mem_type);
  return m;
}

}  // namespace

#define MB_READ_GUARD(what)                                                                                  \
  catch (const H5::Exception& e) {                                                                         \
    throw std::runtime_error("demo file '" + path_ + "': cannot read " + (what) + " (truncated or damaged): " + \
                             h5message(e));                                                                \
  }

std::vector<cv::Mat> DemoReader::images(int k, const std::string& camera) const {
  const int64_t n = numSamples(k);
  const std::string name = "demo_" + std::to_string(k) + "/obs/" + imageDatasetName(camera);
  try {
    std::vector<hsize_t> dims;
    H5::DataSet dataset = openChecked(path_, impl_->data(), name, 4, n, 1, dims);
    if (dims[3] != 3) throw std::runtime_error("demo file '" + path_ + "': dataset 'data/" + name + "' does not have 3 channels");
    if (static_cast<uint64_t>(n) * dims[1] > INT_MAX || dims[2] > INT_MAX)
      throw std::runtime_error("demo file '" + path_ + "': dataset 'data/" + name + "' has frames of " +
                               std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " px, too large for an image");
    const int h = static_cast<int>(dims[1]), w = static_cast<int>(dims[2]);
    cv::Mat all(static_cast<int>(n) * h, w, CV_8UC3);
    if (!all.empty()) dataset.read(all.data, H5::PredType::NATIVE_UINT8);
    std::vector<cv::Mat> frames;
    frames.reserve(n);
    for (int64_t t = 0; t < n; ++t) frames.push_back(all.rowRange(static_cast<int>(t) * h, static_cast<int>(t + 1) * h));
    return frames;
  }
  MB_READ_GUARD("dataset 'data/" + name + "'")
}

RowMatrixf DemoReader::actions(int k) const {
  const int64_t n = numSamples(k);
  const std::string name = "demo_" + std::to_string(k) + "/actions";
  try {
    return readMatrix<RowMatrixf>(path_, impl_->data(), name, n, H5::PredType::NATIVE_FLOAT);
  }
  MB_READ_GUARD("dataset 'data/" + name + "'")
}

EpisodeRecord DemoReader::episode(int k) const {
  const int64_t n = numSamples(k);
  const std::string demo = "demo_" + std::to_string(k);
  EpisodeRecord ep;
  ep.seed = seeds_[k];
  std::string current;
  try {
    if (!impl_->data().nameExists(demo + "/obs")) throw std::runtime_error("demo file '" + path_ + "': missing group 'data/" + demo + "/obs'");
    H5::Group obs = impl_->data().openGroup(demo + "/obs");
    std::vector<std::string> cams;
    for (hsize_t i = 0; i < obs.getNumObjs(); ++i) {
      std::string name = obs.getObjnameByIdx(i);
      if (name.size() > 6 && name.compare(name.size() - 6, 6, "_image") == 0) cams.push_back(name.substr(0, name.size() - 6));
    }
    for (const std::string& camera : cams) ep.images[camera] = images(k, camera);
    current = demo + "/obs/proprio";
    ep.proprio = readMatrix<RowMatrixf>(path_, impl_->data(), current, n, H5::PredType::NATIVE_FLOAT);
    current = demo + "/obs/object_state";
    ep.object_state = readMatrix<RowMatrixf>(path_, impl_->data(), current, n, H5::PredType::NATIVE_FLOAT);
    current = demo + "/actions";
    ep.actions = readMatrix<RowMatrixf>(path_, impl_->data(), current, n, H5::PredType::NATIVE_FLOAT);
    current = demo + "/states";
    ep.states = readMatrix<RowMatrixd>(path_, impl_->data(), current, n, H5::PredType::NATIVE_DOUBLE);
    std::vector<hsize_t> dims;
    current = demo + "/rewards";
    H5::DataSet rewards = openChecked(path_, impl_->data(), current, 1, n, sizeof(float), dims);
    ep.rewards.resize(n);
    rewards.read(ep.rewards.data(), H5::PredType::NATIVE_FLOAT);
    current = demo + "/dones";
    H5::DataSet dones = openChecked(path_, impl_->data(), current, 1, n, 1, dims);
    ep.dones.resize(n);
    dones.read(ep.dones.data(), H5::PredType::NATIVE_UINT8);
  }
  MB_READ_GUARD(current.empty() ? "group 'data/" + demo + "'" : "dataset 'data/" + current + "'")
  return ep;
}

#undef MB_READ_GUARD

}  // namespace mb::bench
