// Second-order forward-mode differentiation of scalar functions of time.
//
// A Jet carries f(t), f'(t) and f''(t); arithmetic and sin/cos propagate them exactly (chain
// and product rules), so the trajectories give analytic velocity, acceleration and angular
// velocity without finite differences.
#pragma once

#include <cmath>

namespace slamperf::generate {

struct Jet {
  double v = 0;   // value
  double d = 0;   // first derivative
  double dd = 0;  // second derivative

  static Jet constant(double c) { return {c, 0, 0}; }
  static Jet variable(double t) { return {t, 1, 0}; }
};

inline Jet operator+(Jet a, Jet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(Jet a, Jet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(Jet a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator*(Jet a, Jet b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2 * a.d * b.d + a.v * b.dd};
}
inline Jet operator+(Jet a, double c) { return {a.v + c, a.d, a.dd}; }
inline Jet operator+(double c, Jet a) { return a + c; }
inline Jet operator-(Jet a, double c) { return {a.v - c, a.d, a.dd}; }
inline Jet operator-(double c, Jet a) { return {c - a.v, -a.d, -a.dd}; }
inline Jet operator*(Jet a, double c) { return {a.v * c, a.d * c, a.dd * c}; }
inline Jet operator*(double c, Jet a) { return a * c; }

inline Jet sin(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {s, c * a.d, -s * a.d * a.d + c * a.dd};
}
inline Jet cos(Jet a) {
  const double s = std::sin(a.v), c = std::cos(a.v);
  return {c, -s * a.d, -c * a.d * a.d - s * a.dd};
}

}  // namespace slamperf::generate
