// Runs the built `pushbelt` binary in a shell and captures exit status, stdout and stderr, so
// tests can check what a user sees: messages and exit codes.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace pushbelt::test {

struct ProcessResult {
  int status = -1;  // exit status, or -1 when the process did not exit normally (crash)
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the binary path as shell text (quote what needs quoting).
inline ProcessResult run_pushbelt(const std::string& args) {
  char out_name[] = "/tmp/pushbelt_test_out_XXXXXX";
  char err_name[] = "/tmp/pushbelt_test_err_XXXXXX";
  const int fo = mkstemp(out_name);
  const int fe = mkstemp(err_name);
  close(fo);
  close(fe);
  const std::string cmd = std::string(PUSHBELT_BINARY) + " " + args + " >" + out_name + " 2>" + err_name;
  const int raw = std::system(cmd.c_str());
  ProcessResult r;
  if (raw != -1 && WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  r.out = slurp(out_name);
  r.err = slurp(err_name);
  std::remove(out_name);
  std::remove(err_name);
  return r;
}

// A temporary file holding `text`, removed when the object goes out of scope.
class TempFile {
 public:
  explicit TempFile(const std::string& text, const std::string& suffix = ".yaml") {
    char name[] = "/tmp/pushbelt_test_XXXXXX";
    const int fd = mkstemp(name);
    close(fd);
    std::remove(name);
    path_ = std::string(name) + suffix;
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace pushbelt::test
