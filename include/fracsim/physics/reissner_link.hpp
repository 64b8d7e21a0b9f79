#pragma once
// The geometrically exact planar (Reissner) beam link of docs/model.md, "Beam links": strains,
// resultants, stored energy, internal force and consistent tangent of one link, as pure functions
// on plain values so that they run inside Kokkos kernels and are unit-tested on the host in
// isolation.
//
// Dofs of a link: d = (u1, v1, psi1, u2, v2, psi2). With the reference axis e and normal n,
// a = e.D / l, b = n.D / l (D = (u2 - u1, v2 - v1)) and the mean rotation pb = (psi1 + psi2)/2:
//   Sigma = cos(pb)(1 + a) + sin(pb) b - 1,  Gamma = -sin(pb)(1 + a) + cos(pb) b,
//   K = (psi2 - psi1) / l,  W = l/2 (EA Sigma^2 + GA_s Gamma^2 + EI K^2).
// f = dW/dd and k = d2W/dd2 follow exactly; with g1 = dSigma/d(a,b) and g2 = dGamma/d(a,b)
// pulled back to d, and p = dpb/dd:
//   dSigma/dd = g1 + Gamma p,  dGamma/dd = g2 - (1 + Sigma) p,  dK/dd = (0,0,-1,0,0,1)/l,
//   d2Sigma/dd2 = g2 p' + p g2' - (1 + Sigma) p p',  d2Gamma/dd2 = -(g1 p' + p g1') - Gamma p p'.

#include <Kokkos_Macros.hpp>
#include <Kokkos_MathematicalFunctions.hpp>

#include <cmath>

