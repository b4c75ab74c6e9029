// Reconfigure refusal: dynamic_reconfigure used to clamp reset_law 0/5/-1 and epsilon -1/0/1/2/Inf
// silently (cfg ranges) and to report NaN it had refused. Now each bad field is refused
// with a warning on /rosout naming it, the service answers with the effective config, and
// ~parameter_updates, the param server and ~design agree with it; a valid field in the
// same request still applies.
#include <dynamic_reconfigure/Config.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "reset_uio/DesignSummary.h"
#include "reset_uio/ResetUIOConfig.h"
#include "spin_until.h"

namespace {

using reset_uio::test::spinUntil;

class ReconfigureRefuse : public testing::Test {
 protected:
  void SetUp() override {
    design_sub_ = nh_.subscribe<reset_uio::DesignSummary>("/reset_uio/design", 10,
        [this](const reset_uio::DesignSummary::ConstPtr& m) { design_ = *m; ++designs_; });
    updates_sub_ = nh_.subscribe<dynamic_reconfigure::Config>("/reset_uio/parameter_updates", 10,
        [this](const dynamic_reconfigure::Config::ConstPtr& m) {
          dynamic_reconfigure::Config copy = *m;
          update_.__fromMessage__(copy);
          ++updates_;
        });
    rosout_sub_ = nh_.subscribe<rosgraph_msgs::Log>("/rosout", 1000,
        [this](const rosgraph_msgs::Log::ConstPtr& m) {
          if (m->name == "/reset_uio" && m->level == rosgraph_msgs::Log::WARN) warnings_.push_back(m->msg);
        });
    ASSERT_TRUE(ros::service::waitForService("/reset_uio/set_parameters", 60000));
    ASSERT_TRUE(spinUntil([this] { return designs_ > 0 && updates_ > 0; }, 20.0));
    spinUntil([this] { return rosout_sub_.getNumPublishers() > 0; }, 5.0);
  }

  // Sends `c`, returns the config the server answers with.
  reset_uio::ResetUIOConfig send(const reset_uio::ResetUIOConfig& c) {
    dynamic_reconfigure::Reconfigure srv;
    c.__toMessage__(srv.request.config);
    EXPECT_TRUE(ros::service::call("/reset_uio/set_parameters", srv));
    reset_uio::ResetUIOConfig answer = c;
    answer.__fromMessage__(srv.response.config);
    return answer;
  }
  bool warned(const std::string& text) {
    return spinUntil([&] {
      for (const std::string& w : warnings_)
        if (w.find(text) != std::string::npos) return true;
      return false;
    }, 5.0);
  }
  double paramDouble(const std::string& name) {
    double v = -12345.0;
    EXPECT_TRUE(nh_.getParam(name, v)) << name;
    return v;
  }

  ros::NodeHandle nh_;
  ros::Subscriber design_sub_, updates_sub_, rosout_sub_;
  reset_uio::DesignSummary design_;
  reset_uio::ResetUIOConfig update_;
  int designs_ = 0, updates_ = 0;
  std::vector<std::string> warnings_;
};

TEST_F(ReconfigureRefuse, BadLawsAreRefusedNotClamped) {
  reset_uio::ResetUIOConfig c = update_;
  ASSERT_EQ(c.reset_law, 1);
  for (int law : {0, 5, -1}) {
    c.reset_law = law;
    const reset_uio::ResetUIOConfig answer = send(c);
    EXPECT_EQ(answer.reset_law, 1) << "law " << law << " must be refused, not clamped";
    EXPECT_TRUE(warned("reset_law = " + std::to_string(law) + " refused")) << law;
    int param = -99;
    EXPECT_TRUE(nh_.getParam("/reset_uio/reset_law", param));
    EXPECT_EQ(param, 1);
  }
  const int designs = designs_;
  spinUntil([&] { return designs_ > designs; }, 2.0);
  EXPECT_EQ(design_.law, 1);
  EXPECT_TRUE(spinUntil([&] { return update_.reset_law == 1; }, 5.0));
}

TEST_F(ReconfigureRefuse, BadEpsilonIsRefusedAndNeverReportedNaN) {
  const double inf = std::numeric_limits<double>::infinity();
  reset_uio::ResetUIOConfig c = update_;
  ASSERT_EQ(c.epsilon, 0.005);
  for (double eps : {-1.0, 0.0, 1.0, 2.0, inf, std::nan("")}) {
    c.epsilon = eps;
    const reset_uio::ResetUIOConfig answer = send(c);
    EXPECT_EQ(answer.epsilon, 0.005) << "epsilon " << eps;
    EXPECT_EQ(paramDouble("/reset_uio/epsilon"), 0.005) << eps;
  }
  EXPECT_TRUE(warned("epsilon = nan refused"));
  EXPECT_TRUE(warned("epsilon = 2 refused"));
  EXPECT_TRUE(spinUntil([&] { return update_.epsilon == 0.005; }, 5.0));
  EXPECT_TRUE(std::isfinite(update_.epsilon));
  EXPECT_NEAR(design_.epsilon, 0.005, 1e-15);
}

TEST_F(ReconfigureRefuse, GoodFieldsOfABadRequestApply) {
  reset_uio::ResetUIOConfig c = update_;
  c.reset_law = 2;
  c.epsilon = std::nan("");
  c.min_reset_interval = -1.0;
  const reset_uio::ResetUIOConfig answer = send(c);
  EXPECT_EQ(answer.reset_law, 2);
  EXPECT_EQ(answer.epsilon, 0.005);
  EXPECT_EQ(answer.min_reset_interval, 0.0);
  EXPECT_TRUE(warned("min_reset_interval = -1 refused"));
  EXPECT_TRUE(spinUntil([&] { return design_.law == 2; }, 5.0)) << "law 2 applies";
  c = answer;
  c.reset_law = 1;  // back, for the other tests
  EXPECT_EQ(send(c).reset_law, 1);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "reconfigure_refuse_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
