#pragma once
// The private parameter tree of a node as a YAML::Node, so the node reads observer.yaml
// (loaded with <rosparam file=...>) with the core's own YAML loader: one loader, one set
// of error messages naming the key.
#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

namespace reset_uio::ros_io {

// XmlRpc struct → map, array → sequence, int/double/bool/string → scalar (doubles at full
// precision). Other types (base64, datetime) become null.
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

// All params under nh's namespace (a private NodeHandle gives ~*); an empty map if none.
YAML::Node paramTree(const ros::NodeHandle& nh);

}  // namespace reset_uio::ros_io
