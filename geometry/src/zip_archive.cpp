#include "hangarplan/geometry/zip_archive.h"

#include <unzip.h>

#include <vector>

#include "hangarplan/geometry/mesh_import.h"

namespace hp {

std::string read_single_zip_entry(const std::string& zip_path) {
  unzFile zip = unzOpen64(zip_path.c_str());
  if (!zip) throw MeshImportError(zip_path, "not a readable .zip archive");
  struct Closer {
    unzFile z;
    ~Closer() { unzClose(z); }
  } closer{zip};
  std::string contents, name;
  int files = 0;
  for (int at = unzGoToFirstFile(zip); at == UNZ_OK; at = unzGoToNextFile(zip)) {
    unz_file_info64 info{};
    char entry[1024] = {};
    if (unzGetCurrentFileInfo64(zip, &info, entry, sizeof entry - 1, nullptr, 0, nullptr, 0) != UNZ_OK)
      throw MeshImportError(zip_path, "a damaged entry in the archive");
    const std::string this_name(entry);
    if (!this_name.empty() && this_name.back() == '/') continue;  // a folder
    if (++files > 1) throw MeshImportError(zip_path, "holds more than one file (" + name + ", " + this_name + "); unzip it and name the file");
    if (info.uncompressed_size > (std::uint64_t{8} << 30)) throw MeshImportError(zip_path, this_name + " is larger than 8 GiB unpacked");
    name = this_name;
    if (unzOpenCurrentFile(zip) != UNZ_OK) throw MeshImportError(zip_path, "cannot open " + name + " in the archive");
    contents.clear();
    std::vector<char> buffer(1 << 16);
    int got = 0;
    while ((got = unzReadCurrentFile(zip, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) contents.append(buffer.data(), static_cast<std::size_t>(got));
    const int closed = unzCloseCurrentFile(zip);
    if (got < 0 || closed != UNZ_OK) throw MeshImportError(zip_path, name + " in the archive is damaged (its checksum or data)");
  }
  if (files == 0) throw MeshImportError(zip_path, "the archive holds no file");
  return contents;
}

}  // namespace hp
