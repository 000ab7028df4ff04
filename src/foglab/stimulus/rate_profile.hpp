// Rate profiles (SPEC.md / issue 4): functions of time for the applied or the injected rate, rad/s.
//   SweepRate          Omega(t) = from + sign(to - from) S t until `to` is reached, then held at `to`
//   StepsRate          a list of (duration, rate) levels, the last held
//   PiecewiseLinearRate  linear between (time, rate) knots, held outside them; read_rate_profile_csv() loads one
//                      from a CSV with the header time_s,rate_deg_per_h
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foglab/stimulus/rate_source.hpp"

namespace foglab {

class SweepRate final : public RateSource {
 public:
  SweepRate(double from_rad_per_s, double to_rad_per_s, double sweep_rate_rad_per_s2);
  void sample(double t0, double dt, std::span<double> out) const override;
  bool affine(double t0, double dt, double& rate0, double& slope) const override;
  double duration_s() const { return duration_s_; }
  double at(double t_s) const;

 private:
  double from_;
  double to_;
  double slope_;
  double duration_s_;
};

class PiecewiseLinearRate final : public RateSource {
 public:
  // Knot times strictly increasing; at least one knot.
  PiecewiseLinearRate(std::vector<double> time_s, std::vector<double> rate_rad_per_s);
  void sample(double t0, double dt, std::span<double> out) const override;
  double at(double t_s) const;
  double start_s() const { return time_s_.front(); }
  double duration_s() const { return time_s_.back(); }

 private:
  std::vector<double> time_s_;
  std::vector<double> rate_;
};

class StepsRate final : public RateSource {
 public:
  struct Level {
    double duration_s;
    double rate_rad_per_s;
  };
  explicit StepsRate(std::vector<Level> levels);
  void sample(double t0, double dt, std::span<double> out) const override;
  double at(double t_s) const;
  double duration_s() const { return ends_s_.back(); }

 private:
  std::vector<Level> levels_;
  std::vector<double> ends_s_;
};

// Throws InputError naming the file and line for anything but a header time_s,rate_deg_per_h and rows of finite
// numbers with strictly increasing time.
// The largest rate profile read: 64 MiB is over a million knots, far more than any table or sweep schedule needs.
inline constexpr std::size_t kMaxRateProfileBytes = std::size_t{64} << 20;
PiecewiseLinearRate read_rate_profile_csv(const std::string& path);

}  // namespace foglab
