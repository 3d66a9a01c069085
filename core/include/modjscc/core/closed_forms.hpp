#pragma once
/// \file
/// Closed-form SDRs of the reference schemes (paper Sec. III) and the linear MMSE decoder.

#include "modjscc/core/setting.hpp"

namespace modjscc {

/// No side information anywhere: SDR = 1 + SNR.
double sdr_no_si(const Setting& setting);
/// SI at both ends (the optimal benchmark): SDR = (1 + P_X/P_Z)(1 + SNR).
double sdr_two_sided(const Setting& setting);
/// Linear encoder A = X/sqrt(P_X) with receiver SI and the MMSE decoder: SDR = 1 + SNR + P_X/P_Z.
double sdr_linear(const Setting& setting);

/// The linear MMSE estimate of X from B = X/sqrt(P_X) + N and Y = X + Z (paper eq. for Scheme 2):
/// Xhat = (sqrt(P_X) P_Z B + (P_X/SNR) Y) / (P_Z + (P_X + P_Z)/SNR).
double linear_mmse_estimate(const Setting& setting, double b, double y);

}  // namespace modjscc
