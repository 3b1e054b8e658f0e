#include "bench/pipeline/run_config.h"

#include "common/input_file.h"

#include "envs/physics/sim_state.h"
#include "envs/renderer/view.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#ifndef MB_CONFIG_DIR
#define MB_CONFIG_DIR "bench/configs"
#endif

namespace mb::bench {
namespace {

const std::set<std::string> kSuites = {"metaworld", "robosuite", "kitchen"};

struct Setter {
  std::string what;  // expected value, for messages
  std::function<void(RunConfig&, const YAML::Node&)> set;
};

[[noreturn]] void bad(const std::string& what) { throw std::runtime_error(what); }

std::string scalarText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

int64_t asInt(const YAML::Node& n, int64_t lo, int64_t hi) {
  if (!n.IsScalar()) bad("not a scalar");
  const int64_t v = n.as<int64_t>();  // throws on non-integers
  if (v < lo || v > hi) bad("out of range");
  return v;
}

bool asBool(const YAML::Node& n) {
  if (!n.IsScalar()) bad("not a scalar");
  return n.as<bool>();
}

std::string asString(const YAML::Node& n) {
  if (!n.IsScalar()) bad("not a scalar");
  return n.Scalar();
}

std::vector<std::string> asStringList(const YAML::Node& n) {
  std::vector<std::string> out;
  if (n.IsScalar()) {  // "a,b" on the command line
    std::stringstream ss(n.Scalar());
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(item);
  } else if (n.IsSequence()) {
    for (const auto& e : n) out.push_back(asString(e));
  } else {
    bad("not a list");
  }
  for (const auto& s : out)
    if (s.empty()) bad("empty entry");
  return out;
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> s = {
      {"tasks", {"all, a suite or comma-separated task ids", [](RunConfig& c, const YAML::Node& n) {
                   std::string joined;
                   for (const auto& t : asStringList(n)) joined += (joined.empty() ? "" : ",") + t;
                   if (joined.empty()) bad("empty");
                   c.tasks = joined;
                 }}},
      {"encoders", {"a list of encoder specs or 'state'", [](RunConfig& c, const YAML::Node& n) {
                      c.encoders = n.IsNull() ? std::vector<std::string>{} : asStringList(n);
                    }}},
      {"demos", {"a list of integers 1..10000", [](RunConfig& c, const YAML::Node& n) {
                   std::vector<int> v;
                   for (const auto& s : asStringList(n)) v.push_back(static_cast<int>(asInt(YAML::Node(s), 1, 10000)));
                   if (v.empty()) bad("empty");
                   c.demos = v;
                 }}},
      {"seeds", {"an integer 1..1000", [](RunConfig& c, const YAML::Node& n) { c.seeds = static_cast<int>(asInt(n, 1, 1000)); }}},
      {"cache", {"a folder", [](RunConfig& c, const YAML::Node& n) { c.cache = n.IsNull() ? "" : asString(n); }}},
      {"view", {"full or no-robot", [](RunConfig& c, const YAML::Node& n) {
                  c.view = asString(n);
                  parseView(c.view);
                }}},
      {"mark", {"true or false", [](RunConfig& c, const YAML::Node& n) { c.mark = asBool(n); }}},
      {"temporal", {"true or false", [](RunConfig& c, const YAML::Node& n) { c.temporal = asBool(n); }}},
      // The key's former name, which config.yaml and records keep (docs/run.md).
      {"temp", {"true or false", [](RunConfig& c, const YAML::Node& n) { c.temporal = asBool(n); }}},
      {"ablation", {"a label of letters, digits, - or _", [](RunConfig& c, const YAML::Node& n) {
                      c.ablation = n.IsNull() ? "" : asString(n);
                      for (char ch : c.ablation)
                        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_') bad("bad character");
                    }}},
      {"image_size", {"an integer 8..4096", [](RunConfig& c, const YAML::Node& n) { c.image_size = static_cast<int>(asInt(n, 8, 4096)); }}},
      {"encoder_input_size", {"an integer 0..4096", [](RunConfig& c, const YAML::Node& n) {
                                c.encoder_input_size = static_cast<int>(asInt(n, 0, 4096));
                              }}},
      {"precision", {"fp32 or bf16", [](RunConfig& c, const YAML::Node& n) {
                       c.precision = asString(n);
                       if (c.precision != "fp32" && c.precision != "bf16") bad("bad precision");
                     }}},
      {"encoder_batch", {"an integer 1..4096", [](RunConfig& c, const YAML::Node& n) { c.encoder_batch = static_cast<int>(asInt(n, 1, 4096)); }}},
      {"head", {"protocol or r3m", [](RunConfig& c, const YAML::Node& n) {
                  c.head = asString(n);
                  if (c.head != "protocol" && c.head != "r3m") bad("bad head");
                }}},
      {"proprio", {"true or false", [](RunConfig& c, const YAML::Node& n) { c.proprio = asBool(n); }}},
      {"train_steps", {"an integer 1..10000000 or a map suite -> integer", [](RunConfig& c, const YAML::Node& n) {
                         if (n.IsScalar()) {
                           const int64_t v = asInt(n, 1, 10000000);
                           for (const auto& s : kSuites) c.train_steps[s] = v;
                         } else if (n.IsMap()) {
                           for (const auto& kv : n) {
                             const std::string suite = kv.first.as<std::string>();
                             if (!kSuites.count(suite)) bad("unknown suite '" + suite + "'");
                             c.train_steps[suite] = asInt(kv.second, 1, 10000000);
                           }
                         } else {
                           bad("not a number or map");
                         }
                       }}},
      {"max_demos", {"an integer 1..10000 or a map suite -> integer", [](RunConfig& c, const YAML::Node& n) {
                       if (n.IsScalar()) {
                         const int v = static_cast<int>(asInt(n, 1, 10000));
                         for (const auto& s : kSuites) c.max_demos[s] = v;
                       } else if (n.IsMap()) {
                         for (const auto& kv : n) {
                           const std::string suite = kv.first.as<std::string>();
                           if (!kSuites.count(suite)) bad("unknown suite '" + suite + "'");
                           c.max_demos[suite] = static_cast<int>(asInt(kv.second, 1, 10000));
                         }
                       } else {
                         bad("not a number or map");
                       }
                     }}},
      {"lr", {"a positive number", [](RunConfig& c, const YAML::Node& n) {
                if (!n.IsScalar()) bad("not a scalar");
                c.lr = n.as<double>();
                if (!(c.lr > 0) || !std::isfinite(c.lr)) bad("not positive");
              }}},
      {"batch", {"an integer 1..65536", [](RunConfig& c, const YAML::Node& n) { c.batch = static_cast<int>(asInt(n, 1, 65536)); }}},
      {"eval_episodes", {"an integer 1..100000", [](RunConfig& c, const YAML::Node& n) {
                           c.eval_episodes = static_cast<int>(asInt(n, 1, 99999));
                         }}},
      {"eval_every", {"an integer 0..10000000", [](RunConfig& c, const YAML::Node& n) { c.eval_every = asInt(n, 0, 10000000); }}},
      {"eval_envs", {"an integer 1..256", [](RunConfig& c, const YAML::Node& n) { c.eval_envs = static_cast<int>(asInt(n, 1, 256)); }}},
      {"demo_seed", {"an integer >= 0", [](RunConfig& c, const YAML::Node& n) {
                       c.demo_seed = static_cast<uint64_t>(asInt(n, 0, int64_t(1) << 62));
                     }}},
      {"demo_noise", {"a number 0..1", [](RunConfig& c, const YAML::Node& n) {
                        if (!n.IsScalar()) bad("not a scalar");
                        c.demo_noise = n.as<double>();
                        if (!(c.demo_noise >= 0 && c.demo_noise <= 1)) bad("not between 0 and 1");
                      }}},
      {"eval_seed", {"an integer >= 0", [](RunConfig& c, const YAML::Node& n) {
                       c.eval_seed = static_cast<uint64_t>(asInt(n, 0, int64_t(1) << 62));
                     }}},
      {"threads", {"an integer 1..256", [](RunConfig& c, const YAML::Node& n) { c.threads = static_cast<int>(asInt(n, 1, 256)); }}},
      {"encoder_threads", {"an integer 1..256", [](RunConfig& c, const YAML::Node& n) {
                             c.encoder_threads = static_cast<int>(asInt(n, 1, 256));
                           }}},
      {"sim_threads", {"an integer 1..256", [](RunConfig& c, const YAML::Node& n) { c.sim_threads = static_cast<int>(asInt(n, 1, 256)); }}},
      {"save_policies", {"true or false", [](RunConfig& c, const YAML::Node& n) { c.save_policies = asBool(n); }}},
  };
  return s;
}

void apply(RunConfig& c, const std::string& source, const std::string& key, const YAML::Node& value) {
  const auto& s = setters();
  std::string top = key, sub;
  if (auto dot = key.find('.'); dot != std::string::npos) {
    top = key.substr(0, dot);
    sub = key.substr(dot + 1);
  }
  auto it = s.find(top);
  if (it == s.end() || (!sub.empty() && top != "train_steps" && top != "max_demos")) {
    std::string known;
    for (const auto& k : runConfigKeys()) known += (known.empty() ? "" : ", ") + k;
    throw std::invalid_argument(source + ": unknown key '" + key + "' (known keys: " + known + ")");
  }
  try {
    if (sub.empty()) {
      it->second.set(c, value);
    } else {
      YAML::Node m(YAML::NodeType::Map);
      m[sub] = value;
      it->second.set(c, m);
    }
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": key '" + key + "': expected " + it->second.what + ", got '" +
                                scalarText(value) + "'");
  }
}


}  // namespace

