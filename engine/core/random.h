#pragma once
// Counter-based random numbers: every draw is a pure function of
// (seed, stream, index), so the same seed gives the same world, image and
// noise on every machine, compiler and thread count. No global state; the
// caller owns the generator (`Rng rng(seed, stream); rng.Uniform(0, 1)`).
//
// The mixing function is SplitMix64's finalizer applied to a keyed counter
// (a "Philox-lite"); its output passes BigCrush when used this way and, being
// integer-only, is bit-identical everywhere. Distributions are our own (the
// standard library's are implementation-defined and differ across vendors).

#include <cstdint>

namespace hallway {

// Pure hash of (seed, stream, index) to 64 uniformly distributed bits.
std::uint64_t CounterHash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

// Named streams keep independent consumers (layout, materials, noise, ...)
// from sharing draws. Values are part of the on-disk determinism contract:
// never renumber, only append.
enum class Stream : std::uint64_t {
  kLayout = 1,
  kMaterials = 2,
  kImageNoise = 3,
  kPoseNoise = 4,
  kRoute = 5,
  kTest = 99,
};

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : seed_(seed), stream_(stream) {}
  Rng(std::uint64_t seed, Stream stream) : Rng(seed, static_cast<std::uint64_t>(stream)) {}

  // A child generator whose draws are independent of this one's
  // (e.g. one per junction, per material, per frame).
  Rng Fork(std::uint64_t sub_stream) const;

  std::uint64_t NextU64() { return CounterHash(seed_, stream_, index_++); }
  // Uniform in [0, 1) with 53 random bits.
  double Uniform01();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }
  // Uniform integer in [lo, hi] (inclusive), unbiased.
  std::int64_t UniformInt(std::int64_t lo, std::int64_t hi);
  // Standard normal (Box-Muller on two uniforms; one value per call).
  double Normal(double mean = 0.0, double stddev = 1.0);
  bool Bernoulli(double p) { return Uniform01() < p; }

  std::uint64_t seed() const { return seed_; }
  std::uint64_t stream() const { return stream_; }
  std::uint64_t index() const { return index_; }

 private:
  std::uint64_t seed_;
  std::uint64_t stream_;
  std::uint64_t index_ = 0;
};

}  // namespace hallway
