// Min/max-envelope decimation of a trace for display. n samples (x_i, y_i), in order, go into at most `max_points`
// buckets of b = ceil(n / max_points) consecutive samples (the last bucket may hold fewer): bucket j holds samples
// i in [j b, min((j + 1) b, n)) and reports
//   x_j = mean of its x,  y_j = mean of its y,  min_j = min of its y,  max_j = max of its y,
// so min_j <= y_i <= max_j for every sample of the bucket: a one-sample spike shows at full height however long the
// trace, and nothing is hidden by the decimation. With b = 1 it is the identity (min = max = y). A NaN sample is
// left out of its bucket's statistics; a bucket of NaNs reports NaN (a gap in the plot).
// Streaming: the total is known up front (the engines know their output count), samples arrive one at a time, and
// memory is O(max_points) whatever n is.
// Growing (growing(max_points), for a run whose length is not known until it ends: the adaptive search): b starts
// at 1, and each time the complete buckets reach C = max_points rounded down to even (at least 2), adjacent pairs
// merge into C / 2 buckets of 2 b samples (x and y: the means of the two, y weighted by its non-NaN samples; min and
// max: of the two). So b is a power of two, bucket j again holds samples [j b, (j + 1) b), at most max_points
// buckets are kept (C plus the open one, when C < max_points), and a bucket's statistics are those of its samples.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace foglab {

struct DecimatedSeries {
  std::vector<double> x, y, min, max;
  std::size_t bucket = 1;  // samples per bucket (b)
  std::size_t size() const { return x.size(); }
};

class EnvelopeDecimator {
 public:
  // total_samples: n (more samples than announced start further buckets); max_points >= 1.
  EnvelopeDecimator(std::size_t total_samples, std::size_t max_points);
  // max_points >= 2.
  static EnvelopeDecimator growing(std::size_t max_points);

  void add(double x, double y);
  // The buckets so far, the partial last one included.
  DecimatedSeries finish();

  std::size_t bucket_size() const { return out_.bucket; }

 private:
  void flush();
  void merge_pairs();
  DecimatedSeries out_;
  std::size_t capacity_ = 0;     // growing: C (0: a fixed bucket size)
  std::vector<double> finites_;  // growing: the non-NaN samples of each complete bucket
  std::size_t count_ = 0;  // samples in the open bucket
  std::size_t finite_ = 0;
  double sum_x_ = 0.0, sum_y_ = 0.0, min_ = 0.0, max_ = 0.0;
};

DecimatedSeries decimate_envelope(std::span<const double> x, std::span<const double> y, std::size_t max_points);

}  // namespace foglab
