// ruio_design and its files (exit codes, strict keys, atomic writes): the documented exit codes, unknown keys
// named, output paths checked before the work, temporaries that nothing else can redirect.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "paper_fixture.h"

namespace {

using reset_uio::test::readText;
using reset_uio::test::TempDir;
using reset_uio::test::changedYaml;
using reset_uio::test::ToolRun;
using reset_uio::test::write;

const std::string kPaperObserver = std::string(RUIO_SOURCE_DIR) + "/config/paper_example_observer.yaml";
const std::string kPaperPlant = std::string(RUIO_SOURCE_DIR) + "/config/paper_example_plant.yaml";
const std::string kSimulate = " --x0=-5,-5,10 --box-lower=-5,-5,10 --box-upper=-5,5,10 --t-end=1";

ToolRun ruio(const std::string& args, const TempDir& dir, const std::string& prefix = "") {
  return reset_uio::test::runDesignTool(args, dir.path(), prefix);
}



// The paper plant with one grid point (about 0.3 s to design with 10 trials).
std::string onePointPlant(const TempDir& dir) {
  return reset_uio::test::smallGridPlant(dir, "{lambda_f: [1.1], lambda_j: [0.8], tau_j: [1]}");
}

void expectError(const ToolRun& r, int code, const std::string& text) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

}  // namespace

// Exit codes: 4 = I/O, 2 = bad arguments, 3 = bad file content, for every subcommand.
TEST(CliExitCodes, AsDocumented) {
  TempDir dir;
  const std::string missing = dir.file("missing.yaml");
  for (const std::string& cmd : {"design '" + missing + "' -o '" + dir.file("o.yaml") + "'",
                                 "check '" + missing + "'", "cuio '" + missing + "'",
                                 "gain '" + missing + "'", "evaluate '" + missing + "'",
                                 "simulate '" + missing + "'" + kSimulate,
                                 "replay '" + missing + "' --samples=x.csv"})
    expectError(ruio(cmd, dir), 4, "cannot read the file");
  expectError(ruio("design '" + kPaperPlant + "' -o /nonexistent/o.yaml", dir), 4,
              "directory '/nonexistent' does not exist");
  expectError(ruio("simulate '" + kPaperObserver + "'" + kSimulate + " --csv=/nonexistent/x.csv", dir), 4,
              "/nonexistent/x.csv");
  expectError(ruio("simulate '" + kPaperObserver + "'" + kSimulate + " --epsilon=1", dir), 2, "--epsilon");
  expectError(ruio("simulate '" + kPaperObserver + "'" + kSimulate + " --law=9", dir), 2, "--law");
  // No uio: section (was exit 4, yaml-cpp's "invalid node; first invalid key: "uio"").
  write(dir.file("nouio.yaml"), "A: [[-1, 1, 0], [-1, 0, 0], [0, -1, -1]]\nB: [[0], [0], [1]]\n"
                                "C: [[1, 0, 0], [0, 0, 1]]\nD: [[-1], [0], [0]]\n");
  for (const std::string& cmd : {"design '" + dir.file("nouio.yaml") + "' -o '" + dir.file("o.yaml") + "'",
                                 "cuio '" + dir.file("nouio.yaml") + "'", "gain '" + dir.file("nouio.yaml") + "'"}) {
    const ToolRun r = ruio(cmd, dir);
    expectError(r, 3, "uio: missing");
    EXPECT_EQ(r.err.find("invalid node"), std::string::npos) << r.err;
  }
  write(dir.file("uio3.yaml"), readText(dir.file("nouio.yaml")) + "uio: 3\n");
  expectError(ruio("cuio '" + dir.file("uio3.yaml") + "'", dir), 3, "uio: expected a mapping");
  write(dir.file("uio_empty.yaml"), readText(dir.file("nouio.yaml")) + "uio: {}\n");  // the defaults
  EXPECT_EQ(ruio("cuio '" + dir.file("uio_empty.yaml") + "'", dir).code, 0);
  EXPECT_FALSE(std::ifstream(dir.file("o.yaml")).good());
}

