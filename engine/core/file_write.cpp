#include "engine/core/file_write.h"

#include <cerrno>
#include <cstdio>
#include <system_error>

#include "engine/core/error.h"

namespace hallway {

std::filesystem::path TemporaryFileFor(const std::filesystem::path& file) {
  std::filesystem::path tmp = file;
  tmp += ".tmp";
  return tmp;
}

void WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes) {
  const std::filesystem::path tmp = TemporaryFileFor(file);
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) ThrowOutputError(file, "cannot write: a folder of that name is in the way");
  errno = 0;
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) ThrowOutputError(file, "cannot write: " + LastOsReason());
  errno = 0;
  bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  ok = std::fflush(f) == 0 && ok;
  int error = errno;
  if (std::fclose(f) != 0 && ok) ok = false, error = errno;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    errno = error;
    ThrowOutputError(file, "cannot write: " + LastOsReason());
  }
  errno = 0;
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    error = errno;
    std::filesystem::remove(tmp, ec);
    errno = error;
    ThrowOutputError(file, "cannot write: " + LastOsReason());
  }
}

}  // namespace hallway
