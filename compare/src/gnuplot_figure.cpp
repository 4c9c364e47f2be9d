#include "cellbreak/compare/gnuplot_figure.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "cellbreak/compare/child_process.hpp"
#include "cellbreak/meshes/atomic_file.hpp"

namespace cellbreak::compare {

namespace fs = std::filesystem;

namespace {

std::string find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const fs::path candidate = fs::path(dir) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return {};
}

std::string clean(const std::string& text) {
  std::string s = text;
  for (char& c : s) {
    if (c == ',' || c == '\'' || c == '"' || c == '\n') c = ' ';
  }
  return s;
}

double at(const std::vector<double>& v, std::size_t i, double fallback) {
  return i < v.size() ? v[i] : fallback;
}

}  // namespace

std::string render_figure(const PlotFigure& fig, const fs::path& dir) {
  const fs::path csv = dir / (fig.name + ".csv");
  const fs::path svg = dir / (fig.name + ".svg");
  std::vector<int> drawn;  // series ids with at least one point
  write_file_atomically(csv, [&](std::ostream& out) {
    out << "series_id,series,x,y,err,low,high\n";
    for (std::size_t s = 0; s < fig.series.size(); ++s) {
      const auto& series = fig.series[s];
      bool any = false;
      for (std::size_t i = 0; i < series.x.size(); ++i) {
        const double x = series.x[i], y = at(series.y, i, NAN);
        if (!std::isfinite(x) || !std::isfinite(y) || (fig.log_x && x <= 0)) continue;
        double err = at(series.err, i, 0.0), low = at(series.low, i, y),
               high = at(series.high, i, y);
        if (!std::isfinite(err)) err = 0;
        if (!std::isfinite(low)) low = y;
        if (!std::isfinite(high)) high = y;
        out << fmt::format("{},{},{},{},{},{},{}\n", s, clean(series.title), x, y, err, low, high);
        any = true;
      }
      if (any) drawn.push_back(static_cast<int>(s));
    }
  });

  const std::string gnuplot = find_in_path("gnuplot");
  if (gnuplot.empty())
    throw std::runtime_error("figure " + fig.name + ": gnuplot not found in PATH");
  // Absolute: a directory named like an option ("-1") must reach gnuplot as a file name.
  const fs::path script = fs::absolute(dir / (fig.name + ".gp.tmp"));
  const fs::path svg_tmp = temporary_path_for(svg);
  {
    std::ostringstream gp;
    gp << "set terminal svg size 600,400 font 'sans,11' background rgb 'white'\n";
    gp << "set output '" << svg_tmp.string() << "'\n";
    gp << "set datafile separator ','\n";
    gp << "set title '" << clean(fig.title) << "' noenhanced\n";
    gp << "set xlabel '" << clean(fig.xlabel) << "' noenhanced\n";
    gp << "set ylabel '" << clean(fig.ylabel) << "' noenhanced\n";
    gp << "set grid\nset key " << clean(fig.key) << " noenhanced\n";
    if (fig.log_x) gp << "set logscale x\n";
    if (std::isfinite(fig.y_min) && std::isfinite(fig.y_max) && fig.y_min < fig.y_max) {
      gp << fmt::format("set yrange [{}:{}]\n", fig.y_min, fig.y_max);
    }
    if (drawn.empty()) {
      gp << "set xrange [0:1]\nset yrange [0:1]\nset label 'no data' at 0.5,0.5 center\n";
      gp << "plot 2 notitle\n";
    } else {
      gp << "plot ";
      for (std::size_t k = 0; k < drawn.size(); ++k) {
        const int s = drawn[k];
        const auto& series = fig.series[s];
        const std::string sel = fmt::format("($1=={}?$4:NaN)", s);
        std::string using_with;
        if (series.style == "yerrorlines") {
          using_with = fmt::format("using 3:{}:5 with yerrorlines", sel);
        } else if (series.style == "yrange") {
          using_with = fmt::format("using 3:{}:6:7 with yerrorlines", sel);
        } else {
          using_with = fmt::format("using 3:{} with {}", sel, series.style);
        }
        gp << (k ? ", \\\n     " : "") << "'" << csv.string() << "' skip 1 " << using_with
           << " title '" << clean(series.title) << "'";
      }
      gp << "\n";
    }
    write_file_atomically(script, gp.str());
  }
  const fs::path log = dir / (fig.name + ".gnuplot.log.tmp");
  const ChildOutcome o = run_child_process({gnuplot, script.string()}, "/dev/null", log, 60);
  const std::string last = last_line_of(log);
  fs::remove(script);
  fs::remove(log);
  if (!o.ok() || !fs::exists(svg_tmp)) {
    fs::remove(svg_tmp);
    throw WriteError(svg, fmt::format("gnuplot failed ({})", describe_failure(o, last, 60)));
  }
  commit_temporary(svg);
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace cellbreak::compare
