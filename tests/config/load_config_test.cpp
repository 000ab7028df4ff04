// Loading and rejecting gyro configurations; derived quantities of PHYSICS.md section 2.
#include "foglab/config/load_config.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "foglab/config/derived.hpp"
#include "foglab/core/constants.hpp"
#include "foglab/core/error.hpp"
#include "temp_dir.hpp"

namespace foglab {
namespace {

const char* kSpecExample = R"(name = "chen2020"
[optics]
coil_length_m = 2200.0
coil_diameter_m = 0.120
wavelength_nm = 1550.0
group_index = 1.468
[loop]
ramp_bits = 15
ramp_reset = "bipolar"
gain = 0.25
output_rate_hz = 100.0
[crosstalk]
model = "linear"
k = 1.6e-7
source = "feedback"
[noise]
arw_deg_per_sqrt_h = 0.0
seed = 1
[site]
latitude_deg = 39.98
[mount]
axis_azimuth_deg = 90.0
axis_elevation_deg = 0.0
[sample]
samples_per_tau = 16
skip_samples = 3
adc_bits = 14
adc_full_scale_v = 2.0
bias_level_v = 1.0
v_pi_v = 3.5
dac_gain_error = 0.0
dac_wrap = "ramp"
modulation = "square"
gain_loop = true
)";

const char* kMinimal = R"([optics]
coil_length_m = 2200
coil_diameter_m = 0.12
wavelength_nm = 1550
)";

