#pragma once
// Plain values to bytes and back, in this machine's byte order: the cache entries (.mesh, .idx, the
// leg store) and the import child's answer on its pipe, all read back by the machine that wrote them.

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

namespace hp::bytes {

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// False (and `at` unchanged) if fewer than sizeof v bytes are left.
template <class T>
bool get(std::string_view in, std::size_t& at, T& v) {
  if (at > in.size() || in.size() - at < sizeof v) return false;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return true;
}

}  // namespace hp::bytes
