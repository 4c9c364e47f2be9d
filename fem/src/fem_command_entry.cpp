#include "cellbreak/fem/fem_command_entry.hpp"

#include <cstdio>
#include <filesystem>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/result.hpp"

namespace cellbreak::fem {

namespace {

int run_command(const meshes::Sample& sample, const FemParameters& parameters,
                const std::string& output, const std::string& sample_path) {
  const MpiSession mpi;
  const meshes::Result result = run_brazilian(sample, parameters, output, sample_path);
  const bool failed = meshes::is_solver_failure(result.stop_reason);
  if (mpi.rank() == 0) {
    std::printf("fem: %s, Fc = %.6g N, sigma_c/Cn = %.4f at step %d; %s\n",
                meshes::to_string(result.stop_reason), result.peak.force,
                result.peak.sigma_c_over_cn, result.peak.step,
                (std::filesystem::path(output) / "result.json").c_str());
    if (failed) {
      const bool newton = result.stop_reason == meshes::StopReason::kNewtonFailed;
      std::fprintf(stderr, "cellbreak: fem: %s: %s; the result holds the last converged state\n",
                   sample_path.c_str(),
                   newton ? "Newton failed at the smallest load step"
                          : "a non-finite number in the solution");
    }
  }
  return failed ? 3 : 0;
}

constexpr FemCommandEntry kEntry{&run_command};

}  // namespace

}  // namespace cellbreak::fem

extern "C" const cellbreak::fem::FemCommandEntry* cellbreak_fem_command_entry() {
  return &cellbreak::fem::kEntry;
}
