// `cellbreak view RUNDIR|PAIRDIR -o view.py`: writes the ParaView Python script that shows a
// run's or a pair's crack patterns side by side (paraview_script.hpp). Argument checks here;
// nothing is written on bad input.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "cellbreak/compare/paraview_script.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

namespace fs = std::filesystem;

struct ViewOptions {
  std::string directory;
  std::string output = "view.py";
};

int run_view(const ViewOptions& o) {
  if (o.output.empty()) throw InputError("-o: empty path");
  const auto series = compare::view_series(o.directory);
  const fs::path out(o.output);
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw InputError("-o: " + o.output + " is a directory");
  if (!out.parent_path().empty() && !fs::is_directory(out.parent_path(), ec)) {
    throw InputError("-o: " + out.parent_path().string() + ": no such directory");
  }
  write_file_atomically(out, compare::paraview_script(series));
  for (const auto& s : series) std::printf("%s: %s\n", s.name.c_str(), s.pvd.string().c_str());
  std::printf("ParaView script: %s (pvpython %s, or ParaView's Run Script)\n", o.output.c_str(),
              o.output.c_str());
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, int& status) {
  auto* cmd = app.add_subcommand(
      "view", "Write a ParaView Python script showing a run's or a pair's crack patterns");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("DIR", o->directory,
                  "A run directory (result.json) or a pair directory (dem/, fem/)")
      ->required();
  cmd->add_option("-o,--output", o->output, "The script to write")->capture_default_str();
  cmd->callback([o, &status] { status = run_view(*o); });
}

}  // namespace cellbreak::app
