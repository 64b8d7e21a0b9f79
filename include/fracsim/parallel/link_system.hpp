#pragma once
// The lattice's links distributed over MPI ranks (issue 3): dof maps (3 dofs per node, global dof
// 3 * node + {0: u, 1: v, 2: psi}), the Jacobian graph built once, and the Kokkos kernels that
// evaluate internal forces and consistent tangents.
//
// A rank owns the nodes the partition gives it and computes every link that touches one of them
// (links across the cut are computed on both sides), summing only into its own rows: assembly
// needs no communication beyond importing the ghost displacements, and each row sums its links
// in global link order, so results do not depend on the number of ranks.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/parallel/tpetra_types.hpp"
#include "fracsim/physics/contact.hpp"
#include "fracsim/geometry/link_section.hpp"
#include "fracsim/physics/material.hpp"
#include "fracsim/physics/reissner_link.hpp"

#include <Kokkos_Core.hpp>
#include <mpi.h>

#include <array>
#include <memory>
#include <vector>

namespace fracsim {

/// The map of the dofs 3 n, 3 n + 1, 3 n + 2 of each node n of `nodes`, in that order (nodes
/// may be listed on several ranks: an overlapping map).
Teuchos::RCP<const Map> dofMap(const std::vector<int>& nodes, const Teuchos::RCP<const Comm>& comm);

class ContactSystem;
class RunTimes;

/// The local indices of a link's two nodes.
struct LinkEnds {
  int first = 0;
  int second = 0;
  /// Node a (0 or 1) of the link.
  KOKKOS_INLINE_FUNCTION int operator[](int a) const { return a == 0 ? first : second; }
};

/// The fracture thresholds of one link.
struct LinkThresholds {
  double strain = 0.0;   ///< eps_cr [-]
  double rotation = 0.0; ///< psi_cr [rad]
};

/// What a link keeps for the kernels: its reference geometry and facet. Its stiffnesses follow
/// from the facet and the one material (LinkSections), so they are not stored: 16 bytes per
/// link of every run.
struct LinkGeometry {
  double length = 0.0; ///< reference length l [m]
  double axisX = 1.0;  ///< e_x of the unit reference axis
  double axisY = 0.0;  ///< e_y
  double facet = 0.0;  ///< shared facet length h [m]
};

/// The sections of the local links as the physics takes them, made from their stored geometry
/// when a kernel asks, by the lattice's own section formulas (so bit for bit its values).
struct LinkSections {
  Kokkos::View<const LinkGeometry*, DeviceType> geometry;
  double youngsModulus = 0.0; ///< E [Pa]
  double shearModulus = 0.0;  ///< G kappa [Pa]
  double thickness = 0.0;     ///< t [m]

  /// The section of local link k.
  KOKKOS_INLINE_FUNCTION LinkSection operator()(int k) const {
    const LinkGeometry g = geometry(k);
    const double area = sectionArea(g.facet, thickness);
    const double secondMoment = sectionSecondMoment(g.facet, thickness);
    return {g.length,
            g.axisX,
            g.axisY,
            youngsModulus * area,
            shearModulus * area,
            youngsModulus * secondMoment};
  }
};

/// Distributed links of one lattice and the kernels over them, and the contact between cells
/// they do not link (parallel/contact_system.hpp), which every force below includes once
/// enableContact() has been called.
class LinkSystem {
public:
  /// Builds maps, ghosting and the graph; `owner` gives the rank of every node (the same on all
  /// ranks of `comm`).
  LinkSystem(const Lattice& lattice, const Material& material, const std::vector<int>& owner,
             const Teuchos::RCP<const Comm>& comm);
  ~LinkSystem();

