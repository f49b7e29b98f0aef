#include "pipeline/core/regular_file.h"

#include <system_error>

#include "pipeline/core/error.h"

namespace aff {

namespace fs = std::filesystem;

std::uintmax_t regularFileSize(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) throw Error(path.string() + ": cannot be read: " + ec.message());
  switch (status.type()) {
    case fs::file_type::regular:
      break;
    case fs::file_type::not_found:
      throw Error(path.string() + ": does not exist");
    case fs::file_type::directory:
      throw Error(path.string() + ": is a folder, not a file");
    case fs::file_type::fifo:
      throw Error(path.string() + ": is a FIFO (named pipe), not a regular file");
    case fs::file_type::character:
    case fs::file_type::block:
      throw Error(path.string() + ": is a device, not a regular file");
    case fs::file_type::socket:
      throw Error(path.string() + ": is a socket, not a regular file");
    default:
      throw Error(path.string() + ": is not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(path.string() + ": cannot be read: " + ec.message());
  return size;
}

}  // namespace aff
