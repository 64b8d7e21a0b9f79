// The Reissner link law (docs/model.md, "Beam links") against independent references: rigid
// motions, finite differences of the energy and the force, and the linear Timoshenko beam.

#include "fracsim/physics/reissner_link.hpp"

#include <Sacado.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fracsim;

namespace {

LinkSection section(double angle, double length = 0.01) {
  // A 1 cm concrete link of facet 1 cm, thickness 0.1 m: EA, GA_s, EI of docs/model.md, "Lattice".
  const double E = 3.0e10, G = 1.25e10, h = 0.01, t = 0.1;
  return {length, std::cos(angle), std::sin(angle), E * h * t, G * h * t, E * t * h * h * h / 12.0};
}

double frobenius(const double* m, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    sum += m[i] * m[i];
  return std::sqrt(sum);
}

/// Dofs of a rigid motion: rotation theta about the point `pivot`, then translation (tx, ty).
void rigidMotion(const LinkSection& link, double theta, double tx, double ty, double d[6]) {
  const double x1 = 0.3, y1 = -0.2; // node 1's position; node 2 = node 1 + l e
  const double x2 = x1 + link.length * link.axisX, y2 = y1 + link.length * link.axisY;
  const double px = 0.1, py = 0.4, c = std::cos(theta), s = std::sin(theta);
  auto move = [&](double x, double y, double& u, double& v) {
    u = px + c * (x - px) - s * (y - py) + tx - x;
    v = py + s * (x - px) + c * (y - py) + ty - y;
  };
  move(x1, y1, d[0], d[1]);
  move(x2, y2, d[3], d[4]);
  d[2] = d[5] = theta;
}

/// The textbook stiffness of a linear Timoshenko beam along x with linear shape functions and
/// one-point (reduced) integration, rotated to the link's axis.
void timoshenkoStiffness(const LinkSection& link, double k[36]) {
  const double l = link.length, EA = link.axialStiffness, GA = link.shearStiffness,
               EI = link.bendingStiffness;
  const double local[6][6] = {{EA / l, 0, 0, -EA / l, 0, 0},
                              {0, GA / l, GA / 2, 0, -GA / l, GA / 2},
                              {0, GA / 2, GA * l / 4 + EI / l, 0, -GA / 2, GA * l / 4 - EI / l},
                              {-EA / l, 0, 0, EA / l, 0, 0},
                              {0, -GA / l, -GA / 2, 0, GA / l, -GA / 2},
                              {0, GA / 2, GA * l / 4 - EI / l, 0, -GA / 2, GA * l / 4 + EI / l}};
  // T maps global dofs to local ones: (u, v) local = R^T (u, v) global, psi unchanged.
  const double c = link.axisX, s = link.axisY;
  double T[6][6] = {};
  for (int node = 0; node < 2; ++node) {
    const int o = 3 * node;
    T[o][o] = c;
    T[o][o + 1] = s;
    T[o + 1][o] = -s;
    T[o + 1][o + 1] = c;
    T[o + 2][o + 2] = 1.0;
  }
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b)
          sum += T[a][i] * local[a][b] * T[b][j];
      k[6 * i + j] = sum;
    }
}

} // namespace

