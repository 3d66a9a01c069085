// posterior_mean and posterior_moments: the exact posterior of the modulo code, broadcast.

#include <pybind11/numpy.h>

#include <cstdint>
#include <optional>

#include "arguments.hpp"
#include "bindings.hpp"
#include "modjscc/api/setting_request.hpp"
#include "modjscc/core/setting.hpp"
#include "moment_columns.hpp"

namespace modjscc::python {
namespace {

using namespace pybind11::literals;

// The decoder of the last single encoder this thread used: building one tabulates the offsets
// of 129 cells (for centroids, a normal tail each), which would dominate a per-sample call.
const quadrature::ModuloPosterior& cached_decoder(double alpha, double beta, double delta,
                                                  Representative rep) {
  struct Entry {
    std::uint64_t key[3];
    Representative rep;
    quadrature::ModuloPosterior decoder;
  };
  thread_local std::optional<Entry> last;
  if (!last || last->key[0] != bits(alpha) || last->key[1] != bits(beta) ||
      last->key[2] != bits(delta) || last->rep != rep) {
    const ModuloEncoder encoder(alpha, beta, delta, rep);  // validates first
    last.reset();
    last.emplace(
        Entry{{bits(alpha), bits(beta), bits(delta)}, rep, quadrature::ModuloPosterior(encoder)});
  }
  return last->decoder;
}

// Calls store(i, moments) at every element of the broadcast of posterior_inputs(), building the
// decoder only when (alpha, beta, delta) change from one element to the next.
template <class Store>
void posterior_loop(const Broadcast& in, Representative rep, Store&& store) {
  if (in.single(2) && in.single(3) && in.single(4) && in.single(5)) {
    // One encoder and one SNR (the common case): one decoder, as a ModuloController holds (and
    // kept for the next call). The errors come in the same order as below.
    // A copy: a Python signal handler run by the loop's Ctrl-C check could replace the cache.
    const quadrature::ModuloPosterior decoder =
        cached_decoder(in.value(2), in.value(3), in.value(4), rep);
    const double snr = api::channel_snr(in.value(5), std::nullopt);
    in.for_each<10>(
        [&](std::size_t i, const double* v) {
          store(i, decoder.moments({v[6], v[7], v[8], v[9], snr}, v[0], v[1]));
        },
        check_signals_every_block);
    return;
  }
  std::optional<quadrature::ModuloPosterior> decoder;
  std::uint64_t key[3] = {0, 0, 0}, snr_key = 0;
  double snr = 0;
  bool have_snr = false;
  in.for_each<10>(
      [&](std::size_t i, const double* v) {
        if (!decoder || bits(v[2]) != key[0] || bits(v[3]) != key[1] || bits(v[4]) != key[2]) {
          decoder.emplace(ModuloEncoder(v[2], v[3], v[4], rep));
          key[0] = bits(v[2]);
          key[1] = bits(v[3]);
          key[2] = bits(v[4]);
        }
        if (!have_snr || bits(v[5]) != snr_key) {
          snr = api::channel_snr(v[5], std::nullopt);
          snr_key = bits(v[5]);
          have_snr = true;
        }
        store(i, decoder->moments({v[6], v[7], v[8], v[9], snr}, v[0], v[1]));
      },
      check_signals_every_block);
}

Broadcast posterior_inputs(const py::object& b, const py::object& y, const py::object& alpha,
                           const py::object& beta, const py::object& delta,
                           const py::object& snr_db, const py::object& prior_mean,
                           const py::object& prior_variance, const py::object& pz,
                           const py::object& p_enc) {
  Broadcast in;
  in.add("b", b)
      .add("y", y)
      .add("alpha", alpha)
      .add("beta", beta)
      .add("delta", delta)
      .add("snr_db", snr_db)
      .add("prior_mean", prior_mean)
      .add("prior_variance", prior_variance)
      .add("pz", pz)
      .add("p_enc", p_enc)
      .finish();
  return in;
}

py::object posterior_mean(const py::object& b, const py::object& y, const py::object& alpha,
                          const py::object& beta, const py::object& delta, const py::object& snr_db,
                          const py::object& prior_mean, const py::object& prior_variance,
                          const py::object& pz, const py::object& p_enc,
                          const py::object& representative) {
  const Representative rep = representative_argument(representative);
  Broadcast in =
      posterior_inputs(b, y, alpha, beta, delta, snr_db, prior_mean, prior_variance, pz, p_enc);
  auto out = in.output<double>();
  double* data = out.mutable_data();
  posterior_loop(in, rep,
                 [&](std::size_t i, const quadrature::PosteriorMoments& m) { data[i] = m.mean; });
  return result(in, out);
}

py::dict posterior_moments(const py::object& b, const py::object& y, const py::object& alpha,
                           const py::object& beta, const py::object& delta,
                           const py::object& snr_db, const py::object& prior_mean,
                           const py::object& prior_variance, const py::object& pz,
                           const py::object& p_enc, const py::object& representative) {
  const Representative rep = representative_argument(representative);
  Broadcast in =
      posterior_inputs(b, y, alpha, beta, delta, snr_db, prior_mean, prior_variance, pz, p_enc);
  MomentColumns out(in);
  posterior_loop(in, rep,
                 [&](std::size_t i, const quadrature::PosteriorMoments& m) { out.store(i, m); });
  return out.columns.dict();
}

}  // namespace

void init_posterior(py::module_& m) {
  m.def(
      "posterior_mean", &posterior_mean, "b"_a, "y"_a, "alpha"_a, "beta"_a, "delta"_a, "snr_db"_a,
      "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
      "representative"_a = "lattice",
      R"doc(E[X | B = b, Y = y], the exact MMSE estimate (quadrature::ModuloPosterior; the same value, bit
for bit, as simulate::ModuloController::decode), for prior X ~ N(prior_mean, prior_variance),
SI Y = X + Z with Z ~ N(0, pz) and channel B = f(X/sqrt(p_enc)) + N, N ~ N(0, 1/SNR).

b                   channel output (channel-input units)
y                   side information (units of X)
alpha, beta, delta  the encoder (delta in units of the normalized source X/sqrt(p_enc))
snr_db              channel SNR in dB
prior_mean          prior mean of X (units of X)
prior_variance      prior variance of X (> 0, units of X^2)
pz                  SI noise power P_Z (> 0, units of X^2)
p_enc               encoder normalization power P_enc (> 0, units of X^2)
representative      "lattice" or "centroid"
Returns E[X|b,y] in units of X: a float for scalars, else an ndarray. Every numeric argument
broadcasts; the decoder is rebuilt only where (alpha, beta, delta) change between
consecutive elements, so fixed coefficients cost nothing extra.
)doc");

  m.def("posterior_moments", &posterior_moments, "b"_a, "y"_a, "alpha"_a, "beta"_a, "delta"_a,
        "snr_db"_a, "prior_mean"_a = 0.0, "prior_variance"_a = 1.0, "pz"_a = 1.0, "p_enc"_a = 1.0,
        "representative"_a = "lattice",
        R"doc(The posterior summary at (b, y), arguments as for posterior_mean(): a dict with "mean"
(E[X|b,y], units of X), "variance" (Var[X|b,y], units of X^2), "log_evidence" (log p(b, y))
and "cells" (cells summed, int). Floats/ints for scalars, else ndarrays.
)doc");
}

}  // namespace modjscc::python