  /// Adds the contact of unlinked cells to every internal force and tangent from now on (no
  /// effect when the list disables it or the cells have no polygons); `linksCanBreak` when
  /// fracture is on.
  void enableContact(const ContactParameters& parameters, bool linksCanBreak);
  /// Charges the forces and the contact to `times` from now on (null: not timed).
  void setRunTimes(RunTimes* times) { runTimes_ = times; }
  /// The RunTimes of the run, or null.
  RunTimes* runTimes() const { return runTimes_; }
  /// The contact, or null when it is off.
  const ContactSystem* contact() const { return contact_.get(); }
  ContactSystem* contact() { return contact_.get(); }
  /// Accepts the contact's friction state at the last force evaluation: schemes call it once
  /// per step, after evaluating the forces at the accepted state.
  void commitContact();
  /// The contact column of energy.csv at the last commit [J]: penalty and friction-spring
  /// energy plus the slip dissipation so far.
  double contactEnergy() const;
  /// The contact potential (penalty and friction springs) at the last force evaluation [J].
  double contactPotential() const;
  /// Adds to the Jacobian graph the unlinked pairs that touched in the last force evaluation
  /// and had no entries (collective); returns whether the graph grew. Matrices created before
  /// keep the old graph: a solve that did not converge should then start again.
  bool addContactCouplings();
  /// Contact forces alone at d (owned dofs, zero when contact is off) (collective).
  void contactForce(const Vector& d, Vector& force) const;

  /// Owned dofs, node by node in ownedNodes() order: the space of displacements and residuals.
  const Teuchos::RCP<const Map>& ownedMap() const { return ownedMap_; }
  /// Owned then ghost dofs: what the kernels read.
  const Teuchos::RCP<const Map>& overlapMap() const { return overlapMap_; }
  /// Global ids of the owned nodes, sorted.
  const std::vector<int>& ownedNodes() const { return ownedNodes_; }
  /// Global ids of the links this rank computes (those touching an owned node), sorted.
  const std::vector<int>& localLinks() const { return localLinks_; }
  /// Global ids of the links whose first node is owned: each link belongs to exactly one rank.
  const std::vector<int>& ownedLinks() const { return ownedLinks_; }
  /// The communicator.
  const Teuchos::RCP<const Comm>& comm() const { return comm_; }
  /// The MPI communicator under comm().
  MPI_Comm mpiComm() const;

  /// A vector of the owned dofs for the displacement of a run's state: on several ranks it is the
  /// owned part of the overlap vector the kernels read, so that gathering it imports the ghosts
  /// only instead of copying every owned dof first (one rank needs no overlap at all). Other
  /// vectors, and this one after contact has added ghosts, are gathered whole.
  Vector stateDisplacement();

  /// The owned entries of a per-global-dof array (3 per node), into `owned`.
  void scatterOwned(const std::vector<double>& global, Vector& owned) const;
  /// The whole of an owned vector, 3 values per global node, on every rank (collective).
  std::vector<double> gatherGlobal(const Vector& owned) const;
  /// scatterOwned for a vector kept only at some owned `rows`: their entries, in that order.
  std::vector<double> scatterOwnedRows(const std::vector<double>& global,
                                       const std::vector<int>& rows) const;
  /// gatherGlobal for a vector that is `values` at the owned `rows` and 0 elsewhere.
  std::vector<double> gatherGlobalRows(const std::vector<int>& rows,
                                       const std::vector<double>& values) const;

  /// A new matrix on the fixed Jacobian graph (owned rows, overlap columns); the graph is built
  /// on the first call (explicit runs never need it).
  Teuchos::RCP<CrsMatrix> createMatrix() const;
  /// The Jacobian graph now: a matrix made before on another graph must be made again.
  const CrsGraph* jacobianGraph() const;
  /// The Gershgorin bound of omega_max^2, the largest row sum of |K0_ij| / sqrt(m_i m_j) over
  /// the free dofs (constrained ones as setConstrainedDofs marked them), with K0 the tangent of
  /// the undeformed lattice and the lumped masses (m, m, J), computed link by link without
  /// assembling K0 (collective) [1/s^2].
  double initialStiffnessGershgorinBound() const;

  /// Marks dofs whose value is prescribed (`constrained` has one flag per global dof): the
  /// tangent gets zero rows and columns there and `diagonal` on the diagonal, which keeps it
  /// symmetric.
  void setConstrainedDofs(const std::vector<char>& constrained, double diagonal);

