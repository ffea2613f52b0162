#pragma once

#include <cxxabi.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <utility>

namespace slung {

/// The demangled name of `type`, for messages.
inline std::string TypeName(const std::type_info& type) {
  int status = 0;
  char* demangled = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string name = status == 0 && demangled != nullptr ? demangled : type.name();
  std::free(demangled);
  return name;
}

/// A copyable value of any type, held by pointer: what a Context keeps for
/// each abstract (typed) state of a leaf system. Clone() gives a deep copy,
/// which is how a discrete update starts from the current value.
class AbstractValue {
 public:
  virtual ~AbstractValue() = default;
  virtual std::unique_ptr<AbstractValue> Clone() const = 0;
  virtual const std::type_info& type() const = 0;

  /// The held value as a T; throws std::logic_error naming both types when it
  /// holds another type.
  template <typename T>
  const T& get() const;
  template <typename T>
  T& get_mutable();
};

template <typename T>
class Value final : public AbstractValue {
 public:
  explicit Value(T value) : value_(std::move(value)) {}
  std::unique_ptr<AbstractValue> Clone() const override { return std::make_unique<Value<T>>(value_); }
  const std::type_info& type() const override { return typeid(T); }
  const T& get() const { return value_; }
  T& get_mutable() { return value_; }

 private:
  T value_;
};

template <typename T>
const T& AbstractValue::get() const {
  if (const auto* typed = dynamic_cast<const Value<T>*>(this)) return typed->get();
  throw std::logic_error("abstract value holds a " + TypeName(type()) + ", asked for a " + TypeName(typeid(T)) +
                         "; use the AbstractStateIndex its system declared");
}

template <typename T>
T& AbstractValue::get_mutable() {
  return const_cast<T&>(static_cast<const AbstractValue*>(this)->get<T>());
}

/// Index of an abstract state of a leaf system, typed by what it holds, as
/// returned by LeafSystem::DeclareAbstractState<T>. Converts to int.
template <typename T>
class AbstractStateIndex {
 public:
  constexpr explicit AbstractStateIndex(int value = -1) : value_(value) {}
  constexpr operator int() const { return value_; }  // NOLINT(runtime/explicit)
  constexpr bool is_valid() const { return value_ >= 0; }

 private:
  int value_;
};

}  // namespace slung
