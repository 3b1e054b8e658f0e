#include "encoder/pretrain/settings.h"

#include <map>
#include <sstream>
#include <stdexcept>

namespace mb::pretraining {

std::string RunSettings::str() const {
  std::ostringstream s;
  s.precision(17);
  s << "objective=" << to_string(objective) << ";mark=" << mark << ";depth=" << depth << ";batch=" << batch
    << ";size=" << size << ";keypoints=" << keypoints << ";verbs=" << verbs << ";threads=" << threads
    << ";seed=" << seed << ";optimizer=" << optimizer << ";lr=" << lr << ";weight_decay=" << weight_decay
    << ";head_hidden=" << head_hidden << ";moco_queue=" << moco_queue << ";moco_dim=" << moco_dim
    << ";vicreg_expander=" << vicreg_expander << ";moco_momentum=" << moco_momentum
    << ";moco_temperature=" << moco_temperature << ";vip_gamma=" << vip_gamma;
  return s.str();
}

RunSettings RunSettings::parse(const std::string& text, const std::string& where) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw std::runtime_error(where + ": malformed run settings '" + text + "'");
    kv[item.substr(0, eq)] = item.substr(eq + 1);
  }
  auto get = [&](const char* key) {
    auto it = kv.find(key);
    if (it == kv.end()) throw std::runtime_error(where + ": run settings lack '" + key + "'");
    return it->second;
  };
  RunSettings c;
  try {
    c.objective = parseObjective(get("objective"));
    c.mark = get("mark") == "1";
    c.depth = std::stoi(get("depth"));
    c.batch = std::stoi(get("batch"));
    c.size = std::stoi(get("size"));
    c.keypoints = std::stoi(get("keypoints"));
    c.verbs = std::stoi(get("verbs"));
    c.threads = std::stoi(get("threads"));
    c.seed = std::stoull(get("seed"));
    c.optimizer = get("optimizer");
    c.lr = std::stod(get("lr"));
    c.weight_decay = std::stod(get("weight_decay"));
    c.head_hidden = std::stoi(get("head_hidden"));
    c.moco_queue = std::stoi(get("moco_queue"));
    c.moco_dim = std::stoi(get("moco_dim"));
    c.vicreg_expander = std::stoi(get("vicreg_expander"));
    c.moco_momentum = std::stod(get("moco_momentum"));
    c.moco_temperature = std::stod(get("moco_temperature"));
    c.vip_gamma = std::stod(get("vip_gamma"));
  } catch (const std::logic_error& e) {
    throw std::runtime_error(where + ": bad run settings (" + e.what() + ")");
  }
  return c;
}

}  // namespace mb::pretraining
