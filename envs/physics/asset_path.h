#pragma once
// Where the project's assets are found at run time.

#include <string>

namespace mb {

/// Absolute path of `relative` under the asset folder: $MB_ASSETS if set, else the source tree's
/// assets/ folder compiled in. Does not check that the file exists.
std::string assetPath(const std::string& relative);

}  // namespace mb
