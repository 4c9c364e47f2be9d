// Reading JSON documents field by field with errors that name the file and the dotted
// field path ("sample.json: material.cn: expected a number"), and the deterministic
// writer settings shared by sample.json and result.json (ordered keys, round-trip
// doubles from nlohmann's shortest representation, two-space indent, final newline).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::meshes::json_format {

using Ordered = nlohmann::ordered_json;

// Text of a document as written to disk.
std::string dump(const Ordered& document);

// Parses `text`; a syntax error becomes InputError("<source>: malformed JSON: ...").
nlohmann::json parse(const std::string& text, const std::string& source);

// Reads a whole file; InputError when it cannot be opened.
std::string read_text_file(const std::filesystem::path& path);

// A view of one JSON object with its path, for typed field access.
class Object {
 public:
  Object(const nlohmann::json& value, std::string source, std::string path);

  const nlohmann::json& at(const std::string& key) const;  // missing -> InputError
  bool has(const std::string& key) const;
  Object object(const std::string& key) const;
  const nlohmann::json& array(const std::string& key) const;
  double number(const std::string& key) const;        // finite or not: caller validates range
  double positive(const std::string& key) const;      // finite and > 0
  double non_negative(const std::string& key) const;  // finite and >= 0
  std::int64_t integer(const std::string& key) const;
  std::uint64_t unsigned_integer(const std::string& key) const;
  std::string string(const std::string& key) const;
  bool boolean(const std::string& key) const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string field(const std::string& key) const;  // "path.key"
  const std::string& source() const { return source_; }
  const nlohmann::json& value() const { return value_; }

 private:
  const nlohmann::json& value_;
  std::string source_;
  std::string path_;
};

// Checks the document's "format" and "version" fields against what this build reads.
void require_format(const Object& root, const std::string& format, std::int64_t version);
// The same for a reader of versions oldest..newest; returns the document's version.
std::int64_t require_format(const Object& root, const std::string& format, std::int64_t oldest,
                            std::int64_t newest);

// The pair [x, y] at o.key, both finite numbers.
Vec2 vec2_at(const Object& o, const std::string& key);

// Element access with the path "field[i]" in errors.
double number_at(const nlohmann::json& array, std::size_t i, const std::string& source,
                 const std::string& field);
std::int64_t integer_at(const nlohmann::json& array, std::size_t i, const std::string& source,
                        const std::string& field);

}  // namespace cellbreak::meshes::json_format
