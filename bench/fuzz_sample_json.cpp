// fuzz_sample_json [MUTANTS] [FIRST_SEED]: seeded mutants of a small valid sample.json
// (tests/support/sample_mutation.hpp) through `cellbreak dem` (its run_cli in a forked
// child per mutant, one at a time: forking from a threaded parent is not safe); prints how
// many were rejected (exit 2, one line naming the file, nothing written), ran (exit 0,
// finite result.json) or broke the contract, with the first broken ones. Exit 1 when any
// broke it. Defaults: 3000 mutants from seed 1.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "sample_mutation.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace cellbreak;
  const int mutants = argc > 1 ? std::atoi(argv[1]) : 3000;
  const std::uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  meshes::GeneratorParameters p;
  p.n_reference = 12;
  p.lloyd_iterations = 5;
  const auto doc =
      nlohmann::ordered_json::parse(meshes::sample_to_json_text(meshes::generate_sample(p)));
  const fs::path dir = fs::temp_directory_path() / ("cellbreak_fuzz_" + std::to_string(getpid()));
  int rejected = 0, ran = 0, broken = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < mutants; ++k) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
    const testing::Mutant m = testing::mutate_sample_json(doc, seed);
    std::string why;
    const fs::path case_dir = dir / std::to_string(k);
    switch (testing::check_mutant(m, case_dir, why)) {
      case testing::MutantOutcome::kRejected:
        ++rejected;
        break;
      case testing::MutantOutcome::kRan:
        ++ran;
        break;
      case testing::MutantOutcome::kContractBroken:
        if (++broken <= 20) {
          std::printf("BROKEN seed %llu (%s): %s\n", static_cast<unsigned long long>(seed),
                      m.description.c_str(), why.c_str());
        }
        break;
    }
    fs::remove_all(case_dir);
  }
  fs::remove_all(dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "fuzz_sample_json: %d mutants (seeds %llu..%llu): %d rejected, %d ran, %d broke the "
      "contract; %.1f s\n",
      mutants, static_cast<unsigned long long>(first),
      static_cast<unsigned long long>(first + static_cast<std::uint64_t>(mutants) - 1), rejected,
      ran, broken, seconds);
  return broken > 0 ? 1 : 0;
}
