#include "hdf5_file.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "hdf5_attributes.h"

#ifndef SLUNG_VERSION
#error "SLUNG_VERSION must be defined by the build"
#endif
#ifndef SLUNG_GIT_SHA
#error "SLUNG_GIT_SHA must be defined by the build"
#endif
#ifndef SLUNG_GIT_DIRTY
#error "SLUNG_GIT_DIRTY must be defined by the build"
#endif

namespace slung {

namespace {

constexpr std::size_t kNameMax = 255;  // NAME_MAX on Linux file systems.
const char kPartialSuffix[] = ".partial";

std::string HexHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buffer[17];
  std::snprintf(buffer, sizeof(buffer), "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string Errno(int error_number) {
  return std::string(std::strerror(error_number)) + " (errno " + std::to_string(error_number) + ")";
}

}  // namespace

std::string Hdf5File::PartialPathFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name = p.filename().string();
  if (name.size() + sizeof(kPartialSuffix) - 1 <= kNameMax) return path + kPartialSuffix;
  const std::string short_name = name.substr(0, 200) + "~" + HexHash(name) + kPartialSuffix;
  return (p.parent_path() / short_name).string();
}

std::string Hdf5File::NonRegularKind(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

Hdf5File::Hdf5File(std::string path, bool overwrite)
    : path_(std::move(path)), partial_path_(PartialPathFor(path_)) {
  if (path_.empty()) {
    throw std::invalid_argument("Hdf5File: the output path is empty; pass a file name like run.h5");
  }
  SilenceHdf5ErrorPrinting();
  for (const std::string& p : {path_, partial_path_}) {
    const std::string kind = NonRegularKind(p);
    if (!kind.empty()) {
      throw std::invalid_argument("Hdf5File: output '" + p + "' is " + kind +
                                  "; only a regular file is ever replaced: choose another name");
    }
  }
  if (!overwrite) {
    for (const std::string& p : {path_, partial_path_}) {
      std::error_code ec;
      if (std::filesystem::exists(p, ec)) {
        throw std::invalid_argument("Hdf5File: output '" + p +
                                    "' already exists; choose another name or allow overwriting");
      }
    }
  }
  OpenLocked(overwrite);
  SetAttribute("slung_version", std::string(SLUNG_VERSION));
  SetAttribute("git_sha", std::string(SLUNG_GIT_SHA));
  SetAttribute("git_dirty", static_cast<std::int64_t>(SLUNG_GIT_DIRTY));
  // A valid (tiny) file on disk from the start: what a later failure salvages.
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) ThrowWriteError("H5Fflush(" + partial_path_ + ")", errno);
  last_flush_ = std::chrono::steady_clock::now();
}

// Creates (O_EXCL without overwrite) and locks the .partial before HDF5
// truncates it, so a second writer is refused before it destroys anything.
void Hdf5File::OpenLocked(bool overwrite) {
  const int flags = O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | (overwrite ? 0 : O_EXCL);
  lock_fd_ = ::open(partial_path_.c_str(), flags, 0644);
  if (lock_fd_ < 0) {
    const int e = errno;
    if (e == EEXIST) {
      throw std::invalid_argument("Hdf5File: output '" + partial_path_ +
                                  "' already exists; choose another name or allow overwriting");
    }
    throw Hdf5Error("cannot create HDF5 file '" + partial_path_ + "': " + Errno(e));
  }
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw Hdf5FileBusy("output '" + partial_path_ +
                       "' is being written by another slung run; wait for it or choose another --out");
  }
  struct stat locked {}, named {};
  if (::fstat(lock_fd_, &locked) != 0 || ::stat(partial_path_.c_str(), &named) != 0 ||
      locked.st_ino != named.st_ino || locked.st_dev != named.st_dev) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw Hdf5FileBusy("output '" + partial_path_ +
                       "' was renamed by another slung run while it was opened; try again");
  }
  // Our flock is the lock; HDF5's own (on a second descriptor) would conflict with it.
  Hdf5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate(file access)");
  CheckHdf5(H5Pset_file_locking(fapl.get(), false, true), "H5Pset_file_locking");
  file_ = Hdf5Handle(H5Fcreate(partial_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()),
                     H5Fclose, "cannot create HDF5 file '" + partial_path_ + "'");
}

