#include "sampling_flags.h"

#include <cmath>
#include <memory>
#include <vector>

#include "cli_args.h"
#include "reset_uio/core/common/errors.h"
#include "reset_uio/core/io/signal_io.h"
#include "reset_uio/core/simulation/signal_generator.h"

namespace reset_uio::tools {

const char* const kSamplingFlags[8] = {"sample-rate", "noise-sigma", "noise-seed", "transient",
                                      "reset-floor", "u", "v", "sample-jitter"};

SamplingOptions samplingFromFlags(const CliArgs& cli, SamplingOptions o) {
  o.sample_rate = cli.getDouble("sample-rate", o.sample_rate);
  if (cli.has("sample-rate") && !(o.sample_rate > 0.0)) throw UsageError("--sample-rate must be > 0 (Hz)");
  if (cli.get("noise-sigma", "") == "auto")
    throw UsageError("--noise-sigma=auto is replay's (the node's estimate of an unknown sigma); here "
                     "--noise-sigma is the std of the noise added to the simulated y and needs a number");
  o.noise_sigma = cli.getDouble("noise-sigma", o.noise_sigma);
  o.noise_seed = static_cast<std::uint64_t>(cli.getInt("noise-seed", static_cast<long>(o.noise_seed), 0));
  o.transient = cli.getDouble("transient", o.transient);
  if (cli.has("reset-floor")) o.reset_floor = cli.getDouble("reset-floor", 0.0);
  o.sample_jitter = cli.getDouble("sample-jitter", o.sample_jitter);
  if (cli.has("sample-jitter") && !o.sampled()) throw UsageError("--sample-jitter needs --sample-rate");
  o.validate();
  return o;
}

const char* const kKalmanFlags[2] = {"kalman", "q-v"};

KalmanOptions kalmanFromFlags(const CliArgs& cli, KalmanMode fallback) {
  KalmanOptions k;
  k.mode = fallback;
  if (cli.has("kalman")) {
    try {
      k.mode = kalmanModeFromString(cli.get("kalman", ""));
    } catch (const Error&) {
      throw UsageError("--kalman=" + cli.get("kalman", "") + ": expected none, augmented, gdm or both");
    }
  }
  k.q_v = cli.getDouble("q-v", k.q_v);
  if (!(std::isfinite(k.q_v) && k.q_v > 0.0))
    throw UsageError("--q-v must be a finite intensity > 0 ((units of v)^2/s)");
  return k;
}

std::function<SignalFn()> signalFromFlag(const std::string& text, const std::string& flag, int size) {
  const auto bad = [&](const std::string& why) {
    return UsageError("--" + flag + "=" + text + ": " + why +
                      " (expected constant:VALUE, step:INITIAL,FINAL,TIME, "
                      "sine:AMPLITUDE,FREQUENCY[,PHASE[,OFFSET]], square:(as sine) or random_walk:SIGMA[,SEED])");
  };
  const size_t colon = text.find(':');
  if (colon == std::string::npos) throw bad("no ':' after the type");
  const std::string type = text.substr(0, colon);
  const Eigen::VectorXd a = parseVector(text.substr(colon + 1), "--" + flag);
  struct Form { const char* type; std::vector<const char*> keys; size_t required; };
  static const std::vector<Form> kForms = {{"constant", {"value"}, 1},
                                           {"step", {"initial", "final", "time"}, 3},
                                           {"sine", {"amplitude", "frequency", "phase", "offset"}, 2},
                                           {"square", {"amplitude", "frequency", "phase", "offset"}, 2},
                                           {"random_walk", {"sigma", "seed"}, 1}};
  for (const Form& f : kForms) {
    if (type != f.type) continue;
    const size_t count = static_cast<size_t>(a.size());
    if (count < f.required || count > f.keys.size())
      throw bad(type + " takes " + std::to_string(f.required) + ".." + std::to_string(f.keys.size()) +
                " numbers, got " + std::to_string(count));
    YAML::Node node;
    node["type"] = type;
    for (size_t i = 0; i < count; ++i) node[f.keys[i]] = a(static_cast<long>(i));
    if (type == "random_walk" && count == 2 && !(a(1) >= 0.0 && a(1) == static_cast<double>(static_cast<long>(a(1)))))
      throw bad("SEED must be an integer >= 0");
    if (type == "random_walk" && count == 2) node["seed"] = static_cast<long>(a(1));
    try {
      parseSignalGenerator(node, flag, size);  // checked once, here
    } catch (const Error& e) {
      throw bad(e.what());
    }
    return [node, flag, size]() -> SignalFn {
      auto g = std::make_shared<SignalGenerator>(parseSignalGenerator(node, flag, size));
      return [g](double t) { return g->at(t); };
    };
  }
  throw bad("unknown type '" + type + "'");
}

}  // namespace reset_uio::tools
