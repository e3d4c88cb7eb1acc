// A seeded random source that gives the same numbers on every machine and standard library.
// (std::uniform_real_distribution and std::normal_distribution are implementation-defined, so a
// fixed seed would not give the same scene everywhere; these are written out.)
#pragma once

#include <cmath>
#include <cstdint>

namespace retrieval_core {

class Random {
 public:
  explicit Random(uint64_t seed) : state_(seed) {}

  // splitmix64: small, fast, and good enough for sampling.
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi] (inclusive).
  int uniformInt(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1)); }
  // Standard normal by Box-Muller (one value per call; deterministic).
  double normal(double mean = 0.0, double sd = 1.0) {
    double u1 = uniform();
    double u2 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  // A new independent stream, e.g. one per thread or per trial.
  Random fork() { return Random(next()); }

 private:
  uint64_t state_;
};

}  // namespace retrieval_core
