// `frep bench` end to end at tiny sizes on the CPU backend: each command writes its Markdown,
// CSV and JSON with the documented columns, the JSON holds the CSV's rows, the stability
// runner records a child's crash, exit status and timeout, and the chart script draws a PNG
// from a CSV.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "image/image_io.h"

namespace {

namespace fs = std::filesystem;

int run(const std::string& cmd, std::string* out = nullptr) {
  std::string text;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  int status = pclose(p);
  if (out) *out = text;
  if (!WIFEXITED(status)) return -1;
  if (WEXITSTATUS(status) != 0) std::cerr << text;
  return WEXITSTATUS(status);
}

std::string frep(const std::string& args) { return std::string(FREP_BIN) + " " + args; }

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_bench_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// RFC 4180 lines: quoted fields may hold commas and doubled quotes.
std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream f(p);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> row{""};
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        row.back() += '"', ++i;
      else if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        row.emplace_back();
      else
        row.back() += c;
    }
    rows.push_back(row);
  }
  return rows;
}

// The JSON file holds the CSV's columns and rows, cell by cell (numbers to the CSV's 6 digits).
void expectJsonMatchesCsv(const fs::path& json, const fs::path& csv,
                          const std::vector<std::string>& columns) {
  auto rows = readCsv(csv);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], columns);
  nlohmann::json j = nlohmann::json::parse(readText(json));
  EXPECT_EQ(j["columns"].get<std::vector<std::string>>(), columns);
  ASSERT_TRUE(j["device"].is_object());
  EXPECT_TRUE(j["device"].contains("GL_RENDERER"));
  EXPECT_TRUE(j["device"].contains("commit"));
  ASSERT_EQ(j["rows"].size(), rows.size() - 1);
  for (size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), columns.size()) << "CSV row " << r;
    const nlohmann::json& o = j["rows"][r - 1];
    for (size_t c = 0; c < columns.size(); ++c) {
      const nlohmann::json& v = o.at(columns[c]);
      const std::string& s = rows[r][c];
      if (v.is_null())
        EXPECT_EQ(s, "") << columns[c];
      else if (v.is_number())
        EXPECT_NEAR(v.get<double>(), std::stod(s), 1e-5 * std::max(1.0, std::fabs(std::stod(s))))
            << columns[c];
      else
        EXPECT_EQ(v.get<std::string>(), s) << columns[c];
    }
  }
}

std::string cell(const std::vector<std::vector<std::string>>& rows, size_t r,
                 const std::string& column) {
  for (size_t c = 0; c < rows[0].size(); ++c)
    if (rows[0][c] == column) return rows[r][c];
  ADD_FAILURE() << "no column " << column;
  return "";
}

TEST(BenchTable1, WritesTheTableWithItsColumns) {
  fs::path d = tempDir("table1");
  ASSERT_EQ(run(frep("bench table1 --models sphere --backends cpu --size 24x16 --frames 2 "
                     "--warmups 1 --no-plot -o " +
                     d.string())),
            0);
  const std::vector<std::string> columns{"model",     "backend",   "mode",   "method",  "frames",
                                         "median_ms", "p10_ms",    "p90_ms", "fps",     "fps_p10",
                                         "fps_p90",   "paper_fps", "ratio",  "hit_pct", "status"};
  expectJsonMatchesCsv(d / "table1.json", d / "table1.csv", columns);
  auto rows = readCsv(d / "table1.csv");
  ASSERT_EQ(rows.size(), 3u);  // the header, P and S
  EXPECT_EQ(cell(rows, 1, "mode"), "P");
  EXPECT_EQ(cell(rows, 2, "mode"), "S");
  for (size_t r = 1; r < 3; ++r) {
    EXPECT_EQ(cell(rows, r, "status"), "ok");
    EXPECT_EQ(cell(rows, r, "frames"), "2");
    double ms = std::stod(cell(rows, r, "median_ms"));
    EXPECT_GT(ms, 0);
    EXPECT_NEAR(std::stod(cell(rows, r, "fps")), 1000 / ms, 1e-3 * 1000 / ms);
    EXPECT_LE(std::stod(cell(rows, r, "p10_ms")), ms);
    EXPECT_GE(std::stod(cell(rows, r, "p90_ms")), ms);
    EXPECT_GT(std::stod(cell(rows, r, "hit_pct")), 10);
    EXPECT_EQ(cell(rows, r, "paper_fps"), "");  // the sphere is not in the paper
  }
  std::string md = readText(d / "table1.md");
  EXPECT_NE(md.find("resolution: 24x16"), std::string::npos) << md;
  EXPECT_NE(md.find("| model | backend | mode |"), std::string::npos) << md;
}

