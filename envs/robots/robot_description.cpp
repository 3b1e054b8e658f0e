#include "envs/robots/robot_description.h"

#include "common/input_file.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <stdexcept>

namespace mb {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

YAML::Node required(const std::string& path, const YAML::Node& parent, const std::string& key,
                    const std::string& where) {
  if (!parent.IsMap()) fail(path, where + " must be a map");
  YAML::Node n = parent[key];
  if (!n) fail(path, "missing key '" + where + (where.empty() ? "" : ".") + key + "'");
  return n;
}

template <typename T>
T scalar(const std::string& path, const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node n = required(path, parent, key, where);
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, "key '" + where + (where.empty() ? "" : ".") + key + "' has a bad value");
  }
}

}  // namespace

RobotDescription loadRobotDescription(const std::string& path) {
  requireRegularFile(path, "robot description");  // "robot description PATH: is a folder, not a file"
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    fail(path, std::string("malformed YAML: ") + e.what());
  }
  RobotDescription d;
  d.file = path;
  const std::filesystem::path urdf = scalar<std::string>(path, root, "urdf", "");
  d.urdf = urdf.is_absolute() ? urdf.string() : (std::filesystem::path(path).parent_path() / urdf).string();
  d.grasp_frame = scalar<std::string>(path, root, "grasp_frame", "");
  const YAML::Node hand = required(path, root, "hand", "");
  d.hand_root = scalar<std::string>(path, hand, "root", "hand");
  const YAML::Node fingers = required(path, hand, "fingers", "hand");
  if (!fingers.IsSequence()) fail(path, "hand.fingers must be a list (empty for a hand without fingers)");
  for (size_t i = 0; i < fingers.size(); ++i) {
    const std::string where = "hand.fingers[" + std::to_string(i) + "]";
    FingerDescription f;
    f.link = scalar<std::string>(path, fingers[i], "link", where);
    f.open = scalar<double>(path, fingers[i], "open", where);
    f.closed = scalar<double>(path, fingers[i], "closed", where);
    if (f.open == f.closed) fail(path, where + ": open and closed are the same joint value");
    d.fingers.push_back(f);
  }
  if (const YAML::Node gap = hand["gap"]) {
    if (!gap.IsSequence() || gap.size() < 2) fail(path, "hand.gap must be a list of at least two [opening, gap] pairs");
    for (size_t i = 0; i < gap.size(); ++i) {
      const std::string where = "hand.gap[" + std::to_string(i) + "]";
      std::pair<double, double> row;
      try {
        if (!gap[i].IsSequence() || gap[i].size() != 2) throw YAML::Exception(YAML::Mark::null_mark(), "");
        row = {gap[i][0].as<double>(), gap[i][1].as<double>()};
      } catch (const YAML::Exception&) {
        fail(path, where + " must be a pair [opening, gap] of numbers");
      }
      if (!d.gap.empty() && row.first <= d.gap.back().first) fail(path, where + ": openings must increase");
      d.gap.push_back(row);
    }
  }
  return d;
}

}  // namespace mb
