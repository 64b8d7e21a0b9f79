// The sensors of Output/Sensors (sensors.csv) against values worked out by hand: the cell lookup,
// the rigid motion of a material point and the change of a distance; a clamp's reaction that
// balances the cantilever's tip load in force and moment (Static) and that is -k u of an axial
// oscillator in every dynamic scheme; an opening gauge across the link that breaks and one
// across a link that does not; a material point at a nucleus that moves as its tracked node; and
// the same sensors.csv on 1 and 2 ranks.

#include "fracsim/app/simulation.hpp"
#include "fracsim/base/errors.hpp"
#include "fracsim/geometry/cell_lookup.hpp"
#include "fracsim/io/sensor_settings.hpp"
#include "fracsim/io/sensors.hpp"
#include "fracsim/loads/conditions.hpp"

#include "test_support.hpp"
#include "two_node_decks.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace fracsim;
using fracsim::testing::readCsv;

namespace {

constexpr double kPi = 3.14159265358979323846;

fs::path scratch(const std::string& name) {
  return fracsim::testing::scratch("sensors", name);
}

/// The text of a file.
std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `deck` with `sensors` (the sublists of Output/Sensors) added at the start of its Output list.
std::string withSensors(std::string deck, const std::string& sensors) {
  const std::string output = "<ParameterList name=\"Output\">";
  const auto at = deck.find(output);
  EXPECT_NE(at, std::string::npos);
  deck.insert(at + output.size(),
              "\n    <ParameterList name=\"Sensors\">\n" + sensors + "    </ParameterList>");
  return deck;
}

/// A sensor sublist of `type` with one more parameter, `extra` (empty: none).
std::string sensor(const std::string& name, const std::string& type,
                   const std::string& extra = "") {
  return "      <ParameterList name=\"" + name +
         "\"><Parameter name=\"Type\" type=\"string\" value=\"" + type + "\"/>" + extra +
         "</ParameterList>\n";
}

/// The header line of a CSV file.
std::string headerOf(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

/// The Voronoi lattice of tests/data/small_deck.xml (0.04 m x 0.02 m, cells of 2 mm, seed 3).
Lattice smallDeckLattice() {
  Teuchos::ParameterList geometry;
  geometry.set("Type", "Voronoi");
  auto& voronoi = geometry.sublist("Voronoi");
  voronoi.set("Domain", Teuchos::Array<double>({0.0, 0.0, 0.04, 0.02}));
  voronoi.set("Cell Size", 0.002);
  voronoi.set("Seed", 3);
  geometry.set("Thickness", 0.1);
  fillDefaults(geometry, geometryValidParameters());
  return buildLattice(geometry, "Geometry", 2400.0, ".");
}

} // namespace

TEST(CellLookup, EveryNucleusLiesInItsOwnCellAndOutsidePointsInNone) {
  const Lattice lattice = smallDeckLattice();
  for (int c = 0; c < lattice.numNodes(); ++c)
    EXPECT_EQ(cellContaining(lattice, lattice.nucleus[c]), c) << "cell " << c;
  EXPECT_EQ(cellContaining(lattice, {-1e-6, 0.01}), -1);
  EXPECT_EQ(cellContaining(lattice, {0.02, 0.0200001}), -1);
  EXPECT_GE(cellContaining(lattice, {0.04, 0.02}), 0); // a corner of the material is in it
}

TEST(CellLookup, PolygonContainsItsInsideAndEdgesButNotItsOutside) {
  const Point2 square[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(polygonContains(square, 4, {0.5, 0.5}));
  EXPECT_TRUE(polygonContains(square, 4, {1.0, 0.3}));
  EXPECT_TRUE(polygonContains(square, 4, {0.0, 0.0}));
  EXPECT_FALSE(polygonContains(square, 4, {1.0 + 1e-12, 0.3}));
  EXPECT_FALSE(polygonContains(square, 4, {0.5, -1e-12}));
}

TEST(CellLookup, FileGeometryTakesTheNearestNucleus) {
  Lattice lattice;
  lattice.nucleus = {{0.0, 0.0}, {0.01, 0.0}};
  EXPECT_EQ(cellContaining(lattice, {0.004, 0.0}), 0);
  EXPECT_EQ(cellContaining(lattice, {0.006, 1.0}), 1);
}

TEST(SensorMath, AMaterialPointTurnsWithItsCell) {
  // A quarter turn about the nucleus carries (1, 0) to (0, 1): a displacement of (-1, 1).
  const PointMotion quarter = materialPointMotion({0, 0}, {1, 0}, 0.0, 0.0, 0.5 * kPi);
  EXPECT_NEAR(quarter.u, -1.0, 1e-15);
  EXPECT_NEAR(quarter.v, 1.0, 1e-15);
  EXPECT_EQ(quarter.psi, 0.5 * kPi);
  // At the nucleus the point moves with the node, exactly.
  const PointMotion at = materialPointMotion({0.3, 0.7}, {0.3, 0.7}, 1.25e-7, -3e-9, 0.2);
  EXPECT_EQ(at.u, 1.25e-7);
  EXPECT_EQ(at.v, -3e-9);
}

TEST(SensorMath, DistanceChangeKeepsTheDigitsOfASmallChange) {
  // Along the gauge the change is the relative displacement; across it, d^2 / (2 L) - d^4 /
  // (8 L^3) + ...: 5e-14 - 1.25e-26 for d = 1e-7 across L = 0.1.
  EXPECT_NEAR(distanceChange(0.1, 0.0, 1e-12, 0.0), 1e-12, 1e-27);
  EXPECT_NEAR(distanceChange(0.0, 0.1, 1e-7, 0.0), 5e-14 - 1.25e-26, 4e-29);
  EXPECT_NEAR(distanceChange(0.06, 0.08, -0.03, -0.04), -0.05, 1e-16);
  // The naive difference of the two lengths keeps none of these digits at coordinates of 1e3.
  EXPECT_NEAR(distanceChange(1e3, 0.0, 1e-12, 0.0), 1e-12, 1e-26);
}

TEST(SensorSettings, EachBadSensorIsRefusedNamingItsParameter) {
  const Lattice lattice = smallDeckLattice();
  Conditions conditions;
  conditions.dirichlet.push_back({"left", {0, 1}, {true, true, false}, 0.0, {}});
  auto refusal = [&](const std::string& type, const std::string& parameter,
                     const Teuchos::ParameterEntry* value) {
    Teuchos::ParameterList list("Sensors");
    auto& item = list.sublist("probe");
    item.set("Type", type);
    if (value != nullptr)
      item.setEntry(parameter, *value);
    try {
      readSensorSettings(list, lattice, conditions, "fracsim/Output/Sensors");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Teuchos::ParameterEntry nowhere(std::string("right"));
  EXPECT_EQ(refusal("Reaction", "Condition", &nowhere),
            "fracsim/Output/Sensors/probe/Condition: \"right\" names no Boundary Conditions "
            "sublist (they are \"left\")");
  const Teuchos::ParameterEntry outside(Teuchos::Array<double>(std::vector<double>{0.05, 0.01}));
  EXPECT_EQ(refusal("Displacement", "Point", &outside)
                .rfind("fracsim/Output/Sensors/probe/Point: the point (0.05", 0),
            0u);
  EXPECT_EQ(refusal("Opening", "Point", &outside),
            "fracsim/Output/Sensors/probe/Point: does not apply to Type Opening (it takes Points)");
  EXPECT_EQ(refusal("Displacement", "", nullptr),
            "fracsim/Output/Sensors/probe: a Displacement sensor needs the parameter \"Point\"");
  // A good one: the columns in order.
  Teuchos::ParameterList list("Sensors");
  list.sublist("held").set("Type", "Reaction");
  list.sublist("held").set("Condition", "left");
  list.sublist("cracks").set("Type", "Cracks");
  const auto sensors = readSensorSettings(list, lattice, conditions, "Sensors");
  ASSERT_EQ(sensors.size(), 2u);
  EXPECT_EQ(SensorHistory::header(sensors, false),
            "time,held:fx,held:fy,held:m,cracks:broken,cracks:length,cracks:max_opening");
  EXPECT_EQ(sensors[0].nodes, (std::vector<int>{0, 1}));
}

// (a) The cantilever of inputs/cantilever.xml under its tip load P (Static, large rotations):
// the clamp balances it, R = (0, -P) and, about the clamp, the moment -(1 + u_tip) P of the load
// at the deformed tip, at every load step, to the solver's tolerance.
TEST(ReactionSensor, ClampBalancesTheCantileverTipLoadInForceAndMoment) {
  const fs::path dir = scratch("cantilever");
  for (const char* file : {"cantilever_nodes.csv", "cantilever_links.csv"})
    fs::copy_file(fs::path(FRACSIM_SOURCE_DIR) / "inputs" / file, dir / file,
                  fs::copy_options::overwrite_existing);
  const std::string deck =
      withSensors(slurp(fs::path(FRACSIM_SOURCE_DIR) / "inputs" / "cantilever.xml"),
                  sensor("clamp", "Reaction",
                         "<Parameter name=\"Condition\" type=\"string\" value=\"clamp\"/>"));
  ASSERT_EQ(fracsim::testing::runDeckChecked(dir, deck), 0);
  const fs::path results = dir / "results" / "cantilever";
  EXPECT_EQ(headerOf(results / "sensors.csv"), "time,clamp:fx,clamp:fy,clamp:m");
  const auto sensors = readCsv(results / "sensors.csv");
  const auto tracked = readCsv(results / "tracked.csv"); // time,node,u,v,psi of the tip
  ASSERT_EQ(sensors.size(), 11u);
  ASSERT_EQ(tracked.size(), 11u);
  const double load = 166666.66666666667;
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const double p = load * sensors[k][0]; // the ramp over 1 s
    EXPECT_EQ(sensors[k][0], tracked[k][0]);
    EXPECT_NEAR(sensors[k][1], 0.0, 1e-6 * load) << "step " << k;
    EXPECT_NEAR(sensors[k][2], -p, 1e-6 * load) << "step " << k;
    EXPECT_NEAR(sensors[k][3], -(1.0 + tracked[k][2]) * p, 1e-6 * load) << "step " << k;
  }
  EXPECT_LT(sensors.back()[3], -0.4 * load); // the tip came back to x = 0.445 m
}

// The axial oscillator of the two-node decks (node 0 clamped, node 1 sliding along x): the clamp
// holds the link's force, fx = -k u_1, and no transverse force nor moment, in every scheme.
class ReactionOscillatorTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ReactionOscillatorTest, ClampHoldsMinusKTimesTheDisplacement) {
  const std::string scheme = GetParam();
  std::string name = scheme;
  for (char& c : name)
    if (c == ' ')
      c = '_';
  const fs::path dir = fracsim::testing::dynamicsScratch("reaction_" + name);
  fracsim::testing::writeTwoNodes(dir, fracsim::testing::kMass, 1.0, 0.01);
  const double period =
      2.0 * kPi * std::sqrt(fracsim::testing::kMass / fracsim::testing::kStiffness);
  const double dt = period / 40.0;
  const std::string integrator =
      "    <Parameter name=\"Type\" type=\"string\" value=\"" + scheme + "\"/>\n";
  std::string deck = fracsim::testing::twoNodeDeck(fracsim::testing::kOscillatorConditions,
                                                   integrator, dt, 60 * dt);
  deck = withSensors(deck, sensor("clamp", "Reaction",
                                  "<Parameter name=\"Condition\" type=\"string\" "
                                  "value=\"clamp\"/>") +
                               sensor("tip", "Displacement",
                                      "<Parameter name=\"Point\" type=\"Array(double)\" "
                                      "value=\"{0.01, 0.0}\"/>"));
  ASSERT_EQ(fracsim::testing::runTwoNodeDeck(dir, deck), 0);
  const auto sensors = readCsv(dir / "results" / "sensors.csv"); // time, fx fy m, u v psi
  const auto tracked = readCsv(dir / "results" / "tracked.csv");
  ASSERT_EQ(sensors.size(), 61u);
  ASSERT_EQ(tracked.size(), 61u);
  const double amplitude = fracsim::testing::kVelocity * period / (2.0 * kPi);
  double largest = 0.0;
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const double u = tracked[k][2];
    EXPECT_NEAR(sensors[k][1], -fracsim::testing::kStiffness * u,
                1e-9 * fracsim::testing::kStiffness * amplitude)
        << "step " << k;
    EXPECT_EQ(sensors[k][2], 0.0);
    EXPECT_NEAR(sensors[k][3], 0.0, 1e-9 * fracsim::testing::kStiffness * amplitude * 0.01);
    EXPECT_EQ(sensors[k][4], u); // the point at node 1's nucleus is node 1
    largest = std::max(largest, std::abs(sensors[k][1]));
  }
  EXPECT_GT(largest, 0.9 * fracsim::testing::kStiffness * amplitude);
}

INSTANTIATE_TEST_SUITE_P(Schemes, ReactionOscillatorTest,
                         ::testing::Values("Central Difference", "Newmark", "HHT-alpha",
                                           "Energy Decaying"),
                         [](const ::testing::TestParamInfo<const char*>& scheme) {
                           std::string out;
                           for (const char* c = scheme.param; *c != '\0'; ++c)
                             if (std::isalnum(static_cast<unsigned char>(*c)))
                               out += *c;
                           return out;
                         });

// (b) A chain of three cells 1 cm apart (File geometry), clamped at node 0 and pulled at node 2
// (held in v and psi) by u_2 = 4.4 um over 10 load steps; link 0-1 breaks at the strain 1e-4
// (its own threshold), at step 5 (strain 1.1e-4; 0.88e-4 at step 4); link 1-2 never does. Until the
// break both links stretch by u_2 / 2; after it, the gauge across the broken facet opens by all of
// u_2 and the other one closes back to 0; the Cracks sensor counts one link of facet 1 cm opened by
// u_2; the clamp's and the puller's reactions carry -k u_2 / 2 and k u_2 / 2, then nothing.
TEST(OpeningSensor, GrowsAcrossTheLinkThatBreaksAndNotElsewhere) {
  const fs::path dir = scratch("chain");
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    std::ofstream(dir / "nodes.csv") << "id,x,y,mass,inertia\n0,0,0,1,1e-4\n1,0.01,0,1,1e-4\n"
                                        "2,0.02,0,1,1e-4\n";
    std::ofstream(dir / "links.csv") << "i,j,width,eps_cr,psi_cr\n0,1,0.01,1e-4,1\n1,2,0.01,1,1\n";
  }
  const double pull = 4.4e-6, k = 3.0e10 * 0.01 * 0.1 / 0.01;
  std::ostringstream deck;
  deck.precision(17);
  deck << R"xml(<ParameterList name="fracsim">
  <ParameterList name="Geometry"><Parameter name="Type" type="string" value="File"/>
    <Parameter name="Thickness" type="double" value="0.1"/></ParameterList>
  <ParameterList name="Material"><Parameter name="Young's Modulus" type="double" value="3.0e10"/>
    <Parameter name="Shear Modulus" type="double" value="1.25e10"/></ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="clamp"><Parameter name="Node IDs" type="Array(int)" value="{0}"/>
      <Parameter name="Dofs" type="string" value="u v psi"/></ParameterList>
    <ParameterList name="guide"><Parameter name="Node IDs" type="Array(int)" value="{2}"/>
      <Parameter name="Dofs" type="string" value="v psi"/></ParameterList>
    <ParameterList name="puller"><Parameter name="Node IDs" type="Array(int)" value="{2}"/>
      <Parameter name="Dofs" type="string" value="u"/>
      <Parameter name="Displacement" type="double" value=")xml"
       << pull << R"xml("/>
      <ParameterList name="Time Function"><Parameter name="Type" type="string" value="Ramp"/>
        <Parameter name="Duration" type="double" value="1.0"/></ParameterList></ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator"><Parameter name="Type" type="string" value="Static"/>
    <Parameter name="Time Step" type="double" value="0.1"/>
    <Parameter name="Final Time" type="double" value="1.0"/>
    <ParameterList name="Static"><Parameter name="Load Steps" type="int" value="10"/></ParameterList>
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Directory" type="string" value="results"/>
    <Parameter name="Tracked Nodes" type="Array(int)" value="{1}"/>
    <ParameterList name="Sensors">
      <ParameterList name="broken gauge"><Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.004, 0.0, 0.006, 0.0}"/></ParameterList>
      <ParameterList name="whole gauge"><Parameter name="Type" type="string" value="Opening"/>
        <Parameter name="Points" type="Array(double)" value="{0.014, 0.0, 0.016, 0.0}"/></ParameterList>
      <ParameterList name="cracks"><Parameter name="Type" type="string" value="Cracks"/></ParameterList>
      <ParameterList name="clamp"><Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="clamp"/></ParameterList>
      <ParameterList name="puller"><Parameter name="Type" type="string" value="Reaction"/>
        <Parameter name="Condition" type="string" value="puller"/></ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>
)xml";
  ASSERT_EQ(fracsim::testing::runDeckChecked(dir, deck.str()), 0);
  // time, broken gauge du dv opening, whole gauge du dv opening, cracks broken length
  // max_opening, clamp fx fy m, puller fx fy m
  const auto rows = readCsv(dir / "results" / "sensors.csv");
  ASSERT_EQ(rows.size(), 11u);
  const double tolerance = 1e-6 * pull;
  for (std::size_t step = 0; step <= 10; ++step) {
    const auto& row = rows[step];
    ASSERT_EQ(row.size(), 16u);
    const double u2 = pull * static_cast<double>(step) / 10.0;
    const bool broken = step >= 5;
    const double across = broken ? u2 : 0.5 * u2, beside = broken ? 0.0 : 0.5 * u2;
    EXPECT_NEAR(row[1], across, tolerance) << "step " << step;
    EXPECT_NEAR(row[3], across, tolerance) << "step " << step;
    EXPECT_NEAR(row[4], beside, tolerance) << "step " << step;
    EXPECT_NEAR(row[6], beside, tolerance) << "step " << step;
    EXPECT_NEAR(row[2], 0.0, tolerance);
    EXPECT_NEAR(row[5], 0.0, tolerance);
    EXPECT_EQ(row[7], broken ? 1.0 : 0.0) << "step " << step;
    EXPECT_EQ(row[8], broken ? 0.01 : 0.0) << "step " << step;
    EXPECT_NEAR(row[9], broken ? u2 : 0.0, tolerance) << "step " << step;
    EXPECT_NEAR(row[10], -k * beside, 1e-6 * k * pull) << "step " << step;
    EXPECT_NEAR(row[11], 0.0, 1e-6 * k * pull) << "step " << step;
    EXPECT_NEAR(row[12], 0.0, 1e-6 * k * pull * 0.01) << "step " << step;
    EXPECT_NEAR(row[13], k * beside, 1e-6 * k * pull) << "step " << step;
    EXPECT_EQ(row[14], 0.0); // the puller holds u only: its fy and m are 0
    EXPECT_EQ(row[15], 0.0);
  }
}

