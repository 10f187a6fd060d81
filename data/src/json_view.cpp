#include "hangarplan/data/json_view.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace hp {
namespace {

std::string type_name(const nlohmann::json& v) {
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

}  // namespace

void JsonView::fail(const std::string& what) const { throw InputError(file_, path_.empty() ? "(top level)" : path_, what); }

std::string JsonView::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool JsonView::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

JsonView JsonView::at(std::string_view key) const {
  if (!value_->is_object()) fail("expected an object, got " + type_name(*value_));
  auto f = value_->find(key);
  if (f == value_->end()) fail("missing key \"" + std::string(key) + "\"");
  return JsonView(*f, file_, child_path(key));
}

std::optional<JsonView> JsonView::find(std::string_view key) const {
  if (!value_->is_object()) fail("expected an object, got " + type_name(*value_));
  auto f = value_->find(key);
  if (f == value_->end()) return std::nullopt;
  return JsonView(*f, file_, child_path(key));
}

std::size_t JsonView::size() const {
  if (!value_->is_array()) fail("expected an array, got " + type_name(*value_));
  return value_->size();
}

JsonView JsonView::operator[](std::size_t index) const {
  if (!value_->is_array()) fail("expected an array, got " + type_name(*value_));
  return JsonView((*value_)[index], file_, path_ + "[" + std::to_string(index) + "]");
}

void JsonView::only_keys(std::initializer_list<std::string_view> allowed) const {
  if (!value_->is_object()) fail("expected an object, got " + type_name(*value_));
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (std::string_view a : allowed) known = known || it.key() == a;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      JsonView(*it, file_, child_path(it.key())).fail("unknown key (expected one of: " + list + ")");
    }
  }
}

double JsonView::number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonView::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("expected a positive number, got " + value_->dump());
  return v;
}

double JsonView::non_negative() const {
  const double v = number();
  if (v < 0.0) fail("expected a number >= 0, got " + value_->dump());
  return v;
}

long long JsonView::integer() const {
  if (value_->is_number_integer()) return value_->get<long long>();
  const double v = number();
  if (v != std::floor(v) || std::fabs(v) > 9.0e15) fail("expected an integer, got " + value_->dump());
  return static_cast<long long>(v);
}

std::string JsonView::string() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name(*value_));
  return value_->get<std::string>();
}

bool JsonView::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + type_name(*value_));
  return value_->get<bool>();
}

std::string read_json_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json parse_json_text(const std::string& s, const std::string& file) {
  try {
    return nlohmann::json::parse(s);
  } catch (const nlohmann::json::parse_error& e) {
    // Turn the byte offset into a line number.
    const std::size_t at = std::min<std::size_t>(e.byte, s.size());
    const long line = 1 + static_cast<long>(std::count(s.begin(), s.begin() + static_cast<long>(at), '\n'));
    throw InputError(file, "line " + std::to_string(line), std::string("invalid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    throw InputError(file, "", std::string("invalid JSON: ") + e.what());
  }
}

nlohmann::json parse_json_file(const std::string& file) { return parse_json_text(read_json_text(file), file); }

}  // namespace hp
