#include "hangarplan/geometry/zip_archive.h"

#include <unzip.h>
#include <zlib.h>

#include <algorithm>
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
    name = this_name;
    // Bounded before anything is unpacked: what the entry says it unpacks to, against a limit and
    // against its compressed size (a city's CityJSON packs some 5 to 20 times; deflate at most ~1 000).
    const std::uint64_t declared = info.uncompressed_size;
    if (declared > (std::uint64_t{8} << 30)) throw MeshImportError(zip_path, name + " is larger than 8 GiB unpacked");
    if (declared > kMaxZipRatio * info.compressed_size + (std::uint64_t{16} << 20))
      throw MeshImportError(zip_path, name + " would unpack to " + std::to_string(declared >> 20) + " MiB from " + std::to_string(info.compressed_size >> 10) +
                                          " KiB, more than " + std::to_string(kMaxZipRatio) + " times: not read (a zip bomb, or damaged)");
    if (unzOpenCurrentFile(zip) != UNZ_OK) throw MeshImportError(zip_path, "cannot open " + name + " in the archive");
    contents.clear();
    contents.reserve(static_cast<std::size_t>(declared));
    std::vector<char> buffer(1 << 16);
    int got = 0;
    while ((got = unzReadCurrentFile(zip, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0) {
      contents.append(buffer.data(), static_cast<std::size_t>(got));
      if (contents.size() > declared) throw MeshImportError(zip_path, name + " unpacks to more than the " + std::to_string(declared) + " bytes it declares");
    }
    const int closed = unzCloseCurrentFile(zip);
    if (closed == UNZ_CRCERROR) throw MeshImportError(zip_path, name + " in the archive is damaged: its CRC-32 does not match its data");
    if (got < 0 || closed != UNZ_OK) throw MeshImportError(zip_path, name + " in the archive is damaged (its data)");
    // Checked here whatever minizip did: an entry that ends early, or whose CRC-32 is not its data's.
    if (contents.size() != declared)
      throw MeshImportError(zip_path, name + " ends early: " + std::to_string(contents.size()) + " of the " + std::to_string(declared) + " bytes it declares");
    uLong crc = crc32(0L, Z_NULL, 0);
    for (std::size_t at = 0; at < contents.size(); at += 1u << 30)
      crc = crc32(crc, reinterpret_cast<const Bytef*>(contents.data() + at), static_cast<uInt>(std::min<std::size_t>(contents.size() - at, 1u << 30)));
    if (crc != info.crc) throw MeshImportError(zip_path, name + " in the archive is damaged: its CRC-32 does not match its data");
  }
  if (files == 0) throw MeshImportError(zip_path, "the archive holds no file");
  return contents;
}

}  // namespace hp
