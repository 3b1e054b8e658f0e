#include "encoder/pretrain/settings.h"

#include "common/parse_number.h"

#include <climits>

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
    c.depth = static_cast<int>(parseInteger(get("depth"), INT_MIN, INT_MAX, "depth", where));
    c.batch = static_cast<int>(parseInteger(get("batch"), INT_MIN, INT_MAX, "batch", where));
    c.size = static_cast<int>(parseInteger(get("size"), INT_MIN, INT_MAX, "size", where));
    c.keypoints = static_cast<int>(parseInteger(get("keypoints"), INT_MIN, INT_MAX, "keypoints", where));
    c.verbs = static_cast<int>(parseInteger(get("verbs"), INT_MIN, INT_MAX, "verbs", where));
    c.threads = static_cast<int>(parseInteger(get("threads"), INT_MIN, INT_MAX, "threads", where));
    c.seed = parseUnsigned(get("seed"), "seed", where);
    c.optimizer = get("optimizer");
    c.lr = parseFinite(get("lr"), "lr", where);
    c.weight_decay = parseFinite(get("weight_decay"), "weight_decay", where);
    c.head_hidden = static_cast<int>(parseInteger(get("head_hidden"), INT_MIN, INT_MAX, "head_hidden", where));
    c.moco_queue = static_cast<int>(parseInteger(get("moco_queue"), INT_MIN, INT_MAX, "moco_queue", where));
    c.moco_dim = static_cast<int>(parseInteger(get("moco_dim"), INT_MIN, INT_MAX, "moco_dim", where));
    c.vicreg_expander = static_cast<int>(parseInteger(get("vicreg_expander"), INT_MIN, INT_MAX, "vicreg_expander", where));
    c.moco_momentum = parseFinite(get("moco_momentum"), "moco_momentum", where);
    c.moco_temperature = parseFinite(get("moco_temperature"), "moco_temperature", where);
    c.vip_gamma = parseFinite(get("vip_gamma"), "vip_gamma", where);
  } catch (const std::logic_error& e) {
    throw std::runtime_error(where + ": bad run settings (" + e.what() + ")");
  }  // a number that does not parse is a runtime_error naming the field
  return c;
}

}  // namespace mb::pretraining