TEST(ReissnerLink, SharedStrainsAreTheDirectorsDottedWithTheChord) {
  // docs/model.md, "Beam links", written the other way round: with the chord phi = e + D / l and
  // the directors t1 = (cos pb) e + (sin pb) n, t2 = -(sin pb) e + (cos pb) n in global components,
  // Sigma = t1.phi - 1 and Gamma = t2.phi; the shared function takes cos(pb) - 1 instead.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const LinkSection link = section(3.0 * uniform(rng));
    const double dx = 0.3 * link.length * uniform(rng), dy = 0.3 * link.length * uniform(rng);
    const double dpsi = 2.0 * uniform(rng), pb = 3.0 * uniform(rng);
    const double ex = link.axisX, ey = link.axisY, c = std::cos(pb), s = std::sin(pb);
    const double phiX = ex + dx / link.length, phiY = ey + dy / link.length;
    const double t1x = c * ex - s * ey, t1y = c * ey + s * ex, t2x = -s * ex - c * ey,
                 t2y = -s * ey + c * ex;
    const LinkStrains e = reissnerStrains(link, dx, dy, dpsi, c - 1.0, s);
    EXPECT_NEAR(e.axial, t1x * phiX + t1y * phiY - 1.0, 1e-14) << trial;
    EXPECT_NEAR(e.shear, t2x * phiX + t2y * phiY, 1e-14) << trial;
    EXPECT_NEAR(e.curvature, dpsi / link.length, 1e-14 * std::abs(dpsi / link.length)) << trial;
  }
}

TEST(ReissnerLink, SharedStrainsDifferentiatedBySacadoGiveTheDirectorsOverTheLength) {
  // dSigma/dD = t1 / l and dGamma/dD = t2 / l at fixed pb; dK/dpsi2 = 1 / l.
  using Fad = Sacado::Fad::SFad<double, 3>;
  const LinkSection link = section(0.8);
  const double pb = 0.6, c = std::cos(pb), s = std::sin(pb), ex = link.axisX, ey = link.axisY;
  const Fad dx(3, 0, 1e-4), dy(3, 1, -2e-4), dpsi(3, 2, 0.1);
  const auto e = reissnerStrains<Fad>(link, dx, dy, dpsi, Fad(c - 1.0), Fad(s));
  const double l = link.length;
  EXPECT_NEAR(e.axial.dx(0), (c * ex - s * ey) / l, 1e-12 / l);
  EXPECT_NEAR(e.axial.dx(1), (c * ey + s * ex) / l, 1e-12 / l);
  EXPECT_NEAR(e.shear.dx(0), (-s * ex - c * ey) / l, 1e-12 / l);
  EXPECT_NEAR(e.shear.dx(1), (-s * ey + c * ex) / l, 1e-12 / l);
  EXPECT_NEAR(e.curvature.dx(2), 1.0 / l, 1e-12 / l);
  EXPECT_EQ(e.axial.dx(2), 0.0);
  EXPECT_EQ(reissnerStrains(link, 1e-4, -2e-4, 0.1, c - 1.0, s).axial, e.axial.val());
}

TEST(ReissnerLink, EveryFormOfTheLinkTakesTheSameStrainsToTheLastBit) {
  // linkStrains, the general force and the closed-form force of the kernels all use
  // reissnerStrains(): given the same cos(pb) - 1 and sin(pb) their strains are equal.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const LinkSection link = section(3.0 * uniform(rng));
    double d[6], f[6];
    for (int i = 0; i < 6; ++i)
      d[i] = (i % 3 == 2 ? 1.0 : 0.2 * link.length) * uniform(rng);
    LinkStrains general;
    linkForce(link, d, f, &general);
    const LinkStrains direct = linkStrains(link, d);
    EXPECT_EQ(direct.axial, general.axial);
    EXPECT_EQ(direct.shear, general.shear);
    EXPECT_EQ(direct.curvature, general.curvature);
    // Node rotations of zero make the half angles exact: cos(pb) - 1 = 0 and sin(pb) = 0.
    d[2] = d[5] = 0.0;
    LinkStrains closed;
    linkForce(link, d, halfAngle(0.0), halfAngle(0.0), f, &closed);
    const LinkStrains zero = linkStrains(link, d);
    EXPECT_EQ(closed.axial, zero.axial);
    EXPECT_EQ(closed.shear, zero.shear);
  }
}

