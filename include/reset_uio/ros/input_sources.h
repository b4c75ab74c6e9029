#pragma once
// y and u of reset_uio_node from standard messages (doc/input_sources.md), by the params
//   y_sources: [{topic: odom, type: nav_msgs/Odometry, fields: [twist.twist.linear.x]},
//               {topic: joint_states, type: sensor_msgs/JointState, fields: [velocity.wheel]}]
//   u_sources: [...]            absent (or []): the reset_uio/Signal topic y (u) as before
//   source_timeout: 0.05        s (steady wall time) a y sample waits for the other sources
// Each entry: topic (resolved in the node's namespace, as y and u), type (message_fields.h),
// fields (dotted paths, message_fields.h), trigger (bool, at most one), wait (bool, default
// true). The fields of all entries, in order, are the entries of y (p in all) or u (q).
// Assembly (source_assembly.h): y by the trigger rule, the trigger the entry with
// trigger: true, else the first; u by the update rule, or the trigger rule when an entry
// has trigger: true. A zero header stamp, and the types without a header
// (Float64MultiArray, Twist), take the node's arrival stamp (SourceSinks::arrival_stamp:
// arrival_stamp.h, strictly increasing also under sim time), counted (stamped on arrival).
// A held source's sample (not the trigger's, trigger rule) stamped more than max_ahead
// beyond ROS time at its arrival is not used (counted, source_ahead): it would stand in
// for a later trigger stamp than it belongs to, while the source's last in-time sample
// stayed in force unseen.
// Errors: reset_uio::Error naming the key, "~y_sources[1]/fields[0]: unknown field ...".
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <yaml-cpp/yaml.h>

#include "reset_uio/core/runtime/sampled_estimator.h"
#include "reset_uio/core/input/source_assembly.h"
#include "reset_uio/ros/deadline_timer.h"
#include "reset_uio/ros/message_fields.h"

namespace reset_uio::ros_io {

struct SourceSpec {
  std::string key;                  // "~y_sources[1]": names the entry in messages
  std::string topic;
  MessageType type = MessageType::kSignal;
  std::vector<std::string> fields;  // dotted paths, checked
  bool trigger = false;
  bool wait = true;
};

struct InputSourcesConfig {
  std::vector<SourceSpec> sources;  // empty: the Signal topic
  AssemblyRule rule = AssemblyRule::kTrigger;
  int trigger = 0;                  // kTrigger: the trigger's index
  double timeout = kDefaultSourceTimeout;
  double max_ahead = 0.5;           // s; the node's max_future
  bool empty() const { return sources.empty(); }
};

// The list root[key] ("y_sources", "u_sources") for a vector of `size` entries (p, q);
// default_rule: kTrigger for y, kUpdate for u (kTrigger if an entry says trigger: true).
// Error(kConfig/kSize) naming the key: not a list, an unknown key in an entry, no topic, an
// unknown type or field, two triggers, fields giving other than `size` entries.
InputSourcesConfig parseInputSources(const YAML::Node& root, const std::string& key, int size,
                                     AssemblyRule default_rule);

// What the sources feed: the node's handleU/handleY, its reject path, its diagnostics.
struct SourceSinks {
  std::function<void(double t, const Vector& value)> sample;
  // kSourceMissing, kOrientationInvalid or kJointStateMalformed, with a detail
  std::function<void(const EstimatorStep& step)> reject;
  std::function<double()> arrival_stamp;  // the stamp of a sample without one (counted)
  std::function<void(const std::string& detail)> ahead;  // a held sample beyond max_ahead
  std::function<void()> wait_timed_out;
  // header.seq of each stamped message, keyed "publisher topic" (null: not counted)
  std::function<void(const std::string& key, uint32_t seq)> sequence;
};

// The subscriptions of one InputSourcesConfig (TransportHints().tcpNoDelay(), queue_size
// each) and their assembly, on the steady clock; a one-shot timer (deadline_timer.h), armed
// only while a sample waits, sends out those whose wait timed out. Callbacks on nh's queue
// (the node's spinner): no locking.
class InputSources {
 public:
  InputSources(ros::NodeHandle nh, const InputSourcesConfig& config, int queue_size, SourceSinks sinks);
  std::string topics() const;  // "/odom (nav_msgs/Odometry), ..." for the start-up log
  // Sends out every waiting sample now (flagged timed out): at shutdown and unload, so no
  // sample that arrived is lost unseen. Returns how many went out.
  int flushWaiting();

 private:
  template <class M>
  void subscribe(int index, const SourceSpec& spec, int queue_size);
  void deliver(int index, double t, const Vector& values);
  void flush();
  bool heldAhead(int index, double t);  // counted through sinks_.ahead
  // The sample of `spec` is none: `reason` (source_missing, orientation_invalid,
  // joint_state_malformed) counted through sinks_.reject with the source named in the detail.
  void rejectSample(const SourceSpec& spec, RejectReason reason, const std::string& detail);

  InputSourcesConfig config_;
  SourceSinks sinks_;
  SourceAssembler assembler_;
  std::vector<ros::Subscriber> subscribers_;
  ros::NodeHandle nh_;
  DeadlineTimer timer_;  // at the assembly's next deadline
  int sent_ = 0;  // samples sent to sinks_.sample
};

}  // namespace reset_uio::ros_io