  /// Marks broken links (one flag per global link): they carry no force and no stiffness.
  void setBrokenLinks(const std::vector<char>& broken);

  /// Sets the fracture thresholds eps_cr and psi_cr of every link (per global link).
  void setThresholds(const std::vector<double>& criticalStrain,
                     const std::vector<double>& criticalRotation);

  /// An intact link whose fracture index reached 1 in the state d.
  struct Failure {
    int link = 0;        ///< global id
    double index = 0.0;  ///< P_ij >= 1
    double energy = 0.0; ///< stored energy W at d [J]
  };

  /// Every intact link with P_ij >= 1 at d, most critical first (ties by id), the same list on
  /// every rank (collective).
  std::vector<Failure> findFailures(const Vector& d) const;

  /// internalForce() and, in the same pass over the links, the fracture criterion: returns the
  /// stored energy and sets `failures` to the number of intact links with P_ij >= 1 over all
  /// ranks, which collectFailures() then lists (collective).
  double internalForceCheckingFracture(const Vector& d, Vector& force, int& failures) const;

  /// The failures of the last findFailures() or internalForceCheckingFracture(), most critical
  /// first, the same list on every rank (collective).
  std::vector<Failure> collectFailures() const;

  /// Internal force on the owned dofs for the owned displacement `d`; returns the stored energy
  /// of all intact links (collective).
  double internalForce(const Vector& d, Vector& force) const;

  /// Internal force and consistent tangent (values refilled on the fixed graph; `tangent` must
  /// come from createMatrix()); returns the stored energy (collective).
  double internalForceAndTangent(const Vector& d, Vector& force, CrsMatrix& tangent) const;

  /// The stress-averaged algorithmic force of the energy-decaying scheme for the step
  /// dOld -> dNew (physics/energy_consistent_link.hpp) on the owned dofs and, when `tangent` is
  /// not null, its exact Jacobian with respect to dNew (forward-mode Sacado; not symmetric).
  void stressAveragedForce(const Vector& dOld, const Vector& dNew, double alpha1, Vector& force,
                           CrsMatrix* tangent) const;

  /// Sum over the links of alpha1 l deps' D deps for the step dOld -> dNew: what the
  /// stress-averaged force dissipates [J] (collective).
  double stressAveragedDissipation(const Vector& dOld, const Vector& dNew, double alpha1) const;

  /// Adds `diagonal` (per owned dof; skipped at constrained dofs) and `factor` times `matrix`
  /// (on the same graph, e.g. K0) to a tangent built by this system.
  void addToTangent(CrsMatrix& tangent, const Vector& diagonal, double factor,
                    const CrsMatrix* matrix) const;

  /// The mean axial stiffness EA/l of the links [N/m]: a well-scaled diagonal for constrained
  /// dofs.
  double typicalStiffness() const { return typicalStiffness_; }

private:
  /// The owned and ghost dofs of `d` as one array for the kernels: d's own values when no
  /// rank has ghosts (one rank: no copy and no overlap vector), else d with its ghosts imported
  /// into `overlap` (made on first use). Valid while d and `overlap` are unchanged.
  using Gathered = Kokkos::View<const double*, Kokkos::LayoutLeft, DeviceType>;
  Gathered gather(const Vector& d, Teuchos::RCP<Vector>& overlap) const;
  /// Sets the overlap map and the importer from localNodes_ (collective): none when no rank
  /// has ghosts.
  void buildOverlap();

  /// (Re)builds the Jacobian graph from the local links and the contact couplings.
  void buildGraph() const;
  /// The link forces and the fracture criterion of internalForceCheckingFracture(), without
  /// contact.
  double linkForceCheckingFracture(const Vector& d, Vector& force, int& failures) const;
  /// Adds the contact forces at d to `force`, and their stiffness to `tangent` when not null.
  void addContact(const Vector& d, Vector& force, CrsMatrix* tangent) const;

  /// Computes, once, where each link's 6 x 6 block goes in the matrix values (-1 for the
  /// entries of rows not owned here and of constrained rows or columns).
  void computeTangentOffsets(const CrsMatrix& tangent) const;

