// Seeded mutants of a sample.json text, for the mutation test (tests/app) and the fuzz
// driver (bench/fuzz_sample_json): each mutant changes one thing of a valid document: a
// number (to NaN, +-1e999, 0, -1, 1e+-300, 2^32+1, a scaled, negated or nudged value), a
// value's type, a missing key, a dropped, duplicated or swapped list element, or a cut-off
// text. Same seed, same mutant. The contract checked on each (check_mutant): `cellbreak dem`
// either rejects it (exit 2, one stderr line naming the file, no output) or runs it
// (exit 0, a result.json without a NaN), within 10 s. Tests and benchmarks only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_in_fork.hpp"

namespace cellbreak::testing {

struct Mutant {
  std::string text;
  std::string description;
};

namespace detail {

inline void collect_pointers(const nlohmann::ordered_json& j, const std::string& path,
                             std::vector<std::string>& leaves,
                             std::vector<std::string>& containers) {
  if (j.is_object() || j.is_array()) {
    if (!path.empty()) containers.push_back(path);
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) {
        collect_pointers(it.value(), path + "/" + it.key(), leaves, containers);
      }
    } else {
      for (std::size_t i = 0; i < j.size(); ++i) {
        collect_pointers(j[i], path + "/" + std::to_string(i), leaves, containers);
      }
    }
  } else {
    leaves.push_back(path);
  }
}

inline std::string replace_token(nlohmann::ordered_json doc, const std::string& pointer,
                                 const std::string& token) {
  doc[nlohmann::ordered_json::json_pointer(pointer)] = "@@MUTANT@@";
  std::string text = doc.dump(2);
  text.replace(text.find("\"@@MUTANT@@\""), 12, token);
  return text;
}

}  // namespace detail

inline Mutant mutate_sample_json(const nlohmann::ordered_json& doc, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  std::vector<std::string> leaves, containers;
  detail::collect_pointers(doc, "", leaves, containers);
  using Ptr = nlohmann::ordered_json::json_pointer;
  const std::size_t kind = pick(10);
  if (kind < 5) {  // a number (the most common input error)
    const std::string& at = leaves[pick(leaves.size())];
    static const char* tokens[] = {"NaN", "1e999", "-1e999", "0",
                                   "-1",  "1e300", "1e-300", "4294967297"};
    const auto& v = doc[Ptr(at)];
    if (pick(2) == 0 || !v.is_number()) {
      const std::string token = tokens[pick(8)];
      return {detail::replace_token(doc, at, token), at + " = " + token};
    }
    const double x = v.get<double>();
    const double factors[] = {-1.0, 1e150, 1e-150, 1.0 + 1e-6, 2.0, 0.5};
    const double f = factors[pick(6)];
    nlohmann::ordered_json m = doc;
    if (v.is_number_integer() && pick(2) == 0) {
      m[Ptr(at)] = v.get<std::int64_t>() + (pick(2) == 0 ? 1 : -1);
    } else {
      m[Ptr(at)] = x * f;
    }
    return {m.dump(2), at + " changed from " + v.dump() + " to " + m[Ptr(at)].dump()};
  }
  nlohmann::ordered_json m = doc;
  if (kind == 5) {  // another type
    const std::string& at = leaves[pick(leaves.size())];
    const nlohmann::ordered_json others[] = {"text", nullptr, true, nlohmann::ordered_json::array(),
                                             nlohmann::ordered_json::object()};
    m[Ptr(at)] = others[pick(5)];
    return {m.dump(2), at + " = " + m[Ptr(at)].dump()};
  }
  if (kind == 6) {  // a missing key or element
    const std::string& at = leaves[pick(leaves.size())];
    const Ptr p(at);
    auto& parent = m[p.parent_pointer()];
    if (parent.is_object()) {
      parent.erase(p.back());
    } else {
      parent.erase(static_cast<std::size_t>(std::stoul(p.back())));
    }
    return {m.dump(2), at + " removed"};
  }
  if (kind == 7 || kind == 8) {  // a list element dropped, duplicated or swapped
    std::vector<std::string> lists;
    for (const auto& c : containers) {
      if (m[Ptr(c)].is_array() && m[Ptr(c)].size() >= 2) lists.push_back(c);
    }
    const std::string& at = lists[pick(lists.size())];
    auto& list = m[Ptr(at)];
    const std::size_t i = pick(list.size());
    const std::size_t j = pick(list.size());
    const std::size_t op = pick(3);
    if (op == 0) {
      list.erase(i);
      return {m.dump(2), at + "[" + std::to_string(i) + "] dropped"};
    }
    if (op == 1) {
      list.push_back(list[i]);
      return {m.dump(2), at + "[" + std::to_string(i) + "] duplicated"};
    }
    std::swap(list[i], list[j]);
    return {m.dump(2),
            at + ": elements " + std::to_string(i) + " and " + std::to_string(j) + " swapped"};
  }
  const std::string text = doc.dump(2);  // cut off
  const std::size_t cut = pick(text.size());
  return {text.substr(0, cut), "text cut at byte " + std::to_string(cut)};
}

// The outcome of one mutant, for counting.
enum class MutantOutcome { kRejected, kRan, kContractBroken };

// Writes the mutant to dir/s.json and runs `cellbreak dem` on it (a short run); `why`
// says how the contract was broken.
inline MutantOutcome check_mutant(const Mutant& mutant, const std::filesystem::path& dir,
                                  std::string& why) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const fs::path file = dir / "s.json";
  { std::ofstream(file, std::ios::binary) << mutant.text; }
  const fs::path out = dir / "out";
  const ProcessOutcome o = run_cellbreak(
      {"dem", file.string(), "-o", out.string(), "--max-steps", "20", "--output-every", "0", "-q"},
      dir / "io", 10.0);
  if (o.timed_out) {
    why = "still running after 10 s";
    return MutantOutcome::kContractBroken;
  }
  if (o.exit_code == 2) {
    if (!one_line(o.err)) {
      why = "stderr is not one line: " + o.err;
    } else if (o.err.find(file.string()) == std::string::npos) {
      why = "error does not name the file: " + o.err;
    } else if (fs::exists(out)) {
      why = "rejected but wrote " + out.string();
    } else {
      return MutantOutcome::kRejected;
    }
    return MutantOutcome::kContractBroken;
  }
  if (o.exit_code == 0) {
    const std::string result = read_whole_file(out / "result.json");
    if (result.empty()) {
      why = "exit 0 without result.json";
    } else if (result.find("null") != std::string::npos) {
      why = "exit 0 with a non-finite number (null) in result.json";
    } else {
      return MutantOutcome::kRan;
    }
    return MutantOutcome::kContractBroken;
  }
  why = "exit " + std::to_string(o.exit_code) + ": " + o.err;
  return MutantOutcome::kContractBroken;
}

}  // namespace cellbreak::testing
