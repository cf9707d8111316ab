// A small SVG line chart (axes with ticks, one polyline per series, a legend): the eval's RMSE
// against horizon and theta' per agent, and the load test's latency against agent count.
#pragma once

#include <string>
#include <vector>

namespace roadcast::eval {

struct LineSeries {
  std::string name;
  std::vector<double> x, y;
  std::string colour = "";  // empty: the next of the palette
  bool in_legend = true;    // many agents of a few kinds: one legend entry per kind
};

std::string svg_line_plot(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<LineSeries>& series);

}  // namespace roadcast::eval
