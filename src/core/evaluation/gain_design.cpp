#include "reset_uio/core/evaluation/gain_design.h"

#include <cmath>
#include <limits>

#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/design/discrete_uio_design.h"
#include "reset_uio/core/design/gain_optimizer.h"
#include "reset_uio/core/common/number_text.h"
#include "reset_uio/core/observer/output_initialization.h"
#include "reset_uio/core/design/uio_design.h"

namespace reset_uio {

namespace {

struct ChoiceName {
  GainChoice choice;
  const char* name;
};
constexpr ChoiceName kChoiceNames[] = {{GainChoice::kDeclared, "declared"},
                                       {GainChoice::kLqr, "lqr"},
                                       {GainChoice::kOptimal, "optimal"},
                                       {GainChoice::kJoint, "joint"}};

GainSpec givenSpec(const Matrix& K) {
  GainSpec spec;
  spec.method = GainSpec::Method::kGiven;
  spec.K = K;
  return spec;
}

bool sameRms(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

GainChoice gainChoiceFromString(const std::string& text) {
  for (const ChoiceName& c : kChoiceNames)
    if (text == c.name) return c.choice;
  throw Error(ErrorKind::kConfig, "gain", "must be declared, lqr, optimal or joint (got '" + text + "')");
}

const char* toString(GainChoice choice) {
  for (const ChoiceName& c : kChoiceNames)
    if (choice == c.choice) return c.name;
  return "?";
}

Matrix designInitialErrorMoment(const PlantConfig& plant, const DesignOptions& options) {
  const int n = plant.sys.n();
  const MonteCarloOptions& mc = options.monte_carlo;
  const InitialBox box = monteCarloBox(n, mc);
  if (mc.x_hat0_mode != InitialEstimate::kFromOutput)
    return initialErrorMomentUniformBox(mc.x_hat0.size() ? mc.x_hat0 : Vector::Zero(n), box.lower, box.upper);
  const Vector centre = 0.5 * (box.lower + box.upper);
  const InitialVertexSet start = initialVertexSet(InitialEstimate::kFromOutput, centre, box, plant.sys.C,
                                                  plant.sys.C * centre, mc.slab_k, mc.sampling.noise_sigma);
  // The uniform moment of the bounding box of what y(0) leaves unknown.
  return initialErrorMomentUniformBox(start.x_hat0, start.vertices.rowwise().minCoeff(),
                                      start.vertices.rowwise().maxCoeff());
}

namespace {

// A discrete candidate: the design's K at its Y, as a given gain (the design is not redone).
GainCandidate discreteCandidate(const std::string& name, const PlantConfig& plant, const DiscreteGainSpec& spec) {
  const CuioDesign d = designDiscreteCuio(plant.sys, plant.period(), plant.Y, spec);
  GainCandidate c{name, plant.gain, {}, d.Y};
  c.discrete.method = DiscreteGainSpec::Method::kGiven;
  c.discrete.K = d.K;
  return c;
}

std::vector<GainCandidate> discreteGainCandidates(const PlantConfig& plant, const DesignOptions& options,
                                                  GainChoice choice) {
  if (choice == GainChoice::kDeclared) return {discreteCandidate("declared", plant, plant.discrete_gain)};
  if (choice == GainChoice::kLqr) {
    DiscreteGainSpec lqr;
    lqr.method = DiscreteGainSpec::Method::kLqr;
    lqr.Q = plant.gain.Q;
    lqr.R = plant.gain.R;
    return {discreteCandidate("lqr", plant, lqr)};
  }
  const double sigma = options.monte_carlo.sampling.sampled() ? options.monte_carlo.sampling.noise_sigma : 0.0;
  const Vector noise = plant.discrete_gain.noise_sigma.size() ? plant.discrete_gain.noise_sigma : Vector::Constant(1, sigma);
  DiscreteGainSpec opt;  // (Opt-gain_d) at the design's start and σ, Y and K together
  opt.method = DiscreteGainSpec::Method::kOptimal;
  opt.noise_sigma = noise;
  opt.W0 = designInitialErrorMoment(plant, options);
  opt.weight = plant.discrete_gain.weight;
  opt.sample_jitter = plant.sample_jitter;
  if (choice == GainChoice::kOptimal)  // noise-free: the fastest start alone
    return {discreteCandidate("optimal w=" + formatShort(opt.weight), plant, opt)};
  if (!(sigma > 0.0))
    throw Error(ErrorKind::kConfig, "gain",
                "joint needs the sampled Monte Carlo with noise_sigma > 0: it trades the transient for the "
                "noise (noise-free, --gain=optimal is the fastest start)");
  DiscreteGainSpec mv;
  mv.method = DiscreteGainSpec::Method::kMinVariance;
  mv.noise_sigma = noise;
  const GainCandidate optimal = discreteCandidate("min_variance", plant, mv);
  std::vector<GainCandidate> out;
  if (plant.discrete_gain.method == DiscreteGainSpec::Method::kMinVariance) {
    out.push_back({"min_variance (declared)", plant.gain, optimal.discrete, optimal.Y});
  } else {  // the declared gain first: it is the reference C-UIO
    out.push_back(discreteCandidate("declared", plant, plant.discrete_gain));
    out.push_back(optimal);
  }
  for (double factor : kDiscreteJointWeights) {
    opt.weight = factor * plant.discrete_gain.weight;
    out.push_back(discreteCandidate("optimal w=" + formatShort(opt.weight), plant, opt));
  }
  return out;
}

}  // namespace

std::vector<GainCandidate> gainCandidates(const PlantConfig& plant, const DesignOptions& options, GainChoice choice) {
  if (plant.domain == DesignDomain::kDiscrete) return discreteGainCandidates(plant, options, choice);
  if (choice == GainChoice::kDeclared) return {{"declared", plant.gain}};
  const CuioDesign lqr = lqrCuio(plant.sys, plant.Y, plant.gain);
  if (choice == GainChoice::kLqr) return {{"lqr", givenSpec(lqr.K)}};
  const double sigma = options.monte_carlo.sampling.sampled() ? options.monte_carlo.sampling.noise_sigma : 0.0;
  if (!(sigma > 0.0 && plant.gain.weight > 0.0))
    throw Error(ErrorKind::kConfig, "gain",
                std::string(toString(choice)) + " needs the sampled Monte Carlo with noise_sigma > 0 (sample_rate "
                "and noise_sigma in the plant file, or --sample-rate / --noise-sigma) and uio/gain weight > 0: "
                "the Ceres gain is tuned for that noise");
  const Matrix W0 = designInitialErrorMoment(plant, options);  // the design's start's W₀
  // The Ceres gain for σ and w from the LQR start.
  auto optimal = [&](double w) { return givenSpec(optimalGainFromLqr(plant.sys, lqr, W0, sigma, w).K); };
  if (choice == GainChoice::kOptimal)
    return {{"optimal w=" + formatShort(plant.gain.weight), optimal(plant.gain.weight)}};
  std::vector<GainCandidate> out;
  if (plant.gain.method == GainSpec::Method::kLqr) {
    out.push_back({"lqr (declared)", givenSpec(lqr.K)});
  } else {  // the declared gain first: it is the reference C-UIO
    out.push_back({"declared", givenSpec(designCuio(plant.sys, plant.Y, plant.gain).K)});
    out.push_back({"lqr", givenSpec(lqr.K)});
  }
  for (double factor : kJointWeights) {
    const double w = factor * plant.gain.weight;
    out.push_back({"optimal w=" + formatShort(w), optimal(w)});
  }
  return out;
}

double jointSteadyRmsRatio(const MonteCarloSummary& a, double reference) {
  const double below = std::min(a.avg_steady_rms_baseline, reference);
  if (below > 0.0) return a.avg_steady_rms_reset / below;
  return a.avg_steady_rms_reset > 0.0 ? std::numeric_limits<double>::infinity() : 1.0;
}

bool ranksBetterJoint(const MonteCarloSummary& a, const MonteCarloSummary& b, double reference) {
  const double ra = jointSteadyRmsRatio(a, reference), rb = jointSteadyRmsRatio(b, reference);
  const bool ok_a = ra <= kSteadyRmsTolerance, ok_b = rb <= kSteadyRmsTolerance;
  if (ok_a != ok_b) return ok_a;
  if (!ok_a) return ra < rb;
  if (!sameRms(a.avg_transient_l2_reset, b.avg_transient_l2_reset))
    return a.avg_transient_l2_reset < b.avg_transient_l2_reset;
  return a.resets_per_second < b.resets_per_second;
}

GainDesignResult designObserverWithGain(const PlantConfig& plant, const DesignOptions& options, GainChoice choice,
                                        const DesignProgress& progress) {
  options.validate(plant.sys.n());
  GainDesignResult out;
  out.candidates = gainCandidates(plant, options, choice);
  if (choice == GainChoice::kJoint && !options.monte_carlo.sampling.sampled())
    throw Error(ErrorKind::kConfig, "gain", "joint ranks by the sampled, noisy Monte Carlo");
  std::vector<PlantConfig> plants;
  std::vector<std::string> skipped;
  for (size_t g = 0; g < out.candidates.size(); ++g) {
    PlantConfig p = plant;
    p.gain = out.candidates[g].spec;
    if (plant.domain == DesignDomain::kDiscrete) {
      p.discrete_gain = out.candidates[g].discrete;
      p.Y = out.candidates[g].Y;
    }
    try {
      out.designs.push_back(designObserver(p, options, progress));
      plants.push_back(p);
    } catch (const Error& e) {
      // joint: a gain without a usable grid is one candidate less, unless it is the reference
      if (choice != GainChoice::kJoint || g == 0 || e.kind() != ErrorKind::kInfeasible) throw;
      skipped.push_back(out.candidates[g].name + " (" + e.what() + ")");
      out.candidates.erase(out.candidates.begin() + static_cast<long>(g));
      --g;
    }
  }
  if (choice != GainChoice::kJoint) {
    out.designs[0].observer.notes["gain"] = out.candidates[0].name;
    return out;
  }

  // σ_ref: the reference C-UIO's steady RMS (the same for every point of its design).
  const DesignResult& reference = out.designs[0];
  out.reference_steady_rms = reference.best().mc.avg_steady_rms_baseline;
  size_t best_g = 0, best_i = reference.chosen;
  for (size_t g = 0; g < out.designs.size(); ++g)
    for (size_t i = 0; i < out.designs[g].feasible.size(); ++i) {
      const DesignCandidate& c = out.designs[g].feasible[i];
      if (c.ranked && ranksBetterJoint(c.mc, out.designs[best_g].feasible[best_i].mc, out.reference_steady_rms)) {
        best_g = g;
        best_i = i;
      }
    }
  out.chosen = best_g;
  DesignResult& won = out.designs[best_g];
  chooseDesign(plants[best_g], options, best_i, &won);
  auto& notes = won.observer.notes;
  const MonteCarloSummary& mc = won.best().mc;
  notes["gain"] = "joint: " + out.candidates[best_g].name + " of " + std::to_string(out.candidates.size()) +
                  " gains; reference C-UIO (" + out.candidates[0].name + ") steady RMS " +
                  formatShort(out.reference_steady_rms) + ", this R-UIO " + formatShort(mc.avg_steady_rms_reset) +
                  " (ratio " + formatFixed(jointSteadyRmsRatio(mc, out.reference_steady_rms), 3) +
                  " <= 1.02 of both the reference and its own C-UIO), transient ||e||2 " +
                  formatShort(mc.avg_transient_l2_reset) + " (reference C-UIO " +
                  formatShort(reference.best().mc.avg_transient_l2_baseline) + ")";
  for (size_t g = 0; g < out.designs.size(); ++g) {
    const DesignResult& d = out.designs[g];
    size_t pick = g == best_g ? best_i : d.chosen;  // each gain's best pair by the joint criterion
    for (size_t i = 0; i < d.feasible.size(); ++i)
      if (d.feasible[i].ranked && ranksBetterJoint(d.feasible[i].mc, d.feasible[pick].mc, out.reference_steady_rms))
        pick = i;
    const MonteCarloSummary& s = d.feasible[pick].mc;
    notes["gain_candidate_" + std::to_string(g + 1)] =
        out.candidates[g].name + ": C-UIO transient ||e||2 " + formatShort(s.avg_transient_l2_baseline) +
        ", steady RMS " + formatShort(s.avg_steady_rms_baseline) + "; best R-UIO transient " +
        formatShort(s.avg_transient_l2_reset) + ", steady RMS ratio " +
        formatFixed(jointSteadyRmsRatio(s, out.reference_steady_rms), 3);
  }
  for (size_t k = 0; k < skipped.size(); ++k) notes["gain_skipped_" + std::to_string(k + 1)] = skipped[k];
  return out;
}

}  // namespace reset_uio
