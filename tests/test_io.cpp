// Output writers: each file is written, then read back as text and checked.

#include "apps/io/csv_history.hpp"
#include "apps/io/progress_line.hpp"
#include "apps/io/pvd_collection.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace valvefsi;

namespace {

fs::path out_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path d = fs::path(VALVEFSI_BINARY_DIR) / "test_io_out" / info->test_suite_name() / info->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << p;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  const char* p = text.c_str();
  for (;;) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    out.push_back(v);
    p = end;
  }
  return out;
}

// Body of <DataArray ... Name="name" ...> ... </DataArray>.
std::string data_array(const std::string& xml, const std::string& name) {
  std::smatch m;
  const std::regex re("<DataArray[^>]*Name=\"" + name + "\"[^>]*>([^<]*)</DataArray>");
  EXPECT_TRUE(std::regex_search(xml, m, re)) << "no DataArray " << name;
  return m.size() > 1 ? m[1].str() : std::string();
}

std::string attribute(const std::string& xml, const std::string& name) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(xml, m, std::regex(name + "=\"([^\"]*)\""))) << name;
  return m.size() > 1 ? m[1].str() : std::string();
}

// Tags balance (a stack check), and xmllint accepts the file when it is installed.
void expect_well_formed_xml(const fs::path& file) {
  const std::string xml = slurp(file);
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([A-Za-z_][\w.-]*)[^>]*?(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator();
       ++it) {
    const auto& m = *it;
    if (m[1] == "/") {
      ASSERT_FALSE(stack.empty()) << "unexpected </" << m[2] << "> in " << file;
      ASSERT_EQ(stack.back(), m[2].str()) << file;
      stack.pop_back();
    } else if (m[3] != "/") {
      stack.push_back(m[2]);
    }
  }
  EXPECT_TRUE(stack.empty()) << "unclosed <" << (stack.empty() ? "" : stack.back()) << "> in "
                             << file;
  if (fs::exists("/usr/bin/xmllint")) {
    const std::string cmd = "/usr/bin/xmllint --noout '" + file.string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
}

// Unit square split along the diagonal 0-2; Gmsh-ordered P2 cells.
mesh::Mesh two_triangles() {
  mesh::Mesh m;
  m.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1},                 // vertices 0..3
             {0.5, 0}, {1, 0.5}, {0.5, 0.5}, {0.5, 1}, {0, 0.5}};  // mid nodes 4..8
  m.cells = {{0, 1, 2, 4, 5, 6}, {0, 2, 3, 6, 7, 8}};
  return m;
}

void expect_close(const std::vector<double>& got, const std::vector<double>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_LE(std::abs(got[i] - want[i]), 1e-15 * std::abs(want[i])) << "entry " << i;
}

}  // namespace

// ---------------------------------------------------------------------------------- VTU

TEST(Vtu, WritesQuadraticTrianglesAndFieldsThatReadBack) {
  const fs::path dir = out_dir();
  const mesh::Mesh mesh = two_triangles();
  io::NodalField p{"pressure [Pa]", 1, {}};
  io::NodalField u{"velocity [m/s]", 2, {}};
  for (int i = 0; i < mesh.num_nodes(); ++i) {
    p.values.push_back(1.0 / (i + 3) - 1e-7 * M_PI);
    u.values.push_back(std::sqrt(2.0) * (i + 1) * 1e-300);
    u.values.push_back(-std::exp(double(i)) * 1e250);
  }
  io::CellField q{"cell_quality", {0.123456789012345678, 1.0 / 7.0}};
  io::write_vtu(dir / "f.vtu", mesh, {p, u}, {q});
  EXPECT_FALSE(fs::exists(dir / "f.vtu.tmp"));
  expect_well_formed_xml(dir / "f.vtu");

  const std::string xml = slurp(dir / "f.vtu");
  EXPECT_EQ(attribute(xml, "NumberOfPoints"), "9");
  EXPECT_EQ(attribute(xml, "NumberOfCells"), "2");
  EXPECT_EQ(numbers(data_array(xml, "types")), (std::vector<double>{22, 22}));
  EXPECT_EQ(numbers(data_array(xml, "offsets")), (std::vector<double>{6, 12}));
  std::vector<double> conn;
  for (const auto& c : mesh.cells) conn.insert(conn.end(), c.begin(), c.end());
  EXPECT_EQ(numbers(data_array(xml, "connectivity")), conn);  // Gmsh order == VTK order

  std::vector<double> pts;
  for (const auto& x : mesh.nodes) pts.insert(pts.end(), {x.x(), x.y(), 0.0});
  EXPECT_EQ(numbers(data_array(xml, "Points")), pts);

  expect_close(numbers(data_array(xml, R"(pressure \[Pa\])")), p.values);
  std::vector<double> u3;
  for (int i = 0; i < mesh.num_nodes(); ++i) u3.insert(u3.end(), {u.values[2 * i], u.values[2 * i + 1], 0.0});
  expect_close(numbers(data_array(xml, R"(velocity \[m/s\])")), u3);
  EXPECT_NE(xml.find("Name=\"velocity [m/s]\" NumberOfComponents=\"3\""), std::string::npos);
  expect_close(numbers(data_array(xml, "cell_quality")), q.values);
}

