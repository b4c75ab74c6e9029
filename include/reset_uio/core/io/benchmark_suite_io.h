#pragma once
// The benchmark's suite file read from YAML (estimator_benchmark.h runs it).
#include <string>

#include <yaml-cpp/yaml.h>

#include "reset_uio/core/evaluation/estimator_benchmark.h"

namespace reset_uio {

// One unknown input: a signal map ({type: sine, ...}, signal_io.h) or a list of them (their
// sum), of m entries; Error(kConfig) naming path (a list entry as path/1, ...).
BenchmarkSignal parseBenchmarkSignal(const std::string& name, const YAML::Node& spec, long m,
                                     const std::string& path);

// The benchmark file (config/benchmark.yaml): {trials, seed, noise_sigmas, x_hat0, plants:
// [{name, plant: PLANT.yaml (its monte_carlo: section), observer: OBSERVER.yaml, sample_rate,
// t_end, transient, x_hat0, signals: {NAME: SPEC, ...}}]}; file paths relative to the
// benchmark file; a plant's x_hat0 overrides the suite's (default from_output), both override
// the plant file's monte_carlo: x_hat0.
// Error(kConfig / kIo) naming the key path ("plants/2/observer") or the file.
BenchmarkSuite loadBenchmarkSuite(const std::string& path);

}  // namespace reset_uio
