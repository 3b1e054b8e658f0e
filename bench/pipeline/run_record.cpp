#include "bench/pipeline/run_record.h"

#include "common/input_file.h"

#include "bench/cli/options.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

namespace mb::bench {

bool RunRecord::operator==(const RunRecord& o) const {
  return schema_version == o.schema_version && encoder == o.encoder && task == o.task && suite == o.suite &&
         view == o.view && ablation == o.ablation && marker == o.marker && temporal == o.temporal && demos == o.demos &&
         seed == o.seed && episodes == o.episodes && successes == o.successes && success_rate == o.success_rate &&
         eval_seeds == o.eval_seeds && eval_policy_steps == o.eval_policy_steps && selection == o.selection &&
         successes_over_training == o.successes_over_training && selected_step == o.selected_step &&
         demo_seeds == o.demo_seeds && train_steps == o.train_steps && train_loss_first == o.train_loss_first &&
         train_loss_final == o.train_loss_final && head == o.head && settings == o.settings;
}

std::string recordJson(const RunRecord& r) {
  nlohmann::json over_training = nlohmann::json::array();
  for (const auto& [step, successes] : r.successes_over_training) over_training.push_back({step, successes});
  const nlohmann::json j = {{"schema_version", kRecordSchemaVersion},
                            {"encoder", r.encoder},
                            {"task", r.task},
                            {"suite", r.suite},
                            {"view", r.view},
                            {"marker", r.marker},
                            {"temp", r.temporal},  // the field's name since schema 1
                            {"ablation", r.ablation},
                            {"demos", r.demos},
                            {"seed", r.seed},
                            {"episodes", r.episodes},
                            {"successes", r.successes},
                            {"success_rate", r.success_rate},
                            {"eval_seeds", r.eval_seeds},
                            {"eval_policy_steps", r.eval_policy_steps},
                            {"selection", r.selection},
                            {"successes_over_training", over_training},
                            {"selected_step", r.selected_step},
                            {"demo_seeds", r.demo_seeds},
                            {"train_steps", r.train_steps},
                            {"train_loss_first", r.train_loss_first},
                            {"train_loss_final", r.train_loss_final},
                            {"head", r.head},
                            {"settings", r.settings}};
  return j.dump(2) + "\n";
}

RunRecord parseRecord(const std::string& text, const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw std::runtime_error("record " + path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (!j.is_object()) throw std::runtime_error("record " + path + ": not a JSON object");
  RunRecord r;
  r.path = path;
  const char* name = "";
  auto field = [&](const char* key) -> const nlohmann::json& {
    name = key;
    if (!j.contains(key)) throw std::runtime_error("record " + path + ": missing field '" + key + "'");
    return j.at(key);
  };
  try {
    r.schema_version = j.contains("schema_version") ? field("schema_version").get<int>() : 0;
    if (r.schema_version < 0 || r.schema_version > kRecordSchemaVersion)
      throw std::runtime_error("record " + path + ": schema version " + std::to_string(r.schema_version) +
                               " is not one this program reads (0.." + std::to_string(kRecordSchemaVersion) + ")");
    r.encoder = field("encoder").get<std::string>();
    r.task = field("task").get<std::string>();
    r.suite = field("suite").get<std::string>();
    r.view = field("view").get<std::string>();
    r.ablation = field("ablation").get<std::string>();
    r.settings = field("settings").get<std::string>();
    r.demos = field("demos").get<int>();
    r.seed = field("seed").get<int>();
    r.episodes = field("episodes").get<int>();
    r.successes = field("successes").get<int>();
    r.success_rate = field("success_rate").get<double>();
    if (r.schema_version >= 1) {
      r.marker = field("marker").get<bool>();
      r.temporal = field("temp").get<bool>();
      r.eval_seeds = field("eval_seeds").get<std::array<uint64_t, 2>>();
      r.eval_policy_steps = field("eval_policy_steps").get<int64_t>();
      r.selection = field("selection").get<std::string>();
      for (const auto& e : field("successes_over_training"))
        r.successes_over_training.emplace_back(e.at(0).get<int64_t>(), e.at(1).get<int>());
      r.selected_step = field("selected_step").get<int64_t>();
      r.demo_seeds = field("demo_seeds").get<std::array<uint64_t, 2>>();
      r.train_steps = field("train_steps").get<int64_t>();
      r.train_loss_first = field("train_loss_first").get<double>();
      r.train_loss_final = field("train_loss_final").get<double>();
      r.head = field("head").get<std::string>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("record " + path + ": bad field '" + name + "' (" + std::string(e.what()) + ")");
  }
  if (r.episodes < 1 || r.successes < 0 || r.successes > r.episodes)
    throw std::runtime_error("record " + path + ": successes " + std::to_string(r.successes) + " of " +
                             std::to_string(r.episodes) + " episodes is impossible");
  return r;
}

std::string runFileStem(const std::string& view, const std::string& ablation, int demos, int seed) {
  return view + "_" + ablation + "_d" + std::to_string(demos) + "_s" + std::to_string(seed);
}

std::string specStem(const std::string& spec) {
  std::string s;
  for (char c : spec) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' || c == '_') ? c : '_';
  return s;
}

namespace {
namespace fs = std::filesystem;

// OUT_DIR/FOLDER/ENCODER/TASK/STEM.EXTENSION: the one place a run's files are named.
std::string runPath(const std::string& out_dir, const char* folder, const std::string& encoder,
                    const std::string& task, const std::string& view, const std::string& ablation, int demos, int seed,
                    const char* extension) {
  return (fs::path(out_dir) / folder / specStem(encoder) / fileStem(task) /
          (runFileStem(view, ablation, demos, seed) + extension))
      .string();
}
}  // namespace

std::string recordPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed) {
  return runPath(out_dir, "records", encoder, task, view, ablation, demos, seed, ".json");
}

std::string policyPath(const std::string& out_dir, const std::string& encoder, const std::string& task,
                       const std::string& view, const std::string& ablation, int demos, int seed) {
  return runPath(out_dir, "policies", encoder, task, view, ablation, demos, seed, ".pt");
}

RunRecord readRecord(const std::string& path) {
  requireRegularFile(path, "record");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("record " + path + ": cannot read");
  std::ostringstream text;
  text << f.rdbuf();
  return parseRecord(text.str(), path);
}

std::vector<RunRecord> readRecords(const std::string& run_dir) {
  const fs::path dir = fs::path(run_dir) / "records";
  if (!fs::is_directory(dir)) throw std::runtime_error("run folder " + run_dir + ": no records/ folder");
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error("run folder " + run_dir + ": no records");
  std::vector<RunRecord> out;
  for (const auto& f : files) out.push_back(readRecord(f));
  return out;
}

void writeFileAtomic(const std::string& path, const std::string& content) {
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  // A temporary file of this call only (mkstemp): processes writing the same file side by side,
  // such as the cells of a sweep each writing its config.yaml, never write into one another's.
  std::string tmp = path + ".tmpXXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file beside " + path + ": " + std::strerror(errno));
  size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  const bool ok = written == content.size() && ::fchmod(fd, 0644) == 0;
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

}  // namespace mb::bench
