// Entry points of mesh input: format from the file name, file checks, dispatch to one reader.
#include <cstdio>
#include <memory>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include <sys/stat.h>

#include "mesh_readers.h"
#include "primseg/mesh.h"

namespace primseg {
namespace {

std::string lowerCase(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

}  // namespace

Expected<MeshFormat> meshFormatFromName(const std::string& fileName) {
  const size_t nameStart = fileName.find_last_of("/\\");
  const std::string baseName =
      nameStart == std::string::npos ? fileName : fileName.substr(nameStart + 1);
  const size_t dot = baseName.find_last_of('.');
  if (dot == std::string::npos || dot + 1 == baseName.size()) {
    return Error{ErrorCode::kUnknownFormat,
                 fileName + ": no file extension; expected .stl, .obj or .off"};
  }
  const std::string extension = lowerCase(baseName.substr(dot + 1));
  if (extension == "stl") return MeshFormat::kStl;
  if (extension == "obj") return MeshFormat::kObj;
  if (extension == "off") return MeshFormat::kOff;
  return Error{ErrorCode::kUnknownFormat, fileName + ": unknown mesh format '." +
                                              baseName.substr(dot + 1) +
                                              "' (expected .stl, .obj or .off)"};
}

Expected<TriangleSoup> readMeshBytes(const uint8_t* bytes, size_t size, MeshFormat format,
                                     const std::string& nameForMessages) {
  if (bytes == nullptr || size == 0) {
    return Error{ErrorCode::kEmptyFile, nameForMessages + ": the file is empty (0 bytes)"};
  }
  switch (format) {
    case MeshFormat::kStl:
      return detail::readStl(bytes, size, nameForMessages);
    case MeshFormat::kObj:
      return detail::readObj(bytes, size, nameForMessages);
    case MeshFormat::kOff:
      return detail::readOff(bytes, size, nameForMessages);
  }
  return Error{ErrorCode::kUnknownFormat, nameForMessages + ": unknown mesh format"};
}

Expected<TriangleSoup> readMeshBytes(const uint8_t* bytes, size_t size,
                                     const std::string& nameForMessages) {
  Expected<MeshFormat> format = meshFormatFromName(nameForMessages);
  if (!format) return format.error();
  return readMeshBytes(bytes, size, format.value(), nameForMessages);
}

Expected<TriangleSoup> readMeshFile(const std::string& path) {
  // POSIX stat rather than std::filesystem: it behaves the same natively and under Emscripten.
  struct stat status;
  if (::stat(path.c_str(), &status) != 0) {
    return Error{ErrorCode::kFileNotFound, path + ": no such file"};
  }
  if (S_ISDIR(status.st_mode)) {
    return Error{ErrorCode::kNotAFile, path + ": is a directory, not a mesh file"};
  }
  if (!S_ISREG(status.st_mode)) {
    return Error{ErrorCode::kNotAFile, path + ": is not a regular file"};
  }
  Expected<MeshFormat> format = meshFormatFromName(path);
  if (!format) return format.error();
  if (status.st_size == 0) {
    return Error{ErrorCode::kEmptyFile, path + ": the file is empty (0 bytes)"};
  }

  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    return Error{ErrorCode::kFileNotFound, path + ": cannot be opened for reading"};
  }
  // Not a std::vector: zero-filling a buffer that fread overwrites costs noticeable time on
  // files of hundreds of megabytes.
  const size_t size = static_cast<size_t>(status.st_size);
  std::unique_ptr<uint8_t[]> bytes(new (std::nothrow) uint8_t[size]);
  if (!bytes) {
    std::fclose(file);
    return Error{ErrorCode::kInvalidOption,
                 path + ": not enough memory to read " + std::to_string(size) + " bytes"};
  }
  const size_t readCount = std::fread(bytes.get(), 1, size, file);
  std::fclose(file);
  if (readCount != size) {
    return Error{ErrorCode::kTruncated, path + ": could read only " + std::to_string(readCount) +
                                            " of " + std::to_string(size) + " bytes"};
  }
  return readMeshBytes(bytes.get(), size, format.value(), path);
}

}  // namespace primseg
