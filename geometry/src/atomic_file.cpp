#include "hangarplan/geometry/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <unistd.h>

#include "hangarplan/geometry/errors.h"

namespace hp {

void prepare_output_file(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw OutputError(path, "an output path is needed");
  std::error_code ec;
  if (path.back() == '/' || fs::is_directory(path, ec)) throw OutputError(path, "is a folder: give a file name");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(path, "cannot make its folder " + parent.string() + ": " + ec.message());
  }
}

std::string prepare_output_folder(const std::string& path) {
  namespace fs = std::filesystem;
  std::string folder = path;
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  std::error_code ec;
  const fs::path normal = fs::path(folder).lexically_normal();
  const fs::path absolute = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (folder.empty() || normal == "." || normal == ".." || normal.filename() == ".." || absolute == absolute.root_path() ||
      absolute == fs::weakly_canonical(fs::current_path(ec), ec))
    throw OutputError(path, "names the current folder, a parent or a root: give a folder of its own for the flights (it is replaced whole)");
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) throw OutputError(path, "exists and is not a folder");
  return folder;
}

void write_file_atomically(const std::string& path, const std::string& content) {
  std::error_code status_error;
  const std::filesystem::file_status status = std::filesystem::status(path, status_error);
  if (!status_error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status)) {
    // A device or a pipe (/dev/null, /dev/stdout): written into as it is; a rename would replace it
    // by a file.
    std::ofstream out(path, std::ios::binary);
    out << content;
    out.flush();
    if (!out) throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
    return;
  }
  prepare_output_file(path);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw OutputError(path, "write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw OutputError(path, "cannot rename temporary file: " + ec.message());
  }
}

bool read_file(const std::string& path, std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

}  // namespace hp
