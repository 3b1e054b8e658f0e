#include "demos.h"

#include "arrays.h"
#include "bench/demos/demo_file.h"

#include <cstring>
#include <stdexcept>

namespace mb::python {

namespace {

// The frames of one camera as one (N, H, W, 3) array (one copy: the frames are separate buffers).
py::array_t<uint8_t> stackFrames(const std::vector<cv::Mat>& frames, const std::string& what) {
  const py::ssize_t n = static_cast<py::ssize_t>(frames.size());
  const int h = n ? frames[0].rows : 0, w = n ? frames[0].cols : 0;
  py::array_t<uint8_t> out({n, static_cast<py::ssize_t>(h), static_cast<py::ssize_t>(w), py::ssize_t{3}});
  uint8_t* dst = out.mutable_data();
  const size_t row_bytes = static_cast<size_t>(w) * 3;
  for (const cv::Mat& f : frames) {
    if (f.type() != CV_8UC3 || f.rows != h || f.cols != w) throw std::runtime_error(what + ": frames differ in size or type");
    for (int r = 0; r < h; ++r, dst += row_bytes) std::memcpy(dst, f.ptr<uint8_t>(r), row_bytes);
  }
  return out;
}

}  // namespace

py::dict loadDemos(const std::string& path, bool images) {
  std::unique_ptr<bench::DemoReader> reader;
  std::vector<bench::EpisodeRecord> episodes;
  // Read with the GIL held, so that loads from several threads never overlap in HDF5.
  reader = std::make_unique<bench::DemoReader>(path);
  for (int k = 0; k < reader->numEpisodes(); ++k) {
    episodes.push_back(reader->episode(k));
    if (!images) episodes.back().images.clear();
  }
  const bench::DemoFileInfo& info = reader->info();
  py::dict file;
  file["env"] = info.env;
  file["view"] = info.view;
  file["marker"] = info.marker;
  file["env_args"] = info.env_args;
  file["total"] = info.total;
  py::list demos;
  for (size_t k = 0; k < episodes.size(); ++k) {
    bench::EpisodeRecord& e = episodes[k];
    py::dict obs;
    for (const auto& [camera, frames] : e.images)
      obs[py::str(bench::imageDatasetName(camera))] = stackFrames(frames, path + " demo_" + std::to_string(k));
    e.images.clear();
    obs["proprio"] = matrixArray(std::move(e.proprio));
    obs["object_state"] = matrixArray(std::move(e.object_state));
    py::dict d;
    d["seed"] = e.seed;
    d["obs"] = obs;
    d["actions"] = matrixArray(std::move(e.actions));
    d["rewards"] = copyArray(std::vector<float>(e.rewards.data(), e.rewards.data() + e.rewards.size()));
    d["dones"] = copyArray(e.dones);
    d["states"] = matrixArray(std::move(e.states));
    demos.append(d);
  }
  file["demos"] = demos;
  return file;
}

void bindDemos(py::module_& m) {
  m.def("load_demos", &loadDemos, py::arg("path"), py::arg("images") = true,
        "A `bench demos` HDF5 file as numpy arrays (see motionbench.load_demos).");
}

}  // namespace mb::python
