#include "message_text.h"

#include <cstdio>

namespace slung::experiments {

std::string EscapeControlBytes(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool c1 = c == 0xC2 && i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xE0) == 0x80;
    if (c < 0x20 || c == 0x7F || c1) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", c1 ? static_cast<unsigned char>(text[++i]) : c);
      out += hex;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace slung::experiments
