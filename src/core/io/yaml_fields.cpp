#include "reset_uio/core/io/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "reset_uio/core/common/errors.h"

namespace reset_uio {

std::string joinPath(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  return path == "~" ? path + key : path + "/" + key;  // "~k", as ROS writes private params
}

namespace {

double toDouble(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) throw Error(ErrorKind::kConfig, where, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(ErrorKind::kConfig, where, "'" + node.Scalar() + "' is not a number");
  }
  if (!std::isfinite(value))
    throw Error(ErrorKind::kNonFinite, where, "'" + node.Scalar() + "' is not a finite number");
  return value;
}

std::string shapeText(long rows, long cols) {
  return (rows >= 0 ? std::to_string(rows) : std::string("r")) + "x" +
         (cols >= 0 ? std::to_string(cols) : std::string("c"));
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions, "trails" →
// "trials" is 1), case-insensitive: the basis of the "did you mean" hint.
size_t editDistance(const std::string& a, const std::string& b) {
  const auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

void rejectUnknownKeys(const YAML::Node& node, const std::string& path, const KnownKeys& known) {
  if (!node.IsMap()) return;
  for (const auto& item : node) {
    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "<non-scalar key>";
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    // The nearest known key, if it is within a third of the key's length (at least 1 edit).
    const std::string* nearest = nullptr;
    size_t best = std::max<size_t>(1, key.size() / 3) + 1;
    for (const std::string& k : known) {
      const size_t d = editDistance(key, k);
      if (d < best) best = d, nearest = &k;
    }
    std::string reason = "unknown key '" + key + "'";
    if (nearest) {
      reason += "; did you mean '" + *nearest + "'?";
    } else {
      reason += " (known keys: ";
      for (size_t i = 0; i < known.size(); ++i) reason += (i ? ", " : "") + known[i];
      reason += ")";
    }
    throw Error(ErrorKind::kConfig, path, reason);
  }
}

YAML::Node requireKey(const YAML::Node& node, const std::string& key, const std::string& path) {
  if (!node.IsMap()) throw Error(ErrorKind::kConfig, path.empty() ? "<root>" : path, "expected a mapping");
  const YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull())
    throw Error(ErrorKind::kConfig, joinPath(path, key), "missing");
  return child;
}

Matrix readMatrix(const YAML::Node& node, const std::string& key, const std::string& path,
                  long rows, long cols) {
  const std::string where = joinPath(path, key);
  const YAML::Node value = requireKey(node, key, path);
  const std::string expected = " (expected a " + shapeText(rows, cols) + " matrix as a list of rows)";
  if (!value.IsSequence()) throw Error(ErrorKind::kConfig, where, "not a list" + expected);
  if (value.size() == 0) {
    if (rows > 0 && cols != 0) throw Error(ErrorKind::kSize, where, "empty" + expected);
    return Matrix(rows > 0 ? rows : 0, 0);
  }
  const bool flat = !value[0].IsSequence();
  Matrix M;
  if (flat) {  // a flat list is a column, or a row when one row is expected
    const long len = static_cast<long>(value.size());
    M = (rows == 1) ? Matrix(1, len) : Matrix(len, 1);
    for (long i = 0; i < len; ++i)
      M(rows == 1 ? 0 : i, rows == 1 ? i : 0) =
          toDouble(value[i], where + "[" + std::to_string(i + 1) + "]");
  } else {
    const long r = static_cast<long>(value.size());
    const long c = static_cast<long>(value[0].size());
    M.resize(r, c);
    for (long i = 0; i < r; ++i) {
      if (!value[i].IsSequence() || static_cast<long>(value[i].size()) != c)
        throw Error(ErrorKind::kSize, where,
                    "row " + std::to_string(i + 1) + " has a different length than row 1" + expected);
      for (long j = 0; j < c; ++j)
        M(i, j) = toDouble(value[i][j],
                           where + "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")");
    }
  }
  if ((rows >= 0 && M.rows() != rows) || (cols >= 0 && M.cols() != cols))
    throw Error(ErrorKind::kSize, where, "is " + shapeText(M.rows(), M.cols()) + expected);
  return M;
}

Vector readVector(const YAML::Node& node, const std::string& key, const std::string& path, long size) {
  const Matrix M = readMatrix(node, key, path);
  if (M.cols() != 1 && M.rows() != 1)
    throw Error(ErrorKind::kSize, joinPath(path, key), "expected a flat list of numbers");
  Vector v = M.cols() == 1 ? Vector(M.col(0)) : Vector(M.row(0).transpose());
  if (size >= 0 && v.size() != size)
    throw Error(ErrorKind::kSize, joinPath(path, key),
                "has " + std::to_string(v.size()) + " entries, expected " + std::to_string(size));
  return v;
}

double readDouble(const YAML::Node& node, const std::string& key, const std::string& path) {
  return toDouble(requireKey(node, key, path), joinPath(path, key));
}

double readDouble(const YAML::Node& node, const std::string& key, const std::string& path,
                  double fallback) {
  if (!node.IsMap() || !node[key].IsDefined() || node[key].IsNull()) return fallback;
  return readDouble(node, key, path);
}

int readInt(const YAML::Node& node, const std::string& key, const std::string& path, int fallback) {
  if (!node.IsMap() || !node[key].IsDefined() || node[key].IsNull()) return fallback;
  const double value = readDouble(node, key, path);
  if (value != std::floor(value) || std::abs(value) > 2e9)
    throw Error(ErrorKind::kConfig, joinPath(path, key), "expected an integer");
  return static_cast<int>(value);
}

bool readBool(const YAML::Node& node, const std::string& key, const std::string& path, bool fallback) {
  const YAML::Node field = node[key];
  if (!field) return fallback;  // absent only: a null value is refused below
  try {
    return field.as<bool>();
  } catch (const YAML::Exception&) {
    throw Error(ErrorKind::kConfig, joinPath(path, key), "expected true or false");
  }
}

double readPositive(const YAML::Node& node, const std::string& key, const std::string& path,
                    double fallback) {
  const double value = readDouble(node, key, path, fallback);
  if (!(std::isfinite(value) && value > 0.0))
    throw Error(ErrorKind::kConfig, joinPath(path, key), "must be a positive number");
  return value;
}

std::string readString(const YAML::Node& node, const std::string& key, const std::string& path,
                       const std::string& fallback) {
  if (!node.IsMap() || !node[key].IsDefined() || node[key].IsNull()) return fallback;
  if (!node[key].IsScalar()) throw Error(ErrorKind::kConfig, joinPath(path, key), "expected a string");
  return node[key].Scalar();
}

std::vector<double> readDoubleList(const YAML::Node& node, const std::string& key,
                                   const std::string& path) {
  const Vector v = readVector(node, key, path);
  return std::vector<double>(v.data(), v.data() + v.size());
}

void emitMatrix(YAML::Emitter& out, const std::string& key, const Matrix& M) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (long i = 0; i < M.rows(); ++i) {
    out << YAML::Flow << YAML::BeginSeq;
    for (long j = 0; j < M.cols(); ++j) out << M(i, j);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

void emitVector(YAML::Emitter& out, const std::string& key, const Vector& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (long i = 0; i < v.size(); ++i) out << v(i);
  out << YAML::EndSeq;
}

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(ErrorKind::kIo, path, "cannot read the file");
  } catch (const YAML::ParserException& err) {
    throw Error(ErrorKind::kConfig, path,
                "YAML syntax error at line " + std::to_string(err.mark.line + 1) + ": " + err.msg);
  }
}

}  // namespace reset_uio
