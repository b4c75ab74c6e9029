// Short soak: the test publishes the paper example plant (x(0) = (-5, -5, 10), sine u, sine
// unknown v; bench/ros/paper_stream.h) at 1 kHz for ~duration s (wall-clock stamps on the
// nominal schedule) to reset_uio_node and checks: at least 99.5 % of the y produced an
// estimate (a shared machine stalls the publisher), ‖x̂ − x‖ < 0.05 at the end, at least one reset, and the node's VmRSS
// (its pid from the slave API getPid) grew ≤ 2 MB from 12 s (markers history 10 s full) to the end.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpc.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "../../bench/ros/stream_publishing.h"
#include "reset_uio/ResetEvent.h"
#include "reset_uio/Signal.h"
#include "reset_uio/StateEstimate.h"
#include "reset_uio/ros/msg_conversions.h"

namespace {

int nodePid(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string uri = result[2];
  const size_t host_at = uri.find("://") + 3, port_at = uri.rfind(':');
  const std::string host = uri.substr(host_at, port_at - host_at);
  const int port = std::stoi(uri.substr(port_at + 1));
  XmlRpc::XmlRpcClient client(host.c_str(), port, "/");
  XmlRpc::XmlRpcValue a, r;
  a[0] = ros::this_node::getName();
  if (!client.execute("getPid", a, r) || r.getType() != XmlRpc::XmlRpcValue::TypeArray) return -1;
  return static_cast<int>(r[2]);
}

long rssKb(int pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long value = -1;
  while (f >> key) {
    if (key == "VmRSS:") {
      f >> value;
      break;
    }
    f.ignore(1 << 12, '\n');
  }
  return value;
}

TEST(SoakShort, OneKilohertzForHalfAMinute) {
  ros::NodeHandle nh, pnh("~");
  const std::string plant_file = pnh.param<std::string>("plant_file", "");
  const double duration = pnh.param("duration", 32.0), rate = 1000.0, h = 1.0 / rate;
  ASSERT_FALSE(plant_file.empty());

  std::mutex mutex;
  std::map<int64_t, std::vector<double>> x_hat;  // by stamp
  size_t resets = 0;
  bool non_finite = false;
  ros::Publisher u_pub = nh.advertise<reset_uio::Signal>("/u", 1000);
  ros::Publisher y_pub = nh.advertise<reset_uio::Signal>("/y", 1000);
  const auto hints = ros::TransportHints().tcpNoDelay();
  ros::Subscriber est_sub = nh.subscribe<reset_uio::StateEstimate>("/reset_uio/estimate", 100000,
      [&](const reset_uio::StateEstimate::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (double v : m->x_hat) non_finite |= !std::isfinite(v);
        x_hat[m->header.stamp.toNSec()] = m->x_hat;
      }, ros::VoidConstPtr(), hints);
  ros::Subscriber reset_sub = nh.subscribe<reset_uio::ResetEvent>("/reset_uio/reset_events", 1000,
      [&](const reset_uio::ResetEvent::ConstPtr&) { std::lock_guard<std::mutex> lock(mutex); ++resets; });
  std::string node_y_received = "?";  // the node's own count (/diagnostics): where a drop happened
  ros::Subscriber diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10,
      [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(mutex);
        for (const auto& status : m->status)
          if (status.name.find("reset_uio: inputs") != std::string::npos)
            for (const auto& kv : status.values)
              if (kv.key == "y received") node_y_received = kv.value;
      });
  ros::AsyncSpinner spinner(1);
  spinner.start();

  const ros::WallTime up = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && ros::WallTime::now() < up &&
         (u_pub.getNumSubscribers() == 0 || y_pub.getNumSubscribers() == 0 ||
          est_sub.getNumPublishers() == 0 || reset_sub.getNumPublishers() == 0))
    ros::WallDuration(0.05).sleep();
  ASSERT_GT(y_pub.getNumSubscribers(), 0u) << "reset_uio_node did not come up";
  ros::WallDuration(0.5).sleep();
  const int pid = nodePid("/reset_uio");
  ASSERT_GT(pid, 0) << "no pid for /reset_uio";

  reset_uio::bench::PaperStream stream(plant_file, h);
  const long count = std::lround(duration * rate);
  std::vector<std::vector<double>> x(static_cast<size_t>(count));
  const double t0 = ros::WallTime::now().toSec() + 0.1;
  long rss_warm = -1, rss_start = rssKb(pid);
  reset_uio::Signal msg;
  for (long k = 0; k < count && ros::ok(); ++k) {
    const double t = t0 + static_cast<double>(k) * h;
    reset_uio::bench::sleepUntil(t);
    x[static_cast<size_t>(k)] = reset_uio::bench::publishSample(stream, t, u_pub, y_pub, msg);
    if (k == 12000) rss_warm = rssKb(pid);
  }
  const ros::WallTime drain = ros::WallTime::now() + ros::WallDuration(10.0);
  while (ros::WallTime::now() < drain) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (static_cast<long>(x_hat.size()) >= count) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ros::WallDuration(1.5).sleep();  // one more /diagnostics (10 Hz updater, 1 s publish period)
  const long rss_end = rssKb(pid);
  std::lock_guard<std::mutex> lock(mutex);
  EXPECT_FALSE(non_finite);
  // A shared 2-core machine can stall the publisher for tens of ms (queues overflow); the
  // zero-drop goal is measured by bench/node_bench.sh. Here at most 0.5 % may be lost.
  RecordProperty("estimates_received", static_cast<int>(x_hat.size()));
  EXPECT_GE(static_cast<long>(x_hat.size()), count - count / 200)
      << "the node dropped more than 0.5 % of the y samples (estimates != y sent); the node counted "
                                                  << node_y_received << " y received (/diagnostics)";
  ASSERT_FALSE(x_hat.empty());
  const auto& [last_ns, last] = *x_hat.rbegin();
  const long k_last = std::lround((static_cast<double>(last_ns) * 1e-9 - t0) * rate);
  ASSERT_GE(k_last, 0);
  ASSERT_LT(k_last, count);
  double err = 0.0;
  for (size_t i = 0; i < last.size(); ++i) err += std::pow(last[i] - x[static_cast<size_t>(k_last)][i], 2);
  err = std::sqrt(err);
  EXPECT_LT(err, 0.05) << "not converged at the end";
  EXPECT_GE(resets, 1u);
  ASSERT_GT(rss_warm, 0);
  EXPECT_LE(rss_end - rss_warm, 2048) << "RSS grew from " << rss_warm << " kB at 12 s to " << rss_end << " kB";
  ROS_INFO("soak_short: %ld y sent, %zu estimates, %zu resets, |x_hat - x| at the end %.2e, node RSS %ld kB "
           "at start, %ld kB at 12 s, %ld kB at the end", count, x_hat.size(), resets, err, rss_start,
           rss_warm, rss_end);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "soak_short_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
