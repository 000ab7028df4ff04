// Loading and rejecting board files (config/board_config.hpp): every error names the board file, its line and key.
#include "foglab/config/board_config.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "foglab/core/error.hpp"
#include "temp_dir.hpp"

namespace foglab {
namespace {

namespace fs = std::filesystem;

std::string axis_toml(const std::string& model_line, int bits = 15, const std::string& extra = "") {
  return "[optics]\ncoil_length_m = 2000\ncoil_diameter_m = 0.1\nwavelength_nm = 1550\n[loop]\nramp_bits = " +
         std::to_string(bits) + "\n[crosstalk]\n" + model_line + "\n" + extra;
}

class BoardFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = foglab::test::make_temp_dir("foglab_board_");
    write("x.toml", axis_toml("model = \"linear\"\nk = 1.6e-7"));
    write("y.toml", axis_toml("model = \"none\""));
    write("z.toml", axis_toml("model = \"none\""));
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  BoardConfig load(const std::string& text) {
    write("BOARD.toml", text);
    return load_board_config((dir_ / "BOARD.toml").string());
  }
  // The error names the board file, the line and the key.
  void expect_rejected(const std::string& text, int line, const std::string& fragment) {
    try {
      load(text);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      const std::string m = e.what();
      const std::string where = (dir_ / "BOARD.toml").string() + ":" + std::to_string(line) + ":";
      EXPECT_EQ(m.rfind(where, 0), 0u) << m;
      EXPECT_NE(m.find(fragment), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }
  fs::path dir_;
};

const char* kGood = R"(name = "imu"
axes = ["x.toml", "y.toml", "z.toml"]
[crosstalk]
matrix_k = [[1.6e-7, 5e-8, -3e-8],
            [4e-8, 2e-7, 2e-8],
            [6e-8, -4e-8, 0]]
)";

TEST_F(BoardFile, LoadsAxesRelativeToTheBoardFileAndReconcilesTheSelfTerms) {
  const BoardConfig b = load(kGood);
  EXPECT_EQ(b.name, "imu");
  EXPECT_EQ(b.axis_paths[1], (dir_ / "y.toml").lexically_normal().string());
  EXPECT_EQ(b.matrix_k[0][1], 5e-8);
  EXPECT_EQ(b.matrix_k[2][1], -4e-8);
  // x: its own linear k, agreeing with the diagonal; y: "none" takes the diagonal; z: none and 0 stays none.
  EXPECT_EQ(b.axes[0].crosstalk.model, CrosstalkModel::kLinear);
  EXPECT_EQ(b.axes[0].crosstalk.k, 1.6e-7);
  EXPECT_EQ(b.axes[1].crosstalk.model, CrosstalkModel::kLinear);
  EXPECT_EQ(b.axes[1].crosstalk.k, 2e-7);
  EXPECT_EQ(b.axes[2].crosstalk.model, CrosstalkModel::kNone);
  EXPECT_EQ(b.source, CrosstalkSource::kFeedback);
}

TEST_F(BoardFile, RejectsAMissingAxisFile) {
  expect_rejected("axes = [\"x.toml\", \"nope.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[0,0,0],[0,0,0],[0,0,0]]\n",
                  1, "axes[1]: cannot open the axis config");
}

TEST_F(BoardFile, RejectsWrongMatrixShapes) {
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],[0,0,0]]\n", 3,
                  "crosstalk.matrix_k: expected a 3x3 array");
  expect_rejected(
      "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],\n[0,0],\n[0,0,0]]\n", 4,
      "row 1: expected three numbers");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = 0.1\n", 3,
                  "expected a 3x3 array");
  expect_rejected("axes = [\"x.toml\", \"y.toml\"]\n[crosstalk]\nmatrix_k = [[0,0,0],[0,0,0],[0,0,0]]\n", 1,
                  "axes: expected three gyro config paths");
  expect_rejected(
      "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],[0,\"a\",0],[0,0,0]]\n", 3,
      "matrix_k[1][1]: expected a number");
}

TEST_F(BoardFile, RejectsUnknownKeys) {
  expect_rejected(std::string(kGood) + "source_typo = \"drive\"\n", 7, "crosstalk.source_typo: unknown key");
  expect_rejected("axis = 1\n" + std::string(kGood), 1, "axis: unknown section or key");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nsource = \"drive\"\n", 2,
                  "crosstalk.matrix_k: required key is missing");
}

