// Bad input: a publisher sends every kind of bad sample; the node survives, never publishes a
// non-finite number (~estimate, ~baseline_estimate, ~lyapunov), and /diagnostics counts each
// rejection reason; huge finite values (max_abs_value) are refused and counted too.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <map>

#include "reset_uio/LyapunovValues.h"
#include "reset_uio/Reinitialize.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"

namespace {

class BadInput : public testing::Test {
 protected:
  void SetUp() override {
    u_pub_ = nh_.advertise<reset_uio::Signal>("/u", 100);
    y_pub_ = nh_.advertise<reset_uio::Signal>("/y", 100);
    est_sub_ = nh_.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 1000,
        [this](const reset_uio::StateEstimate::ConstPtr& m) {
          ++estimates_;
          for (double v : m->x_hat) non_finite_ |= !std::isfinite(v);
          non_finite_ |= !std::isfinite(m->max_V);
        });
    base_sub_ = nh_.subscribe<reset_uio::StateEstimate>("/reset_uio/baseline_estimate", 1000,
        [this](const reset_uio::StateEstimate::ConstPtr& m) {
          for (double v : m->x_hat) non_finite_ |= !std::isfinite(v);
        });
    lyap_sub_ = nh_.subscribe<reset_uio::LyapunovValues>("/reset_uio/lyapunov", 1000,
        [this](const reset_uio::LyapunovValues::ConstPtr& m) {
          for (double v : m->V) non_finite_ |= !std::isfinite(v);
          non_finite_ |= !std::isfinite(m->max);
        });
    diag_sub_ = nh_.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
        [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& status : m->status)
            if (status.name.find("reset_uio: inputs") != std::string::npos)
              for (const auto& kv : status.values) counts_[kv.key] = kv.value;
        });
    waitFor([this] {  // 60 s: under valgrind the node starts slowly
      return u_pub_.getNumSubscribers() > 0 && y_pub_.getNumSubscribers() > 0 &&
             est_sub_.getNumPublishers() > 0 && diag_sub_.getNumPublishers() > 0;
    });
    ASSERT_GT(y_pub_.getNumSubscribers(), 0u) << "reset_uio_node did not come up";
  }

  void send(ros::Publisher& pub, double t, std::vector<double> data) {
    reset_uio::Signal m;
    m.header.stamp = ros::Time(t);
    m.data = std::move(data);
    pub.publish(m);
    ros::WallDuration(0.01).sleep();
    ros::spinOnce();
  }
  template <class Done>
  void waitFor(Done done, double seconds = 60.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (ros::ok() && ros::WallTime::now() < deadline && !done()) {
      ros::WallDuration(0.05).sleep();
      ros::spinOnce();
    }
  }
  int received(const std::string& topic) {
    const auto it = counts_.find(topic + " received");
    return it == counts_.end() ? -1 : std::stoi(it->second);
  }
  int count(const std::string& reason) {
    const auto it = counts_.find("rejected " + reason);
    return it == counts_.end() ? -1 : std::stoi(it->second);
  }

  ros::NodeHandle nh_;
  ros::Publisher u_pub_, y_pub_;
  ros::Subscriber est_sub_, base_sub_, lyap_sub_, diag_sub_;
  std::map<std::string, std::string> counts_;
  int estimates_ = 0;
  bool non_finite_ = false;
};

