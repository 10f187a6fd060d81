#include "table.h"

#include <algorithm>
#include <cstdio>

namespace hp {

std::string Table::markdown() const {
  std::vector<std::size_t> width(header_.size(), 3);
  auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t k = 0; k < row.size() && k < width.size(); ++k) width[k] = std::max(width[k], row[k].size());
  };
  measure(header_);
  for (const auto& r : rows_) measure(r);
  auto line = [&](const std::vector<std::string>& row) {
    std::string s = "|";
    for (std::size_t k = 0; k < width.size(); ++k) {
      const std::string cell = k < row.size() ? row[k] : "";
      s += " " + cell + std::string(width[k] - cell.size(), ' ') + " |";
    }
    return s + "\n";
  };
  std::string out = line(header_) + "|";
  for (std::size_t w : width) out += std::string(w + 2, '-') + "|";
  out += "\n";
  for (const auto& r : rows_) out += line(r);
  return out;
}

}  // namespace hp
