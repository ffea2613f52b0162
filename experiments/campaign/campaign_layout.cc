#include "campaign_layout.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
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

bool ReadFile(const std::string& path, std::string* text, bool allow_fifo, std::size_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  const bool fifo = ::fstat(fd, &st) == 0 && S_ISFIFO(st.st_mode);
  if (!(S_ISREG(st.st_mode) || (fifo && allow_fifo)) || (fifo && ::fcntl(fd, F_SETFL, O_RDONLY) != 0)) {
    ::close(fd);
    return false;
  }
  std::string out;
  char buffer[65536];
  bool ok = true;
  while (out.size() < max_bytes) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = n == 0;
      break;
    }
    out.append(buffer, std::min(static_cast<std::size_t>(n), max_bytes - out.size()));
  }
  ::close(fd);
  if (ok) *text = std::move(out);
  return ok;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int error = fd < 0 ? errno : 0;
  for (std::size_t done = 0; error == 0 && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) error = n < 0 ? errno : ENOSPC;
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (fd >= 0 && ::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());  // no 0-byte or cut .tmp is left behind
    throw CampaignIoError("cannot write '" + path + "': " + std::strerror(error) + " (errno " +
                          std::to_string(error) + ")");
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

DirectoryLock::Result DirectoryLock::Acquire(const Layout& layout, std::string* holder) {
  const int fd = ::open(layout.Lock().c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) {
    *holder = "cannot open '" + layout.Lock() + "': " + std::strerror(errno);
    return Result::kError;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char text[256] = {0};
    const ssize_t n = ::pread(fd, text, sizeof(text) - 1, 0);
    ::close(fd);
    std::string named(text, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!named.empty() && (named.back() == '\n' || named.back() == '\0')) named.pop_back();
    if (error != EWOULDBLOCK) {
      *holder = "cannot lock '" + layout.Lock() + "': " + std::strerror(error);
      return Result::kError;
    }
    *holder = named.empty() ? std::string("another process") : named;
    return Result::kBusy;
  }
  char host[256] = "?";
  ::gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char since[64] = "";
  std::strftime(since, sizeof(since), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  const std::string text = "pid " + std::to_string(::getpid()) + " on " + host + " since " + since + "\n";
  // Without its note the lock still holds; a second driver then names "another process".
  [[maybe_unused]] const bool noted =
      ::ftruncate(fd, 0) == 0 && ::pwrite(fd, text.data(), text.size(), 0) == static_cast<ssize_t>(text.size());
  fd_ = fd;
  return Result::kTaken;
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
  if (!std::filesystem::is_regular_file(std::filesystem::status(layout.H5(run), ec))) {
    s.text = "not a regular file: " + layout.H5(run);  // reading a FIFO would block
    return s;
  }
  try {
    const Hdf5Reader reader(layout.H5(run));
    s.text = reader.Attribute("/", "status").value_or("unclosed");
    RunStatus::State state = RunStatus::State::kMissing;
    if (s.text == "ok") {
      state = RunStatus::State::kOk;
    } else if (s.text.rfind("failed", 0) == 0 && s.text.rfind("failed: I/O error", 0) != 0) {
      state = RunStatus::State::kFailed;  // an I/O failure is not a result: it stays missing
    }
    // A result must be readable: every object header, and the /summary values.
    for (const auto& object : reader.ListObjects()) {
      if (!object.is_dataset) continue;
      reader.Shape(object.path);
      if (object.path.rfind("/summary/", 0) == 0) reader.ReadDoubles(object.path);
    }
    s.state = state;
  } catch (const std::exception& e) {
    s.state = RunStatus::State::kMissing;
    s.text = std::string("unreadable: ") + e.what();
  }
  return s;
}

}  // namespace slung::experiments::campaign
