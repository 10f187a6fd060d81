#pragma once
// hangarbench --cityjson FILE: the CityJSON import's figures, medians over repeated runs: the file as
// it is, and a copy tiled --tiles times over (each copy shifted beside the last, so that a 1.5 MB file
// becomes a city of 100 MB and more) written to a temporary file and imported the same way. Triangles,
// seconds, MB/s and the peak memory of the process. Prints JSON.

#include <ostream>
#include <string>

namespace hp {

int run_cityjson_benchmark(const std::string& file, int tiles, int repeats, std::ostream& out);

}  // namespace hp
