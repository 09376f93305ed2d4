#include "output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace primseg::cli {

namespace fs = std::filesystem;

std::optional<std::string> writeFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string temporaryPath = path + ".tmp";
  std::FILE* file = std::fopen(temporaryPath.c_str(), "wb");
  if (file == nullptr) {
    return "cannot write '" + path + "': " + std::strerror(errno);
  }
  const size_t written = bytes.empty() ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file);
  const int writeErrno = errno;
  const bool flushed = std::fflush(file) == 0;
  const bool closed = std::fclose(file) == 0;
  if (written != bytes.size() || !flushed || !closed) {
    std::remove(temporaryPath.c_str());
    return "cannot write '" + path + "': " + std::strerror(writeErrno ? writeErrno : EIO);
  }
  if (std::rename(temporaryPath.c_str(), path.c_str()) != 0) {
    const int renameErrno = errno;
    std::remove(temporaryPath.c_str());
    return "cannot write '" + path + "': " + std::strerror(renameErrno);
  }
  return std::nullopt;
}

std::optional<std::string> checkOutputPath(const std::string& outputPath) {
  std::error_code error;
  if (fs::is_directory(fs::path(outputPath), error)) {
    return "cannot write '" + outputPath + "': it is a directory";
  }
  fs::path directory = fs::path(outputPath).parent_path();
  if (directory.empty()) directory = ".";
  if (!fs::is_directory(directory, error)) {
    return "cannot write '" + outputPath + "': directory '" + directory.string() +
           "' does not exist";
  }
  return std::nullopt;
}

bool isSameFile(const std::string& first, const std::string& second) {
  std::error_code error;
  if (fs::exists(first, error) && fs::exists(second, error)) {
    const bool same = fs::equivalent(first, second, error);
    if (!error) return same;
  }
  const fs::path firstResolved = fs::weakly_canonical(first, error);
  if (error) return first == second;
  const fs::path secondResolved = fs::weakly_canonical(second, error);
  if (error) return first == second;
  return firstResolved == secondResolved;
}

}  // namespace primseg::cli
