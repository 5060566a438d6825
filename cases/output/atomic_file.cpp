#include "cases/output/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rw::output {

namespace {

std::filesystem::path temp_path(const std::filesystem::path& path) {
  std::filesystem::path t = path;
  t += ".tmp";
  return t;
}

void rename_over(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(from, to, ec);
  if (ec) throw std::runtime_error(to.string() + ": cannot replace the file (" + ec.message() + ")");
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path tmp = temp_path(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(tmp.string() + ": cannot open for writing (" + std::strerror(errno) + ")");
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(tmp.string() + ": write failed (" + std::strerror(errno) + ")");
  rename_over(tmp, path);
}

void write_atomic_with(const std::filesystem::path& path, const std::function<void(const std::filesystem::path&)>& write) {
  const std::filesystem::path tmp = temp_path(path);
  write(tmp);
  rename_over(tmp, path);
}

}  // namespace rw::output
