#include "test_hold.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <stdexcept>

namespace slung::experiments {

TestHold TestHold::FromEnvironment() {
  TestHold hold;
  const char* env = std::getenv("SLUNG_TEST_HOLD");
  if (env == nullptr || *env == '\0') return hold;
  const std::string text = env;
  const std::size_t colon = text.find(':');
  char* end = nullptr;
  const double t = colon == std::string::npos ? NAN : std::strtod(text.c_str(), &end);
  if (colon == std::string::npos || end != text.c_str() + colon || !std::isfinite(t) || t < 0.0 ||
      colon + 1 == text.size()) {
    throw std::invalid_argument("SLUNG_TEST_HOLD = '" + text +
                                "' is not 'T:PATH' (a simulated time >= 0 s and a file); unset it: it is "
                                "for tests only");
  }
  hold.armed_ = true;
  hold.time_s_ = t;
  hold.path_ = text.substr(colon + 1);
  return hold;
}

bool TestHold::Hold(const std::string& out, const std::atomic<bool>* stop, std::ostream* progress) {
  // Written under a private name and linked: PATH appears with its content,
  // and link() fails with EEXIST when another run holds PATH.
  const std::string released = path_ + ".released";
  struct stat st {};
  if (::stat(released.c_str(), &st) == 0) return false;
  const std::string mine = path_ + "." + std::to_string(::getpid());
  const int fd = ::open(mine.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const std::string line = std::to_string(::getpid()) + " " + out + "\n";
  const bool written = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  ::close(fd);
  const bool held = written && ::link(mine.c_str(), path_.c_str()) == 0;
  ::unlink(mine.c_str());
  if (!held) return false;
  bool acknowledged = false;
  const std::time_t give_up = std::time(nullptr) + 300;
  while (::stat(path_.c_str(), &st) == 0 && std::time(nullptr) < give_up) {
    if (!acknowledged && stop != nullptr && stop->load()) {
      acknowledged = true;
      if (progress != nullptr) *progress << "slung: test hold: stop requested" << std::endl;
    }
    const timespec millisecond{0, 1000000};
    ::nanosleep(&millisecond, nullptr);  // a signal cuts it short: the loop looks again
  }
  const int fd_released = ::open(released.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_released >= 0) ::close(fd_released);
  return true;
}

}  // namespace slung::experiments
