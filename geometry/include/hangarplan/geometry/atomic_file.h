#pragma once
// The one way the project writes a file: to a temporary file beside it, then renamed over it, so
// that a reader never sees half a file and a failed run leaves nothing behind. It lives at the bottom
// of the libraries because the voxel cache (a geometry stage) writes files too.

#include <string>

namespace hp {

// Writes a temporary file beside the path and renames it over the path, so that a reader never sees
// half a file. A device or pipe there (/dev/null) is written into as it is; a folder there is an
// error. Throws OutputError naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// The whole file as bytes; nothing if it cannot be opened.
bool read_file(const std::string& path, std::string& bytes);

}  // namespace hp
