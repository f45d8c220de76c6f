// `pushbelt experiment slip-control` as a user meets it before any run starts: every case's
// controller is checked first, so the reference's bare 0.02 kg m^2 secondary (too light for a
// 20 Hz actuator on the falling branch of the traction curve) is refused with exit 2 naming the
// case and the key; so are bad options. The runs themselves are `make validate-quick`'s.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
using test::run_pushbelt;

TEST(CmdExperiment, ASecondaryTooLightForTheActuatorIsRefusedBeforeAnyRun) {
  const fs::path dir = fs::temp_directory_path() / "pushbelt_cmd_experiment_refused";
  fs::remove_all(dir);
  const auto r = run_pushbelt("experiment slip-control --quick --out " + dir.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("control.actuator_bandwidth"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("med_T"), std::string::npos) << r.err;  // the case
  EXPECT_FALSE(fs::exists(dir / "runs"));
}

TEST(CmdExperiment, BadOptionsExitTwoNamingThem) {
  const std::string scenario = std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/p811_slip_control.yaml";
  const std::string out = " --out /tmp/pushbelt_cmd_experiment_x";
  // The arguments, and what the message must name ("" where the parser's own message will do).
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"experiment slip-control " + scenario + " --quick --jobs 0" + out, {"--jobs"}},
      {"experiment slip-control " + scenario, {"--out"}},
      {"experiment nonsense" + out, {}},
      {"experiment slip-control " + scenario + " --set control.slip.damping_ratio=5" + out, {"control.slip.damping_ratio"}},
      {"experiment slip-control " + scenario + " --ratios med,high" + out, {"--ratios", "high"}},
      {"experiment slip-control " + scenario + " --torques 20,-5" + out, {"--torques"}},
      {"experiment slip-control " + scenario + " --torques 20,abc" + out, {"--torques"}},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run_pushbelt(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    for (const std::string& n : named) EXPECT_NE(r.err.find(n), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists("/tmp/pushbelt_cmd_experiment_x/runs"));
}

}  // namespace
}  // namespace pushbelt
