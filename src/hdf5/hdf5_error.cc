#include "hdf5_error.h"

#include <hdf5.h>

namespace slung {

namespace {

herr_t CollectMessage(unsigned /*n*/, const H5E_error2_t* error, void* data) {
  auto* out = static_cast<std::string*>(data);
  if (error->desc != nullptr && error->desc[0] != '\0') {
    if (!out->empty()) *out += "; ";
    *out += error->desc;
  }
  return 0;
}

}  // namespace

std::string Hdf5ErrorMessage(const std::string& what) {
  std::string stack;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, CollectMessage, &stack);
  H5Eclear2(H5E_DEFAULT);
  return stack.empty() ? what : what + ": " + stack;
}

void SilenceHdf5ErrorPrinting() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace slung
