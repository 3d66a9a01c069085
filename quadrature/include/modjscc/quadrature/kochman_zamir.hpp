#pragma once
/// \file
/// Kochman and Zamir's scalar scheme with its own decoder, "modulo, then linear estimate".
///
/// The encoder sends A = [gamma Xn] reduced into [-delta, delta), which is the modulo encoder
/// with alpha = 0, beta = gamma, Delta = 2 delta/gamma and the lattice representative
/// (docs/model.md; evaluate it with the MMSE decoder through sdr_modulo). With the centroid
/// representative the same numbers are another encoder (delta = 2.25, gamma = 1.05: power 0.881
/// instead of 0.994). Their decoder folds the SI out of the channel output,
/// W = [B - gamma Yn]_{2 delta} = [N - gamma Zn]_{2 delta} (the cell index cancels), and then
/// estimates Xn linearly from (Yn, W) as if W were not folded: Xhat = a Yn + b W, with (a, b)
/// the linear MMSE coefficients of the unfolded U = N - gamma Zn. Folding makes it a distinct,
/// weaker decoder than E[X|B,Y].

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/setting.hpp"

namespace modjscc::quadrature {

/// The modulo encoder of Kochman and Zamir's (delta, gamma): (alpha, beta, Delta) =
/// (0, gamma, 2 delta/gamma), lattice representative.
ModuloEncoder kochman_zamir_encoder(double delta, double gamma);

/// SDR of Kochman and Zamir's scheme with the modulo-then-linear decoder, exactly: Xn is
/// independent of (N, Zn), so D = (1-a)^2 + E[(a Zn + b [U])^2], and the moments of the folded
/// Gaussian [U] are sums of truncated-normal moments over the folding cells (no quadrature).
double sdr_kochman_zamir_linear_decoder(double delta, double gamma, const Setting& setting);

}  // namespace modjscc::quadrature