TEST(Vtu, RejectsWrongFieldSizes) {
  const mesh::Mesh mesh = two_triangles();
  EXPECT_THROW(io::vtu_text(mesh, {{"p", 1, std::vector<double>(8)}}), std::invalid_argument);
  EXPECT_THROW(io::vtu_text(mesh, {{"u", 3, std::vector<double>(27)}}), std::invalid_argument);
  EXPECT_THROW(io::vtu_text(mesh, {}, {{"q", std::vector<double>(3)}}), std::invalid_argument);
}

TEST(Vtu, MidNodesGetTheMeanOfTheirEdgeVertices) {
  const mesh::Mesh mesh = two_triangles();
  std::vector<double> v(9, -99.0);  // garbage at mid nodes
  for (int i = 0; i < 4; ++i) v[i] = mesh.nodes[i].x() + 2.0 * mesh.nodes[i].y();
  const auto w = io::interpolate_vertex_field_to_mid_nodes(mesh, v);
  for (int i = 0; i < 9; ++i) EXPECT_DOUBLE_EQ(w[i], mesh.nodes[i].x() + 2.0 * mesh.nodes[i].y()) << i;
  EXPECT_THROW(io::interpolate_vertex_field_to_mid_nodes(mesh, std::vector<double>(4)),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------- PVD

TEST(Pvd, ListsStepsInOrderAndStaysValidAfterEveryAdd) {
  const fs::path dir = out_dir();
  io::PvdCollection pvd(dir / "run.pvd");
  expect_well_formed_xml(dir / "run.pvd");  // valid even before the first step
  const std::vector<double> times{0.0, 0.001, 0.0025, 1.0 / 3.0};
  for (std::size_t k = 0; k < times.size(); ++k) {
    pvd.add(times[k], "fields_" + std::to_string(k) + ".vtu");
    expect_well_formed_xml(dir / "run.pvd");
    EXPECT_FALSE(fs::exists(dir / "run.pvd.tmp"));
    const std::string xml = slurp(dir / "run.pvd");
    const std::regex ds("<DataSet timestep=\"([^\"]*)\"[^>]*file=\"([^\"]*)\"");
    std::size_t n = 0;
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ds); it != std::sregex_iterator();
         ++it, ++n) {
      ASSERT_LE(n, k);
      EXPECT_EQ(std::strtod((*it)[1].str().c_str(), nullptr), times[n]);
      EXPECT_EQ((*it)[2].str(), "fields_" + std::to_string(n) + ".vtu");
    }
    EXPECT_EQ(n, k + 1);
  }
}

// ---------------------------------------------------------------------------------- CSV

TEST(Csv, HeaderAndRowsAreVisibleWhileTheWriterIsAlive) {
  const fs::path dir = out_dir();
  io::CsvHistory csv(dir, {"step", "time [s]", "dt [s]", "newton_iterations", "residual"});
  EXPECT_EQ(csv.path(), dir / "history.csv");
  EXPECT_EQ(lines(slurp(csv.path())),
            (std::vector<std::string>{"step,time [s],dt [s],newton_iterations,residual"}));
  csv.row({1, 1.0 / 3.0, 1e-3, 4, 2.5e-11});
  csv.row({2, 2.0 / 3.0, 1e-3, 3, 1.234567890123456e-12});
  const auto l = lines(slurp(csv.path()));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1], "1,0.333333333333,0.001,4,2.5e-11");
  EXPECT_EQ(l[2], "2,0.666666666667,0.001,3,1.23456789012e-12");
  EXPECT_THROW(csv.row({1, 2}), std::invalid_argument);
}