Hdf5File::~Hdf5File() {
  if (file_ && !write_error_.empty()) Abandon();
  if (file_) {
    // Keep what was logged readable in the .partial file.
    for (auto& s : series_) {
      try {
        s->Close();
      } catch (const std::exception&) {
        // Destructors must not throw; the .partial file is reported as incomplete anyway.
      }
    }
    file_.reset();
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void Hdf5File::RecordWriteError(const std::string& what, int error_number) {
  constexpr std::size_t kMaxDetail = 300;
  const std::string detail = what.size() > kMaxDetail ? what.substr(0, kMaxDetail) + " ..." : what;
  const std::string message = "cannot write '" + partial_path_ + "': " +
                              (error_number != 0 ? Errno(error_number) : "HDF5 error") + " [" +
                              detail + "]";
  if (write_error_.empty()) write_error_ = message;
}

void Hdf5File::ThrowWriteError(const std::string& what, int error_number) {
  RecordWriteError(Hdf5ErrorMessage(what), error_number);
  throw Hdf5Error(write_error_);
}

// Refuses a write of about `raw_bytes` (plus room for metadata) that the
// file-size limit or the free disk space could not take: a write that fails
// half-way can leave HDF5 structures pointing past the end of the file.
void Hdf5File::Preflight(std::size_t raw_bytes) {
  constexpr std::uint64_t kMetadataMargin = 64 * 1024;
  struct stat st {};
  if (::fstat(lock_fd_, &st) != 0) return;
  haddr_t eoa = 0;
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  const std::uint64_t end = H5Fget_eoa(file_.get(), &eoa) >= 0 ? std::max<std::uint64_t>(size, eoa) : size;
  // Rows written since the last flush may still sit in HDF5's chunk cache.
  // Shuffle + deflate never grow a chunk by more than a few bytes per 1 KiB.
  const std::uint64_t raw = raw_bytes + unflushed_raw_bytes_;
  const std::uint64_t needed = end - size + raw + raw / 16 + kMetadataMargin;
  rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size + needed > limit.rlim_cur) {
    RecordWriteError("the file-size limit (ulimit -f) is " + std::to_string(limit.rlim_cur) +
                         " bytes; the file has " + std::to_string(size) + " and needs about " +
                         std::to_string(needed) + " more",
                     EFBIG);
    throw Hdf5Error(write_error_);
  }
  struct statvfs fs {};
  if (::fstatvfs(lock_fd_, &fs) == 0) {
    const std::uint64_t free = static_cast<std::uint64_t>(fs.f_bavail) * fs.f_frsize;
    if (needed > free) {
      RecordWriteError("the file system has " + std::to_string(free) + " bytes free; about " +
                           std::to_string(needed) + " are needed",
                       ENOSPC);
      throw Hdf5Error(write_error_);
    }
  }
}

void Hdf5File::CheckOpen(const std::string& what) const {
  if (!file_) throw std::logic_error("Hdf5File '" + path_ + "': " + what + " after Close()");
}

void Hdf5File::SetAttribute(const std::string& name, const std::string& value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteStringAttribute(file_.get(), name, value);
}

void Hdf5File::SetAttribute(const std::string& name, std::int64_t value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteIntAttribute(file_.get(), name, value);
}

void Hdf5File::SetAttribute(const std::string& name, double value) {
  CheckOpen("SetAttribute(" + name + ")");
  WriteDoubleAttribute(file_.get(), name, value);
}

void Hdf5File::WriteText(const std::string& dataset_path, const std::string& text) {
  CheckOpen("WriteText(" + dataset_path + ")");
  WriteStringDataset(file_.get(), dataset_path, text);
}

void Hdf5File::WriteScalar(const std::string& dataset_path, double value, const std::string& units,
                           const std::string& description) {
  CheckOpen("WriteScalar(" + dataset_path + ")");
  WriteDoubleDataset(file_.get(), dataset_path, {value}, /*scalar=*/true, units, description);
}

void Hdf5File::WriteVector(const std::string& dataset_path, const std::vector<double>& values,
                           const std::string& units, const std::string& description) {
  CheckOpen("WriteVector(" + dataset_path + ")");
  WriteDoubleDataset(file_.get(), dataset_path, values, /*scalar=*/false, units, description);
}

Hdf5TimeSeries& Hdf5File::CreateTimeSeries(const std::string& dataset_path, const SignalInfo& info,
                                           const std::string& time_path) {
  CheckOpen("CreateTimeSeries(" + dataset_path + ")");
  series_.push_back(std::make_unique<Hdf5TimeSeries>(file_.get(), dataset_path, info, time_path));
  series_.back()->set_write_guard([this](std::size_t bytes) {
    Preflight(bytes);
    unflushed_raw_bytes_ += bytes;
  });
  series_.back()->set_write_error_handler(
      [this](const std::string& what, int error_number) { RecordWriteError(what, error_number); });
  return *series_.back();
}

void Hdf5File::Flush() {
  CheckOpen("Flush");
  if (!write_error_.empty()) throw Hdf5Error(write_error_);
  Preflight(0);  // room for the metadata; each dataset checks its own rows
  errno = 0;
  try {
    for (auto& s : series_) s->Flush();
  } catch (const Hdf5Error& e) {
    ThrowWriteError(e.what(), errno);
  }
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) {
    ThrowWriteError("H5Fflush(" + partial_path_ + ")", errno);
  }
  unflushed_raw_bytes_ = 0;
  last_flush_ = std::chrono::steady_clock::now();
  ++num_flushes_;
}

void Hdf5File::MaybeFlush() {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_flush_).count() >= flush_interval_s_) Flush();
}

void Hdf5File::Close(const std::string& status) {
  if (!file_) return;
  if (!write_error_.empty()) CloseAfterWriteFailure();
  try {
    Preflight(0);
    SetAttribute("status", status);
    errno = 0;
    try {
      for (auto& s : series_) s->Close();
    } catch (const Hdf5Error& e) {
      ThrowWriteError(e.what(), errno);
    }
    if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) {
      ThrowWriteError("H5Fflush(" + partial_path_ + ")", errno);
    }
  } catch (const Hdf5Error& e) {
    if (write_error_.empty()) RecordWriteError(e.what(), errno);
    CloseAfterWriteFailure();
  }
  if (!file_.reset()) ThrowWriteError("H5Fclose(" + partial_path_ + ")", errno);
  struct stat locked {}, named {};
  if (::fstat(lock_fd_, &locked) != 0 || ::stat(partial_path_.c_str(), &named) != 0 ||
      locked.st_ino != named.st_ino || locked.st_dev != named.st_dev) {
    throw Hdf5Error("'" + partial_path_ + "' was removed or replaced by another process during " +
                    "the run; this run's data are lost");
  }
  const std::string kind = NonRegularKind(path_);
  if (!kind.empty()) {
    throw Hdf5Error("cannot replace '" + path_ + "': it is " + kind + "; the data stay in '" +
                    partial_path_ + "'");
  }
  if (std::rename(partial_path_.c_str(), path_.c_str()) != 0) {
    throw Hdf5Error("cannot rename '" + partial_path_ + "' to '" + path_ + "': " + Errno(errno));
  }
  ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace slung
