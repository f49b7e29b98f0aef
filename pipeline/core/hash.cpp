#include "pipeline/core/hash.h"

#include <xxhash.h>

#include <cstdio>
#include <fstream>
#include <vector>

#include "pipeline/core/error.h"
#include "pipeline/core/regular_file.h"

namespace aff {

struct Hasher::State {
  XXH3_state_t* xxh = XXH3_createState();
  ~State() { XXH3_freeState(xxh); }
};

Hasher::Hasher() : state_(std::make_unique<State>()) { XXH3_128bits_reset(state_->xxh); }
Hasher::~Hasher() = default;
Hasher::Hasher(Hasher&&) noexcept = default;
Hasher& Hasher::operator=(Hasher&&) noexcept = default;

Hasher& Hasher::bytes(const void* data, std::size_t size) {
  const std::uint64_t n = size;
  XXH3_128bits_update(state_->xxh, &n, sizeof n);
  XXH3_128bits_update(state_->xxh, data, size);
  return *this;
}

Hasher& Hasher::text(std::string_view s) { return bytes(s.data(), s.size()); }

Hasher& Hasher::u64(std::uint64_t v) { return bytes(&v, sizeof v); }

Hasher& Hasher::file(const std::filesystem::path& path) {
  regularFileSize(path);  // names a folder, a FIFO or a device instead of blocking on it or hashing forever
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open file for hashing");
  std::vector<char> buffer(1 << 20);
  std::uint64_t total = 0;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    XXH3_128bits_update(state_->xxh, buffer.data(), got);
    total += got;
  }
  if (in.bad()) throw Error(path.string() + ": read error while hashing");
  return u64(total);
}

std::string Hasher::hex() const {
  const XXH128_hash_t h = XXH3_128bits_digest(state_->xxh);
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return out;
}

std::string hashFile(const std::filesystem::path& path) { return Hasher().file(path).hex(); }

std::string hashText(std::string_view text) { return Hasher().text(text).hex(); }

std::uint64_t deriveSeed(std::uint64_t seed, std::string_view name) {
  return std::stoull(Hasher().u64(seed).text(name).hex().substr(0, 16), nullptr, 16);
}

}  // namespace aff
