#pragma once

#include <cstddef>
#include <string>

namespace slung::experiments {

/// Limits checked on config text before toml++ parses it: toml++ recurses
/// once per nesting level (arrays, inline tables, dotted keys) and a crafted
/// input of a few hundred kB overflows the stack.
constexpr std::size_t kMaxConfigBytes = 1 << 20;  ///< 1 MiB.
constexpr int kMaxConfigNesting = 32;             ///< brackets or key components.

/// "" when `text` is within the limits; otherwise "LINE:COLUMN: <problem and fix>".
/// The scan skips strings and comments; it over-counts dots in numbers after
/// a comma, which only matters for absurd inputs.
std::string CheckTomlBounds(const std::string& text);

}  // namespace slung::experiments
