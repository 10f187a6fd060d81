#pragma once
// The one file inside a .zip (cities publish CityJSON zipped: Den Haag's tiles), read with minizip.

#include <cstdint>
#include <string>

namespace hp {

// An entry that says it unpacks to more than this many times its compressed size (and more than
// 16 MiB) is not unpacked.
inline constexpr std::uint64_t kMaxZipRatio = 100;

// The contents of the archive's only file (folders aside). Throws MeshImportError naming the archive
// when it cannot be opened, holds no file or more than one, would unpack to more than 8 GiB or
// kMaxZipRatio times its size, or its entry is damaged: unpacks to more or less than it declares, or
// its CRC-32 is not its data's (always checked).
std::string read_single_zip_entry(const std::string& zip_path);

}  // namespace hp