// (c) A material point at the nucleus of a tracked node of tests/data/small_deck.xml (central
// differences, a spinning cell) moves as that node: the same numbers as tracked.csv.
TEST(DisplacementSensor, AtANucleusEqualsTheTrackedNode) {
  const Lattice lattice = smallDeckLattice();
  const fs::path dir = scratch("nucleus");
  std::ostringstream point;
  point.precision(17);
  point << "<Parameter name=\"Point\" type=\"Array(double)\" value=\"{" << lattice.nucleus[115].x
        << ", " << lattice.nucleus[115].y << "}\"/>";
  std::string deck = slurp(fs::path(FRACSIM_TEST_DATA) / "small_deck.xml");
  deck = withSensors(deck, sensor("spun", "Displacement", point.str()));
  ASSERT_EQ(fracsim::testing::runDeckChecked(dir, deck), 0);
  const auto sensors = readCsv(dir / "results" / "small" / "sensors.csv");
  std::vector<std::vector<double>> node;
  for (const auto& row : readCsv(dir / "results" / "small" / "tracked.csv"))
    if (row[1] == 115.0)
      node.push_back(row);
  ASSERT_EQ(sensors.size(), node.size());
  ASSERT_EQ(sensors.size(), 11u); // every Interval of 10 steps of 100
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    EXPECT_EQ(sensors[k][0], node[k][0]);
    EXPECT_EQ(sensors[k][1], node[k][2]);
    EXPECT_EQ(sensors[k][2], node[k][3]);
    EXPECT_EQ(sensors[k][3], node[k][4]);
  }
  EXPECT_GT(std::abs(sensors.back()[3]), 0.0); // it did spin
}

