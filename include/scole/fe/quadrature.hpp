#pragma once
/// @file quadrature.hpp
/// Gauss-Legendre quadrature on [0, 1] for integrals along a beam element.
namespace scole::fe {

/// 4-point Gauss-Legendre on [0, 1]: exact to polynomial degree 7 (the degree-6 products of the
/// cubic shape functions with each other or with a cubic field).
inline constexpr double kGauss4Points[4] = {0.0694318442029737, 0.3300094782075719, 0.6699905217924281,
                                            0.9305681557970263};
inline constexpr double kGauss4Weights[4] = {0.1739274225687269, 0.3260725774312731, 0.3260725774312731,
                                             0.1739274225687269};

}  // namespace scole::fe
