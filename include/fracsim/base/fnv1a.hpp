#pragma once
// FNV-1a, the 64-bit Fowler-Noll-Vo hash: the checksums of checkpoints and the fingerprints of
// decks. Not cryptographic; it catches damage and changes, not forgeries.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace fracsim {

/// A running 64-bit FNV-1a hash of the bytes given to it.
class Fnv1a {
public:
  /// Adds `size` bytes at `data`.
  void addBytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= kPrime;
    }
  }

  /// Adds `count` numbers at `values`, each as its little-endian bytes (the same hash on every
  /// machine).
  template <class T> void addValues(const T* values, std::size_t count) {
    static_assert(std::is_arithmetic_v<T> && (sizeof(T) == 1 || sizeof(T) == 8),
                  "bytes or numbers of 8 bytes");
    if constexpr (sizeof(T) == 1) {
      addBytes(values, count);
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, values + i, 8);
        for (int b = 0; b < 8; ++b) {
          const auto byte = static_cast<unsigned char>(bits >> (8 * b));
          addBytes(&byte, 1);
        }
      }
    }
  }

  /// Adds the characters of `text`.
  void addText(const std::string& text) { addBytes(text.data(), text.size()); }

  /// The hash of everything added so far.
  std::uint64_t value() const { return hash_; }

private:
  static constexpr std::uint64_t kOffsetBasis = 14695981039346656037ULL;
  static constexpr std::uint64_t kPrime = 1099511628211ULL;
  std::uint64_t hash_ = kOffsetBasis;
};

} // namespace fracsim
