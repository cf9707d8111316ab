#include "lanes/lateral_quintic.h"

namespace roadcast::lanes {

// With d(0) = d0, d'(0) = v0, d''(0) = 0 and d, d', d'' all 0 at T.
LateralQuintic::LateralQuintic(double d0_m, double v0_mps, double duration_s) : d0_(d0_m), v0_(v0_mps), duration_s_(duration_s) {
  if (!(duration_s_ > 0.0)) return;
  const double t = duration_s_, t3 = t * t * t, t4 = t3 * t, t5 = t4 * t;
  a3_ = (-10.0 * d0_ - 6.0 * v0_ * t) / t3;
  a4_ = (15.0 * d0_ + 8.0 * v0_ * t) / t4;
  a5_ = (-6.0 * d0_ - 3.0 * v0_ * t) / t5;
}

double LateralQuintic::offset_m(double t_s) const {
  if (!(duration_s_ > 0.0) || t_s >= duration_s_) return 0.0;
  if (t_s <= 0.0) return d0_;
  const double t = t_s, t2 = t * t, t3 = t2 * t;
  return d0_ + v0_ * t + a3_ * t3 + a4_ * t3 * t + a5_ * t3 * t2;
}

}  // namespace roadcast::lanes
