#pragma once
// A Markdown table for the terminal, and number formatting for it.

#include <string>
#include <vector>

#include "hangarplan/geometry/text_format.h"  // fixed, for the cells

namespace hp {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  std::string markdown() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace hp