TEST(BenchTable1, PaperFigureAndRatioBesideTheCup) {
  fs::path d = tempDir("table1_cup");
  ASSERT_EQ(run(frep("bench table1 --models cup --backends cpu --size 16x16 --frames 1 "
                     "--warmups 0 --no-plot -o " +
                     d.string())),
            0);
  auto rows = readCsv(d / "table1.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(cell(rows, 1, "paper_fps"), "0.41");  // the paper's CPU column
  double ratio = std::stod(cell(rows, 1, "ratio"));
  EXPECT_NEAR(ratio, std::stod(cell(rows, 1, "fps")) / 0.41, 1e-3 * ratio);
  EXPECT_EQ(cell(rows, 2, "paper_fps"), "");  // no CPU figure with secondary rays
}

TEST(BenchAccuracy, SweepsTheKnobsAndMarksTheDefault) {
  fs::path d = tempDir("accuracy");
  ASSERT_EQ(run(frep("bench accuracy --models sphere --backends cpu --size 16x16 --frames 1 "
                     "--quick --no-plot -o " +
                     d.string())),
            0);
  const std::vector<std::string> columns{"model",
                                         "backend",
                                         "method",
                                         "config",
                                         "step",
                                         "tolerance",
                                         "stack",
                                         "is_default",
                                         "method_used",
                                         "median_ms",
                                         "missed_interior",
                                         "extra_interior",
                                         "mask_silhouette",
                                         "interior_mask_share",
                                         "depth_rel_p99",
                                         "depth_rel_max",
                                         "normal_deg_p99",
                                         "color_p99",
                                         "nonfinite_pixels",
                                         "error_score",
                                         "on_front",
                                         "status"};
  expectJsonMatchesCsv(d / "accuracy.json", d / "accuracy.csv", columns);
  auto rows = readCsv(d / "accuracy.csv");
  // quick: approx 2 steps x 2 tolerances, interval 2 stacks x 2 tolerances, analytic, auto
  ASSERT_EQ(rows.size(), 1u + 4 + 4 + 1 + 1);
  int defaults = 0, front = 0;
  std::vector<std::string> methods;
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(cell(rows, r, "status"), "ok");
    defaults += cell(rows, r, "is_default") == "1";
    front += cell(rows, r, "on_front") == "1";
    methods.push_back(cell(rows, r, "method"));
    double score = std::stod(cell(rows, r, "error_score"));
    EXPECT_DOUBLE_EQ(score, std::max(std::stod(cell(rows, r, "interior_mask_share")),
                                     std::stod(cell(rows, r, "depth_rel_p99"))));
    EXPECT_LT(score, 0.05) << cell(rows, r, "config");  // a sphere is easy for every method
  }
  EXPECT_EQ(defaults, 1);  // the scene's approx step 0.05 tolerance 1e-4
  EXPECT_GE(front, 1);
  EXPECT_EQ(std::count(methods.begin(), methods.end(), "analytic"), 1);
  EXPECT_NE(readText(d / "accuracy.md").find("Pareto front"), std::string::npos);
}

// A stability case folder with one sphere case, outside the repository.
fs::path sphereCase(const fs::path& d) {
  fs::path cases = d / "cases";
  fs::create_directories(cases);
  fs::copy_file(fs::path(FREP_ASSETS_DIR) / "models/sphere.hf", cases / "ball.hf");
  fs::copy_file(fs::path(FREP_ASSETS_DIR) / "scenes/sphere.scene", cases / "ball.scene");
  return cases;
}

const std::vector<std::string> kStabilityColumns{
    "case",        "backend",         "method",         "status",          "exit",
    "wall_s",      "render_ms",       "cost_x_sphere",  "method_used",     "hit_pct",
    "ref_hit_pct", "missed_interior", "extra_interior", "mask_silhouette", "nan_pixels",
    "inf_pixels",  "loop_cap_hits",   "stack_overflows"};

