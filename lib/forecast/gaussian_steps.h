// A trajectory mode's bivariate Gaussians over the position, one per future step, stored as five
// columns of one buffer (mean x, mean y, sigma x, sigma y, rho; entry s of each is step s + 1).
// It is the layout of rc/trajectory_forecast, whose five sequences each take one column in one
// copy, and the layout stream 1's network emits, so neither end transposes 48,600 steps a frame.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <vector>

namespace roadcast::forecast {

struct GaussianStep {
  double mean_x_m = 0.0;
  double mean_y_m = 0.0;
  double sigma_x_m = 0.0;
  double sigma_y_m = 0.0;
  double rho = 0.0;
};

class GaussianSteps {
 public:
  enum Column : std::size_t { kMeanX = 0, kMeanY, kSigmaX, kSigmaY, kRho, kColumns };

  GaussianSteps() = default;
  explicit GaussianSteps(std::size_t count) : columns_(kColumns * count), size_(count) {}
  // Implicit: a list of steps is what this holds, in another layout.
  GaussianSteps(const std::vector<GaussianStep>& steps);
  GaussianSteps(std::initializer_list<GaussianStep> steps) : GaussianSteps(std::vector<GaussianStep>(steps)) {}

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  GaussianStep operator[](std::size_t s) const { return {at(kMeanX, s), at(kMeanY, s), at(kSigmaX, s), at(kSigmaY, s), at(kRho, s)}; }
  GaussianStep back() const { return (*this)[size_ - 1]; }
  void set(std::size_t s, const GaussianStep& g);
  const double* column(Column c) const { return columns_.data() + c * size_; }
  double* column(Column c) { return columns_.data() + c * size_; }

 private:
  double at(Column c, std::size_t s) const { return columns_[c * size_ + s]; }
  std::vector<double> columns_;  // kColumns x size_, column after column
  std::size_t size_ = 0;
};

}  // namespace roadcast::forecast
