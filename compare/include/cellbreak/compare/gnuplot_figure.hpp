// One report figure: its data as CSV (series_id, series, x, y, err, low, high) and an SVG
// drawn by gnuplot (svg terminal) run as a child process. The CSV is the figure's data
// exactly; non-finite points are left out of both.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace cellbreak::compare {

struct PlotSeries {
  std::string title;
  std::string style = "linespoints";  // linespoints, points, lines, yerrorlines, yrange
  std::vector<double> x, y;
  std::vector<double> err;        // yerrorlines: symmetric error
  std::vector<double> low, high;  // yrange: interval
};

struct PlotFigure {
  std::string name;  // file stem, also the figure's id in the report
  std::string title;
  std::string xlabel, ylabel;
  bool log_x = false;
  std::vector<PlotSeries> series;
  // The y-axis range; NaN: gnuplot's autoscale. Points beyond it stay in the CSV (gnuplot
  // clips them); a figure that clips says so with a series of its own.
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  std::string key = "outside right top";  // gnuplot's `set key` placement
};

// Writes DIR/<name>.csv and DIR/<name>.svg; returns the SVG text. Throws
// std::runtime_error naming the figure when gnuplot is missing or fails.
std::string render_figure(const PlotFigure& figure, const std::filesystem::path& dir);

}  // namespace cellbreak::compare
