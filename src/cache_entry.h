#pragma once

#include <cstdint>
#include <string>

namespace slung {

class Context;
class LeafSystem;

/// Index of a discrete state group of a leaf system, as returned by
/// LeafSystem::DeclareDiscreteState. Converts to int so it can index a
/// DiscreteValues or Context::get_discrete_state directly.
class DiscreteStateIndex {
 public:
  constexpr explicit DiscreteStateIndex(int value = -1) : value_(value) {}
  constexpr operator int() const { return value_; }  // NOLINT(runtime/explicit)
  constexpr bool is_valid() const { return value_ >= 0; }

 private:
  int value_;
};

/// The value a Context holds for one cache entry of its system. `version` is
/// the context version the value was computed at (never equal for scratch).
struct AbstractCacheValue {
  virtual ~AbstractCacheValue() = default;
  std::uint64_t version = ~std::uint64_t{0};
};

template <typename T>
struct CacheValue final : AbstractCacheValue {
  explicit CacheValue(T initial) : value(std::move(initial)) {}
  T value;
};

/// A typed handle to a per-context value declared by a LeafSystem
/// (LeafSystem::DeclareCacheEntry or DeclareScratchEntry). Handles are kept as
/// members of the declaring system; the value itself lives in each Context, is
/// allocated on first use and then reused, so evaluating it never allocates
/// unless T's own calc does.
///
/// A cache entry is computed by its calc on the first Eval after any change of
/// the context tree (its prerequisites are the whole context: time, state,
/// parameters, inputs) and returned as is until the next change. A scratch
/// entry is a workspace that is never invalidated; the system must fully
/// overwrite what it reads from it.
template <typename T>
class CacheEntry {
 public:
  /// An empty handle; using it throws until a declared handle is assigned.
  CacheEntry() = default;

  /// The cached value in `context`, recomputed when the context changed since
  /// the last evaluation. Throws std::logic_error for an empty handle, a
  /// context of another system, or a scratch entry.
  const T& Eval(const Context& context) const;
  /// The workspace of a scratch entry in `context` (never invalidated).
  T& GetMutableScratch(const Context& context) const;

  bool is_valid() const { return system_ != nullptr; }
  int index() const { return index_; }

 private:
  friend class LeafSystem;
  CacheEntry(const LeafSystem* system, int index) : system_(system), index_(index) {}

  const LeafSystem* system_ = nullptr;
  int index_ = -1;
};

}  // namespace slung
