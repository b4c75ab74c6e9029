#pragma once
// Parsing of `--key=value`, `--key value`, `--flag` and positionals for ruio_design.
// Unknown flags and malformed values throw UsageError (exit code 2) naming the flag.
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace reset_uio::tools {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  // value_flags take a value; bool_flags do not. "-o" is accepted as an alias of "--output".
  CliArgs(const std::vector<std::string>& args, const std::set<std::string>& value_flags,
          const std::set<std::string>& bool_flags);

  const std::vector<std::string>& positionals() const { return positionals_; }
  std::string positional(size_t i, const std::string& what) const;  // UsageError if absent
  bool has(const std::string& flag) const;
  std::string get(const std::string& flag, const std::string& fallback) const;
  double getDouble(const std::string& flag, double fallback) const;
  long getInt(const std::string& flag, long fallback) const;
  // The same, and UsageError unless lo <= value <= hi.
  long getInt(const std::string& flag, long fallback, long lo,
              long hi = std::numeric_limits<long>::max()) const;
  std::optional<Eigen::VectorXd> getVector(const std::string& flag) const;  // "1,2,3"

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> bools_;
};

// "-5,-5,10" -> vector; UsageError naming the flag on a bad or non-finite entry.
Eigen::VectorXd parseVector(const std::string& text, const std::string& flag);

}  // namespace reset_uio::tools
