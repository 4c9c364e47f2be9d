#include "run_directory.hpp"

#include <fstream>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/json_file.hpp"
#include "cellbreak/meshes/sample_fingerprint.hpp"

namespace cellbreak::app {

namespace fs = std::filesystem;

namespace {

// The files a dem or fem run writes into its directory.
std::vector<fs::path> run_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "result.json" || name == "curve.csv" || name == "vtk" ||
        (name.starts_with("local_problem_") && name.ends_with(".txt")) ||
        name.starts_with("result.json.tmp") || name.starts_with("curve.csv.tmp")) {
      files.push_back(entry.path());
    }
  }
  return files;
}

// Whether result.json in `dir` is a result of `method` on `sample`; `why` says otherwise.
bool same_run(const fs::path& result_path, const std::string& method, const meshes::Sample& sample,
              std::string& why) {
  nlohmann::json doc;
  try {
    doc = meshes::read_json_file(result_path);
  } catch (const std::exception& e) {
    why = "an unreadable result.json";
    return false;
  }
  const auto text = [](const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                  : std::string();
  };
  const std::string found_method = text(doc, "method");
  if (found_method != method) {
    why = fmt::format("a {} result", found_method.empty() ? "non-cellbreak" : found_method);
    return false;
  }
  // result.json v2 names its sample by fingerprint (geometry and material, bit for bit).
  const nlohmann::json block = doc.contains("sample") ? doc["sample"] : nlohmann::json();
  const bool same = text(block, "fingerprint") == meshes::sample_fingerprint(sample);
  if (!same) why = fmt::format("a {} result of another sample", method);
  return same;
}

}  // namespace

void require_writable_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError(
        fmt::format("-o: {}: cannot create the output directory ({})", dir.string(), ec.message()));
  }
  const fs::path probe = dir / ".cellbreak-write-test";
  {
    std::ofstream out(probe);
    if (!out || !(out << "x") || !out.flush()) {
      throw InputError(fmt::format("-o: {}: the output directory is not writable", dir.string()));
    }
  }
  fs::remove(probe, ec);
}

void claim_run_directory(const fs::path& dir, const std::string& method,
                         const meshes::Sample& sample, bool overwrite, bool dry_run) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw InputError(fmt::format("-o: {}: exists and is not a directory", dir.string()));
  }
  const std::vector<fs::path> files =
      fs::exists(dir, ec) ? run_files(dir) : std::vector<fs::path>{};
  if (!files.empty() && !overwrite) {
    std::string why;
    const fs::path result = dir / "result.json";
    if (!fs::exists(result, ec)) {
      why = "the files of an unfinished run (no result.json)";
    } else if (same_run(result, method, sample, why)) {
      why.clear();
    }
    if (!why.empty()) {
      throw InputError(fmt::format(
          "-o: {}: holds {}; choose another directory or pass --overwrite to replace it",
          dir.string(), why));
    }
  }
  if (dry_run) return;
  for (const fs::path& f : files) {
    fs::remove_all(f, ec);
    if (ec) {
      throw InputError(fmt::format("-o: {}: cannot remove the earlier run's {} ({})", dir.string(),
                                   f.filename().string(), ec.message()));
    }
  }
  require_writable_directory(dir);
}

}  // namespace cellbreak::app
