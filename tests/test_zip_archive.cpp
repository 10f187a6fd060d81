#include <catch2/catch.hpp>

#include <zip.h>
#include <zlib.h>

#include <filesystem>
#include <string>

#include "hangarplan/geometry/cityjson.h"
#include "hangarplan/geometry/mesh_import.h"
#include "hangarplan/geometry/zip_archive.h"

// The zip reader on archives written here with minizip's own writer: an entry stored with the CRC
// and sizes we choose, so that a wrong CRC, an entry that ends early and a zip bomb are made on
// purpose; and CityJSON nested past any real file's depth.

using namespace hp;

namespace {

std::string temp_zip(const std::string& name) { return (std::filesystem::temp_directory_path() / ("hangarplan-zip-" + name + ".zip")).string(); }

// One entry: data deflated (or stored raw with the given CRC and declared size).
void write_zip(const std::string& path, const std::string& data, bool raw = false, uLong crc = 0, std::uint64_t declared = 0) {
  zipFile z = zipOpen64(path.c_str(), APPEND_STATUS_CREATE);
  REQUIRE(z);
  zip_fileinfo info{};
  REQUIRE(zipOpenNewFileInZip2_64(z, "city.json", &info, nullptr, 0, nullptr, 0, nullptr, raw ? 0 : Z_DEFLATED, raw ? 0 : Z_DEFAULT_COMPRESSION, raw ? 1 : 0,
                                  declared > 0xffffffffULL ? 1 : 0) == ZIP_OK);
  REQUIRE(zipWriteInFileInZip(z, data.data(), static_cast<unsigned>(data.size())) == ZIP_OK);
  if (raw) REQUIRE(zipCloseFileInZipRaw64(z, declared, crc) == ZIP_OK);
  else REQUIRE(zipCloseFileInZip(z) == ZIP_OK);
  REQUIRE(zipClose(z, nullptr) == ZIP_OK);
}

std::string error_of(const std::string& path) {
  try {
    read_single_zip_entry(path);
  } catch (const MeshImportError& e) {
    return e.what();
  }
  return "";
}

uLong crc_of(const std::string& s) { return crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(s.data()), static_cast<uInt>(s.size())); }

}  // namespace

TEST_CASE("a zip entry is read whole and checked: its CRC-32, its size, its packing ratio", "[zip][errors]") {
  const std::string text = R"({"type": "CityJSON", "version": "2.0", "CityObjects": {}, "vertices": []})";
  const std::string good = temp_zip("good"), stored = temp_zip("stored");
  write_zip(good, text);
  CHECK(read_single_zip_entry(good) == text);
  write_zip(stored, text, true, crc_of(text), text.size());
  CHECK(read_single_zip_entry(stored) == text);
  // Stored with a CRC that is not its data's.
  const std::string bad_crc = temp_zip("bad-crc");
  write_zip(bad_crc, text, true, crc_of(text) ^ 1u, text.size());
  CHECK_THAT(error_of(bad_crc), Catch::Contains("city.json") && Catch::Contains("CRC-32"));
  // Declaring more than it holds: ends early (with the CRC of what it holds).
  const std::string short_entry = temp_zip("short");
  write_zip(short_entry, text, true, crc_of(text), text.size() + 100);
  CHECK_THAT(error_of(short_entry), Catch::Contains("ends early") || Catch::Contains("damaged"));
  // 40 MiB of spaces pack to some 40 KiB: more than 100 times, refused before unpacking.
  const std::string bomb = temp_zip("bomb");
  write_zip(bomb, std::string(40u << 20, ' '));
  CHECK_THAT(error_of(bomb), Catch::Contains("more than 100 times"));
  for (const std::string& f : {good, stored, bad_crc, short_entry, bomb}) std::filesystem::remove(f);
}

TEST_CASE("CityJSON nested deeper than any real file is refused before it is parsed", "[cityjson][errors]") {
  const std::string deep = R"({"type": "CityJSON", "version": "2.0", "CityObjects": {"a": {"type": "Building", "attributes": {"x": )" +
                           std::string(100000, '[') + std::string(100000, ']') + "}}}, \"vertices\": []}";
  try {
    read_cityjson(deep, "deep.city.json");
    FAIL("accepted");
  } catch (const MeshImportError& e) {
    CHECK_THAT(e.what(), Catch::Contains("deep.city.json") && Catch::Contains("nested deeper than 256"));
  }
  // Brackets inside strings do not count.
  const std::string quoted = R"({"type": "CityJSON", "version": "2.0", "CityObjects": {"a": {"type": "Building", "attributes": {"x": ")" +
                             std::string(1000, '[') + "\\\"" + R"("}}}, "vertices": []})";
  CHECK_NOTHROW(read_cityjson(quoted, "quoted.city.json"));
}
