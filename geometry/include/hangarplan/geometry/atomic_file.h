#pragma once
// The one way the project writes a file: to a temporary file beside it, then renamed over it, so
// that a reader never sees half a file and a failed run leaves nothing behind. It lives at the bottom
// of the libraries because the voxel cache (a geometry stage) writes files too.

#include <string>

namespace hp {

// The one rule for output paths, every command and format alike (exit 4 for what cannot be written):
// a path that names a file must not end in '/' nor be a folder, and its missing parent folders are
// made; a path that names a folder (the flight formats) loses its trailing '/', and must not be the
// current folder, a root, nor an existing file. Both throw OutputError naming the path.
void prepare_output_file(const std::string& path);
std::string prepare_output_folder(const std::string& path);

// Writes a temporary file beside the path and renames it over the path, so that a reader never sees
// half a file (prepare_output_file first). A device or pipe there (/dev/null) is written into as it
// is. Throws OutputError naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

// The whole file as bytes; nothing if it cannot be opened.
bool read_file(const std::string& path, std::string& bytes);

}  // namespace hp
