#include "encoder/datasets/epic_import.h"

#include "encoder/datasets/clip_dataset.h"
#include "common/image_file.h"
#include "common/input_file.h"
#include "common/parse_number.h"

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mb {

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

namespace {

// The largest verb class accepted (EPIC-KITCHENS-100 has 97 verb classes); a class of 2^31-1
// asked for a vocabulary of 2^31 names ("cannot create std::vector larger than max_size()").
constexpr std::int64_t kMaxVerbClass = 65535;

struct Segment {
  int line = 0;
  std::string narration_id, participant, video, verb;
  int start = 0, stop = 0, verb_class = -1;
};

std::string frameName(int index, const char* ext) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "frame_%010d.%s", index, ext);
  return buf;
}

cv::Mat readFrame(const fs::path& file, int size) {
  if (!fs::is_regular_file(file)) throw std::runtime_error(file.string() + ": frame not found");
  cv::Mat bgr = readImageFile(file.string(), "frame");
  if (size > 0 && (bgr.cols != size || bgr.rows != size))
    cv::resize(bgr, bgr, cv::Size(size, size), 0, 0, size < bgr.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

/// Reads one frame's hand result: fills K x 3 points (NaN without a hand) and returns contact.
bool readHands(const fs::path& file, int keypoints, float* points) {
  if (!fs::exists(file)) throw std::runtime_error(file.string() + ": hand result not found");
  requireRegularFile(file.string(), "hand result");
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": hand result cannot be opened");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
  std::fill(points, points + keypoints * 3, std::numeric_limits<float>::quiet_NaN());
  if (!j.contains("hands") || !j["hands"].is_array())
    throw std::runtime_error(file.string() + ": no 'hands' array");
  const nlohmann::json* chosen = nullptr;
  for (const auto& hand : j["hands"]) {
    if (!chosen || (hand.value("contact", false) && !chosen->value("contact", false))) chosen = &hand;
  }
  if (!chosen) return false;
  const auto& pts = (*chosen)["keypoints_3d"];
  if (!pts.is_array() || static_cast<int>(pts.size()) != keypoints)
    throw std::runtime_error(file.string() + ": 'keypoints_3d' has " + std::to_string(pts.is_array() ? pts.size() : 0) +
                             " points, expected " + std::to_string(keypoints));
  for (int k = 0; k < keypoints; ++k) {
    if (!pts[k].is_array() || pts[k].size() != 3)
      throw std::runtime_error(file.string() + ": point " + std::to_string(k) + " is not [x, y, z]");
    for (int a = 0; a < 3; ++a) {
      if (!pts[k][a].is_number())
        throw std::runtime_error(file.string() + ": point " + std::to_string(k) + " is not finite (NaN or missing)");
      const double v = pts[k][a].get<double>();
      if (!std::isfinite(v)) throw std::runtime_error(file.string() + ": point " + std::to_string(k) + " is not finite");
      points[k * 3 + a] = static_cast<float>(v);
    }
  }
  return chosen->value("contact", false);
}

}  // namespace