namespace fracsim {

/// Reference geometry and stiffnesses of one link.
struct LinkSection {
  double length = 0.0;           ///< reference length l [m]
  double axisX = 1.0;            ///< e_x of the unit reference axis e = (X2 - X1)/l
  double axisY = 0.0;            ///< e_y
  double axialStiffness = 0.0;   ///< EA [N]
  double shearStiffness = 0.0;   ///< G A_s = G kappa A [N]
  double bendingStiffness = 0.0; ///< EI [N m^2]
};

/// The strain measures of docs/model.md, "Beam links", constant along the link, for double or a
/// Sacado scalar (whose derivatives give the energy-decaying scheme its Jacobian).
template <class T> struct BasicLinkStrains {
  T axial = T(0.0);     ///< Sigma [-]
  T shear = T(0.0);     ///< Gamma [-]
  T curvature = T(0.0); ///< K [1/m]
};

/// The strains of a link in doubles, as the force kernels and the fracture criterion take them.
using LinkStrains = BasicLinkStrains<double>;

/// The strains of a link from the relative motion of its ends, (dx, dy) = (u2 - u1, v2 - v1) [m]
/// and rotationDifference = psi2 - psi1 [rad], and from cos(pb) - 1 and sin(pb) of its mean
/// rotation pb, which the callers get their own way (library or the nodes' half angles).
/// Every form of the link (strains, force, tangent, closed-form force) takes its strains from
/// here, so that they agree to the last bit. Forced inline: GCC would otherwise not inline it
/// early, and then no longer inline linkForceAndTangent() into the assembly kernels.
template <class T>
KOKKOS_FORCEINLINE_FUNCTION BasicLinkStrains<T> reissnerStrains(const LinkSection& link, T dx, T dy,
                                                                T rotationDifference,
                                                                T meanCosineMinusOne, T meanSine) {
  const double ex = link.axisX, ey = link.axisY, inverseLength = 1.0 / link.length;
  const T a = (ex * dx + ey * dy) * inverseLength;
  const T b = (-ey * dx + ex * dy) * inverseLength;
  const T c = 1.0 + meanCosineMinusOne;
  return {meanCosineMinusOne + c * a + meanSine * b, -meanSine * (1.0 + a) + c * b,
          rotationDifference * inverseLength};
}

/// cos(x) - 1 without cancellation: the axial strain of a link then keeps its relative accuracy
/// at any size, so that small vibrations converge to round-off of their own amplitude.
KOKKOS_INLINE_FUNCTION double cosineMinusOne(double x) {
  const double half = Kokkos::Experimental::sin(0.5 * x);
  return -2.0 * half * half;
}

/// cos(psi/2) - 1 and sin(psi/2) of a node's rotation psi: with them a link's mean rotation
/// (psi1 + psi2)/2 needs no trigonometry (the angle-sum formulas), so the force kernels take
/// one sincos per node instead of two per link.
struct HalfAngle {
  double cosineMinusOne = 0.0; ///< cos(psi/2) - 1, without cancellation
  double sine = 0.0;           ///< sin(psi/2)
};

/// Lattice rotations are small: up to |psi| = 1 rad the Taylor series of sin(h) and cos(h) - 1
/// (h = psi/2, to h^15 and h^16: the first terms left out are below 1e-19 of the result, a
/// thousandth of its rounding) cost a third of a library sincos, which was 8 % of an explicit
/// step. Two terms more, as before, had cost a fifth more for nothing.
KOKKOS_INLINE_FUNCTION HalfAngle halfAngle(double psi) {
  const double h = 0.5 * psi;
  if (h >= -0.5 && h <= 0.5) {
    const double h2 = h * h;
    double sine = -1.0 / 1307674368000.0;   // -1/15!
    double cosine = 1.0 / 20922789888000.0; // 1/16!
    const double sineCoefficients[7] = {1.0 / 6227020800.0,
                                        -1.0 / 39916800.0,
                                        1.0 / 362880.0,
                                        -1.0 / 5040.0,
                                        1.0 / 120.0,
                                        -1.0 / 6.0,
                                        1.0};
    const double cosineCoefficients[7] = {-1.0 / 87178291200.0,
                                          1.0 / 479001600.0,
                                          -1.0 / 3628800.0,
                                          1.0 / 40320.0,
                                          -1.0 / 720.0,
                                          1.0 / 24.0,
                                          -0.5};
    for (int k = 0; k < 7; ++k) {
      sine = sine * h2 + sineCoefficients[k];
      cosine = cosine * h2 + cosineCoefficients[k];
    }
    return {cosine * h2, sine * h};
  }
  const double s = Kokkos::Experimental::sin(0.25 * psi), c = Kokkos::Experimental::cos(0.25 * psi);
  return {-2.0 * s * s, 2.0 * s * c};
}

/// Strains of a link whose dofs are d = (u1, v1, psi1, u2, v2, psi2).
KOKKOS_INLINE_FUNCTION LinkStrains linkStrains(const LinkSection& link, const double d[6]) {
  const double meanRotation = 0.5 * (d[2] + d[5]);
  return reissnerStrains(link, d[3] - d[0], d[4] - d[1], d[5] - d[2], cosineMinusOne(meanRotation),
                         Kokkos::Experimental::sin(meanRotation));
}

/// Stored energy W = l/2 (EA Sigma^2 + GA_s Gamma^2 + EI K^2) [J].
KOKKOS_INLINE_FUNCTION double linkEnergy(const LinkSection& link, const LinkStrains& e) {
  return 0.5 * link.length *
         (link.axialStiffness * e.axial * e.axial + link.shearStiffness * e.shear * e.shear +
          link.bendingStiffness * e.curvature * e.curvature);
}

namespace detail {

/// The first derivatives of Sigma, Gamma, K and pb with respect to d, and the strains.
struct LinkGradients {
  LinkStrains strains;
  double g1[6], g2[6], p[6]; ///< see the file comment
  double dAxial[6], dShear[6], dCurvature[6];
};

/// linkGradients() with cos(pb) - 1 and sin(pb) of the mean rotation given.
KOKKOS_INLINE_FUNCTION void linkGradients(const LinkSection& link, const double d[6], double cm1,
                                          double s, LinkGradients& out) {
  const double ex = link.axisX, ey = link.axisY, inverseLength = 1.0 / link.length;
  const double c = 1.0 + cm1;
  const LinkStrains strains = reissnerStrains(link, d[3] - d[0], d[4] - d[1], d[5] - d[2], cm1, s);
  const double axial = strains.axial, shear = strains.shear;
  out.strains = strains;
  // t1 = c e + s n and t2 = -s e + c n in global components, divided by l.
  const double t1x = (c * ex - s * ey) * inverseLength, t1y = (c * ey + s * ex) * inverseLength;
  const double t2x = (-s * ex - c * ey) * inverseLength, t2y = (-s * ey + c * ex) * inverseLength;
  const double g1[6] = {-t1x, -t1y, 0.0, t1x, t1y, 0.0};
  const double g2[6] = {-t2x, -t2y, 0.0, t2x, t2y, 0.0};
  const double p[6] = {0.0, 0.0, 0.5, 0.0, 0.0, 0.5};
  for (int i = 0; i < 6; ++i) {
    out.g1[i] = g1[i];
    out.g2[i] = g2[i];
    out.p[i] = p[i];
    out.dAxial[i] = g1[i] + shear * p[i];
    out.dShear[i] = g2[i] - (1.0 + axial) * p[i];
    out.dCurvature[i] = 0.0;
  }
  out.dCurvature[2] = -inverseLength;
  out.dCurvature[5] = inverseLength;
}

KOKKOS_INLINE_FUNCTION void linkGradients(const LinkSection& link, const double d[6],
                                          LinkGradients& out) {
  const double meanRotation = 0.5 * (d[2] + d[5]);
  linkGradients(link, d, cosineMinusOne(meanRotation), Kokkos::Experimental::sin(meanRotation),
                out);
}

} // namespace detail

/// Internal force f = dW/dd of a link (translations in N, moments in N m); returns W [J] and,
/// when `strains` is not null, the strains on the way (so that a fracture check costs nothing).
namespace detail {
/// The internal force and energy of linkForce() from the gradients.
KOKKOS_INLINE_FUNCTION double forceFromGradients(const LinkSection& link, const LinkGradients& g,
                                                 double f[6]) {
  const double l = link.length;
  const double normal = link.axialStiffness * g.strains.axial;
  const double shear = link.shearStiffness * g.strains.shear;
  const double moment = link.bendingStiffness * g.strains.curvature;
  for (int i = 0; i < 6; ++i)
    f[i] = l * (normal * g.dAxial[i] + shear * g.dShear[i] + moment * g.dCurvature[i]);
  return linkEnergy(link, g.strains);
}
} // namespace detail

/// What the closed-form force of a link gives: f = (-fx, -fy, couple - moment, fx, fy,
/// couple + moment), the strains and the stored energy.
struct LinkForceTerms {
  double fx = 0.0, fy = 0.0; ///< force on node 2 [N]
  double couple = 0.0;       ///< l/2 (N Gamma - V (1 + Sigma)) on each node [N m]
  double moment = 0.0;       ///< M = EI K [N m]
  LinkStrains strains;
  double energy = 0.0; ///< W [J]
};

/// The link force from the dofs and the nodes' half angles of rotation, in closed form and on
/// scalars only (no arrays, no pointers: the form GCC vectorises over a batch of links, should a
/// kernel want that). Without trigonometry: the same force as the general form to round-off.
KOKKOS_INLINE_FUNCTION LinkForceTerms linkForceTerms(const LinkSection& link, double u1, double v1,
                                                     double psi1, double u2, double v2, double psi2,
                                                     const HalfAngle& first,
                                                     const HalfAngle& second) {
  // cos(pb) - 1 and sin(pb) of the mean rotation pb = A + B from the half angles:
  // cos(A + B) - 1 = (cos A - 1) cos B + (cos B - 1) - sin A sin B.
  const double cm1 = first.cosineMinusOne * (1.0 + second.cosineMinusOne) + second.cosineMinusOne -
                     first.sine * second.sine;
  const double s =
      first.sine * (1.0 + second.cosineMinusOne) + (1.0 + first.cosineMinusOne) * second.sine;
  const double c = 1.0 + cm1;
  const double ex = link.axisX, ey = link.axisY;
  LinkForceTerms t;
  t.strains = reissnerStrains(link, u2 - u1, v2 - v1, psi2 - psi1, cm1, s);
  const double normal = link.axialStiffness * t.strains.axial;
  const double shearForce = link.shearStiffness * t.strains.shear;
  t.moment = link.bendingStiffness * t.strains.curvature;
  // l (N dSigma/dd + V dGamma/dd + M dK/dd): the translations take N along t1 = c e + s n and
  // V along t2 = -s e + c n; the rotations the couple l/2 (N Gamma - V (1 + Sigma)) and -+M.
  t.fx = normal * (c * ex - s * ey) + shearForce * (-s * ex - c * ey);
  t.fy = normal * (c * ey + s * ex) + shearForce * (-s * ey + c * ex);
  t.couple = 0.5 * link.length * (normal * t.strains.shear - shearForce * (1.0 + t.strains.axial));
  t.energy =
      0.5 * link.length *
      (normal * t.strains.axial + shearForce * t.strains.shear + t.moment * t.strains.curvature);
  return t;
}

/// linkForce() with the nodes' half angles of rotation given (the force kernels compute them
/// once per node): linkForceTerms() as the six components of f.
KOKKOS_INLINE_FUNCTION double linkForce(const LinkSection& link, const double d[6],
                                        const HalfAngle& first, const HalfAngle& second,
                                        double f[6], LinkStrains* strains = nullptr) {
  const LinkForceTerms t = linkForceTerms(link, d[0], d[1], d[2], d[3], d[4], d[5], first, second);
  if (strains)
    *strains = t.strains;
  f[0] = -t.fx;
  f[1] = -t.fy;
  f[2] = t.couple - t.moment;
  f[3] = t.fx;
  f[4] = t.fy;
  f[5] = t.couple + t.moment;
  return t.energy;
}

KOKKOS_INLINE_FUNCTION double linkForce(const LinkSection& link, const double d[6], double f[6],
                                        LinkStrains* strains = nullptr) {
  detail::LinkGradients g;
  detail::linkGradients(link, d, g);
  if (strains)
    *strains = g.strains;
  return detail::forceFromGradients(link, g, f);
}

/// Internal force f (6) and consistent tangent k = d2W/dd2 (6 x 6, row-major), geometric terms
/// included; returns W [J].
KOKKOS_INLINE_FUNCTION double linkForceAndTangent(const LinkSection& link, const double d[6],
                                                  double f[6], double k[36]) {
  detail::LinkGradients g;
  detail::linkGradients(link, d, g);
  const double l = link.length;
  const double EA = link.axialStiffness, GA = link.shearStiffness, EI = link.bendingStiffness;
  const double normal = EA * g.strains.axial;
  const double shear = GA * g.strains.shear;
  const double moment = EI * g.strains.curvature;
  const double stretch = 1.0 + g.strains.axial;
  for (int i = 0; i < 6; ++i) {
    f[i] = l * (normal * g.dAxial[i] + shear * g.dShear[i] + moment * g.dCurvature[i]);
    for (int j = 0; j < 6; ++j) {
      const double material = EA * g.dAxial[i] * g.dAxial[j] + GA * g.dShear[i] * g.dShear[j] +
                              EI * g.dCurvature[i] * g.dCurvature[j];
      const double pp = g.p[i] * g.p[j];
      const double axialHessian = g.g2[i] * g.p[j] + g.p[i] * g.g2[j] - stretch * pp;
      const double shearHessian = -(g.g1[i] * g.p[j] + g.p[i] * g.g1[j]) - g.strains.shear * pp;
      k[6 * i + j] = l * (material + normal * axialHessian + shear * shearHessian);
    }
  }
  return linkEnergy(link, g.strains);
}

} // namespace fracsim
