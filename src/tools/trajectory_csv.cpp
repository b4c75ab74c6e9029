#include "trajectory_csv.h"

#include <fstream>
#include <iomanip>
#include <utility>
#include <vector>

#include "reset_uio/core/common/errors.h"

namespace reset_uio::tools {

void writeTrajectoryCsv(const std::string& path, const SimulationResult& r, const std::string& what) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorKind::kIo, path, "cannot write the file (" + what + ")");
  const Trajectory& tr = r.trajectory;
  const long n = tr.x.empty() ? 0 : tr.x[0].size(), nv = tr.V.empty() ? 0 : tr.V[0].size();
  out << "t";
  for (const char* name : {"x_", "x_hat_", "x_hat_baseline_", "e_"})
    for (long i = 1; i <= n; ++i) out << "," << name << i;
  for (const char* name : {"V_", "s_"})
    for (long i = 1; i <= nv; ++i) out << "," << name << i;
  for (long j = 1; j <= nv; ++j)
    for (long i = 1; i <= n; ++i) out << ",e_v" << j << "_" << i;  // vertex j, component i
  // The Kalman baselines of the sampled path, when on (one row per sample).
  const std::pair<const char*, const std::vector<Vector>*> kalman[] = {
      {"x_hat_kf_", &tr.x_hat_kf}, {"x_hat_gdm_", &tr.x_hat_gdm}, {"v_hat_gdm_", &tr.v_hat_gdm}};
  for (const auto& [name, series] : kalman)
    if (!series->empty())
      for (long i = 1; i <= (*series)[0].size(); ++i) out << "," << name << i;
  // The certified intervals of the exact path (hull_interval.h), when recorded.
  const std::pair<const char*, const std::vector<Vector>*> bounds[] = {
      {"x_lower_", &tr.x_lower}, {"x_upper_", &tr.x_upper},
      {"x_lower_baseline_", &tr.x_lower_baseline}, {"x_upper_baseline_", &tr.x_upper_baseline}};
  for (const auto& [name, series] : bounds)
    if (!series->empty())
      for (long i = 1; i <= n; ++i) out << "," << name << i;
  // The fault-diagnosis outputs (diagnosis_outputs.h): r on both paths, the rest sampled.
  const std::pair<const char*, const std::vector<Vector>*> fdi[] = {
      {"v_", &tr.v}, {"v_hat_", &tr.v_hat}, {"residual_", &tr.residual}};
  for (const auto& [name, series] : fdi)
    if (!series->empty())
      for (long i = 1; i <= (*series)[0].size(); ++i) out << "," << name << i;
  const std::pair<const char*, const std::vector<Vector>*> scalars[] = {
      {"residual_threshold", &tr.residual_threshold}, {"fault", &tr.fault}};
  for (const auto& [name, series] : scalars)
    if (!series->empty()) out << "," << name;
  out << "\n" << std::setprecision(12);
  for (size_t k = 0; k < tr.t.size(); ++k) {
    out << tr.t[k];
    for (const Vector* v : {&tr.x[k], &tr.x_hat[k], &tr.x_hat_baseline[k], &tr.e[k], &tr.V[k], &tr.s[k]})
      for (long i = 0; i < v->size(); ++i) out << "," << (*v)(i);
    const Matrix& ev = tr.vertices[k];
    for (long j = 0; j < ev.cols(); ++j)
      for (long i = 0; i < ev.rows(); ++i) out << "," << ev(i, j);
    const auto values = [&](const auto& group) {
      for (const auto& [name, series] : group)
        if (!series->empty())
          for (long i = 0; i < (*series)[k].size(); ++i) out << "," << (*series)[k](i);
    };
    values(kalman);
    values(bounds);
    values(fdi);
    values(scalars);
    out << "\n";
  }
  if (!out.flush()) throw Error(ErrorKind::kIo, path, "write failed (" + what + ")");
}

}  // namespace reset_uio::tools
