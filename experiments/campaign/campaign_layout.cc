#include "campaign_layout.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hdf5_reader.h"

namespace slung::experiments::campaign {

std::string RunName(std::int64_t run) {
  char name[32];
  std::snprintf(name, sizeof(name), "%05lld", static_cast<long long>(run));
  return name;
}

std::string Layout::Stem(std::int64_t run) const { return Runs() + "/" + RunName(run); }

bool ReadFile(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  *text = s.str();
  return true;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

RunStatus ReadRunStatus(const Layout& layout, std::int64_t run) {
  RunStatus s;
  std::error_code ec;
  std::string problems;
  if (ReadFile(layout.Invalid(run), &problems)) {
    s.state = RunStatus::State::kInvalid;
    while (!problems.empty() && problems.back() == '\n') problems.pop_back();
    for (char& c : problems) c = c == '\n' ? ';' : c;
    s.text = "invalid: " + problems;
    return s;
  }
  if (!std::filesystem::exists(layout.H5(run), ec)) {
    s.text = "missing";
    return s;
  }
  try {
    const auto status = Hdf5Reader(layout.H5(run)).Attribute("/", "status");
    s.text = status.value_or("unclosed");
    if (s.text == "ok") {
      s.state = RunStatus::State::kOk;
    } else if (s.text.rfind("failed", 0) == 0) {
      s.state = RunStatus::State::kFailed;
    }
  } catch (const std::exception& e) {
    s.text = std::string("unreadable: ") + e.what();
  }
  return s;
}

}  // namespace slung::experiments::campaign
