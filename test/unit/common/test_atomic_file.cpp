// writeFileAtomically / requireWritable (atomic_file.h: all-or-nothing writes), called directly.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "paper_fixture.h"
#include "reset_uio/core/common/atomic_file.h"

namespace reset_uio {
namespace {

using test::kindOf;
using test::readText;
using test::TempDir;

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  TempDir dir;
  const std::string path = dir.file("out.yaml");
  writeFileAtomically(path, "first\n");
  EXPECT_EQ(readText(path), "first\n");
  const std::string big(1 << 20, 'x');  // 1 MiB: more than one write() on some systems
  writeFileAtomically(path, big);
  EXPECT_EQ(readText(path), big);
  writeFileAtomically(path, "");
  EXPECT_EQ(readText(path), "");
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.yaml"});
  requireWritable(path);
  requireWritable(dir.file("new.md"));
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.yaml"});  // the probe is removed
}

TEST(AtomicFile, NeverWritesThroughAPlantedFile) {
  TempDir dir;
  const std::string path = dir.file("out.yaml"), victim = dir.file("victim");
  std::ofstream(victim) << "precious\n";
  ASSERT_EQ(symlink(victim.c_str(), (path + ".tmp").c_str()), 0);  // the old fixed name
  writeFileAtomically(path, "new\n");
  EXPECT_EQ(readText(victim), "precious\n");
  struct stat st {};
  ASSERT_EQ(lstat(path.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
  EXPECT_EQ(readText(path), "new\n");
  // A symlink at the target itself is replaced by the file, its target left alone.
  const std::string link = dir.file("link.yaml");
  ASSERT_EQ(symlink(victim.c_str(), link.c_str()), 0);
  writeFileAtomically(link, "replaced\n");
  EXPECT_EQ(readText(victim), "precious\n");
  ASSERT_EQ(lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISREG(st.st_mode));
  EXPECT_EQ(dir.entries(), (std::set<std::string>{"out.yaml", "out.yaml.tmp", "victim", "link.yaml"}));
}

TEST(AtomicFile, UnwritablePathsAreIoErrorsNamingThePath) {
  TempDir dir;
  test::expectErrorNaming("/nonexistent/dir/out.yaml", [] { requireWritable("/nonexistent/dir/out.yaml"); });
  test::expectErrorNaming("directory '/nonexistent/dir' does not exist",
                          [] { writeFileAtomically("/nonexistent/dir/out.yaml", "x"); });
  EXPECT_EQ(kindOf([&] { requireWritable(dir.path()); }), ErrorKind::kIo);  // a directory
  EXPECT_EQ(kindOf([&] { writeFileAtomically(dir.path() + "/", "x"); }), ErrorKind::kIo);
  EXPECT_EQ(kindOf([] { requireWritable(""); }), ErrorKind::kIo);
  std::ofstream(dir.file("plain")) << "x";
  EXPECT_EQ(kindOf([&] { requireWritable(dir.file("plain") + "/out.yaml"); }), ErrorKind::kIo);
  if (geteuid() != 0) {  // root writes anywhere
    ASSERT_EQ(chmod(dir.path().c_str(), 0500), 0);
    test::expectErrorNaming("no permission", [&] { requireWritable(dir.file("out.yaml")); });
    chmod(dir.path().c_str(), 0700);
  }
  EXPECT_EQ(dir.entries(), std::set<std::string>{"plain"});
}

}  // namespace
}  // namespace reset_uio
