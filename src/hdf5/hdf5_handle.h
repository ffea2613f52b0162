#pragma once

#include <string>
#include <utility>

#include <hdf5.h>

#include "hdf5_error.h"

namespace slung {

/// Owns one HDF5 identifier (file, group, dataset, dataspace, datatype,
/// attribute or property list) and closes it with the matching H5?close
/// function when destroyed. Move-only.
class Hdf5Handle {
 public:
  using Closer = herr_t (*)(hid_t);

  Hdf5Handle() = default;
  /// Takes ownership of `id`; throws Hdf5Error naming `what` when id < 0
  /// (the HDF5 call that produced it failed).
  Hdf5Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
    if (id_ < 0) throw Hdf5Error(Hdf5ErrorMessage(what));
  }
  ~Hdf5Handle() { reset(); }
  Hdf5Handle(Hdf5Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;

  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }

  /// Closes the identifier now; returns false when the close call failed.
  bool reset() {
    bool ok = true;
    if (id_ >= 0 && closer_ != nullptr) ok = closer_(id_) >= 0;
    id_ = H5I_INVALID_HID;
    return ok;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// Throws Hdf5Error naming `what` when an HDF5 call returned a negative status.
inline void CheckHdf5(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Error(Hdf5ErrorMessage(what));
}

}  // namespace slung
