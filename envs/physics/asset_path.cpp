#include "envs/physics/asset_path.h"

#include <cstdlib>

namespace mb {

std::string assetPath(const std::string& relative) {
  const char* env = std::getenv("MB_ASSETS");
  const std::string root = (env && *env) ? env : MB_ASSET_DIR;
  return root + "/" + relative;
}

}  // namespace mb
