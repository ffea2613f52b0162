#pragma once

#include <string>

namespace slung::experiments {

/// `slung inspect FILE`: describes an HDF5 file (also a .partial one) on
/// stdout. Returns 66 for a missing file (naming its .partial when that
/// exists), 74 for an unreadable one, else 0.
int RunInspect(const std::string& path);

}  // namespace slung::experiments
