#include "bench/pipeline/manifest.h"

#include "bench/pipeline/plan.h"
#include "bench/pipeline/run_record.h"
#include "envs/tasks/registry.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mb::bench {
namespace fs = std::filesystem;

bool ManifestCell::operator==(const ManifestCell& o) const {
  return index == o.index && encoder == o.encoder && task == o.task && records == o.records;
}

Manifest makeManifest(const RunConfig& c) {
  const std::vector<std::string> ids = selectTasks(c.tasks);
  if (ids.empty()) throw std::invalid_argument("tasks '" + c.tasks + "' select no task");
  Manifest m;
  m.settings = c.settingsHash();
  const std::string ablation = c.ablationLabel();
  for (const auto& id : ids) {
    const TaskInfo info = makeTask(id)->info();
    const std::vector<int> counts = demoCounts(c, info);
    for (const auto& enc : c.encoders) {
      ManifestCell cell;
      cell.index = static_cast<int>(m.cells.size());
      cell.encoder = enc;
      cell.task = id;
      for (int d : counts)
        for (int r = 0; r < c.seeds; ++r) cell.records.push_back(recordPath("", enc, id, c.view, ablation, d, r));
      m.cells.push_back(std::move(cell));
    }
  }
  return m;
}

std::string manifestPath(const std::string& out_dir) { return (fs::path(out_dir) / "cells.json").string(); }

std::string manifestJson(const Manifest& m) {
  nlohmann::json cells = nlohmann::json::array();
  for (const ManifestCell& c : m.cells)
    cells.push_back({{"cell", c.index}, {"encoder", c.encoder}, {"task", c.task}, {"records", c.records}});
  const nlohmann::json j = {{"settings", m.settings}, {"launch_args", m.launch_args}, {"cells", cells}};
  return j.dump(2) + "\n";
}

Manifest readManifest(const std::string& out_dir) {
  const std::string path = manifestPath(out_dir);
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw std::runtime_error("manifest " + path + ": cannot read (a sweep run with --launcher local or slurm writes it)");
  std::ostringstream text;
  text << f.rdbuf();
  Manifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    m.settings = j.at("settings").get<std::string>();
    m.launch_args = j.at("launch_args").get<std::vector<std::string>>();
    for (const auto& c : j.at("cells")) {
      ManifestCell cell;
      cell.index = c.at("cell").get<int>();
      cell.encoder = c.at("encoder").get<std::string>();
      cell.task = c.at("task").get<std::string>();
      cell.records = c.at("records").get<std::vector<std::string>>();
      if (cell.index != static_cast<int>(m.cells.size()))
        throw std::runtime_error("cell " + std::to_string(cell.index) + " listed as number " +
                                 std::to_string(m.cells.size()));
      m.cells.push_back(std::move(cell));
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("manifest " + path + ": " + e.what());
  }
  return m;
}

void writeManifest(const std::string& out_dir, const Manifest& m) {
  const std::string path = manifestPath(out_dir);
  if (fs::exists(path)) {
    const Manifest old = readManifest(out_dir);
    if (old.settings != m.settings || old.cells != m.cells)
      throw std::runtime_error("manifest " + path + " lists other cells or settings (settings " + old.settings +
                               ", now " + m.settings + "): the run folder holds another sweep; use another --out");
  }
  writeFileAtomic(path, manifestJson(m));
}

namespace {
std::string cellFile(const std::string& out_dir, const char* folder, int cell, const char* extension) {
  return (fs::path(out_dir) / folder / ("cell-" + std::to_string(cell) + extension)).string();
}
}  // namespace

std::string cellLockPath(const std::string& out_dir, int cell) { return cellFile(out_dir, "locks", cell, ".lock"); }
std::string cellLogPath(const std::string& out_dir, int cell) { return cellFile(out_dir, "logs", cell, ".log"); }
std::string cellFailurePath(const std::string& out_dir, int cell) {
  return cellFile(out_dir, "logs", cell, ".failed");
}

}  // namespace mb::bench
