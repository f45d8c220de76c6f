// The numbers of the validation report on inputs whose answers are known by hand: differences,
// interpolation, batch-mean errors, the averages of a synthetic time series, the metric checks and
// the reading of run outputs (including cut-short files).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "sim/core/input_error.hpp"
#include "sim/validation/io.hpp"
#include "sim/validation/metrics.hpp"
#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

TEST(ValidationMetrics, DifferenceStatsByHand) {
  const DifferenceStats s = difference_stats({1, 2, 3}, {1, 1, 1});  // differences 0, 1, 2
  EXPECT_EQ(s.count, 3);
  EXPECT_DOUBLE_EQ(s.max_abs, 2.0);
  EXPECT_DOUBLE_EQ(s.mean, 1.0);
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(difference_stats({-4}, {0}).max_abs, 4.0);
  EXPECT_EQ(difference_stats({}, {}).count, 0);
  EXPECT_THROW(difference_stats({1}, {1, 2}), std::invalid_argument);
}

TEST(ValidationMetrics, InterpolationIsLinearAndClampsAtTheEnds) {
  const std::vector<double> x = {0, 1, 3}, y = {0, 10, 30};
  EXPECT_DOUBLE_EQ(interpolate(x, y, 0.5), 5.0);
  EXPECT_DOUBLE_EQ(interpolate(x, y, 2.0), 20.0);
  EXPECT_DOUBLE_EQ(interpolate(x, y, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(interpolate(x, y, 7.0), 30.0);
}

TEST(ValidationMetrics, BatchMeanErrorFromTheBatchSpread) {
  // Two batches with means 0 and 2: mean 1, standard error sqrt(((0-1)^2 + (2-1)^2) / 1 / 2) = 1.
  const MeanWithError m = batch_mean({0, 0, 2, 2}, 2);
  EXPECT_DOUBLE_EQ(m.mean, 1.0);
  EXPECT_DOUBLE_EQ(m.standard_error, 1.0);
  // A constant series has no error however it is cut.
  EXPECT_DOUBLE_EQ(batch_mean(std::vector<double>(100, 3.5)).standard_error, 0.0);
  // Fewer samples than two per batch: the samples' own spread (sample standard deviation).
  const MeanWithError few = batch_mean({1, 3}, 5);
  EXPECT_DOUBLE_EQ(few.mean, 2.0);
  EXPECT_DOUBLE_EQ(few.standard_error, std::sqrt(2.0));
  // Correlated samples: a slow ramp cut into batches has a large error, though neighbours agree.
  std::vector<double> ramp;
  for (int i = 0; i < 1000; ++i) ramp.push_back(i / 1000.0);
  EXPECT_GT(batch_mean(ramp, 5).standard_error, 0.1);
}

TEST(ValidationMetrics, RatioErrorAddsRelativeErrorsInQuadrature) {
  const MeanWithError a{2.0, 0.2, 10}, b{1.0, 0.1, 10};
  EXPECT_NEAR(ratio_standard_error(a, b), 2.0 * std::sqrt(0.02), 1e-12);
}

TEST(ValidationMetrics, ChecksAndTheirJson) {
  MetricSet set;
  set.add({"a.within", 0.5, "-", {}, 1.0, "why"});
  set.add({"b.above", 1.5, "-", {}, 1.0, "why"});
  set.add({"c.reported", 42.0, "N", {}, {}, "only reported"});
  set.add({"d.at_least", 0.0, "-", 1.0, {}, "flag"});
  set.add({"e.no_data", std::nan(""), "-", {}, {}, "no data"});
  EXPECT_EQ(set.checked_count(), 3);
  EXPECT_EQ(set.failed_count(), 2);
  EXPECT_TRUE(set.find("a.within")->passed());
  EXPECT_FALSE(set.find("b.above")->passed());
  EXPECT_TRUE(set.find("c.reported")->passed());
  EXPECT_FALSE(set.find("d.at_least")->passed());
  EXPECT_THROW(set.add({"a.within", 0, "-", {}, {}, ""}), std::logic_error);
  const std::string json = set.json();
  EXPECT_NE(json.find("\"checked\": 3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"failed\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"b.above\": {"), std::string::npos) << json;
  EXPECT_NE(json.find("\"upper\": 1"), std::string::npos) << json;
  // A metric without data keeps its key but no value (never NaN in JSON).
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
  EXPECT_NE(set.markdown_table("b.").find("**FAIL**"), std::string::npos);
  EXPECT_EQ(set.markdown_table("a.").find("b.above"), std::string::npos);
}

// A measured cause is a diagnosis: the check stays failed and still counts as a failure; a
// passing check never takes one.
TEST(ValidationMetrics, DiagnosedFailuresAreStillFailures) {
  MetricSet set;
  set.add({"psi.low.x", 2.0, "-", {}, 1.0, "why"});
  set.add({"psi.low.y", 0.5, "-", {}, 1.0, "why"});
  set.add({"psi.od.x", 3.0, "-", {}, 1.0, "why"});
  EXPECT_EQ(set.failed_count(), 2);
  EXPECT_EQ(set.diagnosed_count(), 0);
  EXPECT_EQ(set.diagnose("psi.low.", "wedging"), 1);  // only the failed one of the two
  EXPECT_TRUE(set.find("psi.low.x")->diagnosed());
  EXPECT_FALSE(set.find("psi.low.y")->diagnosed());
  EXPECT_TRUE(set.find("psi.low.y")->diagnosis.empty());
  EXPECT_EQ(set.failed_count(), 2);
  EXPECT_EQ(set.diagnosed_count(), 1);
  EXPECT_EQ(set.passed_count(), 1);
  EXPECT_EQ(set.find("psi.low.x")->status(), "fail");
  const std::string json = set.json();
  EXPECT_NE(json.find("\"failed\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"diagnosed\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"diagnosis\": \"wedging\""), std::string::npos) << json;
  EXPECT_NE(set.markdown_table("psi.low.").find("**FAIL** (cause measured)"), std::string::npos);
  EXPECT_EQ(set.markdown_table("psi.od.").find("cause measured"), std::string::npos);
}

// A failed check is a reduced-model simplification only when an ablation's value of the same
// metric lies inside the same tolerance; an ablation still outside it changes nothing, and a
// passing check takes no ablation.
TEST(ValidationMetrics, AnAblationWithinTheToleranceMakesASimplification) {
  MetricSet set;
  set.add({"a.both", 2.0, "-", 0.5, 1.5, "why"});
  set.add({"a.still", 3.0, "-", {}, 1.0, "why"});
  set.add({"a.pass", 0.9, "-", {}, 1.0, "why"});
  set.add({"a.absent", 4.0, "-", {}, 1.0, "why"});
  const std::map<std::string, double> values = {{"a.both", 1.2}, {"a.still", 1.01}, {"a.pass", 5.0}};
  EXPECT_EQ(set.add_ablation("abl", "simulation.disable=x", values), 2);
  EXPECT_TRUE(set.find("a.both")->simplification());
  EXPECT_EQ(set.find("a.both")->status(), "simplification");
  EXPECT_FALSE(set.find("a.still")->simplification());  // 1.01 > 1: outside by a hair is outside
  EXPECT_TRUE(set.find("a.pass")->ablations.empty());
  EXPECT_EQ(set.passed_count(), 1);
  EXPECT_EQ(set.simplification_count(), 1);
  EXPECT_EQ(set.failed_count(), 2);
  // Below the lower bound of a two-sided tolerance is outside too, and NaN never passes.
  EXPECT_EQ(set.add_ablation("abl2", "k=v", {{"a.still", std::nan("")}, {"a.absent", 0.2}}), 2);
  EXPECT_FALSE(set.find("a.still")->simplification());
  EXPECT_TRUE(set.find("a.absent")->simplification());
  MetricSet lower;
  lower.add({"b", 2.0, "-", 0.5, 1.5, "why"});
  lower.add_ablation("abl", "k=v", {{"b", 0.4}});
  EXPECT_FALSE(lower.find("b")->simplification());
  const std::string json = set.json({"", true, "warm", {"belt.play=0.0003"}});
  EXPECT_NE(json.find("\"simplifications\": 2"), std::string::npos) << json;
  EXPECT_NE(json.find("\"status\": \"simplification\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"switches\": \"simulation.disable=x\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"quick\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"start\": \"warm\""), std::string::npos) << json;
  EXPECT_NE(json.find("belt.play=0.0003"), std::string::npos) << json;
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
}

// An ablation's metrics.json read back: the overrides, the plan and every value (a metric without
// one as NaN); a file that is not a validation's is an InputError naming --ablation.
TEST(ValidationMetrics, AblationMetricsReadBackFromMetricsJson) {
  const std::string dir = "/tmp/pushbelt_ablation_read_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  MetricSet set;
  set.add({"a.x", 2.5, "-", {}, 1.0, "why"});
  set.add({"a.none", std::nan(""), "-", {}, 1.0, "why"});
  {
    std::ofstream f(dir + "/metrics.json");
    f << set.json({"assets/scenarios/p811_deformable.yaml", true, "cold", {"simulation.disable=block_inertia"}});
  }
  const AblationMetrics a = read_ablation_metrics(dir);
  ASSERT_EQ(a.identity.overrides.size(), 1u);
  EXPECT_EQ(a.identity.overrides[0], "simulation.disable=block_inertia");
  EXPECT_EQ(a.identity.scenario, "assets/scenarios/p811_deformable.yaml");
  EXPECT_TRUE(*a.identity.quick);
  EXPECT_EQ(a.identity.start, "cold");
  EXPECT_DOUBLE_EQ(a.values.at("a.x"), 2.5);
  EXPECT_TRUE(std::isnan(a.values.at("a.none")));
  {
    std::ofstream f(dir + "/metrics.json");
    f << "{\"checked\": 1}";
  }
  try {
    read_ablation_metrics(dir);
    ADD_FAILURE() << "a metrics.json without metrics was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--ablation"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(dir + "/metrics.json"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(read_ablation_metrics(dir), InputError);
}

// A synthetic time series: constant forces and speeds, energies growing linearly in time.
std::string synthetic_time_series() {
  std::ostringstream s;
  s << "time,Tp,Ts,Fp,Fs,omega_p,omega_s,ratio_geometric,band_tension,compression_lower,compression_upper,input_work,output_work,"
       "stored,dissipated_block_pulley,dissipated_ring_ring\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.001 * i;
    // Before t = 0.05 the run is still ramping: different values, which the average must skip.
    const bool early = t < 0.05 - 1e-12;
    s << t << "," << (early ? 10 : 50) << "," << (early ? 10 : 49) << "," << (early ? 1000 : 3000) << ",2000,100,"
      << (early ? 100 : 99) << ",1,2500,800,0," << 5000 * t << "," << 4900 * t << ",7," << 60 * t << "," << 40 * t << "\n";
  }
  s << "0.101,1,2,3\n";  // a row cut short by an interrupted run: ignored
  return s.str();
}

TEST(ValidationIo, TimeSeriesAveragesFormRatiosOfMeans) {
  const CsvColumns ts = CsvColumns::parse(synthetic_time_series(), "synthetic");
  EXPECT_EQ(ts.rows(), 101u);
  const double Rs = 0.05, cos_beta = std::cos(11.0 * std::numbers::pi / 180.0);
  const RunAverages a = average_time_series(ts, 0.05, Rs, cos_beta);
  EXPECT_EQ(a.samples, 51);
  EXPECT_DOUBLE_EQ(a.Tp.mean, 50.0);
  EXPECT_NEAR(a.psi, 1.5, 1e-12);
  EXPECT_NEAR(a.psi_error, 0.0, 1e-12);
  EXPECT_NEAR(a.slip, 0.01, 1e-12);  // 1 - (99/100)/1
  // mu_eff = Ts cos(beta) / (2 min(Fp, Fs) Rs), eq 3.1
  EXPECT_NEAR(a.traction, 49.0 * cos_beta / (2.0 * 2000.0 * Rs), 1e-12);
  EXPECT_NEAR(a.efficiency, 49.0 * 99.0 / (50.0 * 100.0), 1e-12);
  EXPECT_NEAR(a.loss_power.at("block_pulley"), 60.0, 1e-9);
  EXPECT_NEAR(a.loss_power.at("ring_ring"), 40.0, 1e-9);
  EXPECT_EQ(a.loss_power.count("block_ring"), 0u);  // a column the series has not got
  EXPECT_NEAR(a.work_in_rate, 5000.0, 1e-9);
  EXPECT_NEAR(a.work_out_rate, 4900.0, 1e-9);
  EXPECT_NEAR(a.stored_change_rate, 0.0, 1e-9);
}

TEST(ValidationIo, CsvColumnsNameWhatIsMissing) {
  const CsvColumns c = CsvColumns::parse("a,b\n1,x\n", "table.csv");
  EXPECT_EQ(c.text("b").at(0), "x");
  EXPECT_DOUBLE_EQ(c.numbers("a").at(0), 1.0);
  try {
    c.numbers("b");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("table.csv"), std::string::npos);
  }
  EXPECT_THROW(c.text("z"), std::runtime_error);
  EXPECT_THROW(CsvColumns::parse("", "empty.csv"), std::runtime_error);
}

TEST(ValidationIo, SummaryCutShortIsNotFinished) {
  const std::string complete =
      "{\n  \"status\": \"steady\",\n  \"Fs\": 20000,\n  \"energy_balance_error\": 0.001,\n  \"blocks\": 361,\n  \"play\": 0.0002,\n"
      "  \"block_mass\": 0.0028,\n  \"sim_time\": 0.1,\n  \"wall_time\": 50,\n  \"steady_since\": 0.08,\n  \"stage_seconds\": {}\n}\n";
  const test::TempFile good(complete, ".json");
  const std::optional<RunSummary> s = read_run_summary(good.path());
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, "steady");
  EXPECT_EQ(s->blocks, 361);
  EXPECT_DOUBLE_EQ(s->sim_time, 0.1);
  const test::TempFile cut(complete.substr(0, complete.size() / 2), ".json");
  EXPECT_FALSE(read_run_summary(cut.path()));
  EXPECT_FALSE(read_run_summary("/nonexistent/summary.json"));
}

// The operating clock starts at 0 for slip against rg, at the zero-load phase's end for slip
// against rs0, and nowhere (NaN) when that phase never ended.
TEST(ValidationIo, SummaryGivesWhereTheOperatingClockStarts) {
  const std::string head =
      "{\n  \"status\": \"end_time\",\n  \"Fs\": 20000,\n  \"energy_balance_error\": 0.001,\n  \"blocks\": 361,\n"
      "  \"play\": 0.0002,\n  \"block_mass\": 0.0028,\n  \"sim_time\": 0.5,\n  \"wall_time\": 50,\n  \"steady_since\": -1,\n";
  const std::string tail = "  \"stage_seconds\": {}\n}\n";
  const test::TempFile geometric(head + "  \"slip_reference\": \"geometric\",\n" + tail, ".json");
  EXPECT_EQ(read_run_summary(geometric.path())->operating_clock_start, 0.0);
  const test::TempFile ended(head + "  \"slip_reference\": \"zero-load\",\n  \"zero_load\": {\"measured\": true, \"ratio\": 0.99, "
                             "\"slip_against_geometric\": 0.01, \"settled\": true, \"spread\": 1e-4, \"end_time\": 0.125},\n" + tail,
                             ".json");
  EXPECT_DOUBLE_EQ(read_run_summary(ended.path())->operating_clock_start, 0.125);
  const test::TempFile open(head + "  \"slip_reference\": \"zero-load\",\n  \"zero_load\": {\"measured\": false},\n" + tail, ".json");
  EXPECT_TRUE(std::isnan(read_run_summary(open.path())->operating_clock_start));
}

}  // namespace
}  // namespace pushbelt
