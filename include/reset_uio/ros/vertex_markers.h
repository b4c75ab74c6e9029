#pragma once
// ~markers for rviz (visualization_msgs/MarkerArray), in ~markers/frame_id (the error space,
// default NAME_error: node_config.h), drawing 2-3 chosen
// error coordinates (~markers/indices) as x, y, z:
//   ns "vertex_trajectories"  one LINE_STRIP per vertex e_vi(t) over the last `history` s
//   ns "vertex_polytope"      LINE_LIST of the current vertex set (images of the initial edges:
//                             the hull of Theorem 3 that contains the true error)
//   ns "resets"               SPHERE_LIST of every vertex at each reset instant t_k^-
//   ns "jump_cone"            TRIANGLE_LIST of the jump set boundary eᵀFe = 0 of (R-Obs)
//                             restricted to the drawn coordinates (sector_cone.h): the cone
//                             for 3 coordinates, the filled sector {eᵀF₂e ≤ 0} for 2; its
//                             radius follows the current vertex set (~markers/cone/*)
//   ns "interval_box"         LINE_LIST of the certified interval [x_lower, x_upper] of the
//                             tf's position entries, in the tf's parent frame: the box that
//                             holds the state around the tf estimate (interval_box: true)
#include <deque>
#include <utility>
#include <vector>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "reset_uio/core/observer/hull_interval.h"
#include "reset_uio/core/model/linear_system.h"
#include "reset_uio/ros/node_config.h"

namespace reset_uio::ros_io {

class VertexMarkers {
 public:
  // options.jump_F: the F of (R-Obs); an empty F (or cone: false) draws no cone.
  explicit VertexMarkers(const MarkerOptions& options);

  // edges: the vertex pairs joined by an edge of the initial vertex set (InitialVertexSet::edges:
  // the box corners' or those of the box cut by the measurement slab), kept through the jumps.
  void restart(const std::vector<std::pair<long, long>>& edges);
  void add(const ros::Time& stamp, const Matrix& vertices);        // n×N_v at stamp
  void addReset(const Matrix& vertices_before);
  void setInterval(const StateInterval& interval) { interval_ = interval; }  // the latest
  visualization_msgs::MarkerArray build(const ros::Time& stamp);  // DELETEALL once after restart()
  bool empty() const { return history_.empty(); }

 private:
  geometry_msgs::Point point(const Matrix& vertices, long column) const;
  visualization_msgs::Marker base(const std::string& ns, int id, int type,
                                  const ros::Time& stamp) const;
  // The jump cone (or sector) sized to the vertex set `now`; false if there is none.
  bool cone(const Matrix& now, const ros::Time& stamp, visualization_msgs::Marker& out) const;
  // The box of interval_ on box_indices; false if there is none.
  bool intervalBox(const ros::Time& stamp, visualization_msgs::Marker& out) const;

  MarkerOptions options_;
  Matrix unit_cone_;  // 3×3T mesh of radius 1 in the drawn coordinates (empty: none)
  std::vector<std::pair<long, long>> edges_;  // vertex pairs differing in one box coordinate
  std::deque<std::pair<ros::Time, Matrix>> history_;
  std::vector<geometry_msgs::Point> reset_points_;
  bool restarted_ = false;  // a DELETEALL goes out with the next array
  StateInterval interval_;  // empty until setInterval()
};

}  // namespace reset_uio::ros_io
