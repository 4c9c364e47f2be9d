#include "json_format.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/json_file.hpp"

namespace cellbreak::meshes::json_format {

std::string dump(const Ordered& document) {
  return document.dump(2) + "\n";
}

namespace {

// "line L, column C" of the first occurrence of `token` in `text` (nlohmann's overflow
// error names the number but not where it is).
std::string position_of(const std::string& text, const std::string& token) {
  const std::size_t at = text.find(token);
  if (token.empty() || at == std::string::npos) return "";
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return " at line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1);
}

}  // namespace

nlohmann::json parse(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message already says where ("at line 3, column 7").
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw InputError(source +
                     ": malformed JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the double range (1e999): "number overflow parsing '1e999'".
    const std::string what = e.what();
    const auto open = what.find('\'');
    const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
    const std::string token =
        close == std::string::npos ? std::string() : what.substr(open + 1, close - open - 1);
    throw InputError(source + ": malformed JSON: number '" + token + "'" +
                     position_of(text, token) + " is beyond the range of a finite double");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": malformed JSON: " + e.what());
  }
}

std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Object::Object(const nlohmann::json& value, std::string source, std::string path)
    : value_(value), source_(std::move(source)), path_(std::move(path)) {
  if (!value_.is_object()) {
    throw InputError(source_ + ": " + (path_.empty() ? std::string("document") : path_) +
                     ": expected an object");
  }
}

std::string Object::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void Object::fail(const std::string& key, const std::string& what) const {
  throw InputError(source_ + ": " + field(key) + ": " + what);
}

bool Object::has(const std::string& key) const {
  return value_.contains(key);
}

const nlohmann::json& Object::at(const std::string& key) const {
  const auto it = value_.find(key);
  if (it == value_.end()) fail(key, "missing field");
  return *it;
}

Object Object::object(const std::string& key) const {
  return Object(at(key), source_, field(key));
}

const nlohmann::json& Object::array(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "expected an array");
  return v;
}

double Object::number(const std::string& key) const {
  const auto& v = at(key);
  // NaN and infinities are written by nlohmann as null: treat them as not a number.
  if (!v.is_number()) fail(key, "expected a finite number");
  return v.get<double>();
}

double Object::positive(const std::string& key) const {
  const double x = number(key);
  if (!std::isfinite(x) || !(x > 0.0)) fail(key, "must be a positive finite number");
  return x;
}

double Object::non_negative(const std::string& key) const {
  const double x = number(key);
  if (!std::isfinite(x) || x < 0.0) fail(key, "must be a non-negative finite number");
  return x;
}

std::int64_t Object::integer(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number_integer()) fail(key, "expected an integer");
  return v.get<std::int64_t>();
}

std::uint64_t Object::unsigned_integer(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_number_unsigned()) fail(key, "expected a non-negative integer");
  return v.get<std::uint64_t>();
}

std::string Object::string(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.get<std::string>();
}

bool Object::boolean(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.get<bool>();
}

void require_format(const Object& root, const std::string& format, std::int64_t version) {
  require_format(root, format, version, version);
}

std::int64_t require_format(const Object& root, const std::string& format, std::int64_t oldest,
                            std::int64_t newest) {
  const std::string found = root.string("format");
  if (found != format) {
    root.fail("format", "unknown format '" + found + "' (expected '" + format + "')");
  }
  const std::int64_t v = root.integer("version");
  if (v < oldest || v > newest) {
    const std::string reads = oldest == newest
                                  ? std::to_string(newest)
                                  : std::to_string(oldest) + " to " + std::to_string(newest);
    root.fail("version",
              "unsupported version " + std::to_string(v) + " (this build reads " + reads + ")");
  }
  return v;
}

Vec2 vec2_at(const Object& o, const std::string& key) {
  const auto& v = o.array(key);
  if (v.size() != 2) o.fail(key, "expected [x, y]");
  return {number_at(v, 0, o.source(), o.field(key)), number_at(v, 1, o.source(), o.field(key))};
}

double number_at(const nlohmann::json& array, std::size_t i, const std::string& source,
                 const std::string& field) {
  if (i >= array.size() || !array[i].is_number()) {
    throw InputError(source + ": " + field + "[" + std::to_string(i) +
                     "]: expected a finite number");
  }
  return array[i].get<double>();
}

std::int64_t integer_at(const nlohmann::json& array, std::size_t i, const std::string& source,
                        const std::string& field) {
  if (i >= array.size() || !array[i].is_number_integer()) {
    throw InputError(source + ": " + field + "[" + std::to_string(i) + "]: expected an integer");
  }
  return array[i].get<std::int64_t>();
}

}  // namespace cellbreak::meshes::json_format

namespace cellbreak::meshes {

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  return json_format::parse(text, source);
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  return json_format::parse(json_format::read_text_file(path), path.string());
}

}  // namespace cellbreak::meshes
