#pragma once
// Shared by the libFuzzer targets: the input goes to a file (the parsers under test read files, as
// the CLI does), and only the documented errors may come out.

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

namespace hp::fuzz {

inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& extension) {
  const std::string path = "/tmp/hangarplan-fuzz-" + std::to_string(::getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace hp::fuzz
