// sample.json: deterministic writer, validating reader, one-line errors on bad files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "cellbreak/meshes/sample_io.hpp"

namespace cellbreak::meshes {
namespace {

std::string read_error(const std::string& text) {
  try {
    sample_from_json_text(text, "bad.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

GeneratorParameters small_parameters() {
  GeneratorParameters p;
  p.eta = 3.0;
  p.configuration = 2;
  p.theta_deg = 30.0;
  p.n_reference = 60;
  return p;
}

TEST(SampleIo, RoundTripIsByteIdentical) {
  const Sample s = generate_sample(small_parameters());
  const std::string first = sample_to_json_text(s);
  const Sample back = sample_from_json_text(first, "first");
  EXPECT_EQ(sample_to_json_text(back), first);
  ASSERT_EQ(back.vertices.size(), s.vertices.size());
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    EXPECT_EQ(back.vertices[i].x, s.vertices[i].x);  // bit-identical doubles
    EXPECT_EQ(back.vertices[i].y, s.vertices[i].y);
  }
}

TEST(SampleIo, SameParametersGiveSameBytes) {
  const auto dir = std::filesystem::temp_directory_path() / "cellbreak_sample_io_determinism";
  std::filesystem::create_directories(dir);
  write_sample(generate_sample(small_parameters()), dir / "a.json");
  write_sample(generate_sample(small_parameters()), dir / "b.json");
  EXPECT_EQ(file_text(dir / "a.json"), file_text(dir / "b.json"));
  std::filesystem::remove_all(dir);
}

TEST(SampleIo, WriteLeavesNoTemporaryFile) {
  const auto dir = std::filesystem::temp_directory_path() / "cellbreak_sample_io_atomic";
  std::filesystem::remove_all(dir);
  write_sample(testing::two_by_two_sample(), dir / "s.json");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_NO_THROW(read_sample(dir / "s.json"));
  std::filesystem::remove_all(dir);
}

TEST(SampleIo, RejectsMalformedAndTruncatedJson) {
  const std::string good = sample_to_json_text(testing::two_by_two_sample());
  for (const std::string& text :
       {std::string("{ not json"), good.substr(0, good.size() / 2), std::string("")}) {
    const std::string message = read_error(text);
    EXPECT_NE(message.find("bad.json: malformed JSON"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SampleIo, RejectsUnknownFormatAndVersion) {
  const std::string good = sample_to_json_text(testing::two_by_two_sample());
  EXPECT_NE(read_error(replace_once(good, "cellbreak-sample", "other-sample")).find("format"),
            std::string::npos);
  EXPECT_NE(read_error(replace_once(good, "\"version\": 1", "\"version\": 7")).find("version"),
            std::string::npos);
}

TEST(SampleIo, RejectsMissingField) {
  const std::string good = sample_to_json_text(testing::two_by_two_sample());
  const std::string message = read_error(replace_once(good, "\"gamma\"", "\"gamma_\""));
  EXPECT_NE(message.find("bad.json: material.gamma: missing field"), std::string::npos) << message;
}

TEST(SampleIo, RejectsNegativeDiameterAndStrength) {
  const std::string good = sample_to_json_text(testing::two_by_two_sample());
  EXPECT_NE(read_error(replace_once(good, "\"diameter\": 0.05", "\"diameter\": -0.05"))
                .find("geometry.diameter"),
            std::string::npos);
  EXPECT_NE(
      read_error(replace_once(good, "\"cn\": 10000000.0", "\"cn\": -1.0")).find("material.cn"),
      std::string::npos);
  // NaN has no JSON spelling: a null in its place is not a number.
  EXPECT_NE(
      read_error(replace_once(good, "\"ct\": 10000000.0", "\"ct\": null")).find("material.ct"),
      std::string::npos);
}

TEST(SampleIo, RejectsBondNamingMissingCell) {
  const std::string good = sample_to_json_text(testing::two_by_two_sample());
  const std::string message =
      read_error(replace_once(good, "\"cells\": [\n          2,\n          3\n        ]",
                              "\"cells\": [\n          2,\n          30\n        ]"));
  EXPECT_NE(message.find("geometry.bonds[3].cells: cell 30 does not exist"), std::string::npos)
      << message;
}

TEST(SampleIo, MissingFileIsAnInputError) {
  EXPECT_THROW(read_sample("/nonexistent/sample.json"), InputError);
}

// The CLI turns bad options into one line on stderr and a non-zero exit.
TEST(SampleCli, BadOptionsGiveOneLineAndNonZeroExit) {
  const char* exe = std::getenv("CELLBREAK_EXE");
  ASSERT_NE(exe, nullptr);
  const auto dir = std::filesystem::temp_directory_path() / "cellbreak_sample_cli";
  std::filesystem::create_directories(dir);
  for (const std::string args :
       {"--eta 0.5", "--eta 12", "--cn -5", "--diameter nan", "--no-such-option 3"}) {
    const std::string err = (dir / "err.txt").string();
    const std::string cmd = std::string(exe) + " sample " + args + " -o " +
                            (dir / "s.json").string() + " 2>" + err + " >/dev/null";
    const int rc = std::system(cmd.c_str());
    EXPECT_NE(rc, 0) << args;
    const std::string text = file_text(err);
    EXPECT_FALSE(text.empty()) << args;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "one line: " << text;
    EXPECT_FALSE(std::filesystem::exists(dir / "s.json")) << args;
  }
  std::filesystem::remove_all(dir);
}

TEST(SampleCli, WritesJsonAndVtp) {
  const char* exe = std::getenv("CELLBREAK_EXE");
  ASSERT_NE(exe, nullptr);
  const auto dir = std::filesystem::temp_directory_path() / "cellbreak_sample_cli_ok";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string cmd = std::string(exe) +
                          " sample --eta 3 --config 2 --theta 30 --cells 60 -o " +
                          (dir / "s.json").string() + " >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Sample s = read_sample(dir / "s.json");
  EXPECT_EQ(s.generation.configuration, 2);
  EXPECT_DOUBLE_EQ(s.generation.theta_deg, 30.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "s.vtp"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cellbreak::meshes
