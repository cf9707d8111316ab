#include "eval/svg_scene_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "eval/svg_text.h"

namespace roadcast::eval {
namespace {

constexpr double kSize = 640, kMargin = 40, kLegend = 200;
constexpr const char* kMethodColours[] = {"#d62728", "#1f77b4", "#9467bd", "#ff7f0e", "#8c564b"};

std::string polyline(const std::vector<Eigen::Vector2d>& points, const std::string& colour, const std::string& extra) {
  std::string p;
  for (const Eigen::Vector2d& q : points) p += fmt::format("{:.1f},{:.1f} ", q.x(), q.y());
  return fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\" {} points=\"{}\"/>\n", colour, extra, p);
}

}  // namespace

Ellipse two_sigma_ellipse(const forecast::GaussianStep& g) {
  Eigen::Matrix2d cov;
  cov << g.sigma_x_m * g.sigma_x_m, g.rho * g.sigma_x_m * g.sigma_y_m, g.rho * g.sigma_x_m * g.sigma_y_m, g.sigma_y_m * g.sigma_y_m;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(cov);
  const Eigen::Vector2d major = e.eigenvectors().col(1);
  return {2.0 * std::sqrt(std::max(e.eigenvalues()(1), 0.0)), 2.0 * std::sqrt(std::max(e.eigenvalues()(0), 0.0)),
          std::atan2(major.y(), major.x())};
}

std::string svg_scene_plot(const std::string& title, const std::vector<std::string>& methods, const std::vector<SceneAgentPlot>& agents,
                           const std::vector<int>& ellipse_steps) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  auto extend = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const SceneAgentPlot& a : agents) {
    for (Eigen::Index t = 0; t < a.observed_m.cols(); ++t) extend(a.observed_m.col(t));
    for (Eigen::Index t = 0; t < a.future_m.cols(); ++t) extend(a.future_m.col(t));
    for (const forecast::GaussianSteps& f : a.forecasts) {
      for (std::size_t s = 0; s < f.size(); ++s) extend({f[s].mean_x_m, f[s].mean_y_m});
    }
  }
  if (!(hi.x() >= lo.x())) lo = hi = Eigen::Vector2d::Zero();
  const double span = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1.0});
  const double scale = (kSize - 2 * kMargin) / span;  // pixels per metre, both axes
  auto px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(kMargin + (p.x() - lo.x()) * scale, kSize - kMargin - (p.y() - lo.y()) * scale);
  };
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n<text x=\"{2}\" y=\"24\" font-size=\"15\">{3}</text>\n"
      "<text x=\"{2}\" y=\"{4}\">{5:.0f} m across</text>\n",
      kSize + kLegend, kSize, kMargin, svg_escape(title), kSize - 12, span);
  for (const SceneAgentPlot& a : agents) {
    std::vector<Eigen::Vector2d> obs, fut;
    for (Eigen::Index t = 0; t < a.observed_m.cols(); ++t) obs.push_back(px(a.observed_m.col(t)));
    fut.push_back(obs.back());
    for (Eigen::Index t = 0; t < a.future_m.cols(); ++t) fut.push_back(px(a.future_m.col(t)));
    out += polyline(obs, "black", "");
    out += polyline(fut, "#2ca02c", "");
    for (std::size_t m = 0; m < a.forecasts.size(); ++m) {
      const char* colour = kMethodColours[m % std::size(kMethodColours)];
      std::vector<Eigen::Vector2d> mean = {obs.back()};
      const forecast::GaussianSteps& f = a.forecasts[m];
      for (std::size_t s = 0; s < f.size(); ++s) mean.push_back(px({f[s].mean_x_m, f[s].mean_y_m}));
      out += polyline(mean, colour, "stroke-dasharray=\"4 2\"");
      for (int s : ellipse_steps) {
        if (s < 0 || s >= static_cast<int>(a.forecasts[m].size())) continue;
        const forecast::GaussianStep g = a.forecasts[m][static_cast<std::size_t>(s)];
        const Ellipse e = two_sigma_ellipse(g);
        const Eigen::Vector2d c = px({g.mean_x_m, g.mean_y_m});
        // SVG's y axis points down: the angle flips sign.
        out += fmt::format(
            "<ellipse cx=\"{:.1f}\" cy=\"{:.1f}\" rx=\"{:.2f}\" ry=\"{:.2f}\" transform=\"rotate({:.1f} {:.1f} {:.1f})\" "
            "fill=\"none\" stroke=\"{}\" stroke-opacity=\"0.6\"/>\n",
            c.x(), c.y(), e.a_m * scale, e.b_m * scale, -e.angle_rad * 180.0 / M_PI, c.x(), c.y(), colour);
      }
    }
  }
  double ly = 50;
  auto legend = [&](const std::string& colour, const std::string& name, bool dashed) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\" {4}/><text x=\"{5}\" y=\"{6}\">{7}</text>\n",
        kSize + 8, ly, kSize + 28, colour, dashed ? "stroke-dasharray=\"4 2\"" : "", kSize + 34, ly + 4, svg_escape(name));
    ly += 20;
  };
  legend("black", "observed", false);
  legend("#2ca02c", "recorded future", false);
  for (std::size_t m = 0; m < methods.size(); ++m) legend(kMethodColours[m % std::size(kMethodColours)], methods[m] + " (2σ)", true);
  return out + "</svg>\n";
}

}  // namespace roadcast::eval
