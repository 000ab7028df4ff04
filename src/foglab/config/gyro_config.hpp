// The gyro configuration (SPEC.md "Gyro configuration"): one plain struct per TOML section, each with a visitor
// over its fields. Defaults are the paper's gyro (Chen et al. 2020) where the paper gives a value.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <string_view>
#include <utility>
#include <vector>

#include "foglab/config/field.hpp"

namespace foglab {

enum class RampReset { kWrap, kCentered, kBipolar };
enum class CrosstalkModel { kNone, kLinear, kSine, kTable, kCircuit };
enum class CrosstalkSource { kFeedback, kDrive };
enum class DacWrap { kRamp, kTotal };
enum class Modulation { kSquare, kFourState, kRandomWalk };
enum class SuppressionMethod { kNone, kRandomWalkModulation, kPhaseJumps, kZeroMean2Pi, kRandomDither };
enum class DitherKind { kRandom, kPeriodic };
enum class InjectorDacRange { kUnipolar, kOffsetBinary };

inline constexpr std::array kRampResetNames{std::pair{std::string_view("wrap"), RampReset::kWrap},
                                            std::pair{std::string_view("centered"), RampReset::kCentered},
                                            std::pair{std::string_view("bipolar"), RampReset::kBipolar}};
inline constexpr std::array kCrosstalkModelNames{
    std::pair{std::string_view("none"), CrosstalkModel::kNone},
    std::pair{std::string_view("linear"), CrosstalkModel::kLinear},
    std::pair{std::string_view("sine"), CrosstalkModel::kSine},
    std::pair{std::string_view("table"), CrosstalkModel::kTable},
    std::pair{std::string_view("circuit"), CrosstalkModel::kCircuit}};
inline constexpr std::array kCrosstalkSourceNames{std::pair{std::string_view("feedback"), CrosstalkSource::kFeedback},
                                                  std::pair{std::string_view("drive"), CrosstalkSource::kDrive}};
inline constexpr std::array kDacWrapNames{std::pair{std::string_view("ramp"), DacWrap::kRamp},
                                          std::pair{std::string_view("total"), DacWrap::kTotal}};
inline constexpr std::array kModulationNames{std::pair{std::string_view("square"), Modulation::kSquare},
                                             std::pair{std::string_view("four-state"), Modulation::kFourState},
                                             std::pair{std::string_view("random-walk"), Modulation::kRandomWalk}};

inline constexpr std::array kSuppressionMethodNames{
    std::pair{std::string_view("none"), SuppressionMethod::kNone},
    std::pair{std::string_view("random-walk-modulation"), SuppressionMethod::kRandomWalkModulation},
    std::pair{std::string_view("phase-jumps"), SuppressionMethod::kPhaseJumps},
    std::pair{std::string_view("zero-mean-2pi"), SuppressionMethod::kZeroMean2Pi},
    std::pair{std::string_view("random-dither"), SuppressionMethod::kRandomDither}};
inline constexpr std::array kDitherKindNames{std::pair{std::string_view("random"), DitherKind::kRandom},
                                             std::pair{std::string_view("periodic"), DitherKind::kPeriodic}};

constexpr EnumNames<RampReset> enum_names(RampReset) { return kRampResetNames; }
constexpr EnumNames<CrosstalkModel> enum_names(CrosstalkModel) { return kCrosstalkModelNames; }
constexpr EnumNames<CrosstalkSource> enum_names(CrosstalkSource) { return kCrosstalkSourceNames; }
constexpr EnumNames<DacWrap> enum_names(DacWrap) { return kDacWrapNames; }
constexpr EnumNames<Modulation> enum_names(Modulation) { return kModulationNames; }
constexpr EnumNames<SuppressionMethod> enum_names(SuppressionMethod) { return kSuppressionMethodNames; }
inline constexpr std::array kInjectorDacRangeNames{
    std::pair{std::string_view("unipolar"), InjectorDacRange::kUnipolar},
    std::pair{std::string_view("offset-binary"), InjectorDacRange::kOffsetBinary}};
constexpr EnumNames<DitherKind> enum_names(DitherKind) { return kDitherKindNames; }
constexpr EnumNames<InjectorDacRange> enum_names(InjectorDacRange) { return kInjectorDacRangeNames; }

struct OpticsParams {
  static constexpr std::string_view kSection = "optics";
  double coil_length_m = 2200.0;
  double coil_diameter_m = 0.120;
  double wavelength_nm = 1550.0;
  double group_index = 1.468;