TEST(Csv, AppendModeKeepsTheFileAndChecksTheHeader) {
  const fs::path dir = out_dir();
  const std::vector<std::string> cols{"step", "time [s]"};
  {
    io::CsvHistory csv(dir, cols);
    csv.row({1, 0.5});
  }
  {
    io::CsvHistory csv(dir, cols, io::CsvHistory::Mode::append);
    csv.row({2, 1.0});
  }
  EXPECT_EQ(lines(slurp(dir / "history.csv")),
            (std::vector<std::string>{"step,time [s]", "1,0.5", "2,1"}));
  try {
    io::CsvHistory csv(dir, {"step", "time [ms]"}, io::CsvHistory::Mode::append);
    FAIL() << "header mismatch accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir / "history.csv").string()), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;  // one line
    EXPECT_NE(m.find("column 2 is 'time [s]' there and 'time [ms]' here"), std::string::npos) << m;
  }
  try {  // a version that writes one more column
    io::CsvHistory csv(dir, {"step", "time [s]", "flow_in [m2/s]"}, io::CsvHistory::Mode::append);
    FAIL() << "header mismatch accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("column 3 is none there and 'flow_in [m2/s]' here"), std::string::npos)
        << e.what();
  }
  // The failed open left the file alone.
  EXPECT_EQ(lines(slurp(dir / "history.csv")).size(), 3u);
  // Append to a directory without a history starts one with the header.
  const fs::path fresh = dir / "fresh";
  fs::create_directories(fresh);
  io::CsvHistory(fresh, cols, io::CsvHistory::Mode::append).row({1, 2});
  EXPECT_EQ(lines(slurp(fresh / "history.csv")), (std::vector<std::string>{"step,time [s]", "1,2"}));
}

// --------------------------------------------------------------------------------- JSON

TEST(Json, NumbersRoundTripAndSpecialsBecomeNull) {
  const fs::path dir = out_dir();
  io::SummaryJson j;
  const std::vector<double> xs{1.0 / 3.0, -2.718281828459045e-300, 6.02214076e23, 0.1, 1e-320};
  for (std::size_t i = 0; i < xs.size(); ++i) j.set("x" + std::to_string(i), xs[i]);
  j.set("nan", std::numeric_limits<double>::quiet_NaN());
  j.set("inf", -std::numeric_limits<double>::infinity());
  j.set("steps", std::size_t{123456789012});
  j.set("converged", true);
  j.set("x0", 1.0 / 3.0);  // replacing keeps the position
  j.write(dir / "summary.json");
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
  const std::string text = slurp(dir / "summary.json");

  std::vector<std::string> keys;
  const std::regex entry("\"(\\w+)\": ([^,\\n]+)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry); it != std::sregex_iterator();
       ++it)
    keys.push_back((*it)[1]);
  EXPECT_EQ(keys, (std::vector<std::string>{"x0", "x1", "x2", "x3", "x4", "nan", "inf", "steps",
                                            "converged"}));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    std::smatch m;
    const std::string key = "x" + std::to_string(i);
    ASSERT_TRUE(std::regex_search(text, m, std::regex("\"" + key + "\": ([^,\\n]+)")));
    EXPECT_EQ(std::strtod(m[1].str().c_str(), nullptr), xs[i]) << key << " = " << m[1];
  }
  EXPECT_NE(text.find("\"nan\": null,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"inf\": null,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"steps\": 123456789012,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"converged\": true\n}"), std::string::npos) << text;
  EXPECT_EQ(text.substr(0, 2), "{\n");
  if (fs::exists("/usr/bin/python3")) {
    const std::string cmd = "/usr/bin/python3 -c \"import json,sys; json.load(open(sys.argv[1]))\" '" +
                            (dir / "summary.json").string() + "'";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
}

