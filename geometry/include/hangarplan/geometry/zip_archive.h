#pragma once
// The one file inside a .zip (cities publish CityJSON zipped: Den Haag's tiles), read with minizip.

#include <string>

namespace hp {

// The contents of the archive's only file (folders aside). Throws MeshImportError naming the archive
// when it cannot be opened, holds no file or more than one, or its entry is damaged.
std::string read_single_zip_entry(const std::string& zip_path);

}  // namespace hp