  template <class V>
  void visit(V& v) {
    v("coil_length_m", coil_length_m, {.doc = "coil length L", .unit = "m", .min = 1.0, .max = 1e5, .required = true});
    v("coil_diameter_m", coil_diameter_m,
      {.doc = "coil diameter D", .unit = "m", .min = 1e-3, .max = 10.0, .required = true});
    v("wavelength_nm", wavelength_nm,
      {.doc = "mean wavelength lambda", .unit = "nm", .min = 400.0, .max = 2500.0, .required = true});
    v("group_index", group_index, {.doc = "group index n_g", .min = 1.0, .max = 3.0});
  }
};

struct LoopParams {
  static constexpr std::string_view kSection = "loop";
  int ramp_bits = 15;
  RampReset ramp_reset = RampReset::kBipolar;
  double gain = 0.25;
  double output_rate_hz = 100.0;

  template <class V>
  void visit(V& v) {
    v("ramp_bits", ramp_bits, {.doc = "N: 2^N DAC codes = 2 pi", .unit = "bit", .min = 4, .max = 20});
    v("ramp_reset", ramp_reset, {.doc = "reset architecture: wrap [0,2pi) | centered [-pi,pi) | bipolar (-2pi,2pi)"});
    // K below 1e-6 (about 2^-20) would leave the rate integrator's 32-bit fixed-point gain under 12 bits.
    v("gain", gain, {.doc = "per-tau integrator gain K", .min = 1e-6, .max = 1.0});
    v("output_rate_hz", output_rate_hz, {.doc = "rate of reported output samples", .unit = "Hz", .min = 1e-3,
                                          .max = 1e6});
  }
};

struct CrosstalkParams {
  static constexpr std::string_view kSection = "crosstalk";
  CrosstalkModel model = CrosstalkModel::kNone;
  double k = 0.0;
  double amplitude_rad = 0.0;
  double phase_rad = 0.0;
  std::string table;
  CrosstalkSource source = CrosstalkSource::kFeedback;
  double beta_per_v = 0.0;
  double gamma = 0.0;
  double coupling_time_constant_s = 0.0;

  template <class V>
  void visit(V& v) {
    v("model", model, {.doc = "none | linear | sine | table | circuit"});
    v("k", k, {.doc = "linear: e = k R, either sign (k < 0 locks across a wrap, never on a bipolar ramp)",
               .unit = "rad/rad", .min = -0.05, .max = 0.05});
    v("amplitude_rad", amplitude_rad, {.doc = "sine: e = A sin(R + theta)", .unit = "rad", .min = 0.0, .max = 0.5});
    v("phase_rad", phase_rad, {.doc = "sine: theta", .unit = "rad", .min = -100.0, .max = 100.0});
    v("table", table, {.doc = "table: CSV ramp_phase_rad,error_rad over one ramp period", .is_path = true});
    v("source", source, {.doc = "feedback (feedback DAC, before the adder) | drive (summed drive, after it)"});
    v("beta_per_v", beta_per_v, {.doc = "circuit: u_ADC += beta V^2", .unit = "1/V", .min = -10.0, .max = 10.0});
    v("gamma", gamma, {.doc = "circuit: u_ADC += gamma V", .min = -10.0, .max = 10.0});
    v("coupling_time_constant_s", coupling_time_constant_s,
      {.doc = "circuit: first-order coupling filter h of V and V^2 (0 = direct)", .unit = "s", .min = 0.0,
       .max = 1e-3});
  }
};

struct NoiseParams {
  static constexpr std::string_view kSection = "noise";
  double arw_deg_per_sqrt_h = 0.0;
  std::int64_t seed = 1;