TEST(Json, StringsAreEscaped) {
  EXPECT_EQ(io::json_quote("say \"hi\"\\ back\nnext\ttab\x01 \xc3\xa9"),
            R"("say \"hi\"\\ back\nnext\ttab\u0001 )" "\xc3\xa9\"");
  io::SummaryJson j;
  j.set("case \"a\"", "C:\\runs\nline2");
  EXPECT_EQ(j.text(), "{\n  \"case \\\"a\\\"\": \"C:\\\\runs\\nline2\"\n}\n");
  EXPECT_EQ(io::SummaryJson{}.text(), "{}\n");
}

// ----------------------------------------------------------------------------- Progress

TEST(Progress, FormatsTimesAndEstimatesTheRest) {
  double now = 1000.0;
  io::ProgressLine line(8.0, 0.0, [&] { return now; });
  now += 83.0;
  std::ostringstream os;
  line.print(os, 120, 1.2, 3, 2.1e-11);
  // 15% done in 83 s -> 83 * 85 / 15 = 470.3 s left.
  EXPECT_EQ(os.str(),
            "step 120  t = 1.2000 s (15.0%)  newton 3  |F| 2.1e-11  elapsed 00:01:23  left ~00:07:50\n");
  EXPECT_EQ(line.format(0, 0.0, 0, 0.0, 0.0),
            "step 0  t = 0.0000 s (0.0%)  newton 0  |F| 0.0e+00  elapsed 00:00:00  left --:--:--");
}

TEST(Progress, RestartedRunEstimatesFromItsOwnProgress) {
  io::ProgressLine line(8.0, 4.0, [] { return 0.0; });
  // Restarted at t = 4: a quarter of this run's 4 s in 60 s -> 180 s left; 62.5% of the total.
  EXPECT_EQ(line.format(7, 5.0, 2, 3.3e-9, 60.0),
            "step 7  t = 5.0000 s (62.5%)  newton 2  |F| 3.3e-09  elapsed 00:01:00  left ~00:03:00");
}

TEST(Progress, HoursMinutesSeconds) {
  EXPECT_EQ(io::format_hms(0.4), "00:00:00");
  EXPECT_EQ(io::format_hms(59.6), "00:01:00");
  EXPECT_EQ(io::format_hms(3725), "01:02:05");
  EXPECT_EQ(io::format_hms(100 * 3600 + 5), "100:00:05");
  EXPECT_EQ(io::format_hms(-3), "00:00:00");
  // Past 2^63 s llround gave "-2562047788015215:-30:-8" (time.end = 1e300 left "~" that).
  EXPECT_EQ(io::format_hms(99999 * 3600.0 - 1), "99998:59:59");
  EXPECT_EQ(io::format_hms(99999 * 3600.0), "> 99999 h");
  EXPECT_EQ(io::format_hms(1e300), "> 99999 h");
  EXPECT_EQ(io::format_hms(NAN), "--:--:--");
  EXPECT_EQ(io::format_hms(INFINITY), "--:--:--");
}

TEST(Progress, ARunThatWouldNeverEndPrintsABoundNotGarbage) {
  // time.end = 1e300: one second for 0.00245 s of it.
  io::ProgressLine line(1e300, 0.0, [] { return 0.0; });
  const std::string s = line.format(1, 0.005, 3, 1e-11, 1.0);
  EXPECT_EQ(s, "step 1  t = 0.0050 s (0.0%)  newton 3  |F| 1.0e-11  elapsed 00:00:01  left > 99999 h");
  // time.dt = 1e-300: t itself is tiny.
  io::ProgressLine tiny(7.35, 0.0, [] { return 0.0; });
  const std::string t = tiny.format(1, 1e-300, 1, 1e-11, 1.0);
  EXPECT_EQ(t.substr(t.find("left")), "left > 99999 h") << t;
  // A time too large for %.4f (a dt of 1e290) in exponent form, not 300 digits.
  io::ProgressLine huge(1e296, 0.0, [] { return 0.0; });
  EXPECT_EQ(huge.format(1, 1e290, 1, 1e-11, 1.0),
            "step 1  t = 1.0000e+290 s (0.0%)  newton 1  |F| 1.0e-11  elapsed 00:00:01  left ~277:46:39");
}
