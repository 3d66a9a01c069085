#pragma once
/// \file
/// The exact transmit power E[A^2] of a modulo encoder on a standard normal source.

#include "modjscc/core/encoder.hpp"
#include "modjscc/core/piecewise_affine.hpp"

namespace modjscc::quadrature {

/// E[f(Xn)^2] for Xn ~ N(0,1), summed over cells in closed form:
/// on cell k, E[(c_k + beta Xn)^2; C_k] = P_k ((c_k + beta mu_k)^2 + beta^2 var_k), with the
/// truncated moments mu_k, var_k (a sum of non-negative terms: no cancellation). Cells beyond
/// |x| = 12 carry less than 1e-32 of the mass and are left out.
double encoder_power(const ModuloEncoder& encoder);
/// The same for a piecewise-affine encoder: every piece summed, in closed form.
double encoder_power(const PiecewiseAffineEncoder& encoder);

/// `encoder` scaled to E[A^2] = 1, never above: a scaling by 1/sqrt(E[A^2]) can land an ulp
/// above 1, and is then repeated on what the closed form gives. Throws invalid_parameter for an
/// encoder that sends nothing (E[A^2] = 0).
ModuloEncoder scaled_to_unit_power(const ModuloEncoder& encoder);

}  // namespace modjscc::quadrature