TEST(ReissnerLink, RigidTranslationAndFiniteRotationsGiveZeroStrainAndForce) {
  for (double angle : {0.0, 0.7, 2.0, -2.9}) {
    const LinkSection link = section(angle);
    for (double theta : {0.0, 0.1, 1.0, 3.0, -3.0}) {
      double d[6], f[6], k[36];
      rigidMotion(link, theta, 0.02, -0.05, d);
      const LinkStrains e = linkStrains(link, d);
      EXPECT_NEAR(e.axial, 0.0, 1e-13) << angle << " " << theta;
      EXPECT_NEAR(e.shear, 0.0, 1e-13) << angle << " " << theta;
      EXPECT_EQ(e.curvature, 0.0);
      linkForceAndTangent(link, d, f, k);
      // Round-off of the strains times EA (3e7 N) bounds the force.
      for (double fi : f)
        EXPECT_NEAR(fi, 0.0, 1e-13 * link.axialStiffness);
    }
  }
}

TEST(ReissnerLink, ForceIsTheGradientOfTheEnergy) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const LinkSection link = section(3.0 * uniform(rng));
    double d[6];
    for (int i = 0; i < 6; ++i)
      d[i] = (i % 3 == 2 ? 3.0 : 0.5 * link.length) * uniform(rng);
    double f[6];
    linkForce(link, d, f);
    double fd[6];
    for (int i = 0; i < 6; ++i) {
      const double h = (i % 3 == 2 ? 1.0 : link.length) * 1e-6;
      double plus[6], minus[6];
      std::copy(d, d + 6, plus);
      std::copy(d, d + 6, minus);
      plus[i] += h;
      minus[i] -= h;
      fd[i] =
          (linkEnergy(link, linkStrains(link, plus)) - linkEnergy(link, linkStrains(link, minus))) /
          (2.0 * h);
    }
    double diff[6];
    for (int i = 0; i < 6; ++i)
      diff[i] = f[i] - fd[i];
    EXPECT_LT(frobenius(diff, 6), 1e-7 * frobenius(f, 6)) << "trial " << trial;
  }
}

TEST(ReissnerLink, HalfAnglesOfTheNodesGiveTheSameForceWithoutTrigonometryPerLink) {
  // The force kernels take cos(psi/2) - 1 and sin(psi/2) per node and the angle sums per link:
  // the same force as the trigonometric form, to round-off, at rotations up to 3 rad and at
  // vibrations of 1e-9 rad, where the axial strain keeps its relative accuracy.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double scale = trial < 100 ? 1.0 : 1e-9;
    const LinkSection link = section(3.0 * uniform(rng));
    double d[6];
    for (int i = 0; i < 6; ++i)
      d[i] = scale * (i % 3 == 2 ? 3.0 : 0.5 * link.length) * uniform(rng);
    double trig[6], halves[6];
    LinkStrains a, b;
    const double w = linkForce(link, d, trig, &a);
    const double wHalves = linkForce(link, d, halfAngle(d[2]), halfAngle(d[5]), halves, &b);
    double diff[6];
    for (int i = 0; i < 6; ++i)
      diff[i] = trig[i] - halves[i];
    EXPECT_LE(frobenius(diff, 6), 1e-13 * frobenius(trig, 6)) << "trial " << trial;
    EXPECT_NEAR(wHalves, w, 1e-13 * std::abs(w)) << "trial " << trial;
    EXPECT_NEAR(b.axial, a.axial, 1e-12 * std::abs(a.axial) + 1e-300) << "trial " << trial;
  }
}

TEST(ReissnerLink, HalfAnglesAreCosineMinusOneAndSineOfHalfTheRotation) {
  // The series below 1 rad and the library above it: both to round-off of each value, with
  // cos - 1 keeping its relative accuracy however small the rotation.
  for (double psi = -4.0; psi <= 4.0; psi += 0.0137) {
    for (const double p : {psi, 1e-9 * psi, 0.999999 * (psi > 0 ? 1.0 : -1.0)}) {
      const HalfAngle half = halfAngle(p);
      const double quarter = std::sin(0.25 * p);
      const double cm1 = -2.0 * quarter * quarter, sine = std::sin(0.5 * p);
      EXPECT_NEAR(half.cosineMinusOne, cm1, 4e-16 * std::abs(cm1) + 1e-300) << p;
      EXPECT_NEAR(half.sine, sine, 4e-16 * std::abs(sine) + 1e-300) << p;
    }
  }
}

