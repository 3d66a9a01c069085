#pragma once
/// \file
/// The Gaussian average of a hyperbolic secant, E[sech((g Z - rho)/2)]/2 for Z ~ N(0,1): the
/// mass that two well-separated Gaussian components share. With p_i = a_i N(d; c_i, S),
/// p_j = a_j N(d; c_j, S), g = |c_j - c_i|/sqrt(S), rho = log(a_i/a_j):
///     integral p_i p_j / (p_i + p_j) dd = sqrt(a_i a_j) exp(-g^2/8) half_sech_mean(rho, g).
/// (sech(x/2)/4 is the logistic density, so this is also a logistic-normal convolution.)

namespace modjscc::quadrature {

/// E[sech((g Z - rho)/2)]/2, Z ~ N(0,1), for g >= 4 and any finite rho, to an absolute error
/// below 1e-15 (the value is at most 0.32). Computed in Fourier space,
///     (1/2) integral sech(pi w) cos(w rho) exp(-g^2 w^2 / 2) dw,
/// where the Gaussian factor is narrow (width 1/g) and the integrand analytic in the strip
/// |Im w| < 1/2: the trapezoidal rule converges like exp(-pi/h) and needs ~40 nodes.
/// Throws invalid_parameter for g < 4 or non-finite arguments.
double half_sech_mean(double rho, double g);

}  // namespace modjscc::quadrature