const std::vector<std::string>& runConfigKeys() {
  static const std::vector<std::string> keys = {
      "tasks", "encoders", "demos", "seeds", "cache", "view", "mark", "temporal", "temp", "ablation", "image_size",
      "encoder_input_size", "precision", "encoder_batch", "head", "proprio", "train_steps", "max_demos", "lr",
      "batch", "eval_episodes", "eval_every", "eval_envs", "demo_seed", "demo_noise", "eval_seed", "threads", "encoder_threads", "sim_threads", "save_policies"};
  return keys;
}

std::string RunConfig::ablationLabel() const {
  if (!ablation.empty()) return ablation;
  if (temporal) return "temp";
  if (mark) return "mark";
  return "full";
}

int64_t RunConfig::trainSteps(const std::string& suite) const {
  auto it = train_steps.find(suite);
  if (it == train_steps.end()) throw std::invalid_argument("config: no train_steps." + suite + " for suite '" + suite + "'");
  return it->second;
}

int RunConfig::maxDemos(const std::string& suite) const {
  auto it = max_demos.find(suite);
  if (it == max_demos.end()) throw std::invalid_argument("config: no max_demos." + suite + " for suite '" + suite + "'");
  return it->second;
}

namespace {
void emitBody(YAML::Emitter& e, const RunConfig& c, bool axes) {
  if (axes) {
    e << YAML::Key << "tasks" << YAML::Value << c.tasks;
    e << YAML::Key << "encoders" << YAML::Value << YAML::Flow << c.encoders;
    e << YAML::Key << "demos" << YAML::Value << YAML::Flow << c.demos;
    e << YAML::Key << "seeds" << YAML::Value << c.seeds;
    e << YAML::Key << "cache" << YAML::Value << c.cache;
  }
  e << YAML::Key << "view" << YAML::Value << c.view;
  e << YAML::Key << "mark" << YAML::Value << c.mark;
  // Written as "temp", its former name: the settings hash, and so every record's, is computed from this text.
  e << YAML::Key << "temp" << YAML::Value << c.temporal;
  e << YAML::Key << "ablation" << YAML::Value << c.ablationLabel();
  e << YAML::Key << "image_size" << YAML::Value << c.image_size;
  e << YAML::Key << "encoder_input_size" << YAML::Value << c.encoder_input_size;
  e << YAML::Key << "precision" << YAML::Value << c.precision;
  e << YAML::Key << "encoder_batch" << YAML::Value << c.encoder_batch;
  e << YAML::Key << "head" << YAML::Value << c.head;
  e << YAML::Key << "proprio" << YAML::Value << c.proprio;
  e << YAML::Key << "train_steps" << YAML::Value << YAML::Flow << c.train_steps;
  e << YAML::Key << "max_demos" << YAML::Value << YAML::Flow << c.max_demos;
  char lr[32];
  std::snprintf(lr, sizeof lr, "%.17g", c.lr);
  e << YAML::Key << "lr" << YAML::Value << lr;
  e << YAML::Key << "batch" << YAML::Value << c.batch;
  e << YAML::Key << "eval_episodes" << YAML::Value << c.eval_episodes;
  if (c.eval_every > 0) e << YAML::Key << "eval_every" << YAML::Value << c.eval_every;
  e << YAML::Key << "eval_envs" << YAML::Value << c.eval_envs;
  e << YAML::Key << "demo_seed" << YAML::Value << c.demo_seed;
  if (c.demo_noise > 0) {
    char noise[32];
    std::snprintf(noise, sizeof noise, "%.17g", c.demo_noise);
    e << YAML::Key << "demo_noise" << YAML::Value << noise;
  }
  e << YAML::Key << "eval_seed" << YAML::Value << c.eval_seed;
  if (axes) e << YAML::Key << "threads" << YAML::Value << c.threads;
  e << YAML::Key << "encoder_threads" << YAML::Value << c.encoder_threads;
  if (axes) e << YAML::Key << "sim_threads" << YAML::Value << c.sim_threads;
  e << YAML::Key << "save_policies" << YAML::Value << c.save_policies;
}
}  // namespace

