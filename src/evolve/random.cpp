#include "evolve/random.h"

#include <cmath>
#include <sstream>

namespace flyer {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

}  // namespace

Random::Random(std::uint64_t seed) {
  for (auto& w : s_) w = splitmix64(seed);
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

std::uint64_t Random::below(std::uint64_t n) {
  // Lemire's method would be faster; rejection keeps it obviously unbiased.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x;
  do {
    x = next();
  } while (x >= limit);
  return x % n;
}

double Random::normal() {
  // 1 - uniform() is in (0, 1]: the logarithm is finite.
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

Random Random::split(std::uint64_t salt) {
  return Random(next() ^ (salt * 0x9e3779b97f4a7c15ULL));
}

std::string Random::state() const {
  std::ostringstream ss;
  ss << s_[0] << ' ' << s_[1] << ' ' << s_[2] << ' ' << s_[3];
  return ss.str();
}

bool Random::set_state(const std::string& text) {
  std::istringstream ss(text);
  std::array<std::uint64_t, 4> s{};
  for (auto& w : s) {
    if (!(ss >> w)) return false;
  }
  std::string rest;
  if (ss >> rest) return false;
  if (s[0] == 0 && s[1] == 0 && s[2] == 0 && s[3] == 0) return false;  // xoshiro's fixed point
  s_ = s;
  return true;
}

}  // namespace flyer
