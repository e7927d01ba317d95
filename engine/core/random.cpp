#include "engine/core/random.h"

#include <cmath>
#include <numbers>

namespace hallway {
namespace {

constexpr std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::uint64_t CounterHash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  // Key the counter with seed and stream through two mixing rounds so that
  // nearby seeds and streams give unrelated sequences.
  const std::uint64_t key = Mix(seed + 0x9e3779b97f4a7c15ULL) ^ Mix(stream * 0xd1b54a32d192ed03ULL + 1);
  return Mix(key + (index + 1) * 0x9e3779b97f4a7c15ULL);
}

Rng Rng::Fork(std::uint64_t sub_stream) const {
  return Rng(CounterHash(seed_, stream_, ~sub_stream), sub_stream);
}

double Rng::Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

std::int64_t Rng::UniformInt(std::int64_t lo, std::int64_t hi) {
  const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
  if (span == 0) return static_cast<std::int64_t>(NextU64());  // full 64-bit range
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % span);
  std::uint64_t x = NextU64();
  while (x >= limit) x = NextU64();
  return lo + static_cast<std::int64_t>(x % span);
}

double Rng::Normal(double mean, double stddev) {
  double u1 = Uniform01();
  while (u1 <= 0.0) u1 = Uniform01();
  const double u2 = Uniform01();
  return mean + stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace hallway