std::string RunConfig::toYaml() const {
  YAML::Emitter e;
  e << YAML::BeginMap;
  emitBody(e, *this, true);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string RunConfig::settingsHash() const {
  YAML::Emitter e;
  e << YAML::BeginMap;
  emitBody(e, *this, false);
  e << YAML::EndMap;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(e.c_str(), e.size())));
  return hex;
}

RunConfig loadRunConfig(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
  RunConfig c;
  if (!path.empty()) {
    YAML::Node root;
    try {
      requireRegularFile(path, "config");
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // config errors are invalid_argument, as below
    }
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
      throw std::invalid_argument("config " + path + ": cannot read the file");
    } catch (const YAML::Exception& e) {
      throw std::invalid_argument("config " + path + ": not valid YAML: " + e.what());
    }
    if (!root.IsNull()) {
      if (!root.IsMap()) throw std::invalid_argument("config " + path + ": expected a map of keys to values");
      // yaml-cpp keeps both entries of a repeated key and the later silently wins: refuse it.
      // A key that is a list or map ("? [a, b]") failed as yaml-cpp's bare "bad conversion".
      const auto keyOf = [&](const YAML::Node& k, const std::string& parent) {
        if (!k.IsScalar())
          throw std::invalid_argument("config " + path + ": line " + std::to_string(k.Mark().line + 1) + ": a key" +
                                      (parent.empty() ? "" : " under '" + parent + "'") + " is a list or map, not a name");
        return k.Scalar();
      };
      std::set<std::string> seen;
      for (const auto& kv : root) {
        const std::string key = keyOf(kv.first, "");
        if (!seen.insert(key == "temp" ? "temporal" : key).second)
          throw std::invalid_argument("config " + path + ": key '" + key + "' appears twice" +
                                      (key == "temp" || key == "temporal" ? " (temp is temporal's former name)" : ""));
        if (kv.second.IsMap()) {
          std::set<std::string> inner;
          for (const auto& sub : kv.second)
            if (!inner.insert(keyOf(sub.first, key)).second)
              throw std::invalid_argument("config " + path + ": key '" + key + "." + sub.first.Scalar() + "' appears twice");
        }
      }
      for (const auto& kv : root) apply(c, "config " + path, kv.first.Scalar(), kv.second);
    }
  }
  for (const auto& [key, text] : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception&) {
      value = YAML::Node(text);
    }
    apply(c, "command line", key, value);
  }
  return c;
}

std::string resolveConfigPath(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  if (name_or_path.empty() || fs::is_regular_file(name_or_path)) return name_or_path;
  if (name_or_path.find('/') == std::string::npos) {
    const fs::path p = fs::path(MB_CONFIG_DIR) / (name_or_path + ".yaml");
    if (fs::exists(p)) return p.string();
  }
  if (fs::is_directory(name_or_path)) throw std::invalid_argument("config " + name_or_path + ": is a folder, not a file");
  throw std::invalid_argument("config " + name_or_path + ": no such file (nor " + MB_CONFIG_DIR + "/" + name_or_path +
                              ".yaml)");
}

}  // namespace mb::bench