  template <class V>
  void visit(V& v) {
    v("arw_deg_per_sqrt_h", arw_deg_per_sqrt_h,
      {.doc = "white angle random walk", .unit = "deg/sqrt(h)", .min = 0.0, .max = 100.0});
    v("seed", seed, {.doc = "seed of every random stream", .min = 0.0, .max = 9.2e18});
  }
};

struct SiteParams {
  static constexpr std::string_view kSection = "site";
  double latitude_deg = 39.98;

  template <class V>
  void visit(V& v) {
    v("latitude_deg", latitude_deg, {.doc = "latitude, for earth rate", .unit = "deg", .min = -90.0, .max = 90.0});
  }
};

struct MountParams {
  static constexpr std::string_view kSection = "mount";
  double axis_azimuth_deg = 90.0;
  double axis_elevation_deg = 0.0;

  template <class V>
  void visit(V& v) {
    v("axis_azimuth_deg", axis_azimuth_deg,
      {.doc = "sensitive axis azimuth, from north toward east", .unit = "deg", .min = -360.0, .max = 360.0});
    v("axis_elevation_deg", axis_elevation_deg,
      {.doc = "sensitive axis elevation above the horizon", .unit = "deg", .min = -90.0, .max = 90.0});
  }
};

struct SampleParams {
  static constexpr std::string_view kSection = "sample";
  int samples_per_tau = 16;
  int skip_samples = 3;
  int adc_bits = 14;
  double adc_full_scale_v = 2.0;
  double bias_level_v = 1.0;
  double v_pi_v = 3.5;
  double dac_gain_error = 0.0;
  DacWrap dac_wrap = DacWrap::kRamp;
  Modulation modulation = Modulation::kSquare;
  bool gain_loop = true;
  double gain_loop_gain_per_reset = 0.05;
  double gain_loop_time_constant_s = 0.1;
  double proportional_gain = 0.0;
  double dac_settling_time_constant_s = 0.0;
  double dac_glitch_v_s = 0.0;
  double front_end_highpass_hz = 0.0;
  double front_end_lowpass_hz = 0.0;
  double detector_power_w = 0.0;
  double responsivity_a_per_w = 0.9;
  double spectral_width_nm = 10.0;
  double transimpedance_ohm = 20e3;
  double amplifier_noise_a_per_sqrt_hz = 2e-12;
  double temperature_k = 300.0;

