#include "quadsteer/io/input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace quadsteer::io {

namespace fs = std::filesystem;

std::optional<std::string> read_input_file(const std::string& path, std::size_t max_bytes, std::string& error) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec) {
    error = ec == std::errc::no_such_file_or_directory ? std::strerror(ENOENT) : ec.message();
    return std::nullopt;
  }
  if (fs::is_directory(status)) {
    error = "is a directory";
    return std::nullopt;
  }
  if (!fs::is_regular_file(status)) {
    error = "is not a regular file (a device, pipe or socket cannot be read as input)";
    return std::nullopt;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    error = "is " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) + " accepted";
    return std::nullopt;
  }
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  // Read at most one byte past the limit: a file that grows while it is read is still refused.
  std::string data;
  char buf[1 << 16];
  std::size_t n;
  while (data.size() <= max_bytes && (n = std::fread(buf, 1, sizeof buf, file.get())) > 0) data.append(buf, n);
  if (std::ferror(file.get())) {
    error = std::strerror(errno);
    return std::nullopt;
  }
  if (data.size() > max_bytes) {
    error = "is more than the " + std::to_string(max_bytes) + " bytes accepted";
    return std::nullopt;
  }
  return data;
}

std::string nul_byte_problem(std::string_view text) {
  const std::size_t at = text.find('\0');
  if (at == std::string_view::npos) return "";
  return "NUL byte at offset " + std::to_string(at) + " (a text file never contains one)";
}

}  // namespace quadsteer::io
