// Sweep plans against answers known by construction: the grid is the full Cartesian product in a
// fixed order (the last key fastest), the ranks' shares are disjoint and cover it, bad plans are
// refused naming the file, the line and the key, and the table reads back what each case's
// summary.json holds.
#include "sim/run/sweep.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "sim/core/csv.hpp"
#include "pulleys/variator_geometry.hpp"
#include "sim/core/input_error.hpp"
#include "sim/scenario/reduced_scenario.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
using test::TempFile;

TEST(SweepPlan, TheGridIsEveryCombinationWithTheLastKeyFastest) {
  const TempFile plan("set:\n  simulation.end_time: 0.01\nvary:\n  operation.ratio: [0.5, 1, 2]\n  operation.primary_torque: [10, 20]\n");
  const SweepPlan p = read_sweep_plan(plan.path());
  ASSERT_EQ(p.axes.size(), 2u);
  const std::vector<SweepCase> cases = p.cases();
  ASSERT_EQ(cases.size(), 6u);
  const std::vector<std::pair<std::string, std::string>> expected = {{"0.5", "10"}, {"0.5", "20"}, {"1", "10"},
                                                                     {"1", "20"},   {"2", "10"},   {"2", "20"}};
  std::set<std::string> ids;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].values[0], expected[i].first);
    EXPECT_EQ(cases[i].values[1], expected[i].second);
    ids.insert(cases[i].id);
    // The shared set first, then the case's own values.
    ASSERT_EQ(cases[i].sets.size(), 3u);
    EXPECT_EQ(cases[i].sets[0].key, "simulation.end_time");
    EXPECT_EQ(cases[i].sets[1].key, "operation.ratio");
    EXPECT_EQ(cases[i].sets[2].value, expected[i].second);
  }
  EXPECT_EQ(ids.size(), 6u);
  EXPECT_EQ(cases.front().id, "case_0000");
  EXPECT_EQ(cases.back().id, "case_0005");
  EXPECT_NO_THROW(check_sweep_cases(p, {}));
}

TEST(SweepPlan, RanksShareTheCasesWithoutOverlap) {
  const TempFile plan("vary:\n  operation.primary_torque: [1, 2, 3, 4, 5, 6, 7]\n");
  const std::vector<SweepCase> all = read_sweep_plan(plan.path()).cases();
  for (int size : {1, 2, 3, 8}) {
    std::multiset<std::string> seen;
    for (int rank = 0; rank < size; ++rank) {
      for (const SweepCase& c : cases_of_rank(all, rank, size)) seen.insert(c.id);
    }
    EXPECT_EQ(seen.size(), all.size()) << size;
    for (const SweepCase& c : all) EXPECT_EQ(seen.count(c.id), 1u) << size;
  }
}

void expect_plan_refused(const std::string& text, const std::string& key, int line) {
  const TempFile plan(text);
  try {
    read_sweep_plan(plan.path());
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), plan.path());
  }
}

TEST(SweepPlan, BadPlansAreRefusedNamingTheKeyAndLine) {
  expect_plan_refused("set:\n  simulation.end_time: 0.01\n", "vary", 0);
  expect_plan_refused("vary: {}\n", "vary", 1);
  expect_plan_refused("vary:\n  operation.ratio: []\n", "vary.operation.ratio", 2);
  expect_plan_refused("vary:\n  operation.ratio: 0.5\n", "vary.operation.ratio", 2);
  expect_plan_refused("vary:\n  operation.ratio: [0.5, [1, 2]]\n", "vary.operation.ratio", 2);
  expect_plan_refused("vary:\n  operation.ratio: [0.5]\nwobble: 1\n", "wobble", 3);
  expect_plan_refused("set:\n  operation.ratio: 1\nvary:\n  operation.ratio: [0.5]\n", "vary.operation.ratio", 4);
  expect_plan_refused("vary:\n  operation.ratio: [0.5]\nset:\n  operation.ratio: 1\n", "set.operation.ratio", 4);
  expect_plan_refused("scenario: /nonexistent/pushbelt.yaml\nvary:\n  operation.ratio: [0.5]\n", "scenario", 1);
  expect_plan_refused("vary:\n  a.b: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n  c.d: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n  e.f: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
                      "  g.h: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n  i.j: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n  k.l: [1, 2]\n",
                      "vary", 0);
}