TEST(BenchStability, RunsEachMethodAgainstTheReferenceAndDrawsTheSheet) {
  fs::path d = tempDir("stability");
  fs::path cases = sphereCase(d);
  ASSERT_EQ(run(frep("bench stability --cases-dir " + cases.string() +
                     " --backends cpu --methods approx,interval --size 16x16 -o " +
                     (d / "out").string())),
            0);
  expectJsonMatchesCsv(d / "out/stability.json", d / "out/stability.csv", kStabilityColumns);
  auto rows = readCsv(d / "out/stability.csv");
  ASSERT_EQ(rows.size(), 4u);  // the header, reference, approx, interval
  EXPECT_EQ(cell(rows, 1, "method"), "reference");
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(cell(rows, r, "status"), "ok");
    EXPECT_EQ(cell(rows, r, "exit"), "0");
    EXPECT_EQ(cell(rows, r, "missed_interior"), "0");
    EXPECT_EQ(cell(rows, r, "extra_interior"), "0");
    EXPECT_EQ(cell(rows, r, "nan_pixels"), "0");
  }
  frep::Image sheet = frep::readImage((d / "out/stability_ball.png").string());
  EXPECT_EQ(sheet.width, 3 * 16 + 2 * 2);  // three tiles, two gaps
  EXPECT_EQ(sheet.height, 16);
}

// The cost column: each time over the plain sphere's with the same method used (the
// sphere's own rows are 1), empty where no baseline ran that method.
TEST(BenchStability, GivesEachTimeAsAMultipleOfTheSpheres) {
  fs::path d = tempDir("stability_cost");
  fs::path cases = sphereCase(d);
  for (const char* name : {"sphere", "sphere_search"})
    for (const char* ext : {".hf", ".scene"})
      fs::copy_file(fs::path(FREP_ASSETS_DIR) / "models/stability" / (std::string(name) + ext),
                    cases / (std::string(name) + ext));
  ASSERT_EQ(run(frep("bench stability --cases-dir " + cases.string() +
                     " --backends cpu --methods approx --frames 1 --size 16x16 -o " +
                     (d / "out").string())),
            0);
  auto rows = readCsv(d / "out/stability.csv");
  ASSERT_EQ(rows.size(), 7u);  // the header, then reference and approx of three cases
  for (size_t r = 1; r < rows.size(); ++r) {
    const std::string cost = cell(rows, r, "cost_x_sphere");
    ASSERT_FALSE(cost.empty()) << "row " << r;
    const double ratio = std::stod(cost), ms = std::stod(cell(rows, r, "render_ms"));
    EXPECT_GT(ratio, 0) << "row " << r;
    if (cell(rows, r, "case") == "sphere") EXPECT_DOUBLE_EQ(ratio, 1.0) << "row " << r;
    // the time over a baseline row (sphere or sphere_search) of the same method used
    bool matched = false;
    for (size_t b = 1; b < rows.size(); ++b) {
      const std::string name = cell(rows, b, "case");
      if ((name == "sphere" || name == "sphere_search") &&
          cell(rows, b, "method") == cell(rows, r, "method") &&
          cell(rows, b, "method_used") == cell(rows, r, "method_used") &&
          std::abs(ratio - ms / std::stod(cell(rows, b, "render_ms"))) <= 1e-3 * ratio)
        matched = true;
    }
    EXPECT_TRUE(matched) << "row " << r << ": " << cost;
  }
}

// A sphere whose red channel has no value on its +x half: the renderer writes those
// channels as 0 and reports the pixels, and the table must still count them.
TEST(BenchStability, CountsTheNanColoursTheRendererReported) {
  fs::path d = tempDir("stability_nan");
  fs::path cases = d / "cases";
  fs::create_directories(cases);
  std::ofstream(cases / "nancol.hf")
      << "nancol(x[3], a[1], s[3])\n{\n  array c[3];\n  c = [0, 0, 0];\n"
         "  s[1] = sqrt(-x[1]);\n  s[2] = 0.5;\n  s[3] = 0.5;\n"
         "  nancol = hfSphere(x, c, 4);\n}\n";
  fs::copy_file(fs::path(FREP_ASSETS_DIR) / "scenes/sphere.scene", cases / "nancol.scene");
  ASSERT_EQ(run(frep("bench stability --cases-dir " + cases.string() +
                     " --backends cpu --methods approx --size 16x16 -o " + (d / "out").string())),
            0);
  auto rows = readCsv(d / "out/stability.csv");
  ASSERT_EQ(rows.size(), 3u);  // the header, reference, approx
  EXPECT_EQ(cell(rows, 2, "method"), "approx");
  EXPECT_EQ(cell(rows, 2, "status"), "ok");
  EXPECT_GT(std::stol(cell(rows, 2, "nan_pixels")), 0);
}