  template <class V>
  void visit(V& v) {
    v("samples_per_tau", samples_per_tau, {.doc = "ADC samples per transit time", .min = 2, .max = 1024});
    v("skip_samples", skip_samples, {.doc = "samples dropped after each modulation edge", .min = 0, .max = 1023});
    v("adc_bits", adc_bits, {.doc = "ADC resolution", .unit = "bit", .min = 4, .max = 24});
    v("adc_full_scale_v", adc_full_scale_v, {.doc = "ADC full scale", .unit = "V", .min = 1e-3, .max = 100.0});
    v("bias_level_v", bias_level_v, {.doc = "U0: detector level at the bias point", .unit = "V", .min = 1e-6,
                                     .max = 100.0, .min_open = true});
    v("v_pi_v", v_pi_v, {.doc = "half-wave voltage of the Y-waveguide", .unit = "V", .min = 0.01, .max = 100.0});
    v("dac_gain_error", dac_gain_error, {.doc = "relative error of the DAC's 2 pi full scale", .min = -0.5,
                                         .max = 0.5});
    v("dac_wrap", dac_wrap, {.doc = "ramp: modulation added after the ramp wraps | total: they wrap together"});
    v("modulation", modulation, {.doc = "square | four-state | random-walk"});
    v("gain_loop", gain_loop, {.doc = "the second (2 pi / Vpi) loop"});
    v("gain_loop_gain_per_reset", gain_loop_gain_per_reset,
      {.doc = "gain loop, square / random-walk: fraction of the 2 pi error trimmed per reset slot", .min = 0.0,
       .max = 1.0, .min_open = true});
    v("gain_loop_time_constant_s", gain_loop_time_constant_s,
      {.doc = "gain loop, four-state: time constant of the continuous trim", .unit = "s", .min = 1e-6, .max = 1e4});
    v("proportional_gain", proportional_gain,
      {.doc = "first loop PI: feedback step = rate register - Kp d (0 = integrator only)", .min = 0.0, .max = 1.0});
    v("dac_settling_time_constant_s", dac_settling_time_constant_s,
      {.doc = "feedback DAC first-order settling (0 = ideal step)", .unit = "s", .min = 0.0, .max = 1e-3});
    v("dac_glitch_v_s", dac_glitch_v_s,
      {.doc = "feedback DAC glitch impulse of a full major carry, shared per toggled bit by weight", .unit = "V s",
       .min = -1e-6, .max = 1e-6});
    v("front_end_highpass_hz", front_end_highpass_hz,
      {.doc = "AC coupling corner (0 = DC coupled); AC-coupled input sits at ADC mid-scale", .unit = "Hz",
       .min = 0.0, .max = 1e9});
    v("front_end_lowpass_hz", front_end_lowpass_hz,
      {.doc = "anti-alias first-order low-pass corner (0 = none)", .unit = "Hz", .min = 0.0, .max = 1e10});
    v("detector_power_w", detector_power_w,
      {.doc = "physics noise: optical power at the detector at the bias point (0 = off)", .unit = "W", .min = 0.0,
       .max = 1.0});
    v("responsivity_a_per_w", responsivity_a_per_w,
      {.doc = "physics noise: detector responsivity", .unit = "A/W", .min = 0.01, .max = 2.0});
    v("spectral_width_nm", spectral_width_nm,
      {.doc = "physics noise: source spectral width (RIN = 1 / Delta nu)", .unit = "nm", .min = 0.01, .max = 200.0});
    v("transimpedance_ohm", transimpedance_ohm,
      {.doc = "physics noise: transimpedance R_f (thermal 4 k_B T / R_f)", .unit = "ohm", .min = 1.0, .max = 1e9});
    v("amplifier_noise_a_per_sqrt_hz", amplifier_noise_a_per_sqrt_hz,
      {.doc = "physics noise: amplifier input current noise i_n", .unit = "A/sqrt(Hz)", .min = 0.0, .max = 1e-6});
    v("temperature_k", temperature_k, {.doc = "physics noise: temperature of R_f", .unit = "K", .min = 1.0,
                                       .max = 500.0});
  }
};

// The simulated-rate injector (the seed paper's generator board, PHYSICS.md section 8) and the adder (eq. 9) that
// sums its DAC into the Y-waveguide drive. Its DAC has the gyro's ramp_bits. The injected phase step per tau is
// step LSB g with g = (1 + gain_error)(1 + adder_mismatch): its 2 pi wrap is exactly 2 pi only for g = 1.
// dac_range is how its DAC turns the code j in [0, 2^N) into a phase: unipolar j LSB in [0, 2 pi) (mean pi while
// the code wraps), offset-binary (j - 2^(N-1)) LSB in [-pi, pi) (mid-scale code = 0 V, mean 0). The code sequence
// is the same (hw/rtl emits j either way); only crosstalk from the summed drive sees the difference.
struct InjectorParams {
  static constexpr std::string_view kSection = "injector";
  double gain_error = 0.0;
  double adder_mismatch = 0.0;
  bool track_vpi = true;
  double crosstalk_k = 0.0;
  InjectorDacRange dac_range = InjectorDacRange::kUnipolar;

