// Hdf5File after a failed write: keep what reached the disk readable, add the
// status where it still fits, and never leave HDF5 writing to a broken file.
#include "hdf5_file.h"

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace slung {

// After a write failure: HDF5 keeps its own descriptor and would write
// (and, in 1.10, crash at exit on a failed close), so point that descriptor
// at /dev/null, then close every handle. The file on disk keeps what reached it.
void Hdf5File::Abandon() {
  if (!file_) return;
  void* handle = nullptr;
  if (H5Fget_vfd_handle(file_.get(), H5P_DEFAULT, &handle) >= 0 && handle != nullptr) {
    const int hdf5_fd = *static_cast<int*>(handle);
    const int null_fd = ::open("/dev/null", O_RDWR | O_CLOEXEC);
    if (null_fd >= 0) {
      ::dup2(null_fd, hdf5_fd);
      ::close(null_fd);
    }
  }
  for (auto& s : series_) s->Discard();
  file_.reset();
  H5Eclear2(H5E_DEFAULT);
}

// A v0 superblock (the default format) stores the end-of-file address at
// byte 40. A flush that failed part-way can leave it below objects that did
// reach the disk (HDF5 then refuses the whole file: raise it to the file's
// size) or above the file's size ("truncated file": extend it, sparsely).
void Hdf5File::RepairEndOfFile() const {
  const int fd = ::open(partial_path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  unsigned char head[48] = {};
  struct stat st {};
  if (::pread(fd, head, sizeof(head), 0) == static_cast<ssize_t>(sizeof(head)) &&
      std::memcmp(head, "\x89HDF\r\n\x1a\n", 8) == 0 && head[8] == 0 && head[13] == 8 &&
      ::fstat(fd, &st) == 0) {
    std::uint64_t eof = 0;
    for (int i = 7; i >= 0; --i) eof = (eof << 8) | head[40 + i];
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (eof < size) {
      unsigned char bytes[8];
      for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(size >> (8 * i));
      [[maybe_unused]] const ssize_t written = ::pwrite(fd, bytes, sizeof(bytes), 40);
    } else if (eof > size) {
      [[maybe_unused]] const int extended = ::ftruncate(fd, static_cast<off_t>(eof));  // sparse
    }
  }
  ::close(fd);
}

// Reopens the abandoned file to add `status` (a few hundred bytes, inside the
// margin Preflight keeps). Returns whether the file then opens cleanly with it.
bool Hdf5File::WriteStatusAfterFailure(const std::string& status) {
  RepairEndOfFile();
  Hdf5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate(file access)");
  H5Pset_file_locking(fapl.get(), false, true);
  bool ok = false;
  {
    const hid_t id = H5Fopen(partial_path_.c_str(), H5F_ACC_RDWR, fapl.get());
    if (id >= 0) {
      file_ = Hdf5Handle(id, H5Fclose, "H5Fopen");
      try {
        SetAttribute("status", status);
        ok = H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) >= 0;
      } catch (const std::exception&) {
        ok = false;
      }
      if (ok) {
        ok = file_.reset();
      } else {
        Abandon();
      }
    }
  }
  H5Eclear2(H5E_DEFAULT);
  RepairEndOfFile();
  const hid_t check = H5Fopen(partial_path_.c_str(), H5F_ACC_RDONLY, fapl.get());
  if (check < 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  const bool has_status = H5Aexists(check, "status") > 0;
  H5Fclose(check);
  H5Eclear2(H5E_DEFAULT);
  return ok && has_status;
}

// Close() after a write failure: keeps what reached the disk, adds the
// status where it still fits, renames only a file that has it, and throws.
void Hdf5File::CloseAfterWriteFailure() {
  Abandon();
  const std::string status = "failed: I/O error: " + write_error_;
  std::string where;
  if (WriteStatusAfterFailure(status) && NonRegularKind(path_).empty() &&
      std::rename(partial_path_.c_str(), path_.c_str()) == 0) {
    where = "the data written so far are in '" + path_ + "' (status: failed: I/O error)";
  } else {
    where = "the data written so far are in '" + partial_path_ + "' (no room for a status)";
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
  throw Hdf5Error(write_error_ + "; " + where);
}

}  // namespace slung
