#include "reset_uio/core/simulation/signal_generator.h"

#include <cmath>

namespace reset_uio {

SignalGenerator SignalGenerator::zero(int size) {
  SignalGenerator signal;
  signal.a_ = Vector::Zero(size);
  return signal;
}

SignalGenerator SignalGenerator::constant(const Vector& value) {
  SignalGenerator s;
  s.a_ = value;
  return s;
}

SignalGenerator SignalGenerator::step(const Vector& initial, const Vector& final_value, double time) {
  SignalGenerator s;
  s.type_ = Type::kStep;
  s.a_ = initial;
  s.b_ = final_value;
  s.time_ = time;
  return s;
}

SignalGenerator SignalGenerator::sine(const Vector& amplitude, const Vector& frequency, const Vector& phase,
                                      const Vector& offset) {
  SignalGenerator s;
  s.type_ = Type::kSine;
  s.a_ = amplitude;
  s.b_ = frequency;
  s.c_ = phase;
  s.d_ = offset;
  return s;
}

SignalGenerator SignalGenerator::square(const Vector& amplitude, const Vector& frequency, const Vector& phase,
                                        const Vector& offset) {
  SignalGenerator s = sine(amplitude, frequency, phase, offset);
  s.type_ = Type::kSquare;
  return s;
}

SignalGenerator SignalGenerator::randomWalk(const Vector& sigma, const Vector& initial, long seed) {
  SignalGenerator s;
  s.type_ = Type::kRandomWalk;
  s.a_ = sigma;
  s.walk0_ = initial;
  return s.withSeed(seed);
}

SignalGenerator SignalGenerator::withSeed(long seed) const {
  SignalGenerator s = *this;
  s.t_last_ = 0.0;
  s.walk_ = s.walk0_;
  if (type_ == Type::kRandomWalk) {
    s.seed_ = seed;
    s.rng_.seed(static_cast<unsigned long>(seed));
  }
  return s;
}

Vector SignalGenerator::at(double t) {
  switch (type_) {
    case Type::kConstant: return a_;
    case Type::kStep: return t < time_ ? a_ : b_;
    case Type::kSine:
      return d_ + a_.cwiseProduct(
                      (2.0 * M_PI * b_ * t + c_).unaryExpr([](double x) { return std::sin(x); }));
    case Type::kSquare: {
      Vector w = d_;
      for (int i = 0; i < w.size(); ++i) {
        const double cycles = b_(i) * t + c_(i) / (2.0 * M_PI);  // periods of the sine since its zero
        w(i) += cycles - std::floor(cycles) < 0.5 ? a_(i) : -a_(i);
      }
      return w;
    }
    case Type::kRandomWalk: {
      const double dt = t - t_last_;
      if (dt > 0.0) {
        std::normal_distribution<double> normal;
        for (int i = 0; i < walk_.size(); ++i) walk_(i) += a_(i) * std::sqrt(dt) * normal(rng_);
        t_last_ = t;
      }
      return walk_;
    }
  }
  return a_;
}

}  // namespace reset_uio
