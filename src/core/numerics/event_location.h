#pragma once
// Locating the instant at which a condition starts to hold inside a flow step: τ_k's entry
// into a law's set (TAU_K) and the reset instant of Theorem 2, eq. (lyap-trm2).
// The condition is given as a margin m(s), continuous in s and negative exactly where the
// condition holds (signedMargin makes a margin's sign agree with the boolean test), so a
// bracketing root finder applies: TOMS 748 (Alefeld, Potra & Shi, ACM TOMS 21(3), 1995,
// boost::math::tools::toms748_solve) took 12 evaluations of m per located reset on the
// paper example's chattering law-3 stream (bench BM_LocatedResets, 0.5 s samples), where
// bisection to the same tol = 1e-10 s takes log2(h / tol) ≈ 32; each evaluation is a
// matrix exponential.
#include <functional>

namespace reset_uio {

// g with its sign forced to agree with `holds` (negative iff holds; never 0, never NaN):
// g = 0 or NaN becomes ∓DBL_MIN.
double signedMargin(bool holds, double g);

// The switch instant in (a, b], to within `tol` seconds: the right end of a bracket
// [s₀, s₁] with m(s₀) ≥ 0 > m(s₁), s₁ - s₀ ≤ tol. m_a = m(a), m_b = m(b) are given (the
// caller has them); m_a < 0 returns a; m_b ≥ 0 returns b (nothing to locate).
double locateSwitch(const std::function<double(double)>& m, double a, double b, double m_a,
                    double m_b, double tol);

}  // namespace reset_uio
