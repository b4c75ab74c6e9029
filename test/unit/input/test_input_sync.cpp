// InputSynchronizer (the u/y wait): y held until the u in force at t_{k-1} has arrived
// or sync_timeout passed, in order, bounded; and on the paper example at 100 Hz, a
// SampledEstimator fed through it with u arriving late equals in-order delivery.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "paper_fixture.h"
#include "reset_uio/core/input/held_input.h"
#include "reset_uio/core/input/input_sync.h"
#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/simulation/sampled_plant.h"

namespace reset_uio {
namespace {

const Vector kY = Vector::Constant(2, 1.0);

std::vector<double> stamps(const std::vector<ReleasedOutput>& out) {
  std::vector<double> t;
  for (const ReleasedOutput& r : out) t.push_back(r.item.t);
  return t;
}

TEST(InputSynchronizer, HoldsEachYUntilAUAtItsPreviousStampArrived) {
  InputSynchronizer sync(true, 0.05);
  std::vector<ReleasedOutput> out;
  sync.push(0.00, kY, 100.0, out);  // the first y only initialises: nothing to wait for
  ASSERT_EQ(stamps(out), std::vector<double>({0.00}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kReady);
  out.clear();
  sync.push(0.01, kY, 100.010, out);  // needs the u in force at 0.00
  sync.push(0.02, kY, 100.020, out);  // needs the u at 0.01, and waits behind
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(sync.held(), 2u);
  sync.onU(0.00, 100.021, out);  // a u stamped at t_{k-1} is the one in force there
  ASSERT_EQ(stamps(out), std::vector<double>({0.01}));
  EXPECT_FALSE(out[0].late());
  EXPECT_NEAR(out[0].waited, 0.011, 1e-9);
  out.clear();
  sync.onU(0.005, 100.022, out);  // not yet at 0.01
  EXPECT_TRUE(out.empty());
  sync.onU(0.013, 100.023, out);  // after 0.01: y(0.02) may flow
  EXPECT_EQ(stamps(out), std::vector<double>({0.02}));
  out.clear();
  sync.push(0.03, kY, 100.030, out);  // its u (≥ 0.02) not yet there
  EXPECT_TRUE(out.empty());
  sync.onU(0.02 - 0.5e-9, 100.031, out);  // HeldInput's 1 ns match: at 0.02
  EXPECT_EQ(stamps(out), std::vector<double>({0.03}));
  EXPECT_FALSE(sync.nextDeadline().has_value());
}

TEST(InputSynchronizer, TimeoutReleasesLateAndTheYsBehindKeepTheirOrder) {
  InputSynchronizer sync(true, 0.05);
  std::vector<ReleasedOutput> out;
  sync.push(1.00, kY, 10.000, out);
  out.clear();
  sync.push(1.01, kY, 10.010, out);
  sync.push(1.02, kY, 10.020, out);
  ASSERT_TRUE(sync.nextDeadline().has_value());
  EXPECT_NEAR(*sync.nextDeadline(), 10.060, 1e-12);
  sync.poll(10.059, out);
  EXPECT_TRUE(out.empty());
  sync.poll(10.060, out);  // the first has waited sync_timeout; the second has not
  ASSERT_EQ(stamps(out), std::vector<double>({1.01}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kTimeout);
  EXPECT_TRUE(out[0].late());
  EXPECT_NEAR(out[0].waited, 0.05, 1e-12);
  EXPECT_NEAR(*sync.nextDeadline(), 10.070, 1e-12);
  out.clear();
  sync.push(1.03, kY, 10.030, out);  // needs u ≥ 1.02: behind the held 1.02
  sync.onU(1.015, 10.065, out);      // enough for 1.02 (t_{k-1} = 1.01), not for 1.03
  ASSERT_EQ(stamps(out), std::vector<double>({1.02}));
  EXPECT_FALSE(out[0].late());
  out.clear();
  sync.poll(10.5, out);  // a u that never comes: each y costs at most sync_timeout
  ASSERT_EQ(stamps(out), std::vector<double>({1.03}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kTimeout);
  out.clear();
  sync.push(1.04, kY, std::nan(""), out);  // a broken clock never holds a y forever
  EXPECT_EQ(stamps(out), std::vector<double>({1.04}));
}

TEST(InputSynchronizer, NoWaitWithoutAnInputToWaitFor) {
  for (const auto& [needs_input, timeout] :
       std::vector<std::pair<bool, double>>{{false, 0.05}, {true, 0.0}, {true, std::nan("")}, {true, -1.0}}) {
    InputSynchronizer sync(needs_input, timeout);
    EXPECT_FALSE(sync.waits());
    std::vector<ReleasedOutput> out;
    for (int k = 0; k < 5; ++k) sync.push(0.01 * k, kY, 0.0, out);  // B = 0: no u ever
    EXPECT_EQ(out.size(), 5u);
    EXPECT_EQ(sync.held(), 0u);
    EXPECT_TRUE(std::none_of(out.begin(), out.end(), [](const ReleasedOutput& r) { return r.late(); }));
  }
}

TEST(InputSynchronizer, QueueCapReleasesTheOldestAsQueueFull) {
  InputSynchronizer sync(true, 10.0, 3);
  std::vector<ReleasedOutput> out;
  for (int k = 0; k < 7; ++k) sync.push(0.01 * k, kY, 0.0, out);  // y0 released: the first
  EXPECT_EQ(sync.held(), 3u);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].reason, ReleaseReason::kReady);
  for (int k = 1; k < 4; ++k) {
    EXPECT_EQ(out[k].reason, ReleaseReason::kQueueFull);
    EXPECT_DOUBLE_EQ(out[k].item.t, 0.01 * k);
  }
  EXPECT_STREQ(toString(ReleaseReason::kQueueFull), "queue_full");
}

TEST(InputSynchronizer, StampsThatDoNotAdvanceWaitOnlyInLineAndRestartForgets) {
  InputSynchronizer sync(true, 0.05);
  std::vector<ReleasedOutput> out;
  sync.push(2.00, kY, 0.0, out);
  sync.push(2.01, kY, 0.0, out);  // held: needs u ≥ 2.00
  sync.push(1.50, kY, 0.0, out);  // older (rejected by the estimator): no wait of its own
  sync.push(2.02, kY, 0.0, out);  // t_{k-1} = 2.01, not 1.50
  EXPECT_EQ(stamps(out), std::vector<double>({2.00}));
  out.clear();
  sync.onU(2.00, 0.001, out);  // releases 2.01 and the old one behind it
  EXPECT_EQ(stamps(out), std::vector<double>({2.01, 1.50}));
  out.clear();
  sync.flush(0.002, out);  // before a restart (ROS time jumped back)
  ASSERT_EQ(stamps(out), std::vector<double>({2.02}));
  EXPECT_EQ(out[0].reason, ReleaseReason::kFlushed);
  sync.restart();
  out.clear();
  sync.push(0.5, kY, 0.01, out);   // the first y of the new time line: at once
  sync.push(0.51, kY, 0.02, out);  // needs a u ≥ 0.5 of the new line (the old 2.00 is gone)
  EXPECT_EQ(stamps(out), std::vector<double>({0.5}));
  EXPECT_EQ(sync.held(), 1u);
}

// The node's path (reset_uio_node.cpp handleU/handleY) on simulated arrivals: HeldInput,
// the synchronizer (or none: the node before the u/y wait), SampledEstimator.
struct Delivery {
  double h = 0.01;          // y and u period (stamps), s
  double speed = 1.0;       // wall seconds per stamp second = 1 / speed (rosbag play -r)
  double u_delay = -1e-4;   // wall s from y_k's arrival to u_k's (< 0: u first)
  bool u_stops_at_half = false;
};

struct DeliveredRun {
  std::map<long, Vector> x_hat;  // by sample index
  int late = 0;
  double max_wait = 0.0;
  int processed = 0;
};

DeliveredRun runDelivered(const Delivery& d, bool synchronise, double t_end = 6.0) {
  const ObserverConfig config = test::paperObserver();
  SampledEstimator est(config, test::paperOptions());
  HeldInput held;
  InputSynchronizer sync(est.needsInput(), synchronise ? kDefaultSyncTimeout : 0.0);
  SampledPlant plant(config.plant, d.h, (Vector(3) << -5, -5, 10).finished());
  struct Event {
    double arrival;
    bool is_u;
    long k;
    double t;
    Vector value;
  };
  std::vector<Event> events;
  const long count = std::lround(t_end / d.h);
  for (long k = 0; k <= count; ++k) {
    const double t = k * d.h;
    const Vector u = Vector::Constant(1, std::sin(2 * M_PI * 0.2 * t));
    const double y_arrival = t / d.speed;
    events.push_back({y_arrival, false, k, t, plant.output()});
    if (!(d.u_stops_at_half && k > count / 2)) events.push_back({y_arrival + d.u_delay, true, k, t, u});
    plant.step(u, Vector::Constant(1, 2.0 * std::sin(2 * M_PI * 0.5 * t)));
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.arrival < b.arrival; });
  DeliveredRun run;
  std::map<double, long> index;
  for (const Event& e : events) index[e.t] = e.k;
  std::vector<ReleasedOutput> out;
  const auto process = [&] {  // the node's processY
    for (const ReleasedOutput& r : out) {
      Sample s{r.item.t, Vector(), r.item.y};
      if (est.initialized()) s.u = held.heldOver(est.lastTime(), s.t).value_or(Vector());
      est.process(s);
      run.x_hat[index[r.item.t]] = est.estimate();
      run.late += r.late();
      run.max_wait = std::max(run.max_wait, r.waited);
      ++run.processed;
    }
    out.clear();
  };
  const auto timer = [&](double until) {  // the node's one-shot timer at each deadline
    while (sync.nextDeadline() && *sync.nextDeadline() <= until) {
      sync.poll(*sync.nextDeadline(), out);
      process();
    }
  };
  for (const Event& e : events) {
    timer(e.arrival);
    if (e.is_u) {
      if (held.push(e.t, e.value)) sync.onU(e.t, e.arrival, out);
    } else {
      sync.push(e.t, e.value, e.arrival, out);
    }
    process();
  }
  timer(std::numeric_limits<double>::infinity());
  return run;
}

double maxDifference(const DeliveredRun& a, const DeliveredRun& b, long from = 0) {
  double worst = 0.0;
  for (const auto& [k, x] : a.x_hat)
    if (k >= from) worst = std::max(worst, (x - b.x_hat.at(k)).cwiseAbs().maxCoeff());
  return worst;
}

TEST(InputSynchronizer, LateInputGivesTheInOrderEstimateOnThePaperExample) {
  const DeliveredRun in_order = runDelivered(Delivery{}, false);
  ASSERT_EQ(in_order.x_hat.size(), 601u);
  for (const auto& [speed, delay] : std::vector<std::pair<double, double>>{{1.0, 0.005}, {1.0, 0.020}, {4.0, 0.005}}) {
    Delivery late;
    late.speed = speed;
    late.u_delay = delay;
    const DeliveredRun synced = runDelivered(late, true), unsynced = runDelivered(late, false);
    ASSERT_EQ(synced.x_hat.size(), in_order.x_hat.size());
    const double with = maxDifference(synced, in_order), without = maxDifference(unsynced, in_order);
    std::printf("u %g ms after its y, %gx real time: max |x_hat - in order| %.3g with sync, %.3g without "
                "(%.3g after 2 s); longest wait %.3g ms\n", delay * 1e3, speed, with, without,
                maxDifference(unsynced, in_order, 200), synced.max_wait * 1e3);
    EXPECT_LE(with, 1e-9) << delay << " s late, " << speed << "x";
    EXPECT_EQ(synced.late, 0);
    EXPECT_LE(synced.max_wait, delay + 1e-9);  // held only until its u, never the timeout
    // Without it the u of the previous interval flows whenever u_{k-1} arrives after y_k.
    if (delay * speed > 0.01) {
      EXPECT_GT(without, 1e-4) << delay << " s late, " << speed << "x";
    }
  }
}

TEST(InputSynchronizer, AUThatNeverComesCostsAtMostTheTimeoutPerSample) {
  Delivery stops;
  stops.u_delay = 0.020;
  stops.u_stops_at_half = true;
  const DeliveredRun run = runDelivered(stops, true, 2.0);
  EXPECT_EQ(run.processed, 201);  // every y processed
  EXPECT_GE(run.late, 99);        // the y's after the last u (their t_{k-1} has no u at or after)
  EXPECT_LE(run.late, 101);
  EXPECT_LE(run.max_wait, kDefaultSyncTimeout + 1e-9);
}

}  // namespace
}  // namespace reset_uio