TEST(SweepPlan, ABadScenarioValueNamesTheCase) {
  const TempFile plan("vary:\n  operation.ratio: [1, 99]\n");
  const SweepPlan p = read_sweep_plan(plan.path());
  try {
    check_sweep_cases(p, {});
    ADD_FAILURE() << "ratio 99 accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("case_0001 (operation.ratio = 99)"), std::string::npos) << what;
    EXPECT_NE(what.find("operation.ratio"), std::string::npos) << what;
  }
  try {
    check_sweep_cases(read_sweep_plan(TempFile("vary:\n  operation.wobble: [1]\n").path()), {});
    ADD_FAILURE() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("operation.wobble"), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, TheScenarioIsFoundBesideThePlan) {
  const fs::path dir = fs::temp_directory_path() / "pushbelt_sweep_scenario_test";
  fs::create_directories(dir);
  std::ofstream(dir / "mine.yaml") << "operation:\n  ratio: 2.0\n";
  std::ofstream(dir / "plan.yaml") << "scenario: mine.yaml\nvary:\n  operation.primary_torque: [10]\n";
  const SweepPlan p = read_sweep_plan((dir / "plan.yaml").string());
  ASSERT_TRUE(p.scenario_file.has_value());
  EXPECT_TRUE(fs::equivalent(*p.scenario_file, dir / "mine.yaml"));
  fs::remove_all(dir);
}

// The plans of thesis fig 2.19 (assets/sweeps): every case resolves; the torques are the 19 torque
// ratios -0.9..0.9 of the reduced pushbelt model's capacity at the plan's ratio and 20 kN (eq 2.36:
// a model change that moves Tmax leaves a stale plan, and this fails); the cap is 3 revolutions and
// the window a quarter of one at the plan's speed, from the variator's geometry.
TEST(SweepPlan, TheFig219PlansAreTheThesisTorqueRatiosAtEachRatio) {
  for (const std::string name : {"low", "med", "od"}) {
    SCOPED_TRACE(name);
    const SweepPlan p = read_sweep_plan(std::string(PUSHBELT_SOURCE_DIR) + "/assets/sweeps/fig2_19_" + name + ".yaml");
    EXPECT_NO_THROW(check_sweep_cases(p, {}));
    ASSERT_TRUE(p.scenario_file.has_value());
    const Scenario s = load_scenario(*p.scenario_file, p.sets);
    EXPECT_EQ(s.operation.secondary_clamping_force, 20000.0);
    const std::vector<SweepCase> cases = p.cases();
    ASSERT_EQ(cases.size(), 19u);
    const PsiSolver model = belt_solver(s, BeltModelKind::pushbelt, s.operation.ratio);
    for (int i = 0; i < 19; ++i) {
      const double tau = -0.9 + 0.1 * i, Tp = std::stod(cases[i].values[0]);
      const double capacity = model.reference_torque(s.operation.secondary_clamping_force, tau >= 0 ? 1 : -1);
      EXPECT_NEAR(Tp / capacity, tau, 1e-4) << cases[i].id;
    }
    const BeltPath path = belt_path_for_ratio(s.variator_dims(), s.operation.ratio);
    const double revolution = s.belt.length / (s.operation.primary_speed * path.Rp);
    EXPECT_NEAR(s.simulation.end_time / revolution, 3.0, 0.01);
    EXPECT_NEAR(s.simulation.average_window / revolution, 0.25, 0.0025);
    const double belt_speed = s.operation.primary_speed * path.Rp;
    EXPECT_GT(belt_speed, 9.0);
    EXPECT_LT(belt_speed, 11.5);
  }
}

TEST(SweepTable, OneRowPerCaseWithItsSummaryScalars) {
  const TempFile plan("vary:\n  operation.primary_torque: [10, 20, 30]\n");
  const SweepPlan p = read_sweep_plan(plan.path());
  const fs::path runs = fs::temp_directory_path() / "pushbelt_sweep_table_test";
  fs::remove_all(runs);
  fs::create_directories(runs / "case_0000");
  fs::create_directories(runs / "case_0002");
  std::ofstream(runs / "case_0000" / "summary.json") << R"({"status": "steady", "psi": 1.25, "blocks": 361, "step_limits": {"a": 1}})";
  std::ofstream(runs / "case_0002" / "summary.json") << R"({"status": "diverged", "psi": 0.5, "extra": 7})";
  const std::string path = (runs / "sweep.csv").string();
  std::ofstream(path) << sweep_table(p, runs.string());
  const CsvColumns t = CsvColumns::read(path);
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.text("id"), (std::vector<std::string>{"case_0000", "case_0001", "case_0002"}));
  EXPECT_EQ(t.text("status"), (std::vector<std::string>{"steady", "not run", "diverged"}));
  EXPECT_EQ(t.text("operation.primary_torque"), (std::vector<std::string>{"10", "20", "30"}));
  // Numbers as written; an empty cell where a case has no value.
  EXPECT_EQ(t.text("psi"), (std::vector<std::string>{"1.25", "", "0.5"}));
  EXPECT_EQ(t.text("blocks"), (std::vector<std::string>{"361", "", ""}));
  EXPECT_EQ(t.text("extra"), (std::vector<std::string>{"", "", "7"}));
  EXPECT_FALSE(t.has("step_limits"));  // only scalars
  fs::remove_all(runs);
}

}  // namespace
}  // namespace pushbelt
