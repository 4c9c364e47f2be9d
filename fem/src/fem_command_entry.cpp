#include "cellbreak/fem/fem_command_entry.hpp"

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/exceptions.h>
#include <fmt/format.h>
#include <petscsys.h>

#include <cstdio>
#include <filesystem>
#include <new>
#include <sstream>
#include <string>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/result.hpp"

namespace cellbreak::fem {

namespace {

int run_and_report(const MpiSession& mpi, const meshes::Sample& sample,
                   const FemParameters& parameters, const std::string& output,
                   const std::string& sample_path) {
  const meshes::Result result = run_brazilian(sample, parameters, output, sample_path);
  const bool failed = meshes::is_solver_failure(result.stop_reason);
  if (mpi.rank() == 0) {
    std::printf("fem: %s, Fc = %.6g N, sigma_c/Cn = %.4f at step %d; %s\n",
                meshes::to_string(result.stop_reason), result.peak.force,
                result.peak.sigma_c_over_cn, result.peak.step,
                (std::filesystem::path(output) / "result.json").c_str());
    if (result.integration.measured && !result.integration.converged)
      std::fprintf(stderr,
                   "cellbreak: fem: %s: the integration error %.3g is over its bound %.3g "
                   "(result.json integration): its strength is not counted as converged\n",
                   sample_path.c_str(), result.integration.error, result.integration.bound);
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

// One line from a deal.II exception's message (its own is several, with a stack trace).
std::string one_line(const dealii::ExceptionBase& e) {
  std::ostringstream info;
  e.print_info(info);
  std::string text;
  for (const char c : info.str()) {
    if (c == '\n' || c == '\t' || c == ' ') {
      if (!text.empty() && text.back() != ' ') text += ' ';
    } else {
      text += c;
    }
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text.empty() ? std::string(e.get_exc_name()) : text;
}

// The function a deal.II exception names ("... in function\n    void dealii::F(args)"): F.
std::string function_of(const dealii::ExceptionBase& e) {
  const std::string text = e.what();
  const auto at = text.find("in function");
  if (at == std::string::npos) return {};
  auto begin = text.find_first_not_of(" \n", at + 11);
  const auto end = text.find_first_of("(\n", begin);
  if (begin == std::string::npos || end == std::string::npos) return {};
  const std::string line = text.substr(begin, end - begin);
  const auto space = line.rfind(' ');  // after the return type
  return space == std::string::npos ? line : line.substr(space + 1);
}

int report_failure(const std::string& sample_path, const std::string& what) {
  std::fprintf(stderr, "cellbreak: fem: %s: %s; the files written so far are kept\n",
               sample_path.c_str(), what.c_str());
  return 3;
}

int run_command(const meshes::Sample& sample, const FemParameters& parameters,
                const std::string& output, const std::string& sample_path) {
  const MpiSession mpi;
  // Out of memory and the libraries' own failures end the run here with one line and exit
  // 3 (the result files are written at the run's end; the VTK frames before it are whole).
  // A failed write (WriteError) goes on to the command line, which names the option.
  const std::string at =
      fmt::format("at refine {}, degree {}", parameters.refine, parameters.degree);
  try {
    return run_and_report(mpi, sample, parameters, output, sample_path);
  } catch (const std::bad_alloc&) {
    return report_failure(sample_path, "out of memory " + at);
  } catch (const dealii::ExcPETScError& e) {
    if (e.error_code == PETSC_ERR_MEM) return report_failure(sample_path, "out of memory " + at);
    const char* text = nullptr;
    PetscErrorMessage(static_cast<PetscErrorCode>(e.error_code), &text, nullptr);
    const std::string where = function_of(e);
    return report_failure(sample_path,
                          fmt::format("PETSc error {}{}{} {}", e.error_code,
                                      text != nullptr ? fmt::format(" ({})", text) : std::string(),
                                      where.empty() ? std::string() : " in " + where, at));
  } catch (const dealii::ExceptionBase& e) {
    return report_failure(sample_path, fmt::format("deal.II: {} {}", one_line(e), at));
  } catch (const WriteError&) {
    throw;
  } catch (const std::exception& e) {
    // The solvers' own errors (already one line), e.g. a PETSc error inside MUMPS's solve.
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    if (what.starts_with("fem: ")) what.erase(0, 5);
    const bool memory =
        what.find(fmt::format("error number {}", PETSC_ERR_MEM)) != std::string::npos;
    return report_failure(sample_path, memory ? "out of memory " + at : what + " " + at);
  }
}

constexpr FemCommandEntry kEntry{&run_command};

}  // namespace

}  // namespace cellbreak::fem

extern "C" const cellbreak::fem::FemCommandEntry* cellbreak_fem_command_entry() {
  return &cellbreak::fem::kEntry;
}
