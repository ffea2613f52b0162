#include "callback_guard.h"

namespace slung::sundials::internal {

void CallbackGuard::RethrowIfCaught() {
  if (!exception_) return;
  std::exception_ptr exception = std::move(exception_);
  exception_ = nullptr;
  std::rethrow_exception(exception);
}

void CallbackGuard::Clear() {
  exception_ = nullptr;
  last_error_message_.clear();
  last_warning_message_.clear();
}

void CallbackGuard::ErrorHandler(int error_code, const char* module, const char* function,
                                 char* message, void* user_data) {
  auto* guard = static_cast<CallbackGuard*>(user_data);
  std::string text = std::string(module ? module : "SUNDIALS") + "::" +
                     (function ? function : "?") + ": " + (message ? message : "");
  // SUNDIALS reports warnings (CV_WARNING / ARK_WARNING = 99) through the same
  // handler; they are not errors and must not overwrite an error message.
  if (error_code > 0) {
    guard->last_warning_message_ = std::move(text);
  } else {
    guard->last_error_message_ = std::move(text);
  }
}

}  // namespace slung::sundials::internal
