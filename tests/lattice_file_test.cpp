// File geometry (docs/deck-reference.md): round trip, and each malformed file named with its line.

#include "fracsim/base/errors.hpp"
#include "fracsim/geometry/lattice_file.hpp"
#include "fracsim/geometry/tessellation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace fracsim;

namespace {

std::string scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "fracsim_lattice_file_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::ofstream(path) << text;
  return path;
}

const std::string kNodes = "id,x,y,mass,inertia\n0,0,0,1,0.1\n1,1,0,1,0.1\n2,2,0,1,0.1\n";
const std::string kLinks = "i,j,width\n0,1,0.1\n1,2,0.1\n";

/// The message of the InputError that reading these files throws ("" when none is thrown).
std::string errorOf(const std::string& nodes, const std::string& links) {
  try {
    readLatticeFiles(writeText("n.csv", nodes), writeText("l.csv", links));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(LatticeFile, RoundTripsAVoronoiLatticeExactly) {
  const Box box{0, 0, 0.02, 0.01};
  Lattice original = clippedVoronoi(randomNuclei(box, 0.001, 0.0005, 5), box);
  completeLattice(original, 0.1, 2400.0, false);
  original.criticalStrain.assign(original.numLinks(), 1.0e-4);
  original.criticalRotation.assign(original.numLinks(), 2.0e-3);
  writeLatticeFiles(original, scratch("rt_nodes.csv"), scratch("rt_links.csv"));
  Lattice copy = readLatticeFiles(scratch("rt_nodes.csv"), scratch("rt_links.csv"));
  completeLattice(copy, 0.1, 0.0, true);
  ASSERT_EQ(copy.numNodes(), original.numNodes());
  ASSERT_EQ(copy.numLinks(), original.numLinks());
  EXPECT_FALSE(copy.hasPolygons());
  for (int n = 0; n < copy.numNodes(); ++n) {
    EXPECT_EQ(copy.nucleus[n].x, original.nucleus[n].x);
    EXPECT_EQ(copy.nucleus[n].y, original.nucleus[n].y);
    EXPECT_EQ(copy.mass[n], original.mass[n]);
    EXPECT_EQ(copy.rotaryInertia[n], original.rotaryInertia[n]);
  }
  EXPECT_EQ(copy.linkNode1, original.linkNode1);
  EXPECT_EQ(copy.linkNode2, original.linkNode2);
  EXPECT_EQ(copy.facetLength, original.facetLength);
  for (int k = 0; k < copy.numLinks(); ++k) {
    EXPECT_EQ(copy.linkLength(k), original.linkLength(k));
    EXPECT_EQ(copy.linkSecondMoment(k), original.linkSecondMoment(k));
  }
  EXPECT_EQ(copy.criticalStrain, original.criticalStrain);
  EXPECT_EQ(copy.criticalRotation, original.criticalRotation);
}

TEST(LatticeFile, ReadsColumnsInAnyOrderWithCommentsAndBlankLines) {
  const std::string nodes = "# a chain\nmass,id,inertia,y,x\n\n1,1,0.1,0,1\n1,0,0.1,0,0\r\n";
  const Lattice lattice =
      readLatticeFiles(writeText("n2.csv", nodes), writeText("l2.csv", "j,i,width\n1,0,0.2\n"));
  ASSERT_EQ(lattice.numNodes(), 2);
  EXPECT_EQ(lattice.nucleus[1].x, 1.0);
  EXPECT_EQ(lattice.linkNode1[0], 0);
  EXPECT_EQ(lattice.linkNode2[0], 1);
  EXPECT_EQ(lattice.facetLength[0], 0.2);
}

TEST(LatticeFile, MissingColumnNamesFileAndLine) {
  const std::string message = errorOf("id,x,y,mass\n0,0,0,1\n", kLinks);
  EXPECT_NE(message.find("n.csv', line 1: missing column 'inertia'"), std::string::npos) << message;
}

TEST(LatticeFile, DanglingNodeIdNamesFileAndLine) {
  const std::string message = errorOf(kNodes, "i,j,width\n0,1,0.1\n1,3,0.1\n");
  EXPECT_NE(message.find("l.csv', line 3: node id 3 does not exist"), std::string::npos) << message;
}

TEST(LatticeFile, DuplicateLinkNamesFileAndLine) {
  const std::string message = errorOf(kNodes, "i,j,width\n0,1,0.1\n1,2,0.1\n1,0,0.1\n");
  EXPECT_NE(message.find("l.csv', line 4: duplicate link between nodes 1 and 0"), std::string::npos)
      << message;
}

TEST(LatticeFile, ZeroLengthLinkNamesFileAndLine) {
  const std::string coincident = kNodes + "3,1,0,1,0.1\n";
  std::string message = errorOf(coincident, "i,j,width\n1,3,0.1\n");
  EXPECT_NE(message.find("l.csv', line 2: zero-length link"), std::string::npos) << message;
  message = errorOf(kNodes, "i,j,width\n2,2,0.1\n");
  EXPECT_NE(message.find("l.csv', line 2: zero-length link"), std::string::npos) << message;
}

TEST(LatticeFile, OtherMalformedRowsNameFileAndLine) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"id,x,y,mass,inertia\n0,0,zero,1,0.1\n", kLinks}, "n.csv', line 2: column 'y'"},
      {{"id,x,y,mass,inertia\n0,0,0,1\n", kLinks}, "n.csv', line 2: expected 5 fields"},
      {{"id,x,y,mass,inertia\n0,0,0,-1,0.1\n", kLinks}, "n.csv', line 2: mass must be positive"},
      {{"id,x,y,mass,inertia\n0,0,0,1,0.1\n0,1,0,1,0.1\n", kLinks},
       "n.csv', line 3: node id 0 appears twice"},
      {{"id,x,y,mass,inertia\n0,0,0,1,0.1\n2,1,0,1,0.1\n", kLinks}, "id 1 is missing"},
      {{"", kLinks}, "n.csv', line 0: the file is empty"},
      {{kNodes, "i,j,width\n0,1,0\n"}, "l.csv', line 2: width must be positive"},
      {{kNodes, "i,j,width,eps_cr\n0,1,0.1,1e-4\n"}, "give both threshold columns"},
      {{kNodes, "i,j,width,colour\n0,1,0.1,red\n"}, "l.csv', line 1: unknown column 'colour'"},
      {{kNodes, "i,j,width\n0.5,1,0.1\n"}, "l.csv', line 2: column 'i': '0.5' is not an integer"},
  };
  for (const auto& [files, expected] : cases) {
    const std::string message = errorOf(files.first, files.second);
    EXPECT_NE(message.find(expected), std::string::npos)
        << "expected \"" << expected << "\" in \"" << message << "\"";
  }
  EXPECT_EQ(errorOf(kNodes, kLinks), "");
  try {
    readLatticeFiles(scratch("does_not_exist.csv"), scratch("l.csv"));
    FAIL() << "a missing file must throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open geometry file"), std::string::npos);
  }
}