TEST_F(BadInput, EveryReasonIsCountedAndNothingNonFiniteIsPublished) {
  const double t0 = ros::Time::now().toSec() - 20.0, h = 0.01;
  const std::vector<double> y{-5.0, 10.0}, u{0.0};
  send(y_pub_, t0, y);                                   // initialises (no u needed)
  send(y_pub_, t0 + h, y);                               // B ≠ 0 and no u yet: input_missing
  // y(1) waits up to sync_timeout for a u at t0 (input_sync.h); none comes, so it flows
  // late and is refused. Sent before that, u(0) would make it flow (doc/input_sync.md).
  waitFor([this] { return count("input_missing") >= 1; });
  for (int k = 0; k <= 20; ++k) {                        // good samples
    send(u_pub_, t0 + k * h, u);
    // u and y are two connections, so the node may take y(1) before u(0) when it is slow
    // (valgrind): one more input_missing. Waiting for the node to count u(0) fixes the order.
    if (k == 0) waitFor([this] { return received("u") >= 1; });
    send(y_pub_, t0 + (k + 1) * h, y);
  }
  double t = t0 + 21 * h;
  send(y_pub_, t + h, {1.0, 2.0, 3.0});                  // output_size
  send(y_pub_, t + h, {NAN, 1.0});                       // output_non_finite
  send(y_pub_, t + h, {1.0, INFINITY});                  // output_non_finite
  send(u_pub_, t, {INFINITY});                           // input_non_finite
  send(u_pub_, t, {1.0, 2.0});                           // input_size
  send(u_pub_, t0 + 20 * h, u);                          // input_stamp_not_increasing (duplicate)
  send(u_pub_, t0, u);                                   // input_stamp_not_increasing (old)
  send(y_pub_, t - 0.5, y);                              // stamp_not_increasing (old)
  send(y_pub_, ros::Time::now().toSec() + 100.0, y);     // stamp_in_future
  send(y_pub_, t + 5.0, y);                              // gap > max_gap: reinitialises
  t += 5.0;
  for (int k = 1; k <= 10; ++k) {                        // and it carries on
    send(u_pub_, t + (k - 1) * h, u);
    send(y_pub_, t + k * h, y);
  }
  // Wait for the node to catch up (it may run under valgrind, ~50x slower: bench/valgrind_node.sh):
  // every estimate in and the last reason counted in its diagnostics.
  const int expected_estimates = 1 + 21 + 1 + 10;        // init + good + gap restart + after
  waitFor([&] { return count("gap") >= 1 && estimates_ >= expected_estimates; });
  EXPECT_FALSE(non_finite_);
  EXPECT_GE(estimates_, expected_estimates);
  EXPECT_EQ(count("input_missing"), 1);
  EXPECT_EQ(count("output_size"), 1);
  EXPECT_EQ(count("output_non_finite"), 2);
  EXPECT_EQ(count("input_non_finite"), 1);
  EXPECT_EQ(count("input_size"), 1);
  EXPECT_EQ(count("input_stamp_not_increasing"), 2);
  EXPECT_EQ(count("stamp_not_increasing"), 1);
  EXPECT_EQ(count("stamp_in_future"), 1);
  EXPECT_EQ(count("gap"), 1);
  EXPECT_GE(std::stoi(counts_["late_input"]), 1);        // y(1), which waited for u(0) in vain
  EXPECT_TRUE(ros::service::exists("/reset_uio/reinitialize", false)) << "the node must still be up";
}

}  // namespace

// Huge values: |v| ~ 1e160 through ~reinitialize is refused naming the field, and three
// y of [1e300, 1e300] (which corrupted both estimates for minutes) are counted output_too_large.
TEST_F(BadInput, HugeFiniteValuesAreRefusedAndCounted) {
  reset_uio::Reinitialize srv;
  srv.request.x_hat0 = {1e160, 1e160, 1e160};
  ASSERT_TRUE(ros::service::call("/reset_uio/reinitialize", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("x_hat0"), std::string::npos) << srv.response.message;
  srv.request.x_hat0.clear();
  srv.request.box_lower = {-5.0, -5.0, 10.0};
  srv.request.box_upper = {-5.0, 1e160, 10.0};
  ASSERT_TRUE(ros::service::call("/reset_uio/reinitialize", srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("initial_state_box/upper"), std::string::npos) << srv.response.message;

  const double t0 = ros::Time::now().toSec() - 10.0, h = 0.01;
  const std::vector<double> y{-5.0, 10.0}, u{0.0};
  const int before = estimates_;
  send(y_pub_, t0, y);                                   // a start (or a gap restart)
  for (int k = 1; k <= 3; ++k) {
    send(u_pub_, t0 + (k - 1) * h, u);
    if (k == 1) waitFor([this] { return received("u") >= 1; });
    send(y_pub_, t0 + k * h, {1e300, 1e300});            // output_too_large
  }
  send(y_pub_, t0 + 4 * h, y);                           // taken again
  waitFor([&] { return count("output_too_large") >= 3 && estimates_ >= before + 2; });
  EXPECT_EQ(estimates_, before + 2);                     // the start and the last y only
  EXPECT_EQ(count("output_too_large"), 3);
  EXPECT_FALSE(non_finite_);
  EXPECT_TRUE(ros::service::exists("/reset_uio/reinitialize", false)) << "the node must still be up";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "bad_input_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
