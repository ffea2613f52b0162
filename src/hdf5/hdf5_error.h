#pragma once

#include <stdexcept>
#include <string>

namespace slung {

/// Thrown when an HDF5 library call fails. The message names the operation,
/// the file or object path, and the innermost messages of the HDF5 error stack.
class Hdf5Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds an Hdf5Error message: "<what>: <HDF5 error stack summary>" and
/// clears the HDF5 error stack.
std::string Hdf5ErrorMessage(const std::string& what);

/// Turns off HDF5's automatic printing of error stacks to stderr (we report
/// errors through exceptions instead). Idempotent.
void SilenceHdf5ErrorPrinting();

}  // namespace slung
