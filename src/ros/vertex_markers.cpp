#include "reset_uio/ros/vertex_markers.h"

#include <algorithm>
#include <cmath>

#include "reset_uio/core/observer/sector_cone.h"

namespace reset_uio::ros_io {

namespace {
constexpr size_t kMaxResetPoints = 10000;

std_msgs::ColorRGBA color(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r; c.g = g; c.b = b; c.a = a;
  return c;
}
}  // namespace

VertexMarkers::VertexMarkers(const MarkerOptions& options) : options_(options) {
  const size_t dims = std::min<size_t>(options_.indices.size(), 3);
  if (!options_.cone || options_.jump_F.size() == 0 || dims < 2) return;
  // F_I = F(I, I): eᵀFe restricted to the drawn coordinates (the others set to 0). The
  // meshes are homogeneous (a cone is scale invariant), so one of radius 1 is scaled.
  const std::vector<int> drawn(options_.indices.begin(), options_.indices.begin() + dims);
  const Matrix F_I = principalRestriction(options_.jump_F, drawn);
  unit_cone_ = dims == 3 ? jumpConeMesh(F_I, 1.0, options_.cone_segments)
                         : jumpSectorFan(F_I, 1.0, options_.cone_segments);
}

void VertexMarkers::restart(const std::vector<std::pair<long, long>>& edges) {
  interval_ = StateInterval();
  edges_ = edges;  // the vertices move by linear maps (flow, jump): the same pairs stay edges
  history_.clear();
  reset_points_.clear();
  restarted_ = true;
}

void VertexMarkers::add(const ros::Time& stamp, const Matrix& vertices) {
  history_.emplace_back(stamp, vertices);
  while (!history_.empty() && (stamp - history_.front().first).toSec() > options_.history)
    history_.pop_front();
}

void VertexMarkers::addReset(const Matrix& vertices_before) {
  for (long i = 0; i < vertices_before.cols() && reset_points_.size() < kMaxResetPoints; ++i)
    reset_points_.push_back(point(vertices_before, i));
}

geometry_msgs::Point VertexMarkers::point(const Matrix& vertices, long column) const {
  double xyz[3] = {0.0, 0.0, 0.0};
  for (size_t axis = 0; axis < options_.indices.size() && axis < 3; ++axis)
    xyz[axis] = options_.scale * vertices(options_.indices[axis], column);
  geometry_msgs::Point p;
  p.x = xyz[0]; p.y = xyz[1]; p.z = xyz[2];
  return p;
}

visualization_msgs::Marker VertexMarkers::base(const std::string& ns, int id, int type,
                                               const ros::Time& stamp) const {
  visualization_msgs::Marker m;
  m.header.frame_id = options_.frame_id;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 0.1 * options_.scale;  // line width: 0.1 error units
  return m;
}

visualization_msgs::MarkerArray VertexMarkers::build(const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  if (restarted_) {
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    array.markers.push_back(clear);
    restarted_ = false;
  }
  if (history_.empty()) return array;
  const Matrix& now = history_.back().second;
  for (long i = 0; i < now.cols(); ++i) {
    auto strip = base("vertex_trajectories", static_cast<int>(i),
                      visualization_msgs::Marker::LINE_STRIP, stamp);
    strip.color = color(0.2f, 0.4f + 0.6f * i / std::max<long>(1, now.cols()), 1.0f);
    for (const auto& [t, vertices] : history_) strip.points.push_back(point(vertices, i));
    if (strip.points.size() >= 2) array.markers.push_back(strip);
  }
  auto hull = base("vertex_polytope", 0, visualization_msgs::Marker::LINE_LIST, stamp);
  hull.color = color(1.0f, 0.6f, 0.0f);
  hull.scale.x = 0.2 * options_.scale;
  for (const auto& [i, j] : edges_) {
    if (i >= now.cols() || j >= now.cols()) continue;
    hull.points.push_back(point(now, i));
    hull.points.push_back(point(now, j));
  }
  if (!hull.points.empty()) array.markers.push_back(hull);
  visualization_msgs::Marker jump_cone;
  if (cone(now, stamp, jump_cone)) array.markers.push_back(jump_cone);
  visualization_msgs::Marker box;
  if (intervalBox(stamp, box)) array.markers.push_back(box);
  if (!reset_points_.empty()) {
    auto resets = base("resets", 0, visualization_msgs::Marker::SPHERE_LIST, stamp);
    resets.scale.x = resets.scale.y = resets.scale.z = 0.35 * options_.scale;
    resets.color = color(1.0f, 0.1f, 0.1f);
    resets.points = reset_points_;
    array.markers.push_back(resets);
  }
  return array;
}

bool VertexMarkers::cone(const Matrix& now, const ros::Time& stamp,
                         visualization_msgs::Marker& out) const {
  if (unit_cone_.cols() == 0) return false;
  // Radius in error units: radius_factor × max_i ‖(e_vi)_I‖, at least min_radius.
  double largest = 0.0;
  for (long i = 0; i < now.cols(); ++i) {
    double squared = 0.0;
    for (size_t axis = 0; axis < options_.indices.size() && axis < 3; ++axis)
      squared += now(options_.indices[axis], i) * now(options_.indices[axis], i);
    largest = std::max(largest, std::sqrt(squared));
  }
  const double radius = std::max(options_.cone_min_radius, options_.cone_radius_factor * largest);
  out = base("jump_cone", 0, visualization_msgs::Marker::TRIANGLE_LIST, stamp);
  out.scale.x = out.scale.y = out.scale.z = 1.0;  // TRIANGLE_LIST: scale multiplies the points
  out.color = color(0.35f, 1.0f, 0.5f, 0.5f);
  out.points.reserve(unit_cone_.cols());
  const double metres = options_.scale * radius;
  for (long k = 0; k < unit_cone_.cols(); ++k) {
    geometry_msgs::Point p;
    p.x = metres * unit_cone_(0, k);
    p.y = metres * unit_cone_(1, k);
    p.z = metres * unit_cone_(2, k);
    out.points.push_back(p);
  }
  return true;
}

bool VertexMarkers::intervalBox(const ros::Time& stamp, visualization_msgs::Marker& out) const {
  const long n = interval_.lower.size();
  if (!options_.interval_box || n == 0 || interval_.upper.size() != n) return false;
  double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};  // missing axes flat at 0, as the tf
  for (size_t axis = 0; axis < options_.box_indices.size() && axis < 3; ++axis) {
    const int j = options_.box_indices[axis];
    if (j < 0 || j >= n) return false;
    lo[axis] = interval_.lower(j);
    hi[axis] = interval_.upper(j);
  }
  out = base("interval_box", 0, visualization_msgs::Marker::LINE_LIST, stamp);
  out.header.frame_id = options_.box_frame;
  out.scale.x = 0.02 * (hi[0] - lo[0] + hi[1] - lo[1] + hi[2] - lo[2]) + 1e-3;  // thin at any size
  out.color = color(0.1f, 0.9f, 0.9f);
  // the 12 edges of the box: corners c and c with one coordinate flipped
  for (int c = 0; c < 8; ++c) {
    for (int axis = 0; axis < 3; ++axis) {
      if (c & (1 << axis)) continue;
      for (const int corner : {c, c | (1 << axis)}) {
        geometry_msgs::Point p;
        p.x = (corner & 1) ? hi[0] : lo[0];
        p.y = (corner & 2) ? hi[1] : lo[1];
        p.z = (corner & 4) ? hi[2] : lo[2];
        out.points.push_back(p);
      }
    }
  }
  return true;
}

}  // namespace reset_uio::ros_io
