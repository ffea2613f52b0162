#include "toml_bounds.h"

namespace slung::experiments {

namespace {
std::string At(int line, int column, const std::string& message) {
  return std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}
}  // namespace

std::string CheckTomlBounds(const std::string& text) {
  if (text.size() > kMaxConfigBytes) {
    return At(1, 1, "the config is " + std::to_string(text.size()) + " bytes; at most " +
                        std::to_string(kMaxConfigBytes) + " are accepted");
  }
  int depth = 0, key_parts = 0, line = 1, column = 0;
  bool in_key = true;  // before '=' on a line (or after ',' / '{'): dots separate key parts
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      in_key = true;
      key_parts = 0;
      continue;
    }
    if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool multi = text.compare(i, 3, std::string(3, c)) == 0;
      const std::string close = multi ? std::string(3, c) : std::string(1, c);
      std::size_t j = i + close.size();
      while (j < text.size()) {
        if (c == '"' && text[j] == '\\') {
          j += 2;
          continue;
        }
        if (!multi && text[j] == '\n') break;
        if (text.compare(j, close.size(), close) == 0) break;
        if (text[j] == '\n') {
          ++line;
          column = 0;
        }
        ++j;
      }
      i = std::min(text.size(), j + close.size()) - 1;
      continue;
    }
    if (c == '[' || c == '{') {
      if (++depth > kMaxConfigNesting) {
        return At(line, column, "nesting deeper than " + std::to_string(kMaxConfigNesting) +
                                    " levels of [ and {; Slung configs need at most 4");
      }
      if (c == '{') {
        in_key = true;
        key_parts = 0;
      }
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    } else if (c == '=') {
      in_key = false;
    } else if (c == ',') {
      in_key = true;
      key_parts = 0;
    } else if (c == '.' && in_key) {
      if (++key_parts >= kMaxConfigNesting) {
        return At(line, column, "a key with more than " + std::to_string(kMaxConfigNesting) +
                                    " dotted parts; Slung keys have at most 3");
      }
    }
  }
  return "";
}

}  // namespace slung::experiments