  static constexpr unsigned char kIntact = 1;       ///< linkState_ bit: the link carries force
  static constexpr unsigned char kCountsEnergy = 2; ///< linkState_ bit: this rank owns the link

  const Lattice& lattice_;
  std::vector<int> owner_;
  RunTimes* runTimes_ = nullptr;
  std::unique_ptr<ContactSystem> contact_;
  std::vector<std::array<int, 2>> contactCouplings_; ///< global node pairs added to the graph
  std::vector<int> localIndex_;                      ///< per global node, -1 when not local
  std::vector<char> constrainedFlags_;               ///< per global dof
  Teuchos::RCP<const Comm> comm_;
  Teuchos::RCP<const Map> ownedMap_, overlapMap_;
  Teuchos::RCP<const Import> importer_;
  mutable Teuchos::RCP<const CrsGraph> graph_;       ///< built on first use (buildGraph)
  mutable Teuchos::RCP<Vector> overlapDisplacement_; ///< see gather()
  /// With stateDisplacement(): the ghost rows of overlapDisplacement_, and their import.
  Teuchos::RCP<Vector> ghostDisplacement_;
  Teuchos::RCP<const Import> ghostImporter_;
  /// gather()'s overlap for the other vectors then (made on first use: implicit schemes only).
  mutable Teuchos::RCP<Vector> overlapOther_;
  mutable Teuchos::RCP<Vector> overlapPrevious_; ///< the stress-averaged forces' d_n
  mutable Teuchos::RCP<Vector> scratchForce_;    ///< findFailures' unused forces, made on first use
  std::vector<int> ownedNodes_, localNodes_, localLinks_, ownedLinks_;
  int numOwnedNodes_ = 0;
  double typicalStiffness_ = 0.0;

  Kokkos::View<LinkEnds*, DeviceType> linkNodes_; ///< local node indices per link
  LinkSections linkSection_; ///< reference geometry and stiffness per local link
  Kokkos::View<unsigned char*, DeviceType> linkState_;      ///< kIntact | kCountsEnergy bits
  Kokkos::View<LinkThresholds*, DeviceType> linkThreshold_; ///< eps_cr, psi_cr per link
  Kokkos::View<char*, DeviceType> dofConstrained_;          ///< 1 per constrained overlap dof
  Kokkos::View<int*, DeviceType> ownedConstrainedDofs_; ///< local rows of constrained owned dofs
  double constrainedDiagonal_ = 1.0;
  /// Per local link, the value offsets of its 6 x 6 block (row-major); built on the first
  /// tangent assembly so that explicit runs never pay its memory.
  mutable Kokkos::View<int* [36], DeviceType> tangentOffset_;
  mutable Kokkos::View<int*, DeviceType> diagonalOffset_; ///< of each constrained owned dof
  mutable Kokkos::View<int*, DeviceType>
      ownedDiagonalOffset_; ///< of every owned dof, -1 when constrained
  mutable bool tangentOffsetsValid_ = false;
  /// The failing links of the last fracture-checking force pass (local link index in `link`),
  /// in the order the kernel found them, and how many there were (may exceed the capacity: the
  /// pass is then run again with room for all).
  mutable Kokkos::View<Failure*, DeviceType> failureList_;
  mutable Kokkos::View<int, DeviceType> failureCount_;
  /// cos(psi/2) - 1 and sin(psi/2) per local node, refreshed by every force evaluation.
  Kokkos::View<HalfAngle*, DeviceType> halfAngles_;
  /// Fills halfAngles_ from gathered (owned and ghost) displacements and returns it.
  Kokkos::View<const HalfAngle*, DeviceType> nodeHalfAngles(const Gathered& x) const;
  /// The explicit force pass of internalForce() and internalForceCheckingFracture() over the
  /// links (no contact); returns this rank's share of the stored energy and, when `failing` is
  /// not null, checks fracture: fills failureList_ and sets *failing to this rank's count.
  double explicitLinkForces(const Vector& d, Vector& force, int* failing) const;
};

} // namespace fracsim
