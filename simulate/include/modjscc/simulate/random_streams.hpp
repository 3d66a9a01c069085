#pragma once
/// \file
/// Counter-based seeding: every (seed, run, stream) names its own generator, so a run's draws
/// depend on nothing else: not on the thread that runs it, nor on which runs ran before.

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cstdint>

namespace modjscc::simulate {

/// The independent random inputs of one closed-loop run.
enum class Stream : std::uint64_t {
  plant_noise = 1,       ///< W_t
  side_information = 2,  ///< Z_t
  channel = 3,           ///< N_t
  scaling = 4,           ///< the randomized scaling's draws, shared by sensor and controller
};

/// A 64-bit generator seed from (seed, run, stream): SplitMix64's finalizer applied to each
/// word in turn, so nearby counters give unrelated seeds.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t run, Stream stream);

/// Draws from one stream. Boost.Random's engine and distributions give the same sequence on
/// every platform and standard library.
class RandomStream {
 public:
  /// The stream `stream` of run `run` under `seed`.
  RandomStream(std::uint64_t seed, std::uint64_t run, Stream stream)
      : engine_(stream_seed(seed, run, stream)) {}
  /// A standard normal draw.
  double normal() { return normal_(engine_); }
  /// A uniform draw on [low, high); `low` itself when the range is one point (Boost's
  /// distribution would redraw forever, never below `high`), without drawing.
  double uniform(double low, double high) {
    if (!(low < high)) return low;
    return boost::random::uniform_real_distribution<double>(low, high)(engine_);
  }

 private:
  boost::random::mt19937_64 engine_;
  boost::random::normal_distribution<double> normal_;
};

}  // namespace modjscc::simulate
