// Seeded random streams. Every random stream of a run derives from the config's [noise] seed and a fixed stream id,
// so the same config and seed give bit-identical output whatever else runs. Stream ids: 1 phase-engine noise,
// 2 detector noise (sample engine), 3 random-walk modulation, 4 suppression (loop/suppression.hpp).
//  - Xoshiro256pp: xoshiro256++ (Blackman & Vigna 2019), period 2^256 - 1, seeded through splitmix64.
//  - GaussianStream: N(0, 1) by Boost.Random's ziggurat normal_distribution on that generator.
// Both are plain values: copying one mid-stream gives two streams that continue identically.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include <boost/random/normal_distribution.hpp>

namespace foglab {

// splitmix64 (Steele, Lea, Flood 2014): the recommended seeder of xoshiro.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

class Xoshiro256pp {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  // Stream `stream_id` of seed `seed`: distinct ids give independent streams.
  explicit Xoshiro256pp(std::uint64_t seed = 1, std::uint64_t stream_id = 0) {
    std::uint64_t sm = seed ^ (0xD1B54A32D192ED03ULL * (stream_id + 1));
    for (auto& w : s_) w = splitmix64(sm);
  }

  result_type operator()() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>((*this)() >> 11) * 0x1.0p-53; }

  friend bool operator==(const Xoshiro256pp&, const Xoshiro256pp&) = default;

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed = 1, std::uint64_t stream_id = 0) : engine_(seed, stream_id) {}
  double operator()() { return normal_(engine_); }
  // Fills out[i] = sigma * z_i.
  void fill(std::span<double> out, double sigma) {
    for (double& x : out) x = sigma * normal_(engine_);
  }

 private:
  Xoshiro256pp engine_;
  boost::random::normal_distribution<double> normal_;
};

}  // namespace foglab