// (d) The reduced scabbing deck (central differences, fracture, contact) with a sensor of each
// type gives on 2 ranks the sensors.csv of 1 rank: the same numbers, the reactions (summed in
// another order) to round-off.
TEST(SensorsOnRanks, TwoRanksWriteTheSensorsOfOne) {
  int size = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::string deck = withSensors(
      slurp(fs::path(FRACSIM_SOURCE_DIR) / "tests" / "regression" / "scabbing.xml"),
      sensor("left", "Reaction",
             "<Parameter name=\"Condition\" type=\"string\" value=\"left support\"/>") +
          sensor("right", "Reaction",
                 "<Parameter name=\"Condition\" type=\"string\" value=\"right support\"/>") +
          sensor("bottom", "Displacement",
                 "<Parameter name=\"Point\" type=\"Array(double)\" value=\"{0.2, 0.001}\"/>") +
          sensor("cmod", "Opening",
                 "<Parameter name=\"Points\" type=\"Array(double)\" "
                 "value=\"{0.19, 0.001, 0.21, 0.001}\"/>") +
          sensor("cracks", "Cracks"));
  const fs::path dir = scratch("ranks");
  ASSERT_EQ(fracsim::testing::runDeckChecked(dir, deck), 0);
  if (rank != 0)
    return;
  // The same deck on rank 0 alone.
  const fs::path alone = dir / "alone";
  fs::create_directories(alone);
  std::ofstream(alone / "deck.xml") << deck;
  const auto cwd = fs::current_path();
  fs::current_path(alone);
  std::ostringstream log;
  const int status = fracsim::runDeck("deck.xml", MPI_COMM_SELF, log);
  fs::current_path(cwd);
  ASSERT_EQ(status, 0) << log.str();
  const fs::path file = fs::path("results") / "scabbing" / "sensors.csv";
  const auto one = readCsv(alone / file), many = readCsv(dir / file);
  ASSERT_EQ(one.size(), many.size());
  ASSERT_EQ(one.size(), 21u);
  double reaction = 0.0; // the largest reaction, the scale of their round-off
  for (const auto& row : one)
    for (int c = 1; c <= 6; ++c)
      reaction = std::max(reaction, std::abs(row[c]));
  EXPECT_GT(reaction, 0.0);
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k].size(), 16u);
    for (int c = 1; c <= 6; ++c)
      EXPECT_NEAR(many[k][c], one[k][c], 1e-12 * reaction) << "row " << k << " column " << c;
    for (int c = 7; c < 16; ++c)
      EXPECT_EQ(many[k][c], one[k][c]) << "row " << k << " column " << c << " on " << size;
  }
  EXPECT_GT(one.back()[13], 0.0); // links broke, and were counted
}
