#pragma once

#include <exception>
#include <string>
#include <utility>

namespace slung::sundials::internal {

/// Bridge between SUNDIALS' C call frames and C++ callbacks.
///
/// C++ exceptions must not unwind through SUNDIALS' C frames (undefined
/// behaviour, and SUNDIALS' memory would be left mid-step). Every C trampoline
/// runs the user callback through Invoke(), which catches any exception,
/// stores it and returns -1 (an unrecoverable callback failure, so SUNDIALS
/// returns promptly). After the SUNDIALS call returns, the integrator calls
/// RethrowIfCaught(), so the exception reaches the caller of Advance unchanged.
///
/// It also receives SUNDIALS' error and warning messages (through
/// ErrorHandler, installed with *SetErrHandlerFn) instead of letting SUNDIALS
/// print them to stderr; the last error message is kept for ErrorInfo.
class CallbackGuard {
 public:
  /// Runs `callback` (returning int); any exception becomes -1 and is stored.
  template <typename Callback>
  int Invoke(Callback&& callback) noexcept {
    if (exception_) return -1;  // Do not run more user code after a throw.
    try {
      return std::forward<Callback>(callback)();
    } catch (...) {
      exception_ = std::current_exception();
      return -1;
    }
  }

  /// Rethrows (and clears) an exception caught by Invoke, if any.
  void RethrowIfCaught();

  /// Clears the stored message and exception before a SUNDIALS call.
  void Clear();

  const std::string& last_error_message() const { return last_error_message_; }
  const std::string& last_warning_message() const { return last_warning_message_; }

  /// Matches CVErrHandlerFn and ARKErrHandlerFn; `user_data` is the guard.
  static void ErrorHandler(int error_code, const char* module, const char* function,
                           char* message, void* user_data);

 private:
  std::exception_ptr exception_;
  std::string last_error_message_;
  std::string last_warning_message_;
};

}  // namespace slung::sundials::internal