std::string error_of(const std::string& text) {
  try {
    parse_gyro_config(text, "g.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LoadConfig, SpecExampleLoads) {
  const GyroConfig c = parse_gyro_config(kSpecExample, "g.toml");
  EXPECT_EQ(c.name, "chen2020");
  EXPECT_EQ(c.loop.ramp_reset, RampReset::kBipolar);
  EXPECT_EQ(c.crosstalk.model, CrosstalkModel::kLinear);
  EXPECT_DOUBLE_EQ(c.crosstalk.k, 1.6e-7);
  EXPECT_EQ(c.sample.modulation, Modulation::kSquare);
  EXPECT_TRUE(c.sample.gain_loop);
  EXPECT_DOUBLE_EQ(parse_gyro_config(kMinimal, "g.toml").optics.coil_length_m, 2200.0);  // integers for doubles
}

TEST(LoadConfig, DerivedQuantitiesOfThePapersGyro) {
  // PHYSICS.md section 2: tau = 10.77 us, f_p = 46.41 kHz, K_s = 3.570 s, LSB = 1.917e-4 rad,
  // Omega_LSB = 5.37e-5 rad/s = 11.08 deg/h, 1 deg/h = 0.0903 LSB/tau, 0.256 Hz per deg/h, 11.525 deg/h horizontal.
  const DerivedQuantities d = derive(parse_gyro_config(kSpecExample, "g.toml"));
  EXPECT_NEAR(d.tau_s, 10.77e-6, 0.005e-6);
  EXPECT_NEAR(d.eigen_frequency_hz, 46.41e3, 5.0);
  EXPECT_NEAR(d.sagnac_scale_s, 3.570, 0.0005);
  EXPECT_NEAR(d.lsb_phase_rad, 1.917e-4, 0.0005e-4);
  EXPECT_NEAR(d.lsb_rate_rad_per_s, 5.37e-5, 0.005e-5);
  EXPECT_NEAR(d.lsb_rate_deg_per_h, 11.08, 0.005);
  EXPECT_NEAR(d.lsb_per_tau_per_deg_per_h, 0.0903, 0.00005);
  EXPECT_NEAR(d.reset_frequency_hz_per_deg_per_h, 0.256, 0.0005);
  EXPECT_NEAR(d.earth_rate_horizontal_deg_per_h, 11.525, 0.0005);
  EXPECT_EQ(d.earth_rate_input_deg_per_h, 0.0);  // pointing east, level
  // Eq. 7 in closed form: Omega_LSB = lambda c / (L D 2^N).
  EXPECT_NEAR(d.lsb_rate_rad_per_s, 1550e-9 * kSpeedOfLight_m_per_s / (2200.0 * 0.12 * 32768.0), 1e-15);
  EXPECT_EQ(d.steps_per_output, std::llround(1.0 / (100.0 * d.tau_s)));
}

TEST(LoadConfig, ErrorsNameFileLineAndKey) {
  std::string text = std::string(kMinimal) + "[loop]\nramp_bitz = 15\n";
  EXPECT_EQ(error_of(text), "g.toml:6: loop.ramp_bitz: unknown key (did you mean 'ramp_bits'?)");
  text = std::string(kMinimal) + "[loop]\nramp_bits = \"15\"\n";
  EXPECT_EQ(error_of(text), "g.toml:6: loop.ramp_bits: expected an integer");
  text = std::string(kMinimal) + "[loop]\ngain = 1.5\n";
  EXPECT_EQ(error_of(text), "g.toml:6: loop.gain: value 1.5 is out of range [1e-06, 1]");
  text = std::string(kMinimal) + "[loop]\ngain = 0.0\n";
  EXPECT_EQ(error_of(text), "g.toml:6: loop.gain: value 0 is out of range [1e-06, 1]");
  text = std::string(kMinimal) + "[crosstalk]\nk = nan\n";
  EXPECT_EQ(error_of(text), "g.toml:6: crosstalk.k: must be finite");
  text = std::string(kMinimal) + "[crosstalk]\nk = inf\n";
  EXPECT_EQ(error_of(text), "g.toml:6: crosstalk.k: must be finite");
  text = std::string(kMinimal) + "[crosstalk]\nmodel = \"quadratic\"\n";
  EXPECT_EQ(error_of(text),
            "g.toml:6: crosstalk.model: \"quadratic\" is not one of \"none\", \"linear\", \"sine\", \"table\", "
            "\"circuit\"");
  text = std::string(kMinimal) + "[sample]\ngain_loop = 1\n";
  EXPECT_EQ(error_of(text), "g.toml:6: sample.gain_loop: expected true or false");
  text = std::string(kMinimal) + "[turntable]\nrate = 1\n";
  EXPECT_EQ(error_of(text), "g.toml:5: turntable: unknown section or key");
  text = "[optics]\ncoil_length_m = 2200\nwavelength_nm = 1550\n";
  EXPECT_EQ(error_of(text), "g.toml:1: optics.coil_diameter_m: required key is missing");
  text = std::string(kMinimal) + "loop = 3\n";
  EXPECT_NE(error_of(text).find("g.toml:"), std::string::npos);
  text = std::string(kMinimal) + "[loop\n";
  EXPECT_EQ(error_of(text).rfind("g.toml:5: ", 0), 0u) << error_of(text);
  text = std::string(kMinimal) + "[sample]\nsamples_per_tau = 8\nskip_samples = 4\n";
  EXPECT_NE(error_of(text).find("sample.skip_samples"), std::string::npos);
  text = std::string(kMinimal) + "[crosstalk]\nmodel = \"table\"\n";
  EXPECT_EQ(error_of(text), "g.toml:6: crosstalk.table: model \"table\" needs a table file");
}

TEST(LoadConfig, KeepsTheLineOfEachKeyForLaterErrors) {
  // kMinimal holds lines 1-4; [suppression] is line 5, its keys 6 and 7. A key not given falls back to its section.
  const GyroConfig c = parse_gyro_config(std::string(kMinimal) + "[suppression]\nmethod = \"phase-jumps\"\n"
                                                                  "jump_interval_s = 1e-6\n", "g.toml");
  EXPECT_EQ(c.line_of("optics.wavelength_nm"), 4);
  EXPECT_EQ(c.line_of("suppression.method"), 6);
  EXPECT_EQ(c.line_of("suppression.jump_interval_s"), 7);
  EXPECT_EQ(c.line_of("suppression.dither_amplitude_rad"), 5);
  EXPECT_EQ(c.line_of("noise.seed"), 0);
}

TEST(LoadConfig, SuppressionSectionLoadsAndRejectsBadValues) {
  GyroConfig c = parse_gyro_config(std::string(kMinimal) + "[suppression]\nmethod = \"phase-jumps\"\n"
                                                            "jump_interval_s = 0.002\n", "g.toml");
  EXPECT_EQ(c.suppression.method, SuppressionMethod::kPhaseJumps);
  EXPECT_DOUBLE_EQ(c.suppression.jump_interval_s, 0.002);
  c = parse_gyro_config(std::string(kMinimal) + "[suppression]\nmethod = \"random-dither\"\ndither = \"periodic\"\n"
                                                "dither_amplitude_rad = 0.3\ndither_frequency_hz = 250\n", "g.toml");
  EXPECT_EQ(c.suppression.dither, DitherKind::kPeriodic);
  EXPECT_DOUBLE_EQ(c.suppression.dither_frequency_hz, 250.0);
  EXPECT_EQ(parse_gyro_config(kMinimal, "g.toml").suppression.method, SuppressionMethod::kNone);

  std::string text = std::string(kMinimal) + "[suppression]\nmethod = \"dither\"\n";
  EXPECT_EQ(error_of(text),
            "g.toml:6: suppression.method: \"dither\" is not one of \"none\", \"random-walk-modulation\", "
            "\"phase-jumps\", \"zero-mean-2pi\", \"random-dither\"");
  text = std::string(kMinimal) + "[suppression]\njump_interval_s = 0\n";
  EXPECT_EQ(error_of(text), "g.toml:6: suppression.jump_interval_s: value 0 is out of range (0, 10000]");
  text = std::string(kMinimal) + "[suppression]\ndither_amplitude_rad = 3.5\n";
  EXPECT_EQ(error_of(text), "g.toml:6: suppression.dither_amplitude_rad: value 3.5 is out of range (0, 3]");
  text = std::string(kMinimal) + "[suppression]\ndither = \"sine\"\n";
  EXPECT_NE(error_of(text).find("g.toml:6: suppression.dither:"), std::string::npos) << error_of(text);
  text = std::string(kMinimal) + "[suppression]\njump_interval = 0.001\n";
  EXPECT_EQ(error_of(text), "g.toml:6: suppression.jump_interval: unknown key (did you mean 'jump_interval_s'?)");
  text = std::string(kMinimal) + "[suppression]\ndither_frequency_hz = -1\n";
  EXPECT_NE(error_of(text).find("suppression.dither_frequency_hz"), std::string::npos) << error_of(text);
  text = std::string(kMinimal) + "[sample]\nmodulation = \"four-state\"\n[suppression]\n"
                                 "method = \"random-walk-modulation\"\n";
  EXPECT_NE(error_of(text).find("suppression.method"), std::string::npos) << error_of(text);
}

class TableFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = foglab::test::make_temp_dir("foglab_cfg_");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(TableFiles, TableIsLoadedRelativeToTheConfig) {
  write("xt.csv", "ramp_phase_rad,error_rad\n0.0,1e-6\n3.0,-1e-6\n");
  const std::string cfg =
      write("g.toml", std::string(kMinimal) + "[crosstalk]\nmodel = \"table\"\ntable = \"xt.csv\"\n");
  const GyroConfig c = load_gyro_config(cfg);
  ASSERT_EQ(c.table_data.error_rad.size(), 2u);
  EXPECT_DOUBLE_EQ(c.table_data.error_rad[1], -1e-6);
}

TEST_F(TableFiles, BadTablesAreRejectedWithTheirLine) {
  auto load_with = [&](const std::string& table_text) -> std::string {
    write("xt.csv", table_text);
    const std::string cfg =
        write("g.toml", std::string(kMinimal) + "[crosstalk]\nmodel = \"table\"\ntable = \"xt.csv\"\n");
    try {
      load_gyro_config(cfg);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(load_with("ramp_phase_rad,error_rad\n0.0,1e-6\n1.0,abc\n").find("xt.csv:3: error_rad"),
            std::string::npos);
  EXPECT_NE(load_with("phase,err\n0,1\n").find("xt.csv:1"), std::string::npos);
  EXPECT_NE(load_with("ramp_phase_rad,error_rad\n0.0,nan\n1,2\n").find("xt.csv:2"), std::string::npos);
  EXPECT_NE(load_with("ramp_phase_rad,error_rad\n7.0,1\n1,2\n").find("[0, 2 pi)"), std::string::npos);
  EXPECT_NE(load_with("ramp_phase_rad,error_rad\n0,10\n1,0.1\n").find(":2: error_rad: must lie in [-0.5, 0.5]"),
            std::string::npos);
  EXPECT_NE(load_with("").find("empty"), std::string::npos);
  EXPECT_NE(load_with("ramp_phase_rad,error_rad\n0.5\n").find("xt.csv:2"), std::string::npos);
  // Every message names the config's key and line too.
  EXPECT_NE(load_with("").find("g.toml:7: crosstalk.table"), std::string::npos);
  std::filesystem::remove(dir_ / "xt.csv");
  const std::string cfg =
      write("g.toml", std::string(kMinimal) + "[crosstalk]\nmodel = \"table\"\ntable = \"missing.csv\"\n");
  EXPECT_THROW(load_gyro_config(cfg), InputError);
  EXPECT_THROW(load_gyro_config((dir_ / "none.toml").string()), InputError);
}

}  // namespace
}  // namespace foglab
