// Hostile and broken input: devices, FIFOs, folders, binary files, odd line ends, several YAML
// documents, huge and absurd values. Every case ends with exit 2 and one short, printable message
// naming the file or key (or is read correctly), never a crash, a hang, exit 1 or raw bytes on the
// terminal. The mutation test feeds a few hundred broken variants of the reference scenario to
// `pushbelt scenario`.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tests/support/process.hpp"

namespace pushbelt {
namespace {

namespace fs = std::filesystem;
using test::ProcessResult;
using test::TempFile;

// The binary under `timeout`: 124 means it hung.
// (Its own output files: ctest runs these tests side by side.)
ProcessResult run_bounded(const std::string& args, int seconds = 20) {
  char out_name[] = "/tmp/pushbelt_hostile_out_XXXXXX", err_name[] = "/tmp/pushbelt_hostile_err_XXXXXX";
  close(mkstemp(out_name));
  close(mkstemp(err_name));
  const std::string out = out_name, err = err_name;
  const std::string cmd = "timeout " + std::to_string(seconds) + " " + PUSHBELT_BINARY + " " + args + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  ProcessResult r;
  if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.out = test::slurp(out);
  r.err = test::slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

bool printable(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](char c) { return c == '\n' || (c >= 0x20 && c < 0x7f); });
}

// Exit 2, stderr one short printable message that contains `needle`.
void expect_refused(const std::string& args, const std::string& needle) {
  const ProcessResult r = run_bounded(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  EXPECT_LT(r.err.size(), 600u) << r.err;
  EXPECT_TRUE(printable(r.err)) << r.err;
}

std::string fifo_path() {
  const std::string p = testing::TempDir() + "/pushbelt_hostile_fifo";
  fs::remove(p);
  mkfifo(p.c_str(), 0600);
  return p;
}

TEST(HostileInput, DevicesFifosAndFoldersAreRefusedNamingTheFile) {
  const std::string fifo = fifo_path();
  for (const std::string& f : {std::string("/dev/zero"), std::string("/dev/urandom"), fifo, testing::TempDir()}) {
    expect_refused("scenario " + f, f);
    expect_refused("run " + f + " --out /tmp/pushbelt_hostile_run", f);
  }
  // Files a scenario names: the sheave influence table and the block mesh.
  for (const std::string& f : {std::string("/dev/zero"), fifo, testing::TempDir()}) {
    expect_refused("scenario --set variator.primary.sheave.model=table --set variator.primary.sheave.table=" + f,
                   "variator.primary.sheave.table");
    expect_refused("scenario --set belt.block.mesh=" + f, "belt.block.mesh");
  }
  fs::remove(fifo);
}

// A scenario above the size limit is refused before it is read.
TEST(HostileInput, AHugeScenarioIsRefused) {
  const std::string path = testing::TempDir() + "/pushbelt_hostile_huge.yaml";
  { std::ofstream(path) << "# " << std::string(17 << 20, 'x') << "\n"; }
  expect_refused("scenario " + path, "larger than the limit");
  fs::remove(path);
}

// The values of a file as `pushbelt scenario` resolves them, without the origin comments.
std::string values_of(const std::string& file) {
  const ProcessResult r = run_bounded("scenario " + file);
  EXPECT_EQ(r.status, 0) << r.err;
  std::string out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) out += line.substr(0, line.find("  #")) + "\n";
  return out;
}

TEST(HostileInput, CrAndCrlfLineEndsReadAsLf) {
  const std::string body = "operation:\n  ratio: 1.5\n  primary_torque: 70\nbelt:\n  play: 0.0003\n";
  std::string cr = body, crlf;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  for (char c : body) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  TempFile lf_file(body), cr_file(cr), crlf_file(crlf);
  const std::string expected = values_of(lf_file.path());
  EXPECT_NE(expected.find("ratio: 1.5"), std::string::npos);
  EXPECT_EQ(values_of(cr_file.path()), expected);
  EXPECT_EQ(values_of(crlf_file.path()), expected);
  // Line numbers count CR line ends too: the error is on line 3.
  std::string bad = "operation:\r  ratio: 1.5\r  primary_torque: lots\r";
  TempFile bad_file(bad);
  expect_refused("scenario " + bad_file.path(), bad_file.path() + ":3");
}

TEST(HostileInput, ASecondYamlDocumentIsRefused) {
  TempFile two("operation:\n  ratio: 1.5\n---\noperation:\n  ratio: 2\n");
  expect_refused("scenario " + two.path(), "second YAML document");
}

// Binary bytes never reach the terminal raw: at most a short escaped excerpt.
TEST(HostileInput, BinaryInputIsNeverEchoedRaw) {
  std::mt19937 rng(16);
  std::string with_nul, without_nul;
  for (int i = 0; i < 4000; ++i) with_nul += char(rng() & 0xff);
  for (char c : with_nul) without_nul += c == 0 ? 'x' : c;
  TempFile a(with_nul), b(without_nul), c("operation:\n  ratio: \x01\x9b\xff\xfe" + without_nul.substr(0, 300) + "\n");
  for (const TempFile* f : {&a, &b, &c}) {
    const ProcessResult r = run_bounded("scenario " + f->path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_LT(r.err.size(), 600u);
    EXPECT_TRUE(printable(r.err)) << r.err;
  }
}

// A huge --set value is echoed at most about 60 characters.
TEST(HostileInput, AHugeSetValueIsEchoedShort) {
  const std::string value(5000, '9');
  const ProcessResult r = run_bounded("scenario --set operation.ratio=" + value + "x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("operation.ratio"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 300u) << r.err;
  EXPECT_EQ(r.err.find(std::string(70, '9')), std::string::npos) << r.err;
}

// `scenario` refuses what `run` refuses, with the same message.
TEST(HostileInput, ScenarioRefusesWhatRunRefuses) {
  for (const std::string set : {"simulation.time_step=1e308", "simulation.sample_interval=0.5", "contact.block_pulley.stiffness=1e308",
                                "contact.block_pulley.tangential_stiffness=1e308"}) {
    const ProcessResult s = run_bounded("scenario --set " + set);
    const ProcessResult r = run_bounded("run --quiet --out /tmp/pushbelt_hostile_run_refused --set " + set);
    EXPECT_EQ(s.status, 2) << set << "\n" << s.err;
    EXPECT_EQ(r.status, 2) << set << "\n" << r.err;
    EXPECT_EQ(s.err, r.err) << set;
    EXPECT_NE(s.err.find(set.substr(0, set.find('='))), std::string::npos) << s.err;
  }
  EXPECT_FALSE(fs::exists("/tmp/pushbelt_hostile_run_refused/summary.json"));
}

// Cross-field checks name the key to change and its allowed range.
TEST(HostileInput, CrossFieldChecksNameTheKeyToChange) {
  expect_refused("scenario --set reduced.traction.peak_slip=0.005", "reduced.traction.peak_slip: must exceed reduced.traction.knee_slip");
  expect_refused("scenario --set belt.block.head_width=0.03", "belt.block.head_width");
  // The reference belt (0.65 m) fits centre distances of about 0.10 to 0.19 m.
  for (const std::string cd : {"0.2", "0.3", "1e308"}) {
    const ProcessResult r = run_bounded("scenario --set variator.center_distance=" + cd);
    EXPECT_EQ(r.status, 2) << cd << "\n" << r.err;
    EXPECT_NE(r.err.find("variator.center_distance"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("allowed: 0.1"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("inf"), std::string::npos) << r.err;
  }
  EXPECT_EQ(run_bounded("scenario --set variator.center_distance=0.16").status, 0);
}

// Broken variants of the reference scenario: each ends with exit 0 or 2 and a short printable
// message; never a signal, a hang or exit 1.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST(HostileInput, MutantsOfTheReferenceScenarioAreRefusedCleanly) {
  const std::vector<std::string> ref = lines_of(test::slurp(std::string(PUSHBELT_SOURCE_DIR) + "/assets/scenarios/p811.yaml"));
  ASSERT_GT(ref.size(), 100u);
  std::vector<std::size_t> values;  // lines of the form "  key: value"
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const std::string& l = ref[i];
    const auto colon = l.find(": ");
    if (colon != std::string::npos && l.find_first_not_of(' ') < colon && l[l.find_first_not_of(' ')] != '#') values.push_back(i);
  }
  ASSERT_GT(values.size(), 50u);
  const std::vector<std::string> garbage = {"garbage", "1e308", "-1e308", "-1", "0", "nan", ".nan", "inf", "-.inf", "[1, 2]",
                                            "{a: 1}", "true", "'text'", "1e-320", "999999999999", "0x10", "~", "\"\"",
                                            "\x01\x02\xff\xfe", "1.5.5", "&a 1", "*a", "!!binary AAAA", "|", "- 1"};
  std::mt19937 rng(1613);
  std::vector<std::string> mutants;
  for (int k = 0; k < 320; ++k) {
    std::vector<std::string> m = ref;
    const std::size_t at = values[rng() % values.size()];
    switch (k % 5) {
      case 0: m.erase(m.begin() + long(rng() % m.size())); break;            // a line deleted
      case 1: m.insert(m.begin() + long(at), m[at]); break;                  // a key given twice
      case 2:                                                                // a value replaced
      case 3: {
        const std::string& g = garbage[rng() % garbage.size()];
        m[at] = m[at].substr(0, m[at].find(": ") + 2) + g;
        break;
      }
      default: {                                                             // binary bytes in a line
        std::string& l = m[rng() % m.size()];
        for (int b = 0; b < 4; ++b) l.insert(l.begin() + long(rng() % (l.size() + 1)), char(rng() & 0xff));
      }
    }
    mutants.push_back(joined(m));
  }
  const std::string path = testing::TempDir() + "/pushbelt_mutant.yaml";
  int accepted = 0, refused = 0;
  for (std::size_t k = 0; k < mutants.size(); ++k) {
    { std::ofstream(path, std::ios::binary) << mutants[k]; }
    const ProcessResult r = run_bounded("scenario " + path, 10);
    ASSERT_TRUE(r.status == 0 || r.status == 2) << "mutant " << k << ": exit " << r.status << "\n" << r.err << "\n" << mutants[k];
    if (r.status == 2) {
      ++refused;
      EXPECT_LT(r.err.size(), 600u) << "mutant " << k << "\n" << r.err;
      EXPECT_TRUE(printable(r.err)) << "mutant " << k << "\n" << r.err;
      EXPECT_NE(r.err.find(path), std::string::npos) << "mutant " << k << "\n" << r.err;
    } else {
      ++accepted;
    }
  }
  fs::remove(path);
  // Most broken variants are refused; a few (a deleted comment, a value still in range) are not.
  EXPECT_GT(refused, 200) << accepted << " accepted";
}

}  // namespace
}  // namespace pushbelt
