#include "reset_uio/ros/input_sources.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ros/message_traits.h>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio::ros_io {

namespace {

constexpr double kLogPeriod = 2.0;  // s between throttled errors
const KnownKeys kEntryKeys = {"topic", "type", "fields", "trigger", "wait"};

std::vector<std::string> readFieldPaths(const YAML::Node& entry, const std::string& at) {
  const YAML::Node list = entry["fields"];
  const std::string path = at + "/fields";
  if (!list) throw Error(ErrorKind::kConfig, path, "missing: the list of field paths");
  if (!list.IsSequence() || list.size() == 0)
    throw Error(ErrorKind::kConfig, path, "expected a non-empty list of field paths");
  std::vector<std::string> fields;
  for (size_t j = 0; j < list.size(); ++j) {
    if (!list[j].IsScalar())
      throw Error(ErrorKind::kConfig, path + "[" + std::to_string(j) + "]", "expected a field path");
    fields.push_back(list[j].as<std::string>());
  }
  return fields;
}

SourceSpec parseEntry(const YAML::Node& entry, const std::string& at) {
  if (!entry.IsMap()) throw Error(ErrorKind::kConfig, at, "expected a map {topic, type, fields}");
  rejectUnknownKeys(entry, at, kEntryKeys);
  SourceSpec spec;
  spec.key = at;
  spec.topic = readString(entry, "topic", at, "");
  if (spec.topic.empty()) throw Error(ErrorKind::kConfig, at + "/topic", "missing: the topic to subscribe");
  const std::string type = readString(entry, "type", at, "");
  const std::optional<MessageType> parsed = parseMessageType(type);
  if (!parsed)
    throw Error(ErrorKind::kConfig, at + "/type",
                (type.empty() ? std::string("missing") : "unknown type '" + type + "'") +
                    "; valid: " + messageTypeNames());
  spec.type = *parsed;
  spec.fields = readFieldPaths(entry, at);
  checkFields(spec.type, spec.fields, at + "/fields");
  spec.trigger = readBool(entry, "trigger", at, false);
  spec.wait = readBool(entry, "wait", at, true);
  return spec;
}

std::vector<AssemblySource> assemblySources(const InputSourcesConfig& config) {
  std::vector<AssemblySource> sources;
  for (const SourceSpec& spec : config.sources)
    sources.push_back({static_cast<int>(spec.fields.size()), spec.wait});
  if (sources.empty()) sources.push_back({1, true});  // unused: the node takes Signal then
  return sources;
}

}  // namespace

InputSourcesConfig parseInputSources(const YAML::Node& root, const std::string& key, int size,
                                     AssemblyRule default_rule) {
  InputSourcesConfig config;
  config.rule = default_rule;
  config.timeout = readDouble(root, "source_timeout", "~", config.timeout);
  if (!std::isfinite(config.timeout) || config.timeout < 0.0 || config.timeout > 10.0)
    throw Error(ErrorKind::kConfig, "~source_timeout", "must be in [0, 10] s");
  const std::string path = joinPath("~", key);
  const YAML::Node list = root[key];
  if (!list || list.IsNull()) return config;
  if (!list.IsSequence())
    throw Error(ErrorKind::kConfig, path, "expected a list of {topic, type, fields}");
  int entries = 0, triggers = 0;
  for (size_t i = 0; i < list.size(); ++i) {
    config.sources.push_back(parseEntry(list[i], path + "[" + std::to_string(i) + "]"));
    entries += static_cast<int>(config.sources.back().fields.size());
    if (config.sources.back().trigger) {
      ++triggers;
      config.trigger = static_cast<int>(i);
      config.rule = AssemblyRule::kTrigger;
    }
  }
  if (triggers > 1) throw Error(ErrorKind::kConfig, path, "at most one entry may have trigger: true");
  const bool is_y = !key.empty() && key[0] == 'y';
  if (!config.sources.empty() && entries != size)
    throw Error(ErrorKind::kSize, path,
                "the fields give " + std::to_string(entries) + " entries; the observer's " +
                    (is_y ? "y has p = " : "u has q = ") + std::to_string(size));
  return config;
}

