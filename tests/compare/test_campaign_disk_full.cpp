// A campaign whose disk fills up (the atomic writer's fault-injection hook,
// CELLBREAK_FAIL_WRITES: docs/cli.md, *Output paths*): the campaign stops with exit 3 and
// one last line naming the file and -o, no std::terminate, no temporary file; a resume on
// a disk with room finishes the campaign. `report` on a full disk: exit 3, one line naming
// the file and CAMPAIGN_DIR.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "campaign_fixture.hpp"

namespace cellbreak::compare {
namespace {

using namespace campaign_testing;

std::string last_line(const std::string& text) {
  const std::string trimmed = text.substr(0, text.find_last_not_of('\n') + 1);
  return trimmed.substr(trimmed.find_last_of('\n') + 1);
}

int temporaries(const fs::path& root) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    n += e.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
  }
  return n;
}

class FullDisk : public Campaign {
 protected:
  void TearDown() override {
    ::unsetenv("CELLBREAK_FAIL_WRITES");
    Campaign::TearDown();
  }
};

TEST_F(FullDisk, CampaignStopsWithOneLineAndResumes) {
  const fs::path dir = fresh_dir("full_campaign");
  const fs::path file = write_campaign(dir / "in", tiny_campaign());
  const fs::path out = dir / "out";
  ::setenv("CELLBREAK_FAIL_WRITES", "theta_45/fem/done.json", 1);
  const auto failed = run_cellbreak({"campaign", file.string(), "-o", out.string()}, dir / "log");
  ::unsetenv("CELLBREAK_FAIL_WRITES");
  EXPECT_EQ(failed.exit_code, 3);
  const std::string err = read_text(dir / "log" / "stderr.txt");
  EXPECT_EQ(err.find("terminate"), std::string::npos) << err;
  const std::string line = last_line(err);
  EXPECT_NE(line.find("cellbreak: campaign: cannot write "), std::string::npos) << err;
  EXPECT_NE(line.find("done.json (-o " + out.string() + "): No space left on device"),
            std::string::npos)
      << err;
  EXPECT_EQ(temporaries(out), 0);
  EXPECT_LT(count_done(out), 12);
  const auto resumed = run_cellbreak({"campaign", file.string(), "-o", out.string()}, dir / "log2");
  EXPECT_EQ(resumed.exit_code, 0) << read_text(dir / "log2" / "stderr.txt");
  EXPECT_EQ(count_done(out), 12);

  ::setenv("CELLBREAK_FAIL_WRITES", "report/index.html", 1);
  const auto report = run_cellbreak({"report", out.string()}, dir / "log3");
  EXPECT_EQ(report.exit_code, 3);
  const std::string report_err = read_text(dir / "log3" / "stderr.txt");
  EXPECT_EQ(report_err, "cellbreak: report: cannot write " +
                            (out / "report" / "index.html").string() + " (CAMPAIGN_DIR " +
                            out.string() + "): No space left on device\n");
  EXPECT_EQ(temporaries(out), 0);
}

}  // namespace
}  // namespace cellbreak::compare
