#pragma once

#include <string>

namespace hp {

// Writes content to a temporary file beside path, then renames it over path, so that a reader never
// sees half a file and a failed run leaves nothing behind. Throws InputError on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace hp
