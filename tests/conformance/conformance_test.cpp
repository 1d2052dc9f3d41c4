// Conformance with the original interpreter: every case of ../shared/conformance/cases
// (parse errors on the same line; same object, values and attributes; domain errors where the
// reference had a run-time error). Skipped with a message when the folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hfc/cli/conformance.h"

TEST(Conformance, AllReferenceCasesPass) {
  std::filesystem::path dir = std::filesystem::path(FREP_SHARED_DIR) / "conformance" / "cases";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no conformance cases at " << dir;
  std::ostringstream log;
  hfc::ConformanceSummary s = hfc::runConformance(dir.string(), log);
  EXPECT_GT(s.passed, 0);
  EXPECT_EQ(s.failed, 0) << log.str();
  for (const hfc::ConformanceCaseResult& c : s.cases)
    for (const std::string& f : c.failures) ADD_FAILURE() << f;
}

TEST(Conformance, RunnerDetectsAWrongAnswer) {
  // A case whose expected value is wrong must fail: the runner really compares.
  std::filesystem::path tmp = std::filesystem::temp_directory_path() / "hfc_conformance_selftest";
  std::filesystem::create_directories(tmp);
  {
    std::ofstream(tmp / "wrong.hf") << "my_model(x[3], a[1]) { my_model = x[1] + 1; }\n";
    std::ofstream(tmp / "wrong.expect") << "# object=my_model X_dim=3 A_dim=1 S_dim=1\n"
                                        << "1 0 0 0\t3 1 0\n";
    std::ofstream(tmp / "right.hf") << "my_model(x[3], a[1]) { my_model = x[1] + 1; }\n";
    std::ofstream(tmp / "right.expect") << "# object=my_model X_dim=3 A_dim=1 S_dim=1\n"
                                        << "1 0 0 0\t2 1 0\n";
    std::ofstream(tmp / "err.hf") << "my_model(x[3], a[1]) {\n my_model = ; }\n";
    std::ofstream(tmp / "err.expect") << "parse-error 2 12 Expression expected\n";
  }
  std::ostringstream log;
  hfc::ConformanceSummary s = hfc::runConformance(tmp.string(), log);
  EXPECT_EQ(s.passed, 2) << log.str();
  EXPECT_EQ(s.failed, 1) << log.str();
  EXPECT_NE(log.str().find("2 passed, 1 failed"), std::string::npos);
  std::filesystem::remove_all(tmp);
}
