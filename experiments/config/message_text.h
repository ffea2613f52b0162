#pragma once

#include <string>

namespace slung::experiments {

/// `text` with every control byte (C0, DEL, and C1 as UTF-8 0xC2 0x80..0x9F)
/// written as \xNN, so that a key or value that arrived through a TOML \u
/// escape never reaches a terminal raw. Idempotent: its output has no control
/// byte.
std::string EscapeControlBytes(const std::string& text);

}  // namespace slung::experiments
