#include "reset_uio/ros/param_tree.h"

#include <iomanip>
#include <sstream>
#include <string>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/yaml_fields.h"

namespace reset_uio::ros_io {

namespace {
std::string fullPrecision(double value) {
  std::ostringstream out;
  out << std::setprecision(17) << value;
  return out.str();
}
}  // namespace

YAML::Node toYaml(const XmlRpc::XmlRpcValue& value) {
  XmlRpc::XmlRpcValue v = value;  // the XmlRpc accessors are non-const
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return YAML::Node(static_cast<bool>(v));
    case XmlRpc::XmlRpcValue::TypeInt: return YAML::Node(static_cast<int>(v));
    case XmlRpc::XmlRpcValue::TypeDouble: return YAML::Load(fullPrecision(static_cast<double>(v)));
    case XmlRpc::XmlRpcValue::TypeString: return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node list(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) list.push_back(toYaml(v[i]));
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it) map[it->first] = toYaml(it->second);
      return map;
    }
    default: return YAML::Node(YAML::NodeType::Null);
  }
}

YAML::Node paramTree(const ros::NodeHandle& nh) {
  XmlRpc::XmlRpcValue tree;
  if (!nh.getParam(nh.getNamespace(), tree)) return YAML::Node(YAML::NodeType::Map);
  return toYaml(tree);
}

YAML::Node withParamFiles(const YAML::Node& params, std::initializer_list<const char*> file_keys) {
  YAML::Node root = params.IsMap() ? YAML::Clone(params) : YAML::Node(YAML::NodeType::Map);
  for (const char* key : file_keys) {
    const std::string file = readString(params, key, "~", "");
    if (file.empty()) continue;
    const YAML::Node loaded = loadYamlFile(file);  // Error(kIo/kConfig, file) if unreadable
    if (!loaded.IsMap())
      throw Error(ErrorKind::kConfig, std::string("~") + key, "'" + file + "' is not a YAML mapping");
    for (const auto& kv : loaded) {
      const std::string name = kv.first.as<std::string>();
      if (!root[name]) root[name] = kv.second;
    }
  }
  return root;
}

}  // namespace reset_uio::ros_io
