#pragma once
// The private parameter tree of a node as a YAML::Node, so the node reads observer.yaml
// (loaded with <rosparam file=...>) with the core's own YAML loader: one loader, one set
// of error messages naming the key.
#include <initializer_list>

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

namespace reset_uio::ros_io {

// XmlRpc struct → map, array → sequence, int/double/bool/string → scalar (doubles at full
// precision). Other types (base64, datetime) become null.
YAML::Node toYaml(const XmlRpc::XmlRpcValue& value);

// All params under nh's namespace (a private NodeHandle gives ~*); an empty map if none.
YAML::Node paramTree(const ros::NodeHandle& nh);

// `params` with the top-level keys of the YAML files named by the params `file_keys`
// (e.g. _observer_file:=observer.yaml, for rosrun) added where `params` has none: params on
// the server win, then the files in the order given. Paths absolute or relative to the
// working directory. Error(kIo/kConfig) naming the file or "~KEY" when one is unusable.
YAML::Node withParamFiles(const YAML::Node& params, std::initializer_list<const char*> file_keys);

}  // namespace reset_uio::ros_io