  template <class V>
  void visit(V& v) {
    v("gain_error", gain_error, {.doc = "relative error of the injector DAC's 2 pi full scale", .min = -0.5,
                                 .max = 0.5});
    v("adder_mismatch", adder_mismatch,
      {.doc = "relative gain of the adder's injector input against its feedback input, less 1", .min = -0.5,
       .max = 0.5});
    v("track_vpi", track_vpi, {.doc = "the injector's full scale follows the gyro's gain (2 pi) loop"});
    v("crosstalk_k", crosstalk_k,
      {.doc = "crosstalk of the injector's own DAC: e += k_inj R_inj", .unit = "rad/rad", .min = -0.05,
       .max = 0.05});
    v("dac_range", dac_range,
      {.doc = "unipolar: code j gives phase j LSB in [0, 2 pi) | offset-binary: (j - 2^(N-1)) LSB in [-pi, pi)"});
  }
};

// Dead-band suppression (PHYSICS.md section 9), one method at a time; loop/suppression.hpp states the maths.
//  - random-walk-modulation: the sample engine's random-walk modulation (sample.modulation = "random-walk");
//    the phase engine has no modulation and rejects it.
//  - phase-jumps: every jump_interval_s the ramp register is reloaded with a uniform random phase (a random jump
//    modulo 2 pi); the demodulator blanks the next slot and the jump stays out of the rate register and output.
//  - zero-mean-2pi: one extra DAC bit; the DAC outputs the ramp x in [0, 2 pi) or x - 2 pi, the latter with
//    probability x / 2 pi, drawn every transit time.
//  - random-dither: a phase step D_n per transit time added to the ramp register and taken out of the demodulated
//    error (the FPGA knows it), so the ramp moves without the loop seeing a rate: dither = "random" draws D_n
//    uniform in [-A, A]; "periodic" is D_n = A sin(2 pi f t_n), which leaves dynamic lock zones.
struct SuppressionParams {
  static constexpr std::string_view kSection = "suppression";
  SuppressionMethod method = SuppressionMethod::kNone;
  double jump_interval_s = 1e-3;
  double dither_amplitude_rad = 0.5;
  DitherKind dither = DitherKind::kRandom;
  double dither_frequency_hz = 100.0;

  template <class V>
  void visit(V& v) {
    v("method", method, {.doc = "none | random-walk-modulation | phase-jumps | zero-mean-2pi | random-dither"});
    v("jump_interval_s", jump_interval_s,
      {.doc = "phase-jumps: T_j, time between random ramp jumps (at least 2 transit times)", .unit = "s",
       .min = 0.0, .max = 1e4, .min_open = true});
    // |D| + |phi_s| < pi keeps the dithered step unambiguous for the interferometer (checked by the engine).
    v("dither_amplitude_rad", dither_amplitude_rad,
      {.doc = "random-dither: A, the dither phase step per transit time (|D_n| <= A)", .unit = "rad", .min = 0.0,
       .max = 3.0, .min_open = true});
    v("dither", dither, {.doc = "random-dither: random (D_n uniform in [-A, A]) | periodic (A sin(2 pi f t))"});
    v("dither_frequency_hz", dither_frequency_hz,
      {.doc = "random-dither, periodic: dither frequency f", .unit = "Hz", .min = 0.0, .max = 1e7, .min_open = true});
  }
};

// The modulation the sample engine runs: random-walk when [suppression] selects it, else sample.modulation.
inline Modulation effective_modulation(Modulation configured, SuppressionMethod method) {
  return method == SuppressionMethod::kRandomWalkModulation ? Modulation::kRandomWalk : configured;
}

// A crosstalk table as loaded from its CSV: e(R) sampled over one ramp period [0, 2 pi), sorted by phase.
struct CrosstalkTableData {
  std::vector<double> ramp_phase_rad;
  std::vector<double> error_rad;
};

struct GyroConfig {
  std::string name = "gyro";
  OpticsParams optics;
  LoopParams loop;
  CrosstalkParams crosstalk;
  NoiseParams noise;
  SiteParams site;
  MountParams mount;
  SampleParams sample;
  InjectorParams injector;
  SuppressionParams suppression;

  std::string source_file;          // the TOML file it came from ("" when built in code)
  // The file line of each key given ("section.key") and of each section ("section"), for errors found after load.
  std::map<std::string, long, std::less<>> source_lines;
  // The line of `key`, else of its section, else 0.
  long line_of(std::string_view key) const {
    if (auto it = source_lines.find(key); it != source_lines.end()) return it->second;
    if (auto it = source_lines.find(key.substr(0, key.find('.'))); it != source_lines.end()) return it->second;
    return 0;
  }
  CrosstalkTableData table_data;    // loaded when crosstalk.model == table

  // Calls f(section) for each section struct, in file order.
  template <class F>
  void for_each_section(F&& f) {
    f(optics);
    f(loop);
    f(crosstalk);
    f(noise);
    f(site);
    f(mount);
    f(sample);
    f(injector);
    f(suppression);
  }
};

}  // namespace foglab
