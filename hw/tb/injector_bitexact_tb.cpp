// Verilator testbench: the RTL injector (hw/rtl/injector_regs.v around sigma_delta_injector.v) and the C++ model
// (foglab/stimulus/sigma_delta_injector.hpp: SigmaDeltaInjector, InjectorDac, injector_reference_code) side by side,
// one clock a transit time, through the register port as the gyro's processor writes it. At every strobe the DAC code,
// the step, the accumulator and the reference code of the two must be identical; any difference fails at once.
//   1. rate words held for TAUS_PER_WORD strobes each: zero, +-1 (the smallest word), +-2^32 (+-1 LSB per tau), the
//      paper's 0.0053 LSB per tau, +-(2^(W-1) - 1) and -2^(W-1) (full scale), words one off a whole LSB, and
//      seeded random words; inside each run, every 2^16 strobes, an enable gap and, every 2^18, a clear
//   2. a random sequence: strobes, word writes (also at a strobe's edge), CTRL writes (enable, track, clear),
//      trim changes, in any order on any cycle
// Usage: injector_bitexact_tb [taus]: the total strobes of part 1 (default 1e7). Prints the counts; exit 0 iff equal.
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "foglab/stimulus/sigma_delta_injector.hpp"

#include VTOP_HEADER

namespace {

constexpr int kDacBits = TB_DAC_BITS;
constexpr int kWordBits = TB_WORD_BITS;
constexpr int kStepBits = kWordBits - 32 + 1;
constexpr int kRefBits = 16;
constexpr int kTrimFraction = 30;

std::int64_t sign_extend(std::uint64_t x, int bits) {
  if (bits >= 64) return static_cast<std::int64_t>(x);
  const std::uint64_t m = std::uint64_t{1} << (bits - 1);
  x &= (std::uint64_t{1} << bits) - 1;
  return static_cast<std::int64_t>((x ^ m) - m);
}

class Bench {
 public:
  Bench() : dac_(kDacBits) {
    top_.clk = 0;
    top_.strobe = 0;
    top_.wr_en = 0;
    top_.trim = 0;
    top_.eval();
  }

  // One clock: the inputs of this cycle, then the rising edge; the model does what the RTL's edge does.
  void cycle(bool strobe, bool write, unsigned addr, std::uint32_t data) {
    top_.strobe = strobe;
    top_.wr_en = write;
    top_.wr_addr = static_cast<std::uint8_t>(addr);
    top_.wr_data = data;
    top_.trim = static_cast<std::uint32_t>(trim_);
    top_.clk = 0;
    top_.eval();
    top_.clk = 1;
    top_.eval();
    // The model: a clear at this edge wins over its strobe; the strobe uses the enable and word before the writes.
    const bool clear = write && addr == 0 && (data & 0x100u) != 0;
    bool stepped = false;
    if (clear) {
      injector_.reset();
      dac_.reset();
      step_ = 0;
      ++clears_;
    } else if (strobe && enable_) {
      step_ = injector_.step();
      dac_.step(step_);
      stepped = true;
    }
    if (strobe) ref_ = foglab::injector_reference_code(trim_, track_, kRefBits, kTrimFraction);
    if (write && addr == 0) {
      enable_ = (data & 1u) != 0;
      track_ = (data & 2u) != 0;
    } else if (write && addr == 1) {
      lo_ = data;
    } else if (write && addr == 2) {
      word_ = sign_extend((static_cast<std::uint64_t>(data) << 32) | lo_, kWordBits);
      injector_.set_rate_word(word_);
    }
    if (stepped) ++steps_;
    check(stepped);
  }

  void write_word(std::int64_t w, bool strobe_at_hi) {
    cycle(false, true, 1, static_cast<std::uint32_t>(w));
    cycle(strobe_at_hi, true, 2, static_cast<std::uint32_t>(static_cast<std::uint64_t>(w) >> 32));
  }
  void write_ctrl(bool enable, bool track, bool clear, bool strobe) {
    cycle(strobe, true, 0, (enable ? 1u : 0u) | (track ? 2u : 0u) | (clear ? 0x100u : 0u));
  }
  void strobes(std::int64_t n) {
    for (std::int64_t i = 0; i < n; ++i) cycle(true, false, 0, 0);
  }
  void set_trim(std::int32_t t) { trim_ = t; }

  bool ok() const { return mismatches_ == 0; }
  std::int64_t steps() const { return steps_; }
  std::int64_t compared() const { return compared_; }
  std::int64_t clears() const { return clears_; }