TEST_F(BoardFile, RejectsNonFiniteAndOutOfRangeNumbers) {
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,nan,0],[0,0,0],[0,0,0]]\n",
                  3, "matrix_k[0][1]: must be finite");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],[0,0,0],[0,-inf,0]]\n",
                  3, "matrix_k[2][1]: must be finite");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],[0,-0.06,0],[0,0,0]]\n",
                  3, "matrix_k[1][1]: value -0.06 is out of range [-0.05, 0.05]");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0.2,0],[0,0,0],[0,0,0]]\n",
                  3, "out of range [-0.05, 0.05]");
}

TEST_F(BoardFile, RejectsASelfTermThatContradictsTheAxisFile) {
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[2e-7,0,0],[0,0,0],[0,0,0]]\n",
                  3, "matrix_k[0][0]: the self term 2e-07 contradicts axis 0");
  write("y.toml", axis_toml("model = \"sine\"\namplitude_rad = 1e-6"));
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\nmatrix_k = [[1.6e-7,0,0],[0,1e-7,0],[0,0,0]]\n",
                  3, "matrix_k[1][1]: must be 0: the self term of axis 1");
}

TEST_F(BoardFile, RejectsMixedDacsSourcesAndInjectorCrosstalk) {
  write("z.toml", axis_toml("model = \"none\"", 16));
  expect_rejected(kGood, 2, "ramp_bits 16");
  write("z.toml", axis_toml("model = \"none\"\nsource = \"drive\""));
  expect_rejected(kGood, 3, "crosstalk.source: axis 2");
  write("z.toml", axis_toml("model = \"none\"", 15, "[injector]\ncrosstalk_k = 1e-8\n"));
  expect_rejected(kGood, 2, "crosstalk_k");
  write("z.toml", axis_toml("model = \"none\"", 15, "[suppression]\nmethod = \"zero-mean-2pi\"\n"));
  expect_rejected(kGood, 2, "runs no suppression method");
}

TEST_F(BoardFile, LoadsPairTablesAndRejectsBadOnes) {
  write("xy.csv", "ramp_phase_rad,error_rad\n0,1e-7\n3.14159,-1e-7\n");
  const std::string base = "axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\n"
                           "matrix_k = [[1.6e-7,0,0],[0,0,0],[0,0,0]]\n";
  const BoardConfig b = load(base + "[[crosstalk.pair]]\naxis = 0\ndac = 1\ntable = \"xy.csv\"\n");
  EXPECT_TRUE(b.has_pair_table(0, 1));
  EXPECT_FALSE(b.has_pair_table(1, 0));
  EXPECT_EQ(b.pair_table[0][1].error_rad.size(), 2u);
  expect_rejected(base + "[[crosstalk.pair]]\naxis = 0\ndac = 0\ntable = \"xy.csv\"\n", 4, "a pair needs two axes");
  expect_rejected(base + "[[crosstalk.pair]]\naxis = 1\ndac = 3\ntable = \"xy.csv\"\n", 6,
                  "crosstalk.pair.dac: expected an axis");
  expect_rejected(base + "[[crosstalk.pair]]\naxis = 0\ndac = 1\ntable = \"nope.csv\"\n", 7,
                  "cannot open the crosstalk table");
  expect_rejected(base + "[[crosstalk.pair]]\naxis = 0\ndac = 1\ntable = \"xy.csv\"\ngain = 2\n", 8,
                  "crosstalk.pair.gain: unknown key");
  expect_rejected("axes = [\"x.toml\", \"y.toml\", \"z.toml\"]\n[crosstalk]\n"
                  "matrix_k = [[1.6e-7,5e-8,0],[0,0,0],[0,0,0]]\n[[crosstalk.pair]]\naxis = 0\ndac = 1\n"
                  "table = \"xy.csv\"\n",
                  4, "matrix_k[0][1] must be 0");
}

TEST_F(BoardFile, AnAxisFilesOwnErrorNamesThatFile) {
  write("y.toml", axis_toml("model = \"linear\"\nk = nan"));
  try {
    load(kGood);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("y.toml:9: crosstalk.k: must be finite"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace foglab
