// Reconfigure and reinitialize: dynamic_reconfigure switches the reset law at run time (~design and ~reset_events
// report it), ~reinitialize restarts the observer and its vertex set (reset_count 0, the
// initial V_i again), and the tf2 transform world → reset_uio_estimate carries x̂.
#include <dynamic_reconfigure/client.h>
#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cmath>
#include <deque>

#include "reset_uio/DesignSummary.h"
#include "reset_uio/LyapunovValues.h"
#include "reset_uio/Reinitialize.h"
#include "reset_uio/ResetEvent.h"
#include "reset_uio/ResetUIOConfig.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "spin_until.h"

namespace {

using reset_uio::test::spinUntil;

TEST(ReconfigureReinit, LawChangeReinitializeAndTf) {
  ros::NodeHandle nh;
  std::deque<reset_uio::StateEstimate> estimates;
  std::vector<reset_uio::ResetEvent> resets;
  std::vector<reset_uio::LyapunovValues> lyapunov;
  reset_uio::DesignSummary design;
  int designs = 0;
  auto est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 1000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) { estimates.push_back(*m); });
  auto lyap_sub = nh.subscribe<reset_uio::LyapunovValues>("/reset_uio/lyapunov", 1000,
      [&](const reset_uio::LyapunovValues::ConstPtr& m) { lyapunov.push_back(*m); });
  auto reset_sub = nh.subscribe<reset_uio::ResetEvent>("/reset_uio/reset_events", 100,
      [&](const reset_uio::ResetEvent::ConstPtr& m) { resets.push_back(*m); });
  auto design_sub = nh.subscribe<reset_uio::DesignSummary>("/reset_uio/design", 10,
      [&](const reset_uio::DesignSummary::ConstPtr& m) { design = *m; ++designs; });
  // the plant waits for the node and this test on /y: only once every link above is up
  ASSERT_TRUE(reset_uio::test::linksUp({&est_sub, &lyap_sub, &reset_sub, &design_sub}, 30.0))
      << "no link to the node's ~estimate, ~lyapunov, ~reset_events or ~design";
  auto y_sub = nh.subscribe<reset_uio::Signal>("/y", 10, [&](const reset_uio::Signal::ConstPtr&) { (void)nh; });
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer);

  // latched ~design for a late joiner, law 1 from the params
  ASSERT_TRUE(spinUntil([&] { return designs > 0; }, 20.0)) << "no latched ~design";
  EXPECT_EQ(design.law, 1);
  EXPECT_TRUE(design.law_proven);
  EXPECT_EQ(design.vertex_count, 2u);
  EXPECT_NEAR(design.lambda_f, 1.1, 1e-12);
  EXPECT_NEAR(design.lambda_j, 0.8, 1e-12);

  // the first reset under law 1
  ASSERT_TRUE(spinUntil([&] { return !resets.empty(); }, 30.0)) << "no reset under law 1";
  EXPECT_EQ(resets.front().law, 1);

  // tf: the translation is (x̂_0, x̂_2, 0) of an estimate with the same stamp
  geometry_msgs::TransformStamped tf;
  ASSERT_TRUE(spinUntil([&] {
    try {
      tf = tf_buffer.lookupTransform("world", "reset_uio_estimate", ros::Time(0));
      return true;
    } catch (const tf2::TransformException&) { return false; }
  }, 10.0)) << "no tf world -> reset_uio_estimate";
  bool matched = false;
  spinUntil([&] {  // the estimate of that stamp may still be on its way
    for (const auto& e : estimates)
      if (e.header.stamp == tf.header.stamp && !matched) {
        matched = true;
        EXPECT_NEAR(tf.transform.translation.x, e.x_hat[0], 1e-12);
        EXPECT_NEAR(tf.transform.translation.y, e.x_hat[2], 1e-12);
        EXPECT_NEAR(tf.transform.translation.z, 0.0, 1e-12);
      }
    return matched;
  }, 3.0);
  EXPECT_TRUE(matched) << "tf stamp matches no estimate";

  // dynamic_reconfigure: law 2 from the next sample on
  ros::CallbackQueue client_queue;  // the client waits on its own subscriptions
  ros::NodeHandle client_nh("/reset_uio");
  client_nh.setCallbackQueue(&client_queue);
  ros::AsyncSpinner client_spinner(1, &client_queue);
  client_spinner.start();
  ASSERT_TRUE(ros::service::waitForService("/reset_uio/set_parameters", 5000));
  dynamic_reconfigure::Client<reset_uio::ResetUIOConfig> client("/reset_uio", client_nh);
  reset_uio::ResetUIOConfig config;
  ASSERT_TRUE(client.getCurrentConfiguration(config, ros::Duration(5.0)));
  EXPECT_EQ(config.reset_law, 1);
  config.reset_law = 2;
  config.epsilon = 0.01;
  ASSERT_TRUE(client.setConfiguration(config));
  ASSERT_TRUE(spinUntil([&] { return design.law == 2; }, 10.0)) << "~design did not report law 2";
  EXPECT_NEAR(design.epsilon, 0.01, 1e-12);
  EXPECT_FALSE(design.law_proven);

  // ~reinitialize: restart with the configured box; reset_count back to 0, V_i(0) again
  const double V_first_1 = lyapunov.front().V[0], V_first_2 = lyapunov.front().V[1];
  reset_uio::Reinitialize srv;
  ASSERT_TRUE(ros::service::waitForService("/reset_uio/reinitialize", 5000));
  ASSERT_TRUE(ros::service::call("/reset_uio/reinitialize", srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  const size_t resets_before = resets.size();
  estimates.clear();
  lyapunov.clear();
  reset_uio::StateEstimate restarted;
  ASSERT_TRUE(spinUntil([&] {
    for (const auto& e : estimates)
      if (e.time_since_start == 0.0) { restarted = e; return true; }
    return false;
  }, 10.0)) << "no restarted estimate";
  EXPECT_EQ(restarted.reset_count, 0u);
  for (double v : restarted.x_hat) EXPECT_NEAR(v, 0.0, 1e-12);  // x̂(0) = 0
  bool lyapunov_seen = false;
  ASSERT_TRUE(spinUntil([&] {
    for (const auto& l : lyapunov)
      if (l.header.stamp == restarted.header.stamp) {
        lyapunov_seen = true;
        EXPECT_NEAR(l.V[0], V_first_1, 1e-9);  // the same initial vertices e_vi(0) = x̂(0) - v_i
        EXPECT_NEAR(l.V[1], V_first_2, 1e-9);
      }
    return lyapunov_seen;
  }, 5.0));

  // a bad box is refused and changes nothing
  reset_uio::Reinitialize bad;
  bad.request.box_lower = {1.0, 2.0};
  ASSERT_TRUE(ros::service::call("/reset_uio/reinitialize", bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_NE(bad.response.message.find("initial_state_box"), std::string::npos) << bad.response.message;

  // resets after the restart count from 1 again and carry law 2
  if (spinUntil([&] { return resets.size() > resets_before; }, 20.0)) {
    EXPECT_EQ(resets[resets_before].index, 1u);
    EXPECT_EQ(resets[resets_before].law, 2);
    EXPECT_NEAR(resets[resets_before].epsilon, 0.01, 1e-12);
  } else {
    ADD_FAILURE() << "no reset under law 2 after the restart";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "reconfigure_reinit_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
