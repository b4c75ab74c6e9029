#pragma once
// The C-UIO gain K chosen with the reset design (`design --gain=...`):
//   declared  the plant's uio: gain (designObserver as it is)
//   lqr       LQR on the dual with uio/gain's Q, R (identity by default)
//   optimal   the Ceres gain of gain_optimizer.h, J(K) = trace(X W₀) + w trace Σ, at the
//             declared noise σ (the sampled Monte Carlo's) and w = uio/gain's weight
//   joint     candidates {lqr, optimal at w·kJointWeights...}, each with its own grid of
//             Theorem 1 and Monte Carlo (designObserver), every (gain, grid point) pair
//             ranked by ranksBetterJoint; the best pair is the design.
// A discrete design (uio/domain: discrete) has its own candidates: declared; lqr (the dual
// DARE); optimal = (Opt-gain_d) at the Monte Carlo's W₀ and σ, w = uio/gain's weight; joint =
// the declared gain (the reference), min_variance (Y chosen with K) and (Opt-gain_d) at
// w·kDiscreteJointWeights (Y and K together, discrete_uio_design.h).
// W₀ is that of the start the Monte Carlo uses: from_output's (the x(0) box cut by the slab
// |C x - y(0)| ≤ slab_k σ at y(0) = C c, c the box centre; initialVertexSet), as the
// uniform moment of its bounding box; given: the uniform moment of the whole box about x̂(0).
//
// The joint criterion (noisy Monte Carlo only). The reference is the C-UIO the user would
// otherwise run, the declared gain's (its steady RMS σ_ref on the very same trials): ranking
// by "improvement over its own C-UIO" would let a fast, noisy gain win against a C-UIO that
// is just as noisy. A pair is admissible when its R-UIO's steady RMS is within
// kSteadyRmsTolerance of both σ_ref and its own C-UIO's (the resets add no noise to the flow
// they jump); among the admissible, the lower mean transient ‖e‖₂ of the R-UIO (absolute:
// what the user gets) wins, ties fewer resets per second; outside, the lower RMS ratio.
#include <string>
#include <vector>

#include "reset_uio/core/evaluation/observer_design.h"

namespace reset_uio {

enum class GainChoice { kDeclared, kLqr, kOptimal, kJoint };
// "declared" | "lqr" | "optimal" | "joint"; Error(kConfig, "gain") naming them otherwise.
GainChoice gainChoiceFromString(const std::string& text);
const char* toString(GainChoice choice);

// The noise-weight variants of joint, as multiples of uio/gain's weight (default 1).
constexpr double kJointWeights[] = {1.0, 10.0, 100.0, 1000.0};

// ... and of a discrete design's (Opt-gain_d), whose steady variance costs far more than the
// continuous J's noise term at the same w (a sample's noise enters undamped through E).
constexpr double kDiscreteJointWeights[] = {10.0, 100.0, 1000.0, 10000.0};

struct GainCandidate {
  std::string name;  // "lqr", "optimal w=10", "min_variance q=0.1"
  GainSpec spec;     // method kGiven with the candidate's K
  // A discrete design's candidate (uio/domain: discrete): method kGiven with its K, at its Y.
  DiscreteGainSpec discrete{};
  Matrix Y{};
};

// W₀ of the Monte Carlo's start (above); Error naming the monte_carlo field.
Matrix designInitialErrorMoment(const PlantConfig& plant, const DesignOptions& options);

// The gains of `choice` (one for lqr / optimal, all for joint; declared: the plant's).
// optimal / joint need the sampled Monte Carlo with σ > 0 and weight > 0: Error(kConfig,
// "gain") naming noise_sigma otherwise.
std::vector<GainCandidate> gainCandidates(const PlantConfig& plant, const DesignOptions& options, GainChoice choice);

// σ_ref: the steady RMS the reference C-UIO reaches; true when a ranks strictly above b.
bool ranksBetterJoint(const MonteCarloSummary& a, const MonteCarloSummary& b, double reference_steady_rms);
// The larger of a's steady RMS ratios to σ_ref and to its own C-UIO (1 when both are 0).
double jointSteadyRmsRatio(const MonteCarloSummary& a, double reference_steady_rms);

struct GainDesignResult {
  std::vector<GainCandidate> candidates;
  std::vector<DesignResult> designs;  // per candidate, in order (one for declared/lqr/optimal)
  size_t chosen = 0;                  // the candidate whose design won
  double reference_steady_rms = 0.0;  // joint: σ_ref (the declared gain's C-UIO)
  const DesignResult& best() const { return designs[chosen]; }
};

// designObserver per candidate gain; for joint the best pair by ranksBetterJoint
// (chooseDesign), its notes saying which gain won and why. Errors: designObserver's (a
// candidate without a usable grid is skipped when another has one), gainCandidates'.
GainDesignResult designObserverWithGain(const PlantConfig& plant, const DesignOptions& options, GainChoice choice,
                                        const DesignProgress& progress = {});

}  // namespace reset_uio
