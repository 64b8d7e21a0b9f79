// The rigid placement of a cell's vertices against rotations worked by hand: a 3-4-5 rotation,
// a quarter turn, and a rotation so small that only the displacement form keeps its digits.

#include "fracsim/physics/rigid_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracsim;

TEST(RigidMotion, VertexTurnsAboutTheNucleusAndFollowsItsDisplacement) {
  // cos psi = 0.6, sin psi = 0.8: the arm (1, 2) turns to (0.6 - 1.6, 0.8 + 1.2) = (-1, 2).
  const Point2 nucleus{1.0, 2.0}, vertex{2.0, 4.0};
  const Point2 placed = placedVertex(nucleus, vertex, 0.5, -0.25, 0.6, 0.8);
  EXPECT_NEAR(placed.x, 1.0 + 0.5 - 1.0, 1e-15);
  EXPECT_NEAR(placed.y, 2.0 - 0.25 + 2.0, 1e-15);
  const Point2 shift = vertexDisplacement(nucleus, vertex, 0.5, -0.25, 0.6, 0.8);
  EXPECT_NEAR(shift.x, 0.5 - 1.0 - 1.0, 1e-15);   // u + (-1 - 1)
  EXPECT_NEAR(shift.y, -0.25 + 2.0 - 2.0, 1e-15); // v + (2 - 2)
}

TEST(RigidMotion, QuarterTurnMapsTheArmToItsNormal) {
  // psi = pi/2 about the nucleus (3, -1): the arm (0.5, 0) becomes (0, 0.5).
  const Point2 nucleus{3.0, -1.0}, vertex{3.5, -1.0};
  const Point2 placed = placedVertex(nucleus, vertex, 0.0, 0.0, 0.0, 1.0);
  EXPECT_EQ(placed.x, 3.0);
  EXPECT_EQ(placed.y, -0.5);
  const Point2 shift = vertexDisplacement(nucleus, vertex, 0.0, 0.0, 0.0, 1.0);
  EXPECT_EQ(shift.x, -0.5);
  EXPECT_EQ(shift.y, 0.5);
}

TEST(RigidMotion, DisplacementOfATinyRotationKeepsItsRelativeAccuracyFarFromTheOrigin) {
  // At 1 km from the origin, a rotation of 1e-12 rad moves a vertex 1 m from its nucleus by
  // 1e-12 m across the arm: the difference of places rounds that to 1e-13 of the coordinates.
  const double psi = 1e-12;
  const Point2 nucleus{1000.0, 1000.0}, vertex{1001.0, 1000.0};
  const Point2 shift = vertexDisplacement(nucleus, vertex, 0.0, 0.0, std::cos(psi), std::sin(psi));
  EXPECT_NEAR(shift.y, psi, 1e-15 * psi);
  EXPECT_NEAR(shift.x, -0.5 * psi * psi, 1e-24); // second order: below the rounding of cos
}

TEST(RigidMotion, FacetSeparationOfARigidMotionIsZero) {
  // Both cells moved and turned as one rigid body about nucleus 1: the faces stay together.
  const Point2 x1{0.0, 0.0}, x2{2.0, 1.0};
  const double psi = 0.3, c = std::cos(psi), s = std::sin(psi);
  const Point2 arm{x2.x - x1.x, x2.y - x1.y};
  const double u2 = 0.5 + (c - 1.0) * arm.x - s * arm.y, v2 = -0.2 + s * arm.x + (c - 1.0) * arm.y;
  const FacetSeparation gap = facetSeparation(x1, x2, 0.5, -0.2, psi, u2, v2, psi);
  EXPECT_NEAR(gap.opening, 0.0, 1e-15);
  EXPECT_NEAR(gap.sliding, 0.0, 1e-15);
}

TEST(RigidMotion, FacetSeparationSplitsAGapIntoOpeningAndSliding) {
  // Link along x from (0,0) to (1,0); cell 2 moved by (3e-4, 1e-4) unturned: the faces part by
  // 3e-4 along the axis and slide by 1e-4 across it.
  const FacetSeparation gap =
      facetSeparation({0.0, 0.0}, {1.0, 0.0}, 0.0, 0.0, 0.0, 3e-4, 1e-4, 0.0);
  EXPECT_NEAR(gap.opening, 3e-4, 1e-18);
  EXPECT_NEAR(gap.sliding, 1e-4, 1e-18);
  // A link along y, cell 1 moved by -2e-4 along y: an opening of 2e-4.
  const FacetSeparation up =
      facetSeparation({0.0, 0.0}, {0.0, 1.0}, 0.0, -2e-4, 0.0, 0.0, 0.0, 0.0);
  EXPECT_NEAR(up.opening, 2e-4, 1e-18);
  EXPECT_NEAR(up.sliding, 0.0, 1e-18);
}