TEST(ReissnerLink, TangentEqualsCentralDifferencesOfTheForceAtLargeRotations) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const LinkSection link = section(M_PI * uniform(rng));
    double d[6];
    // Rotations up to 3 rad and stretches up to 50 %: far beyond any linearisation.
    for (int i = 0; i < 6; ++i)
      d[i] = (i % 3 == 2 ? 3.0 : 0.5 * link.length) * uniform(rng);
    double f[6], k[36], fd[36];
    linkForceAndTangent(link, d, f, k);
    for (int j = 0; j < 6; ++j) {
      const double h = (j % 3 == 2 ? 1.0 : link.length) * 1e-5;
      double plus[6], minus[6], fp[6], fm[6];
      std::copy(d, d + 6, plus);
      std::copy(d, d + 6, minus);
      plus[j] += h;
      minus[j] -= h;
      linkForce(link, plus, fp);
      linkForce(link, minus, fm);
      for (int i = 0; i < 6; ++i)
        fd[6 * i + j] = (fp[i] - fm[i]) / (2.0 * h);
    }
    double diff[36];
    for (int i = 0; i < 36; ++i)
      diff[i] = k[i] - fd[i];
    const double error = frobenius(diff, 36) / frobenius(k, 36);
    worst = std::max(worst, error);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        EXPECT_NEAR(k[6 * i + j], k[6 * j + i], 1e-9 * frobenius(k, 36));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(ReissnerLink, SmallDisplacementTangentIsTheOnePointTimoshenkoStiffness) {
  for (double angle : {0.0, 0.4, 1.5707963267948966, 2.5, -1.0}) {
    const LinkSection link = section(angle);
    const double d[6] = {0, 0, 0, 0, 0, 0};
    double f[6], k[36], reference[36], diff[36];
    linkForceAndTangent(link, d, f, k);
    timoshenkoStiffness(link, reference);
    for (int i = 0; i < 36; ++i)
      diff[i] = k[i] - reference[i];
    EXPECT_LT(frobenius(diff, 36), 1e-14 * frobenius(reference, 36)) << "angle " << angle;
    for (double fi : f)
      EXPECT_EQ(fi, 0.0);
  }
}

TEST(ReissnerLink, MomentsAndForcesMatchTheClosedFormsOfModelMd) {
  const LinkSection link = section(0.3);
  const double d[6] = {1e-4, -2e-4, 0.3, 5e-4, 1e-4, 0.5};
  double f[6];
  linkForce(link, d, f);
  const LinkStrains e = linkStrains(link, d);
  const double N = link.axialStiffness * e.axial, V = link.shearStiffness * e.shear,
               M = link.bendingStiffness * e.curvature, l = link.length;
  const double pb = 0.4, c = std::cos(pb), s = std::sin(pb), ex = link.axisX, ey = link.axisY;
  const double t1x = c * ex - s * ey, t1y = c * ey + s * ex, t2x = -s * ex - c * ey,
               t2y = -s * ey + c * ex;
  const double scale = std::abs(N) + std::abs(V);
  EXPECT_NEAR(f[3], N * t1x + V * t2x, 1e-12 * scale);
  EXPECT_NEAR(f[4], N * t1y + V * t2y, 1e-12 * scale);
  EXPECT_NEAR(f[0], -f[3], 1e-12 * scale);
  EXPECT_NEAR(f[1], -f[4], 1e-12 * scale);
  EXPECT_NEAR(f[2], 0.5 * l * (N * e.shear - V * (1 + e.axial)) - M, 1e-12 * scale * l);
  EXPECT_NEAR(f[5], 0.5 * l * (N * e.shear - V * (1 + e.axial)) + M, 1e-12 * scale * l);
}
