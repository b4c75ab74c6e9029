#pragma once
// The paper's simulation example, shared by the unit tests.
#include <dirent.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace reset_uio::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(RUIO_SOURCE_DIR) + "/" + relative;
}
inline PlantConfig paperPlant() { return loadPlantConfig(sourcePath("config/paper_example_plant.yaml")); }
inline ObserverConfig paperObserver() {
  return loadObserverConfig(sourcePath("config/paper_example_observer.yaml"));
}
// The estimator options of the paper's run: x̂(0) = 0, x(0) known except x2 ∈ [-5, 5].
inline EstimatorOptions paperOptions() {
  EstimatorOptions o;
  o.x_hat0 = Vector::Zero(3);
  o.box_lower = (Vector(3) << -5, -5, 10).finished();
  o.box_upper = (Vector(3) << -5, 5, 10).finished();
  return o;
}
inline Matrix rows(std::initializer_list<std::initializer_list<double>> r) {
  Matrix M(static_cast<long>(r.size()), static_cast<long>(r.begin()->size()));
  long i = 0;
  for (const auto& row : r) {
    long j = 0;
    for (double v : row) M(i, j++) = v;
    ++i;
  }
  return M;
}

// A `replay --samples` CSV (t,u_1,y_1,y_2) of the paper plant at 100 Hz for 30 s from
// x(0) = (-5, -5, 10): u = sin t, v = 0.5 sin 2t + 0.2, y + white noise of std sigma (seeded).
inline void writeNoisySamples(const std::string& path, const ObserverConfig& config, double sigma,
                              unsigned long seed) {
  std::ofstream out(path);
  out << std::setprecision(17) << "t,u_1,y_1,y_2\n";
  SampledPlant plant(config.plant, 0.01, (Vector(3) << -5, -5, 10).finished(), sigma, seed);
  for (long k = 0; k <= 3000; ++k) {
    const double t = k / 100.0, u = std::sin(t);
    const Vector y = plant.output();
    out << t << "," << u << "," << y(0) << "," << y(1) << "\n";
    plant.step(Vector::Constant(1, u), Vector::Constant(1, 0.5 * std::sin(2.0 * t) + 0.2));
  }
}

// A fresh folder under /tmp, removed with its contents at the end of the scope.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/ruio_cli_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }
  bool empty() const {
    return std::system(("test -z \"$(ls -A '" + path_ + "')\"").c_str()) == 0;
  }
  std::set<std::string> entries() const {  // the names in it
    std::set<std::string> names;
    if (DIR* d = opendir(path_.c_str())) {
      while (const dirent* e = readdir(d))
        if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.insert(e->d_name);
      closedir(d);
    }
    return names;
  }

 private:
  std::string path_;
};

inline void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// The YAML file `source` changed by `change`, written to dir/name (a bad-input case of a file).
inline std::string changedYaml(const TempDir& dir, const std::string& source, const std::string& name,
                               const std::function<void(YAML::Node&)>& change) {
  YAML::Node root = YAML::LoadFile(source);
  change(root);
  YAML::Emitter e;
  e << root;
  write(dir.file(name), e.c_str());
  return dir.file(name);
}
inline std::string slurp(const std::string& path) {
  std::stringstream ss;
  ss << std::ifstream(path).rdbuf();
  return ss.str();
}

// The PNG signature (ISO/IEC 15948 §5.2) and at least min_bytes.
inline void expectPng(const std::string& path, size_t min_bytes) {
  const std::string data = slurp(path);
  EXPECT_GE(data.size(), min_bytes) << path;
  EXPECT_EQ(data.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
}

// The interpreter the pictures need: python3 on PATH, else Debian's (a pyenv python3
// without matplotlib can come first on PATH); "" if neither imports matplotlib.
inline std::string pythonWithMatplotlib() {
  for (const char* python : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(python) + " -c 'import matplotlib, numpy' >/dev/null 2>&1").c_str()) == 0)
      return python;
  return "";
}

// Sets (or, with nullptr, unsets) an environment variable for the scope; ruio_design inherits it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// The paper plant with a small grid around the paper's choice, as dir/name.
inline std::string smallGridPlant(const TempDir& dir, const std::string& grid,
                                  const std::string& name = "plant.yaml") {
  std::ifstream in(sourcePath("config/paper_example_plant.yaml"));
  std::stringstream ss;
  ss << in.rdbuf() << "\nlmi:\n  grid: " << grid << "\n";
  write(dir.file(name), ss.str());
  return dir.file(name);
}

// One run of the ruio_design binary: exit code, stdout, and stderr
// (through a file in dir). shell_prefix runs first in the same shell (e.g. "ulimit -f 1; ").
struct ToolRun {
  int code = -1;
  std::string out, err;
};
inline ToolRun runDesignTool(const std::string& args, const std::string& dir,
                             const std::string& shell_prefix = "") {
  const std::string err_file = dir + "/.stderr";
  const std::string cmd = shell_prefix + std::string(RUIO_DESIGN_EXE) + " " + args + " 2>'" + err_file + "'";
  ToolRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof(buf), pipe)) > 0) r.out.append(buf, got);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream ss;
  ss << std::ifstream(err_file).rdbuf();
  r.err = ss.str();
  std::remove(err_file.c_str());
  return r;
}

inline std::string readText(const std::string& path) {
  std::stringstream ss;
  ss << std::ifstream(path).rdbuf();
  return ss.str();
}

// The kind / the message of the Error fn() throws (a gtest failure / "" if none).
inline ErrorKind kindOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& err) {
    return err.kind();
  }
  ADD_FAILURE() << "no reset_uio::Error thrown";
  return ErrorKind::kInput;
}
inline std::string messageOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& err) {
    return err.what();
  }
  return "";
}

// f() throws an Error whose message names `option` (a gtest failure otherwise).
template <typename F>
void expectErrorNaming(const std::string& option, F&& f) {
  try {
    f();
    FAIL() << "expected an Error naming " << option;
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find(option), std::string::npos) << err.what();
  }
}

}  // namespace reset_uio::test