 private:
  std::uint32_t read(unsigned addr) {
    top_.rd_addr = static_cast<std::uint8_t>(addr);
    top_.eval();
    return top_.rd_data;
  }
  void check(bool stepped) {
    ++compared_;
    const auto code = static_cast<std::uint64_t>(top_.dac_code);
    const std::uint64_t acc = read(4);
    const std::int64_t step = sign_extend(read(6), 32);
    const std::int64_t step_model = sign_extend(static_cast<std::uint64_t>(step_), kStepBits < 32 ? kStepBits : 32);
    const bool valid = top_.step_valid != 0;
    const auto ref = static_cast<std::uint64_t>(top_.ref_code);
    if (code != dac_.code() || acc != injector_.accumulator() || step != step_model || valid != stepped ||
        ref != ref_) {
      if (mismatches_++ < 10) {
        std::printf("MISMATCH at cycle %" PRId64 " word %" PRId64 ": code rtl %" PRIu64 " model %" PRIu64
                    ", acc rtl %" PRIu64 " model %" PRIu64 ", step rtl %" PRId64 " model %" PRId64
                    ", valid %d/%d, ref %" PRIu64 "/%" PRIu64 "\n",
                    compared_, word_, code, dac_.code(), acc, injector_.accumulator(), step, step_model, valid,
                    stepped, ref, ref_);
      }
    }
  }

  VTOP top_;
  foglab::SigmaDeltaInjector injector_;
  foglab::InjectorDac dac_;
  std::int64_t word_ = 0;
  std::int64_t step_ = 0;
  std::uint64_t ref_ = std::uint64_t{1} << (kRefBits - 1);
  std::uint32_t lo_ = 0;
  std::int32_t trim_ = 0;
  bool enable_ = false;
  bool track_ = false;
  std::int64_t steps_ = 0;
  std::int64_t compared_ = 0;
  std::int64_t clears_ = 0;
  std::int64_t mismatches_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t total = argc > 1 ? std::strtoll(argv[1], nullptr, 10) : 10'000'000;
  constexpr std::int64_t kFull = kWordBits >= 64 ? INT64_MAX : (std::int64_t{1} << (kWordBits - 1)) - 1;
  constexpr std::int64_t kOne = std::int64_t{1} << 32;
  std::vector<std::int64_t> words = {0,
                                     1,
                                     -1,
                                     kOne,
                                     -kOne,
                                     foglab::injector_rate_word(0.0053),
                                     -foglab::injector_rate_word(0.0053),
                                     kOne / 2,
                                     kOne - 1,
                                     -kOne + 1,
                                     kOne + 1,
                                     3 * kOne + kOne / 3,
                                     kFull,
                                     -kFull,
                                     -kFull - 1,
                                     kFull - kOne / 7,
                                     (std::int64_t{1} << (kDacBits - 1)) * kOne - 1,
                                     -(std::int64_t{1} << (kDacBits - 1)) * kOne};
  std::mt19937_64 rng(20200117);
  while (words.size() < 28) {
    // Random words of every magnitude: a random bit length, a random sign.
    const int bits = static_cast<int>(rng() % static_cast<std::uint64_t>(kWordBits - 1)) + 1;
    const auto mag = static_cast<std::int64_t>(rng() & ((std::uint64_t{1} << bits) - 1));
    words.push_back(rng() & 1 ? mag : -mag);
  }
  Bench b;
  b.write_ctrl(true, true, true, false);
  const std::int64_t per_word = total / static_cast<std::int64_t>(words.size()) + 1;
  std::uniform_int_distribution<std::int32_t> trim_dist(INT32_MIN, INT32_MAX);
  for (std::size_t i = 0; i < words.size(); ++i) {
    b.write_word(words[i], i % 2 == 1);  // every other word written at a strobe's edge
    b.set_trim(trim_dist(rng) >> (i % 16));
    for (std::int64_t done = 0; done < per_word; done += 1 << 16) {
      b.strobes(std::min<std::int64_t>(1 << 16, per_word - done));
      b.write_ctrl(false, true, false, true);  // enable off: the strobes below do nothing
      b.strobes(3);
      b.write_ctrl(true, true, (done >> 16) % 4 == 3, done % 3 == 0);
    }
  }
  const std::int64_t part1 = b.steps();
  // 2. Random sequences.
  for (std::int64_t i = 0; i < total / 10; ++i) {
    const std::uint64_t r = rng();
    const bool strobe = (r & 7) < 5;
    const unsigned action = static_cast<unsigned>((r >> 3) & 255);
    if (action < 4) {
      b.write_ctrl(((r >> 11) & 3) != 0, ((r >> 13) & 1) != 0, ((r >> 14) & 15) == 0, strobe);
    } else if (action < 8) {
      b.cycle(strobe, true, 1 + ((r >> 11) & 1), static_cast<std::uint32_t>(r >> 32));
    } else if (action < 12) {
      b.write_word(words[(r >> 11) % words.size()], strobe);
    } else {
      if (action < 16) b.set_trim(static_cast<std::int32_t>(r >> 32));
      b.cycle(strobe, false, 0, 0);
    }
  }
  std::printf("injector RTL vs C++ (DAC %d bits, word %d bits): %zu rate words, %" PRId64
              " steps compared in the held-word runs, %" PRId64 " in all; %" PRId64 " cycles compared, %" PRId64
              " clears: %s\n",
              kDacBits, kWordBits, words.size(), part1, b.steps(), b.compared(), b.clears(),
              b.ok() ? "identical" : "DIFFERENT");
  return b.ok() ? 0 : 1;
}
