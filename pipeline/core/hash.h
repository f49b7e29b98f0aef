// Content hashing for the run manifest: a stage's work is redone only when the hash of its inputs and
// options changes. XXH3-128 (libxxhash) is used: fast enough to hash multi-gigabyte ScanNet meshes and
// wide enough that accidental collisions do not matter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace aff {

/// Incremental hasher. Every update is length-prefixed so that ("ab","c") and ("a","bc") differ.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(Hasher&&) noexcept;
  Hasher& operator=(Hasher&&) noexcept;
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& bytes(const void* data, std::size_t size);
  Hasher& text(std::string_view s);
  Hasher& u64(std::uint64_t v);
  /// Hashes the file's contents (not its name or time stamps). Throws aff::Error if unreadable.
  Hasher& file(const std::filesystem::path& path);

  /// 32 lower-case hex digits.
  std::string hex() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Hash of a file's contents, as 32 hex digits.
std::string hashFile(const std::filesystem::path& path);
/// Hash of a string, as 32 hex digits.
std::string hashText(std::string_view text);

/// A seed for one item's random choices, derived from the run seed and the item's name, so that an
/// item's random numbers depend on neither the thread count nor which other items run.
std::uint64_t deriveSeed(std::uint64_t seed, std::string_view name);

}  // namespace aff
