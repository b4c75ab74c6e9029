#pragma once
// The paper example plant (config/paper_example_plant.yaml) from x(0) = (-5, -5, 10), a known
// sine u (1, 0.2 Hz) and an unknown sine v (2, 0.5 Hz) the observer never sees, sampled
// exactly (ZOH) at period h: the stream the node benchmark, the soak and soak_short send.
// Header-only so the rostest (test/integration/soak_short.cpp) can use it too.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "reset_uio/core/io/config_io.h"
#include "reset_uio/core/simulation/sampled_plant.h"
#include "reset_uio/core/io/signal_io.h"
#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio::bench {

class PaperStream {
 public:
  PaperStream(const std::string& plant_file, double h)
      : sys_(loadPlantConfig(plant_file).sys),
        h_(h),
        u_gen_(parseSignalGenerator(YAML::Load("{type: sine, amplitude: 1.0, frequency: 0.2, phase: 0.0}"), "u", sys_.q())),
        v_gen_(parseSignalGenerator(YAML::Load("{type: sine, amplitude: 2.0, frequency: 0.5, phase: 0.0}"), "v", sys_.m())) {
    restart();
  }
  // Back to x(0) and t = 0 (a new episode).
  void restart() {
    Vector x0(3);
    x0 << -5.0, -5.0, 10.0;
    plant_.emplace(sys_, h_, x0);
    k_ = 0;
  }
  double t() const { return static_cast<double>(k_) * h_; }   // s since the episode start
  Vector u() { return u_gen_.at(t()); }
  Vector y() { return plant_->output(); }
  const Vector& x() const { return plant_->state(); }
  void step(const Vector& u) {
    plant_->step(u, v_gen_.at(t()));
    ++k_;
  }

 private:
  LinearSystem sys_;
  double h_;
  SignalGenerator u_gen_, v_gen_;
  std::optional<SampledPlant> plant_;
  long k_ = 0;
};

}  // namespace reset_uio::bench
