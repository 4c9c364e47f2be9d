#include "cellbreak/compare/run_table_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

namespace {

using nlohmann::json;

// The per-run fields a page moves out of summary.json (summary_json.cpp writes them).
constexpr const char* kDetailKeys[] = {"analysis", "limit", "first_loss_sigma_c_over_cn"};

std::string cell_text(const json& v) {
  if (v.is_null()) return "";
  if (!v.is_string()) return v.dump();
  const std::string& s = v.get_ref<const std::string&>();
  if (s.find_first_of("\r\n") != std::string::npos) return cell_text(json(v.dump()));
  if (s.find_first_of(",\"") == std::string::npos &&
      (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Every leaf of `v` under `path`, in the object's own key order.
void flatten(const json& v, const std::string& path,
             std::vector<std::pair<std::string, const json*>>& out) {
  if (v.is_object() && !v.empty()) {
    for (const auto& [key, value] : v.items())
      flatten(value, path.empty() ? key : path + "." + key, out);
    return;
  }
  out.emplace_back(path, &v);
}

std::string join_row(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + cells[i];
  return line + "\n";
}

}  // namespace

json page_summary(const json& summary) {
  json page = summary;
  if (page.contains("runs") && page["runs"].is_array()) {
    for (json& run : page["runs"])
      for (const char* key : kDetailKeys) run.erase(key);
  }
  page["runs_table"] = kRunsTableFile;
  return page;
}

std::string runs_csv(const json& summary) {
  std::vector<std::string> columns;
  std::map<std::string, std::size_t> index;  // column path -> position
  std::vector<std::vector<std::pair<std::string, const json*>>> rows;
  for (const json& run : summary.at("runs")) {
    rows.emplace_back();
    flatten(run, "", rows.back());
    for (const auto& [path, value] : rows.back()) {
      if (index.emplace(path, columns.size()).second) columns.push_back(path);
    }
  }
  std::string out = join_row(columns);
  for (const auto& row : rows) {
    std::vector<std::string> cells(columns.size());
    for (const auto& [path, value] : row) cells[index.at(path)] = cell_text(*value);
    out += join_row(cells);
  }
  return out;
}

std::vector<std::string> parse_csv_line(const std::string& line, const std::string& where) {
  std::vector<std::string> fields(1);
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ',') {
      fields.emplace_back();
      ++i;
    } else if (line[i] == '"' && fields.back().empty()) {
      ++i;
      for (;;) {
        if (i >= line.size()) throw InputError(where + ": unterminated quoted field");
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          fields.back() += '"';
          i += 2;
        } else if (line[i] == '"') {
          ++i;
          break;
        } else {
          fields.back() += line[i++];
        }
      }
      if (i < line.size() && line[i] != ',')
        throw InputError(where + ": text after a closing quote");
    } else {
      fields.back() += line[i++];
    }
  }
  return fields;
}

std::vector<std::string> check_runs_table(const json& summary, const std::filesystem::path& table) {
  const std::string name = table.string();
  std::ifstream in(table);
  if (!in) return {name + ": cannot be read (the summary's runs_table)"};
  std::vector<std::string> out;
  std::string line;
  std::vector<std::string> header;
  try {
    if (!std::getline(in, line)) return {name + ": empty"};
    header = parse_csv_line(line, name + ":1");
    std::size_t job = header.size();
    for (std::size_t c = 0; c < header.size(); ++c) job = header[c] == "job" ? c : job;
    if (job == header.size()) return {name + ": no job column"};
    const json& runs = summary.at("runs");
    std::size_t row = 0;
    while (std::getline(in, line)) {
      const std::string at = fmt::format("{}:{}", name, row + 2);
      const std::vector<std::string> cells = parse_csv_line(line, at);
      if (cells.size() != header.size()) {
        out.push_back(
            fmt::format("{}: {} fields, the header has {}", at, cells.size(), header.size()));
      } else if (row >= runs.size() || runs[row].value("job", std::string()) != cells[job]) {
        out.push_back(
            fmt::format("{}: job {} is not runs[{}] of the summary", at, cells[job], row));
      }
      for (std::size_t c = 0; c < cells.size() && c < header.size(); ++c) {
        char* end = nullptr;
        const double v = std::strtod(cells[c].c_str(), &end);
        if (!cells[c].empty() && *end == '\0' && !std::isfinite(v))
          out.push_back(fmt::format("{}: {} is not finite", at, header[c]));
      }
      ++row;
    }
    if (row != runs.size())
      out.push_back(fmt::format("{}: {} rows, the summary lists {} runs", name, row, runs.size()));
  } catch (const InputError& e) {
    out.push_back(e.what());
  } catch (const json::exception&) {
    out.push_back(name + ": the summary has no runs[] to check it against");
  }
  return out;
}

}  // namespace cellbreak::compare
