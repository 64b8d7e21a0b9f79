// Checkpoint integrity: the FNV-1a hash against its published test vectors, a checkpoint that
// reads back with its deck fingerprint, a flipped byte refused naming its dataset, and deck
// fingerprints that see every digit of a state-defining parameter but not their order, the
// defaults written out, or Output.

#include "fracsim/base/errors.hpp"
#include "fracsim/base/fnv1a.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/deck_fingerprint.hpp"
#include "test_support.hpp"

#include <Teuchos_ParameterList.hpp>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdio>
#include <string>

namespace {

using fracsim::Checkpoint;
using fracsim::Fnv1a;

std::uint64_t fnv(const std::string& text) {
  Fnv1a hash;
  hash.addText(text);
  return hash.value();
}

Checkpoint smallCheckpoint() {
  Checkpoint c;
  c.step = 7;
  c.steps = 10;
  c.time = 7e-6;
  c.dt = 1e-6;
  c.numNodes = 2;
  c.numLinks = 1;
  c.displacement = {1e-3, 2e-3, 3e-3, 4e-3, 5e-3, 6e-3};
  c.halfVelocity = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0};
  c.external = std::vector<double>(6, 0.5);
  c.reaction = std::vector<double>(6, -0.5);
  c.linkBroken = {1};
  c.breakTime = {3e-6};
  c.fractureEnergy = 0.25;
  c.deckFingerprint = {{"Geometry", 11}, {"Material", 22}};
  return c;
}

/// Flips the lowest bit of the first byte of `dataset`'s values in the file at `path`.
void flipFirstByte(const std::string& path, const char* dataset) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(file, dataset, H5P_DEFAULT);
  const haddr_t offset = H5Dget_offset(set);
  H5Dclose(set);
  H5Fclose(file);
  ASSERT_NE(offset, HADDR_UNDEF);
  std::FILE* raw = std::fopen(path.c_str(), "r+b");
  ASSERT_NE(raw, nullptr);
  std::fseek(raw, static_cast<long>(offset), SEEK_SET);
  const int byte = std::fgetc(raw);
  std::fseek(raw, static_cast<long>(offset), SEEK_SET);
  std::fputc(byte ^ 1, raw);
  std::fclose(raw);
}

Teuchos::ParameterList deck() {
  Teuchos::ParameterList d("fracsim");
  d.sublist("Geometry").set("Type", std::string("Voronoi"));
  d.sublist("Geometry").set("Thickness", 0.1);
  d.sublist("Material").set("Young's Modulus", 3.0e10);
  d.sublist("Material").set("Shear Modulus", 1.25e10);
  d.sublist("Loads").sublist("pull").set("Total Force",
                                         Teuchos::Array<double>(Teuchos::tuple(1.0e3, 0.0, 0.0)));
  d.sublist("Output").set("Interval", 10);
  return d;
}

} // namespace

TEST(Fnv1a, MatchesThePublishedTestVectors) {
  // Landon Curt Noll's FNV test suite (test_fnv.c, FNV-1a 64-bit).
  EXPECT_EQ(fnv(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv("foobar"), 0x85944171f73967e8ULL);
  // A number is hashed as its little-endian bytes: 1.0 is 0x3ff0000000000000.
  const double one = 1.0;
  Fnv1a number;
  number.addValues(&one, 1);
  EXPECT_EQ(number.value(), fnv(std::string("\0\0\0\0\0\0\xf0\x3f", 8)));
}

TEST(Checkpoint, ReadsBackWithItsDeckFingerprint) {
  const auto path = (fracsim::testing::scratch("checkpoint", "round_trip") / "c.h5").string();
  const Checkpoint written = smallCheckpoint();
  fracsim::writeCheckpoint(path, written);
  const Checkpoint read = fracsim::readCheckpoint(path);
  EXPECT_EQ(read.step, 7);
  EXPECT_EQ(read.displacement, written.displacement);
  EXPECT_EQ(read.linkBroken, written.linkBroken);
  EXPECT_EQ(read.breakTime, written.breakTime);
  EXPECT_EQ(read.deckFingerprint, written.deckFingerprint);
}

TEST(Checkpoint, AFlippedByteIsRefusedNamingItsDataset) {
  for (const char* dataset : {"displacement", "link_broken", "step", "deck_fingerprints"}) {
    const auto path = (fracsim::testing::scratch("checkpoint", "flipped") / "c.h5").string();
    fracsim::writeCheckpoint(path, smallCheckpoint());
    flipFirstByte(path, dataset);
    try {
      fracsim::readCheckpoint(path);
      ADD_FAILURE() << "a flipped byte in " << dataset << " was read";
    } catch (const fracsim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("damaged: ") + dataset +
                                           " does not match the checksum"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(DeckFingerprint, SeesEveryDigitButNotOrderOrOutput) {
  const auto reference = fracsim::deckFingerprint(deck());
  ASSERT_EQ(reference.size(), 8U); // the lists that define the state, absent ones too
  EXPECT_TRUE(fracsim::differingLists(reference, fracsim::deckFingerprint(deck())).empty());

  Teuchos::ParameterList reordered("fracsim");
  reordered.sublist("Material").set("Shear Modulus", 1.25e10);
  reordered.sublist("Material").set("Young's Modulus", 3.0e10);
  reordered.sublist("Loads") = deck().sublist("Loads");
  reordered.sublist("Geometry") = deck().sublist("Geometry");
  reordered.sublist("Output").set("Interval", 500); // outputs may change in a restart
  EXPECT_TRUE(fracsim::differingLists(reference, fracsim::deckFingerprint(reordered)).empty());

  auto stiffer = deck();
  stiffer.sublist("Material").set("Young's Modulus", 3.0000000000000004e10); // the next double
  EXPECT_EQ(fracsim::differingLists(reference, fracsim::deckFingerprint(stiffer)),
            std::vector<std::string>{"Material"});
  auto pulled = deck();
  pulled.sublist("Loads").sublist("pull").set(
      "Total Force", Teuchos::Array<double>(Teuchos::tuple(1.0000001e3, 0.0, 0.0)));
  pulled.sublist("Geometry").set("Thickness", 0.12);
  EXPECT_EQ(fracsim::differingLists(reference, fracsim::deckFingerprint(pulled)),
            (std::vector<std::string>{"Geometry", "Loads"}));
}
