// The cellbreak command line: the subcommands of this build on one CLI11 app, and the
// mapping of every way a command can end to the documented exit status.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "cellbreak/meshes/error.hpp"
#include "commands.hpp"

namespace cellbreak::app {

void add_all_commands(CLI::App& app, int& status) {
  app.require_subcommand(1);
  add_sample_command(app, status);
#ifdef CELLBREAK_HAVE_DEM_COMMAND
  add_dem_command(app, status);
#endif
#ifdef CELLBREAK_HAVE_FEM_COMMAND
  add_fem_command(app, status);
#endif
#ifdef CELLBREAK_HAVE_LIMIT_COMMAND
  add_limit_command(app, status);
#endif
#ifdef CELLBREAK_HAVE_COMPARE_COMMAND
  add_compare_commands(app, status);
  add_view_command(app, status);
#endif
}

int run_cli(CLI::App& app, int argc, char** argv) {
  int status = 0;
  add_all_commands(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other input error (CLI11's default adds a second line), and
    // exit 2 whatever CLI11's own code for the kind of error.
    std::fprintf(stderr, "cellbreak: %s (see --help)\n", e.what());
    return 2;
  } catch (const cellbreak::InputError& e) {
    std::fprintf(stderr, "cellbreak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Input is checked before a run starts, so what is left is a failure during the run
    // (a solver's internal error, a disk that filled up).
    std::fprintf(stderr, "cellbreak: error: %s\n", e.what());
    return 3;
  }
  return status;
}

}  // namespace cellbreak::app
