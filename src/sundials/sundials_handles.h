#pragma once

// Internal: unique_ptr owners for the SUNDIALS objects the integrators hold,
// and the flag check used after every SUNDIALS set-up call. Included only by
// the wrapper's .cc files (it includes SUNDIALS headers).

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

namespace slung::sundials::internal {

/// Deleter calling a SUNDIALS destroy function that takes the object itself.
template <auto kDestroy>
struct DestroyWith {
  template <typename T>
  void operator()(T* object) const {
    kDestroy(object);
  }
};

inline void FreeContext(SUNContext context) { SUNContext_Free(&context); }

using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, DestroyWith<&FreeContext>>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, DestroyWith<&N_VDestroy>>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, DestroyWith<&SUNMatDestroy>>;
using LinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, DestroyWith<&SUNLinSolFree>>;
using NonlinearSolverPtr =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, DestroyWith<&SUNNonlinSolFree>>;

inline ContextPtr MakeContext() {
  SUNContext context = nullptr;
  const int flag = SUNContext_Create(nullptr, &context);
  if (flag != 0 || context == nullptr) {
    throw std::runtime_error("SUNContext_Create failed with flag " + std::to_string(flag));
  }
  return ContextPtr(context);
}

/// A SUNDIALS *GetReturnFlagName function (returns a malloc'ed string).
using FlagNameFunction = char* (*)(long int flag);

inline std::string FlagName(FlagNameFunction name_function, int flag) {
  char* name = name_function(flag);
  std::string result = name != nullptr ? name : "UNKNOWN";
  std::free(name);
  return result;
}

/// Throws std::runtime_error naming the SUNDIALS call and flag when `flag` is
/// an error. Used for set-up calls, whose failure is a programming error.
inline void CheckFlag(int flag, const char* call, FlagNameFunction name_function) {
  if (flag < 0) {
    throw std::runtime_error(std::string("SUNDIALS call ") + call + " failed with " +
                             FlagName(name_function, flag) + " (" + std::to_string(flag) + ")");
  }
}

/// Throws when a SUNDIALS constructor returned null.
template <typename T>
T CheckNotNull(T object, const char* call) {
  if (object == nullptr) {
    throw std::runtime_error(std::string("SUNDIALS call ") + call + " returned null");
  }
  return object;
}

}  // namespace slung::sundials::internal