int importEpicKitchens(const EpicImportOptions& o) {
  const std::string& csv = o.annotations_csv;
  requireRegularFile(csv, "annotations file");
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv + ": annotations file cannot be opened");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(csv + ": empty file");
  const std::vector<std::string> header = splitCsvLine(line);
  auto column = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    throw std::runtime_error(csv + ": no column '" + name + "' in the header");
  };
  const int c_id = column("narration_id"), c_p = column("participant_id"), c_v = column("video_id"),
            c_start = column("start_frame"), c_stop = column("stop_frame"), c_verb = column("verb"),
            c_class = column("verb_class");

  std::vector<Segment> segments;
  std::map<int, std::string> classes;
  std::map<std::string, int> first_line;  // narration id -> CSV line it first appeared on
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = splitCsvLine(line);
    const std::string where = csv + ":" + std::to_string(number);
    if (f.size() < header.size()) throw std::runtime_error(where + ": " + std::to_string(f.size()) + " fields, expected " + std::to_string(header.size()));
    Segment s;
    s.line = number;
    s.narration_id = f[c_id];
    s.participant = f[c_p];
    s.video = f[c_v];
    s.verb = f[c_verb];
    // Frame numbers are 10-digit file names; the vocabulary is allocated up to the largest class.
    s.start = static_cast<int>(parseInteger(f[c_start], 1, 2147483647, "start_frame", where));
    s.stop = static_cast<int>(parseInteger(f[c_stop], 1, 2147483647, "stop_frame", where));
    if (s.stop < s.start) throw std::runtime_error(where + ": bad frame range " + f[c_start] + ".." + f[c_stop]);
    s.verb_class = static_cast<int>(parseInteger(f[c_class], 0, kMaxVerbClass, "verb_class", where));
    // The narration id names the clip's files: a path ("../x", "/tmp/x") or a repeated id would
    // write outside the dataset or over another clip.
    const bool plain = !s.narration_id.empty() && s.narration_id != "." && s.narration_id != ".." &&
                       std::all_of(s.narration_id.begin(), s.narration_id.end(), [](unsigned char ch) {
                         return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
                       });
    if (!plain)
      throw std::runtime_error(where + ": narration_id '" + s.narration_id +
                               "' is not a plain name (letters, digits, '_', '-', '.')");
    if (auto [it, fresh] = first_line.emplace(s.narration_id, number); !fresh)
      throw std::runtime_error(where + ": narration_id '" + s.narration_id + "' repeats line " +
                               std::to_string(it->second));
    if (o.verbs.empty()) {
      auto [it, inserted] = classes.emplace(s.verb_class, s.verb);
      if (!inserted && it->second != s.verb)
        throw std::runtime_error(where + ": verb class " + std::to_string(s.verb_class) + " is '" + it->second +
                                 "' elsewhere, '" + s.verb + "' here");
    } else if (std::find(o.verbs.begin(), o.verbs.end(), s.verb) == o.verbs.end()) {
      throw std::runtime_error(where + ": unknown verb '" + s.verb + "' (not in the verb vocabulary)");
    }
    segments.push_back(s);
    if (o.max_clips > 0 && static_cast<int>(segments.size()) >= o.max_clips) break;
  }

  std::vector<std::string> verbs = o.verbs;
  if (verbs.empty()) {
    const int n = classes.empty() ? 0 : classes.rbegin()->first + 1;
    verbs.assign(n, "");
    for (const auto& [cls, verb] : classes) verbs[cls] = verb;
    for (int i = 0; i < n; ++i)
      if (verbs[i].empty()) verbs[i] = "class" + std::to_string(i);  // classes absent from this CSV
  }
  ClipDataset out = fs::exists(fs::path(o.out_dir) / "dataset.json") ? ClipDataset::open(o.out_dir)
                                                                        : ClipDataset::create(o.out_dir, o.keypoints, verbs);
  if (out.index().keypoints != o.keypoints || out.index().verbs != verbs)
    throw std::runtime_error(o.out_dir + ": existing dataset has another keypoint count or verb vocabulary");

  int written = 0;
  for (const Segment& s : segments) {
    Clip c;
    c.id = s.narration_id;
    c.verb = s.verb;
    c.verb_class = static_cast<int>(std::find(verbs.begin(), verbs.end(), s.verb) - verbs.begin());
    c.source = "epic-kitchens:" + s.video + ":" + std::to_string(s.start) + "-" + std::to_string(s.stop);
    c.fps = o.fps / std::max(1, o.stride);
    c.keypoints = o.keypoints;
    const fs::path rgb_dir = fs::path(o.rgb_root) / s.participant / s.video;
    const fs::path hand_dir = fs::path(o.hands_root) / s.participant / s.video;
    for (int index = s.start; index <= s.stop; index += std::max(1, o.stride)) {
      const cv::Mat frame = readFrame(rgb_dir / frameName(index, "jpg"), o.size);
      if (c.frames == 0) {
        c.height = frame.rows;
        c.width = frame.cols;
      } else if (frame.rows != c.height || frame.cols != c.width) {
        throw std::runtime_error((rgb_dir / frameName(index, "jpg")).string() + ": frame size differs within the segment");
      }
      c.rgb.insert(c.rgb.end(), frame.datastart, frame.dataend);
      if (!o.no_hand_root.empty()) {
        const cv::Mat clean = readFrame(fs::path(o.no_hand_root) / s.participant / s.video / frameName(index, "jpg"), o.size);
        if (clean.size() != frame.size())
          throw std::runtime_error(o.no_hand_root + ": hand-removed frame " + std::to_string(index) + " has another size");
        c.rgb_no_hand.insert(c.rgb_no_hand.end(), clean.datastart, clean.dataend);
      }
      c.points.resize(c.points.size() + o.keypoints * 3);
      c.contact.push_back(readHands(hand_dir / frameName(index, "json"), o.keypoints,
                                    c.points.data() + c.points.size() - o.keypoints * 3)
                              ? 1
                              : 0);
      ++c.frames;
    }
    // Intrinsics are unknown to the importer; a centered principal point and a 90 degree
    // horizontal field of view are recorded (documented in docs/clips.md).
    c.fx = c.fy = c.width / 2.0;
    c.cx = c.width / 2.0;
    c.cy = c.height / 2.0;
    out.write(c);
    ++written;
  }
  return written;
}

}  // namespace mb
