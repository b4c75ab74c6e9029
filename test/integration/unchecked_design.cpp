// The design check at start-up: the node ran observer files that `ruio_design check` rejects (with L = 0
// the error was still ~1 after 15 s and diagnostics said OK). Now the node without the
// opt-out never comes up, and the one with allow_unchecked_design: true runs with an ERROR
// design diagnostic that names the failing check.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>
#include "spin_until.h"

namespace {

using reset_uio::test::spinUntil;

TEST(UncheckedDesign, RefusedWithoutOptOutErrorDiagnosticWithIt) {
  ros::NodeHandle nh;
  diagnostic_msgs::DiagnosticStatus lenient_design;
  bool lenient_seen = false, strict_seen = false;
  auto sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 100,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status) {
          if (s.name == "lenient: design") { lenient_design = s; lenient_seen = true; }
          if (s.name.rfind("strict:", 0) == 0) strict_seen = true;
        }
      });
  ASSERT_TRUE(spinUntil([&] { return lenient_seen; }, 60.0)) << "the lenient node did not come up";
  EXPECT_EQ(lenient_design.level, diagnostic_msgs::DiagnosticStatus::ERROR);
  EXPECT_NE(lenient_design.message.find("ruio_design check"), std::string::npos) << lenient_design.message;
  std::string failures;
  for (const auto& kv : lenient_design.values)
    if (kv.key == "check failures") failures = kv.value;
  EXPECT_EQ(failures.rfind("error_identity = ", 0), 0u) << failures;
  EXPECT_TRUE(ros::service::exists("/lenient/reinitialize", false));
  // strict parses its params before advertising anything: give it as long again
  spinUntil([&] { return strict_seen; }, 3.0);
  EXPECT_FALSE(strict_seen) << "the strict node publishes diagnostics: it started";
  EXPECT_FALSE(ros::service::exists("/strict/reinitialize", false)) << "the strict node started";
  ros::V_string nodes;
  ASSERT_TRUE(ros::master::getNodes(nodes));
  for (const std::string& n : nodes) EXPECT_NE(n, "/strict") << "still registered: it did not exit";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "unchecked_design_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