TEST(BenchStability, RecordsATimeoutOfAChild) {
  fs::path d = tempDir("stability_timeout");
  fs::path cases = sphereCase(d);
  // A child that never ends, stopped at the limit.
  fs::path hang = d / "hang.sh";
  std::ofstream(hang) << "#!/bin/sh\nexec sleep 30\n";
  fs::permissions(hang, fs::perms::owner_all);
  ASSERT_EQ(run(frep("bench stability --cases-dir " + cases.string() +
                     " --backends cpu --methods approx --size 16x16 --timeout 0.3 --frep " +
                     hang.string() + " -o " + (d / "out").string())),
            0);
  auto rows = readCsv(d / "out/stability.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(cell(rows, r, "status"), "timeout");
    EXPECT_EQ(cell(rows, r, "exit"), "");
    double wall = std::stod(cell(rows, r, "wall_s"));
    EXPECT_GE(wall, 0.3);
    EXPECT_LT(wall, 10);  // killed, not waited for
  }
}

TEST(BenchStability, RecordsACrashAndAnExitStatus) {
  fs::path d = tempDir("stability_crash");
  fs::path cases = sphereCase(d);
  // The reference crashes (SIGSEGV); the method exits with status 3.
  fs::path bad = d / "bad.sh";
  std::ofstream(bad) << "#!/bin/sh\nfor a; do [ \"$a\" = --reference ] && kill -SEGV $$; done\n"
                        "echo failing; exit 3\n";
  fs::permissions(bad, fs::perms::owner_all);
  ASSERT_EQ(run(frep("bench stability --cases-dir " + cases.string() +
                     " --backends cpu --methods approx --size 16x16 --frep " + bad.string() +
                     " -o " + (d / "out").string())),
            0);
  auto rows = readCsv(d / "out/stability.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(cell(rows, 1, "status"), "signal 11 (SIGSEGV)");
  EXPECT_EQ(cell(rows, 2, "status"), "exit 3");
  EXPECT_EQ(cell(rows, 2, "exit"), "3");
  EXPECT_EQ(cell(rows, 2, "missed_interior"), "");  // no image, no comparison
}

TEST(BenchPlot, DrawsTheChartsFromACsv) {
  fs::path d = tempDir("plot");
  std::ofstream(d / "table1.csv")
      << "model,backend,mode,method,frames,median_ms,p10_ms,p90_ms,fps,fps_p10,fps_p90,"
         "paper_fps,ratio,hit_pct,status\n"
         "cup,gpu,P,analytic,2,10,9,11,100,90,110,120,0.83,30,ok\n"
         "cup,cpu,P,analytic,2,30,29,31,33,32,34,0.41,81,30,ok\n";
  std::ofstream(d / "accuracy.csv")
      << "model,backend,method,config,step,tolerance,stack,is_default,method_used,median_ms,"
         "missed_interior,extra_interior,mask_silhouette,interior_mask_share,depth_rel_p99,"
         "depth_rel_max,normal_deg_p99,color_p99,nonfinite_pixels,error_score,on_front,status\n"
         "cup,cpu,approx,approx step=0.2 tol=0.001,0.2,0.001,,0,approx,5,9,0,2,0.01,1e-3,0.01,"
         "1,0.1,0,0.01,1,ok\n"
         "cup,cpu,approx,approx step=0.05 tol=0.0001,0.05,0.0001,,1,approx,9,0,0,2,0,1e-4,1e-3,"
         "0.5,0.05,0,1e-4,1,ok\n"
         "cup,cpu,interval,interval stack=32 tol=0.0001,,0.0001,32,0,interval,20,0,0,2,0,0,0,0,"
         "0,0,0,1,ok\n";
  std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  for (const char* kind : {"table1", "accuracy"}) {
    std::string out;
    ASSERT_EQ(run(python + " " + FREP_PLOT_SCRIPT + " " + kind + " " +
                      (d / (std::string(kind) + ".csv")).string() + " " + d.string(),
                  &out),
              0)
        << out;
  }
  for (const char* png : {"table1.png", "accuracy_cup.png", "accuracy_summary.png"}) {
    frep::Image img = frep::readImage((d / png).string());
    EXPECT_GT(img.width, 200) << png;
    EXPECT_GT(img.height, 200) << png;
  }
}

}  // namespace
