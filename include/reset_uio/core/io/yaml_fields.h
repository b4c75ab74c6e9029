#pragma once
// Typed reading of YAML fields with errors that name the key path and the expected shape.
// Matrices are lists of rows ([[1, 0], [0, 1]]); a p×1 matrix may also be a flat list.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

// The child `key` of `node`, or Error(kConfig, path + "/" + key, "missing").
YAML::Node requireKey(const YAML::Node& node, const std::string& key, const std::string& path);

// rows/cols < 0: any. Error(kConfig/kSize/kNonFinite) naming path/key.
Matrix readMatrix(const YAML::Node& node, const std::string& key, const std::string& path,
                  long rows = -1, long cols = -1);
Vector readVector(const YAML::Node& node, const std::string& key, const std::string& path,
                  long size = -1);
double readDouble(const YAML::Node& node, const std::string& key, const std::string& path);
double readDouble(const YAML::Node& node, const std::string& key, const std::string& path,
                  double fallback);  // fallback when absent
int readInt(const YAML::Node& node, const std::string& key, const std::string& path, int fallback);
// fallback when absent; a null value or anything but true/false is Error(kConfig).
bool readBool(const YAML::Node& node, const std::string& key, const std::string& path, bool fallback);
// fallback when absent; the value read (or the fallback) must be finite and > 0: Error(kConfig).
double readPositive(const YAML::Node& node, const std::string& key, const std::string& path,
                    double fallback);
std::string readString(const YAML::Node& node, const std::string& key, const std::string& path,
                       const std::string& fallback);
std::vector<double> readDoubleList(const YAML::Node& node, const std::string& key,
                                   const std::string& path);

// The field path of `key` under `path`: "" + k = "k", the node's private namespace "~" + k =
// "~k" (as ROS writes private params), else "path/k". Every message names fields this way.
std::string joinPath(const std::string& path, const std::string& key);

// The keys a section of a file may hold; each reader keeps its section's table beside it
// (add the key there when a reader learns one).
using KnownKeys = std::vector<std::string>;
// Every key of the mapping `node` (at `path`, "" = the top level) must be in `known`, else
// Error(kConfig, path, "unknown key 'noise_sigm'; did you mean 'noise_sigma'?"), or the known
// keys listed when none is near: a typo must not be silently ignored. A non-mapping passes
// (the readers of its fields say what is wrong with it).
void rejectUnknownKeys(const YAML::Node& node, const std::string& path, const KnownKeys& known);
// The file loaders reject unknown keys; a ROS param tree, which shares its namespace with
// the node's own keys, is parsed with kAllow.
enum class UnknownKeys { kAllow, kReject };
inline void checkKeys(const YAML::Node& node, const std::string& path, const KnownKeys& known,
                      UnknownKeys unknown) {
  if (unknown == UnknownKeys::kReject) rejectUnknownKeys(node, path, known);
}

// Writers: list-of-rows matrices and flow-style vectors, full double precision.
void emitMatrix(YAML::Emitter& out, const std::string& key, const Matrix& M);
void emitVector(YAML::Emitter& out, const std::string& key, const Vector& v);

// Parses a file; Error(kConfig, path, "cannot read"/parser message with line) otherwise.
YAML::Node loadYamlFile(const std::string& path);

}  // namespace reset_uio