InputSources::InputSources(ros::NodeHandle nh, const InputSourcesConfig& config, int queue_size,
                           SourceSinks sinks)
    : config_(config),
      sinks_(std::move(sinks)),
      assembler_(assemblySources(config), config.rule, config.trigger, config.timeout,
                 static_cast<std::size_t>(std::max(queue_size, 1))),
      nh_(nh),
      timer_(nh, [this] { flush(); }) {
  for (size_t i = 0; i < config_.sources.size(); ++i)
    visitMessageType(config_.sources[i].type, [&](auto tag) {
      subscribe<typename decltype(tag)::type>(static_cast<int>(i), config_.sources[i], queue_size);
    });
}

template <class M>
void InputSources::subscribe(int index, const SourceSpec& spec, int queue_size) {
  auto reader = std::make_shared<const FieldReader<M>>(spec.fields, spec.key + "/fields");
  const boost::function<void(const ros::MessageEvent<const M>&)> callback =
      [this, index, reader](const ros::MessageEvent<const M>& event) {
        try {
          const boost::shared_ptr<const M>& msg = event.getConstMessage();
          double t = 0.0;
          bool has_stamp = false;
          if constexpr (ros::message_traits::HasHeader<M>::value) {
            has_stamp = !msg->header.stamp.isZero();
            if (has_stamp) t = msg->header.stamp.toSec();
            // holes in header.seq per publisher and topic: messages lost before this callback
            if (sinks_.sequence)
              sinks_.sequence(event.getPublisherName() + " " + config_.sources[index].topic, msg->header.seq);
          }
          if (!has_stamp) t = sinks_.arrival_stamp();  // no header (Float64MultiArray, Twist) or zero
          if (heldAhead(index, t)) return;
          Vector values(reader->size());
          std::string detail;
          if (const RejectReason why = reader->read(*msg, values, detail); why != RejectReason::kNone)
            return rejectSample(config_.sources[index], why, detail);
          deliver(index, t, values);
        } catch (const std::exception& err) {  // nothing may leave a callback (the node's rule)
          ROS_ERROR_STREAM_THROTTLE(kLogPeriod, "reset_uio_node: input source " << config_.sources[index].key
                                    << " failed: " << err.what());
        }
      };
  subscribers_.push_back(nh_.subscribe<M, const ros::MessageEvent<const M>&>(
      spec.topic, queue_size, callback, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
}

bool InputSources::heldAhead(int index, double t) {
  if (config_.rule != AssemblyRule::kTrigger || index == config_.trigger) return false;
  const double now = ros::Time::now().toSec();
  if (t <= now + config_.max_ahead) return false;
  std::ostringstream detail;
  detail.precision(15);
  detail << config_.sources[index].topic << " (" << config_.sources[index].key << ") stamped " << t
         << " s, more than " << config_.max_ahead << " s (max_future) ahead of ROS time " << now << " s";
  sinks_.ahead(detail.str());
  return true;
}

int InputSources::flushWaiting() {
  const int before = sent_;
  assembler_.flush(steadyNow());
  flush();
  return sent_ - before;
}

void InputSources::deliver(int index, double t, const Vector& values) {
  assembler_.add(index, t, values, steadyNow());
  flush();
}

void InputSources::flush() {
  for (const AssembledSample& s : assembler_.poll(steadyNow())) {
    if (s.status == AssembledStatus::kMissing) {
      std::ostringstream detail;
      detail.precision(15);
      detail << "has no sample at or before t = " << s.t << " s";
      rejectSample(config_.sources[s.missing_source], RejectReason::kSourceMissing, detail.str());
      continue;
    }
    if (s.status == AssembledStatus::kTimedOut) sinks_.wait_timed_out();
    ++sent_;
    sinks_.sample(s.t, s.value);
  }
  timer_.arm(assembler_.nextDeadline());  // a sample waiting for another source goes out at its timeout
}

void InputSources::rejectSample(const SourceSpec& spec, RejectReason reason, const std::string& detail) {
  EstimatorStep step;
  step.reason = reason;
  step.detail = spec.topic + " (" + toString(spec.type) + ", " + spec.key + ") " + detail;
  sinks_.reject(step);
}

std::string InputSources::topics() const {
  std::string out;
  for (size_t i = 0; i < subscribers_.size(); ++i)
    out += (i ? ", " : "") + subscribers_[i].getTopic() + " (" + toString(config_.sources[i].type) + ")";
  return out;
}

}  // namespace reset_uio::ros_io
