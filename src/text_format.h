#pragma once

#include <string>

// Text for messages and command lines. FormatNumber and FormatVector (numbers
// in messages) live in the math layer's number_format.h, included here.
#include "number_format.h"

namespace slung {

/// `arg` quoted for a POSIX shell: unchanged when it holds only safe
/// characters, else in single quotes (an embedded ' becomes '\'').
inline std::string ShellQuote(const std::string& arg) {
  if (!arg.empty() && arg.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                            "0123456789_-+=./:,@%") == std::string::npos) {
    return arg;
  }
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace slung
