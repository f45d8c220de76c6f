// `pushbelt reduced ...` as a user meets it: CSV with a header and finite SI numbers, sweeps and
// ratio lists as group columns, plots, and exit status 2 with one clear message for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/core/csv.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

using test::run_pushbelt;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double num(std::size_t row, const std::string& name) const { return std::stod(rows.at(row).at(col(name))); }
};

// The table through the project's CSV reader, row by row as text.
Csv parse(const std::string& text) {
  const CsvColumns columns = CsvColumns::parse(text, "stdout", CsvShortRow::is_error);
  Csv c;
  c.header = columns.header();
  c.rows.assign(columns.rows(), {});
  for (const std::string& h : c.header) {
    const std::vector<std::string>& cells = columns.text(h);
    for (std::size_t r = 0; r < cells.size(); ++r) c.rows[r].push_back(cells[r]);
  }
  return c;
}

Csv run_csv(const std::string& args) {
  const auto r = run_pushbelt(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  const Csv c = parse(r.out);
  for (const auto& row : c.rows) {
    EXPECT_EQ(row.size(), c.header.size()) << args;
    for (const std::string& cell : row) {
      EXPECT_EQ(cell.find("nan"), std::string::npos) << args;
      EXPECT_EQ(cell.find("inf"), std::string::npos) << args;
    }
  }
  return c;
}

void expect_refused(const std::string& args, const std::string& needle) {
  const auto r = run_pushbelt(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\nstderr: " << r.err;
}

TEST(ReducedCli, PsiHasTheDocumentedColumns) {
  const Csv c = run_csv("reduced psi --model continuous --friction coulomb --ratio 1 --tau-min -0.5 --tau-max 0.5 --points 3");
  EXPECT_EQ(c.header, (std::vector<std::string>{"tau", "psi", "Fp", "Fs", "Tp"}));
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_NEAR(c.num(1, "psi"), 1.0, 1e-9);      // MED, no torque
  EXPECT_NEAR(c.num(1, "Fs"), 20000.0, 1e-3);   // N, the scenario's clamping force
  EXPECT_GT(c.num(2, "psi"), 1.0);
  EXPECT_NEAR(c.num(2, "Fp") / c.num(2, "Fs"), c.num(2, "psi"), 1e-9);
  const Csv p = run_csv("reduced psi --model pushbelt --ratio 0.45,1,2.25 --points 5");
  EXPECT_EQ(p.header, (std::vector<std::string>{"ratio", "tau", "psi", "Fp", "Fs", "Tp", "regime", "T0"}));
  EXPECT_EQ(p.rows.size(), 15u);
  EXPECT_EQ(p.rows[0][p.col("regime")].substr(0, 4), "low_");
  EXPECT_EQ(p.rows[14][p.col("regime")], "od_positive");
}

TEST(ReducedCli, SweepsAddAGroupColumn) {
  const Csv c = run_csv("reduced psi --ratio 2.25 --points 3 --sweep gamma=0,0.04,0.08");
  EXPECT_EQ(c.header.front(), "gamma");
  ASSERT_EQ(c.rows.size(), 9u);
  EXPECT_GT(c.num(2, "psi"), c.num(8, "psi"));  // tau = 1: larger gamma, lower Psi (fig 2.15)
  const Csv k = run_csv("reduced psi --ratio 1 --points 3 --sweep operation.secondary_clamping_force=15000,25000");
  EXPECT_NEAR(k.num(2, "psi"), k.num(5, "psi"), 1e-9);  // fig 2.18
  EXPECT_NEAR(k.num(5, "Fs"), 25000.0, 1e-3);
  const Csv f = run_csv("reduced psi --model continuous --ratio 1 --points 3 --tau-min 0 --tau-max 0.6 --sweep friction=coulomb,viscoplastic");
  EXPECT_EQ(f.rows[3][0], "viscoplastic");
  const Csv m = run_csv("reduced psi --ratio 0.45 --points 3 --sweep mu1=0,0.03");
  EXPECT_GT(m.num(4, "psi"), m.num(1, "psi"));  // fig 2.17 at LOW
}

TEST(ReducedCli, EverySubcommandWritesCsv) {
  EXPECT_EQ(run_csv("reduced distribution --ratio 2 --tau 0.5").header.at(0), "pulley");
  EXPECT_EQ(run_csv("reduced traction --ratio 1 --points 4 --tau-max 0.8").header.at(1), "nu");
  EXPECT_EQ(run_csv("reduced shift --ratio 1 --points 4").header.back(), "drg_dt");
  EXPECT_EQ(run_csv("reduced shift --transient --fp-fs 1.5 --duration 0.1 --law cmm").header.at(1), "t");
  EXPECT_EQ(run_csv("reduced slip-dynamics --ratio 1 --points 4").header.at(8), "lambda_5_7");
  EXPECT_EQ(run_csv("reduced efficiency --ratio 1 --points 4").header.at(6), "eta");
  EXPECT_EQ(run_csv("reduced efficiency --versus margin --points 3").header.at(1), "margin");
}

TEST(ReducedCli, SlipDynamicsEigenvalueFollowsTheTractionSlope) {
  // Slips between the knees of the traction curve (1 %, 2.5 %), where its slope is defined.
  const Csv c = run_csv("reduced slip-dynamics --ratio 1 --nu-min 0.004 --nu-max 0.044 --points 5");
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    EXPECT_EQ(c.num(i, "lambda_5_7") < 0, c.num(i, "M_nu") > 0) << i;
    EXPECT_NEAR(c.num(i, "lambda_jacobian"), c.num(i, "lambda_5_7"), 1e-5 * std::fabs(c.num(i, "lambda_5_7")));
  }
}

TEST(ReducedCli, SlipControlDesignsForTheFallingBranch) {
  // The slip-control scenario (beltbox secondary inertia) at 2 % (rising curve, slope 1.6) and
  // 3 % (falling, -0.5): the gains are designed for the falling branch at both, so there the two
  // plants agree and the real pole is where the placement puts it, p3 = wa - a - 2 zeta wc.
  const Csv c = run_csv("reduced slip-control " + std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/p811_slip_control.yaml --setpoint 0.02,0.03");
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.num(0, "M_nu_curve"), 1.6);
  EXPECT_EQ(c.num(0, "M_nu_design"), -0.5);
  EXPECT_LT(c.num(0, "a_curve"), 0.0);  // stable open loop on the rising branch
  EXPECT_GT(c.num(0, "a_design"), 0.0);
  EXPECT_EQ(c.num(1, "a_curve"), c.num(1, "a_design"));
  const double wa = 2 * M_PI * 20, wc = 2 * M_PI * 4;
  EXPECT_NEAR(c.num(1, "real_pole"), wa - c.num(1, "a_design") - 2 * 0.8 * wc, 1e-6 * wa);
  EXPECT_GT(c.num(1, "kp"), 0.0);
  // A stable plant under gains for an unstable one answers a setpoint step more slowly.
  EXPECT_GT(c.num(0, "rise_time"), c.num(1, "rise_time"));
  expect_refused("reduced slip-control --setpoint 0.19", "--setpoint");
}

TEST(ReducedCli, OutFileAndPlot) {
  const std::string dir = std::filesystem::temp_directory_path() / "pushbelt_reduced_cli_test";
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/psi.csv", png = dir + "/psi.png";
  std::filesystem::remove(png);
  const bool have_matplotlib = std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
  const auto r = run_pushbelt("reduced psi --ratio 0.45,1 --points 5 --out " + csv + (have_matplotlib ? " --plot " + png : ""));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(parse(test::slurp(csv)).rows.size(), 10u);
  if (have_matplotlib) {
    EXPECT_GT(std::filesystem::file_size(png), 1000u);
  }
}

TEST(ReducedCli, MissingPlotToolsAreAClearError) {
  // A missing plot script or interpreter: a clear error, non-zero status, the CSV still written.
  const std::string dir = std::filesystem::temp_directory_path() / "pushbelt_reduced_cli_test";
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/noplot.csv";
  std::filesystem::remove(csv);
  auto run_with = [&](const std::string& env) {
    const std::string cmd = env + " " + std::string(PUSHBELT_BINARY) + " reduced psi --ratio 1 --points 3 --out " + csv + " --plot " + dir +
                            "/noplot.png 2>" + dir + "/err.txt";
    const int raw = std::system(cmd.c_str());
    return std::pair{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, test::slurp(dir + "/err.txt")};
  };
  const auto [s1, e1] = run_with("PUSHBELT_PLOT_SCRIPT=/nonexistent/plot_csv.py");
  EXPECT_NE(s1, 0);
  EXPECT_NE(e1.find("plot script"), std::string::npos) << e1;
  EXPECT_EQ(parse(test::slurp(csv)).rows.size(), 3u);
  std::filesystem::remove(csv);
  const auto [s2, e2] = run_with("PUSHBELT_PYTHON=/nonexistent/python3");
  EXPECT_NE(s2, 0);
  EXPECT_NE(e2.find("matplotlib"), std::string::npos) << e2;
  EXPECT_EQ(parse(test::slurp(csv)).rows.size(), 3u);
}

TEST(ReducedCli, BadInputExitsWithStatusTwo) {
  expect_refused("reduced psi --mu 0", "value > 0");
  expect_refused("reduced psi --mu -0.1", "--mu");
  expect_refused("reduced psi --set friction.block_pulley.mu=0", "friction.block_pulley.mu");
  expect_refused("reduced psi --set reduced.continuous.mu=-1 --model continuous", "reduced.continuous.mu");
  expect_refused("reduced psi --tau-max 1.5", "--tau-max: 1.5 is out of range (allowed: -1 <= value <= 1)");
  expect_refused("reduced psi --tau-min -2", "--tau-min");
  expect_refused("reduced psi --tau-min 0.5 --tau-max 0.1", "--tau-min");
  expect_refused("reduced psi --ratio 5", "--ratio: 5 is outside the reachable range");
  expect_refused("reduced psi --ratio 1,abc", "'abc' is not a number");
  expect_refused("reduced psi --points 1", "--points");
  expect_refused("reduced psi --model rubber", "unknown model 'rubber'");
  expect_refused("reduced psi --model continuous --friction sticky", "unknown friction law 'sticky'");
  expect_refused("reduced psi --model pushbelt --friction viscous", "Coulomb");
  expect_refused("reduced psi --sweep nonsense=1,2", "unknown sweep parameter");
  expect_refused("reduced psi --sweep gamma", "NAME=v1,v2");
  expect_refused("reduced psi --gamma 2", "gamma");
  expect_refused("reduced psi --mu1 -0.01", "mu1");
  expect_refused("reduced psi --set reduced.pushbelt.ratio_od=0.9", "reduced.pushbelt.ratio_od");
  expect_refused("reduced distribution --tau 3", "--tau");
  expect_refused("reduced shift --law newton", "unknown shift law");
  expect_refused("reduced shift --fp-fs-min 0", "--fp-fs-min");
  expect_refused("reduced shift --transient --rg0 9", "--rg0");
  expect_refused("reduced shift --transient --schedule /nonexistent.csv", "--schedule");
  expect_refused("reduced slip-dynamics --nu-min 0", "--nu-min");
  expect_refused("reduced efficiency --versus speed", "--versus");
  expect_refused("reduced nosuch", "nosuch");
  expect_refused("reduced", "psi, distribution, traction, shift, slip-dynamics, efficiency");
}

TEST(ReducedCli, UnreachableTorqueIsSaidClearly) {
  // Viscous friction at rg = 1 cannot carry tau = -0.9 at 20 kN: the message gives the reachable range.
  const auto r = run_pushbelt("reduced psi --model continuous --friction viscous --ratio 1 --points 3 --tau-min -0.9 --tau-max 0");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--tau-min: tau = -0.9 is beyond what the continuous model with viscous friction"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reachable: "), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace pushbelt
