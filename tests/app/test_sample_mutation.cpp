// The seeded mutation test over sample.json: 300 mutants of a small valid sample (one
// change each, tests/support/sample_mutation.hpp), each fed to `cellbreak dem`. Every one
// must be either rejected (exit 2, one line naming the file, nothing written) or run
// (exit 0, a result.json without NaN), within 10 s. bench/fuzz_sample_json runs thousands.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "sample_mutation.hpp"

namespace cellbreak::testing {
namespace {

namespace fs = std::filesystem;

TEST(SampleMutation, EveryMutantIsRejectedInOneLineOrRunsToFiniteResults) {
  const fs::path dir = fs::temp_directory_path() / "cellbreak_sample_mutation";
  fs::remove_all(dir);
  meshes::GeneratorParameters p;
  p.n_reference = 12;
  p.lloyd_iterations = 5;
  const auto doc =
      nlohmann::ordered_json::parse(meshes::sample_to_json_text(meshes::generate_sample(p)));
  constexpr int kMutants = 300;
  int rejected = 0, ran = 0;
  for (int k = 0; k < kMutants; ++k) {
    const Mutant mutant = mutate_sample_json(doc, 1000 + static_cast<std::uint64_t>(k));
    std::string why;
    const fs::path case_dir = dir / std::to_string(k);
    switch (check_mutant(mutant, case_dir, why)) {
      case MutantOutcome::kRejected:
        ++rejected;
        break;
      case MutantOutcome::kRan:
        ++ran;
        break;
      case MutantOutcome::kContractBroken:
        ADD_FAILURE() << "mutant " << k << " (" << mutant.description << "): " << why;
        break;
    }
    fs::remove_all(case_dir);
  }
  std::printf("sample.json mutants: %d, rejected %d, ran %d, contract broken %d\n", kMutants,
              rejected, ran, kMutants - rejected - ran);
  // The mutants exercise both sides of the contract.
  EXPECT_GT(rejected, kMutants / 2);
  EXPECT_GT(ran, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace cellbreak::testing