// Strict keys: an unknown key in a plant or observer file is an error naming it (it was ignored).
TEST(CliUnknownKeys, NamedWithTheNearestKnownKey) {
  TempDir dir;
  std::string plant = changedYaml(dir, kPaperPlant, "p1.yaml", [](YAML::Node& r) { r["noise_sigm"] = 0.1; });
  expectError(ruio("cuio '" + plant + "'", dir), 3, "unknown key 'noise_sigm'; did you mean 'noise_sigma'?");
  plant = changedYaml(dir, kPaperPlant, "p2.yaml", [](YAML::Node& r) { r["monte_carlo"]["trails"] = 5; });
  expectError(ruio("design '" + plant + "' -o '" + dir.file("o.yaml") + "' --quiet", dir), 3,
              "monte_carlo: unknown key 'trails'; did you mean 'trials'?");
  plant = changedYaml(dir, kPaperPlant, "p3.yaml", [](YAML::Node& r) { r["lmi"]["grid"]["lamda_f"] = YAML::Load("[1.1]"); });
  expectError(ruio("design '" + plant + "' -o '" + dir.file("o.yaml") + "' --quiet", dir), 3,
              "lmi/grid: unknown key 'lamda_f'; did you mean 'lambda_f'?");
  plant = changedYaml(dir, kPaperPlant, "p4.yaml", [](YAML::Node& r) { r["uio"]["gain"]["wieght"] = 1; });
  expectError(ruio("cuio '" + plant + "'", dir), 3, "uio/gain: unknown key 'wieght'; did you mean 'weight'?");
  plant = changedYaml(dir, kPaperPlant, "p5.yaml", [](YAML::Node& r) { r["solver"] = "csdp"; });
  expectError(ruio("cuio '" + plant + "'", dir), 3, "unknown key 'solver' (known keys: A, B, C, D, uio,");
  EXPECT_FALSE(std::ifstream(dir.file("o.yaml")).good());

  std::string obs = changedYaml(dir, kPaperObserver, "o1.yaml", [](YAML::Node& r) { r["reset"]["lamda_j"] = 0.5; });
  expectError(ruio("check '" + obs + "'", dir), 3, "reset: unknown key 'lamda_j'; did you mean 'lambda_j'?");
  obs = changedYaml(dir, kPaperObserver, "o2.yaml", [](YAML::Node& r) { r["samplerate"] = 100; });
  expectError(ruio("simulate '" + obs + "'" + kSimulate, dir), 3, "unknown key 'samplerate'; did you mean 'sample_rate'?");
  // The keys that are read pass: top-level sample_rate, noise_sigma; free-form notes.
  obs = changedYaml(dir, kPaperObserver, "o3.yaml", [](YAML::Node& r) {
    r["sample_rate"] = 100;
    r["noise_sigma"] = 0.0;
    r["notes"]["anything"] = "goes";
  });
  const ToolRun ok = ruio("check '" + obs + "'", dir);
  EXPECT_EQ(ok.code, 0) << ok.err;
}

// Atomic writes: `design -o OK --report=BAD` wrote the observer and then failed on the report.
TEST(CliOutputFiles, EveryOutputPathIsCheckedBeforeAnyIsWritten) {
  TempDir dir;
  const std::string plant = onePointPlant(dir), obs = dir.file("observer.yaml");
  const ToolRun r = ruio("design '" + plant + "' -o '" + obs + "' --report=/nonexistent/r.md --trials=10 --quiet", dir);
  expectError(r, 4, "/nonexistent/r.md: cannot write the file: directory '/nonexistent' does not exist");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"plant.yaml"});
  expectError(ruio("design '" + plant + "' -o '" + dir.path() + "' --quiet", dir), 4, "a directory");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"plant.yaml"});
}

// Atomic writes: a symlink planted at FILE.tmp redirected the write into its target.
TEST(CliOutputFiles, APlantedTemporarySymlinkIsNotWrittenThrough) {
  TempDir dir;
  const std::string plant = onePointPlant(dir), obs = dir.file("observer.yaml");
  write(dir.file("victim"), "precious\n");
  ASSERT_EQ(symlink(dir.file("victim").c_str(), (obs + ".tmp").c_str()), 0);
  ASSERT_EQ(symlink(dir.file("victim").c_str(), dir.file("r.md.tmp").c_str()), 0);
  const ToolRun r = ruio("design '" + plant + "' -o '" + obs + "' --report='" + dir.file("r.md") +
                         "' --no-pictures --trials=10 --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(readText(dir.file("victim")), "precious\n");
  struct stat st {};
  ASSERT_EQ(lstat(obs.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode)) << "observer.yaml must be a file, not the planted link";
  EXPECT_TRUE(YAML::LoadFile(obs)["reset"]["P"].IsSequence());
  EXPECT_NE(readText(dir.file("r.md")).find("# R-UIO design report"), std::string::npos);
  // Nothing else is left: the planted links stay as they were, no temporary of ours.
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"plant.yaml", "victim", "observer.yaml", "observer.yaml.tmp",
                                                 "r.md", "r.md.tmp", "r_data"}));
}

// Atomic writes: a file-size limit killed the tool (SIGXFSZ) mid-write and left FILE.tmp behind.
TEST(CliOutputFiles, AFileSizeLimitFailsTheWriteAndLeavesNothing) {
  TempDir dir;
  const std::string plant = onePointPlant(dir), obs = dir.file("observer.yaml");
  const ToolRun r = ruio("design '" + plant + "' -o '" + obs + "' --trials=10 --quiet", dir, "ulimit -f 1; ");
  expectError(r, 4, "write failed: File too large");  // the observer file is ~2.2 kB > 1 kB
  EXPECT_EQ(dir.entries(), std::set<std::string>{"plant.yaml"});
}
