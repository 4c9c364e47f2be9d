// The cellbreak command line: the subcommands of this build on one CLI11 app, and the
// mapping of every way a command can end to the documented exit status.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iterator>
#include <new>
#include <string>
#include <vector>

#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

namespace fs = std::filesystem;

// Whether `path` lies in (or is) `root`, compared by components.
bool within(const fs::path& path, const fs::path& root) {
  const fs::path p = path.lexically_normal(), r = root.lexically_normal();
  auto pi = p.begin();
  for (auto ri = r.begin(); ri != r.end(); ++ri, ++pi) {
    if (ri->empty() && std::next(ri) == r.end()) break;  // a trailing slash
    if (pi == p.end() || *pi != *ri) return false;
  }
  return true;
}

std::string short_name(const CLI::Option& opt) {
  if (!opt.get_snames().empty()) return "-" + opt.get_snames().front();
  if (!opt.get_lnames().empty()) return "--" + opt.get_lnames().front();
  return opt.get_name(true);
}

// "-o DIR": the option of the running subcommand whose path holds `path` (the longest such
// path), or empty: a write failure names the option the user can change.
std::string option_holding(const CLI::App& app, const fs::path& path) {
  std::string best, best_value;
  for (const CLI::App* cmd : app.get_subcommands()) {
    for (const CLI::Option* opt : cmd->get_options()) {
      std::vector<std::string> values = opt->results();
      if (values.empty() && !opt->get_default_str().empty()) values = {opt->get_default_str()};
      for (const std::string& v : values) {
        // A file option also holds its siblings of the same stem (sample.json's .vtp).
        const fs::path value = v;
        const bool sibling = value.has_extension() && path.parent_path() == value.parent_path() &&
                             path.stem() == value.stem();
        if (!v.empty() && (within(path, v) || sibling) && v.size() > best_value.size()) {
          best_value = v;
          best = short_name(*opt) + " " + v;
        }
      }
    }
  }
  return best;
}

std::string command_of(const CLI::App& app) {
  const auto commands = app.get_subcommands();
  return commands.empty() ? std::string("cellbreak") : commands.front()->get_name();
}

}  // namespace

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
  } catch (const WriteError& e) {
    // The output paths are checked before a run starts: a write that fails now failed
    // during the run (most often the disk filled up).
    const std::string option = option_holding(app, e.path());
    std::fprintf(stderr, "cellbreak: %s: cannot write %s%s: %s\n", command_of(app).c_str(),
                 e.path().c_str(), option.empty() ? "" : (" (" + option + ")").c_str(),
                 e.reason().c_str());
    return 3;
  } catch (const fs::filesystem_error& e) {
    const std::string option = option_holding(app, e.path1());
    std::fprintf(stderr, "cellbreak: %s: %s%s: %s\n", command_of(app).c_str(), e.path1().c_str(),
                 option.empty() ? "" : (" (" + option + ")").c_str(), e.code().message().c_str());
    return 3;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "cellbreak: %s: out of memory\n", command_of(app).c_str());
    return 3;
  } catch (const std::exception& e) {
    // Input is checked before a run starts, so what is left is a failure during the run
    // (a solver's internal error, a disk that filled up).
    std::fprintf(stderr, "cellbreak: error: %s\n", e.what());
    return 3;
  }
  return status;
}

}  // namespace cellbreak::app
