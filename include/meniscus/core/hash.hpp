// SPDX-License-Identifier: MIT
// FNV-1a, 64-bit (Fowler, Noll & Vo; IETF draft-eastlake-fnv): the checksum of a checkpoint and the fingerprint of
// a mesh. It is not cryptographic: it catches truncated, flipped and mixed-up bytes, not a forger.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

namespace meniscus {

class Fnv1a {
 public:
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) state_ = (state_ ^ p[i]) * prime;
  }
  template <class T>
  void add_value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    add(&v, sizeof v);
  }
  /// The size first, so that ("ab", "c") and ("a", "bc") differ.
  void add_text(std::string_view s) {
    add_value(static_cast<std::uint64_t>(s.size()));
    add(s.data(), s.size());
  }
  template <class T>
  void add_array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    add_value(static_cast<std::uint64_t>(v.size()));
    add(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t value() const { return state_; }

 private:
  static constexpr std::uint64_t prime = 0x100000001b3ULL;
  std::uint64_t state_ = 0xcbf29ce484222325ULL;  ///< the offset basis
};

}  // namespace meniscus
