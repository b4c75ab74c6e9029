#pragma once
// Test signals for the known input u and the unknown input v of (general-sys), as the
// plant simulator node and tests use them. t is in seconds since the signal's start.
//   constant:     w(t) = value
//   step:         w(t) = initial for t < time, final afterwards
//   sine:         w(t) = offset + amplitude ⊙ sin(2π frequency t + phase)   (Hz, rad)
//   square:       w(t) = offset ± amplitude, + over the first half of each period of the
//                 sine above (frac(frequency t + phase/2π) < 1/2), - over the second: the
//                 sign of that sine, + at its upward zeros; same keys as sine
//   random_walk:  w(t_k) = w(t_{k-1}) + sigma ⊙ sqrt(t_k - t_{k-1}) ξ_k,  ξ_k ~ N(0, I),
//                 seeded (the same seed gives the same signal); starts at `initial`.
// YAML form (parseSignalGenerator, io/signal_io.h): {type: sine, amplitude: [1],
// frequency: [0.5], phase: [0], offset: [0]}; a scalar where a vector is expected is used
// for every entry.
#include <random>
#include <string>

#include "reset_uio/core/model/linear_system.h"

namespace reset_uio {

class SignalGenerator {
 public:
  enum class Type { kConstant, kStep, kSine, kSquare, kRandomWalk };

  // By type, from its parameters (vectors of one size, the signal's).
  static SignalGenerator zero(int size);
  static SignalGenerator constant(const Vector& value);
  static SignalGenerator step(const Vector& initial, const Vector& final_value, double time);
  static SignalGenerator sine(const Vector& amplitude, const Vector& frequency, const Vector& phase,
                              const Vector& offset);
  static SignalGenerator square(const Vector& amplitude, const Vector& frequency, const Vector& phase,
                                const Vector& offset);
  static SignalGenerator randomWalk(const Vector& sigma, const Vector& initial, long seed);

  // This signal from its start; a random walk seeded `seed` instead (the others unchanged).
  SignalGenerator withSeed(long seed) const;
  long seed() const { return seed_; }  // the random walk's (1 for the other types)

  // w(t); random_walk is stateful and must be called with non-decreasing t.
  Vector at(double t);
  int size() const { return static_cast<int>(a_.size()); }
  Type type() const { return type_; }

 private:
  Type type_ = Type::kConstant;
  Vector a_, b_, c_, d_;  // per type: value | initial, final | amplitude, frequency, phase, offset
                          // (sine, square) | sigma (random_walk)
  double time_ = 0.0, t_last_ = 0.0;
  Vector walk_, walk0_;  // the random walk's value, its initial value
  long seed_ = 1;
  std::mt19937_64 rng_;
};

}  // namespace reset_uio
