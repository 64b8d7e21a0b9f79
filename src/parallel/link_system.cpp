#include "fracsim/parallel/link_system.hpp"

#include "fracsim/compressed_rows.hpp"
#include "fracsim/io/run_times.hpp"
#include "fracsim/parallel/communicator.hpp"
#include "fracsim/parallel/contact_system.hpp"
#include "fracsim/parallel/dof_numbering.hpp"
#include "fracsim/parallel/gather.hpp"

#include "fracsim/physics/energy_consistent_link.hpp"
#include "fracsim/physics/fracture.hpp"
#include "fracsim/physics/reissner_link.hpp"

#include <Sacado.hpp>

#include <Teuchos_OrdinalTraits.hpp>

#include <algorithm>
#include <array>
#include <numeric>

namespace fracsim {

Teuchos::RCP<const Map> dofMap(const std::vector<int>& nodes,
                               const Teuchos::RCP<const Comm>& comm) {
  // When the ranks' nodes are consecutive blocks in rank order (always on one rank), the map is
  // Tpetra's contiguous one, which stores no list of ids and no global-to-local table (16 bytes
  // per dof otherwise).
  bool consecutive = true;
  for (std::size_t i = 1; i < nodes.size() && consecutive; ++i)
    consecutive = nodes[i] == nodes[i - 1] + 1;
  const MPI_Comm mpi = rawMpiComm(*comm);
  const long long before = sumOverLowerRanks(static_cast<long long>(nodes.size()), mpi);
  int blocks = consecutive && (nodes.empty() || nodes.front() == before) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &blocks, 1, MPI_INT, MPI_MIN, mpi);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  if (blocks == 1)
    return Teuchos::rcp(new Map(invalid, 3 * nodes.size(), 0, comm));
  std::vector<GlobalOrdinal> dofs;
  dofs.reserve(3 * nodes.size());
  for (int node : nodes)
    for (int d = 0; d < 3; ++d)
      dofs.push_back(3 * static_cast<GlobalOrdinal>(node) + d);
  return Teuchos::rcp(new Map(invalid, Teuchos::ArrayView<const GlobalOrdinal>(dofs), 0, comm));
}

LinkSystem::LinkSystem(const Lattice& lattice, const Material& material,
                       const std::vector<int>& owner, const Teuchos::RCP<const Comm>& comm)
    : lattice_(lattice), owner_(owner), comm_(comm) {
  const int rank = comm->getRank();
  const int numNodes = lattice.numNodes();
  for (int n = 0; n < numNodes; ++n)
    if (owner[n] == rank)
      ownedNodes_.push_back(n);
  numOwnedNodes_ = static_cast<int>(ownedNodes_.size());

  localIndex_.assign(static_cast<std::size_t>(numNodes), -1);
  auto& localIndex = localIndex_;
  for (int i = 0; i < numOwnedNodes_; ++i)
    localIndex[ownedNodes_[i]] = i;
  std::vector<int> ghosts;
  for (int k = 0; k < lattice.numLinks(); ++k) {
    const int a = lattice.linkNode1[k], b = lattice.linkNode2[k];
    if (owner[a] != rank && owner[b] != rank)
      continue;
    localLinks_.push_back(k);
    if (owner[a] == rank)
      ownedLinks_.push_back(k);
    for (int n : {a, b})
      if (owner[n] != rank)
        ghosts.push_back(n);
  }
  // Held for the whole run: no growth slack (up to half of each list).
  ownedNodes_.shrink_to_fit();
  localLinks_.shrink_to_fit();
  ownedLinks_.shrink_to_fit();
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  localNodes_ = ownedNodes_;
  localNodes_.insert(localNodes_.end(), ghosts.begin(), ghosts.end());
  for (std::size_t i = ownedNodes_.size(); i < localNodes_.size(); ++i)
    localIndex[localNodes_[i]] = static_cast<int>(i);

  ownedMap_ = dofMap(ownedNodes_, comm);
  buildOverlap();
  halfAngles_ = Kokkos::View<HalfAngle*, DeviceType>("node half angles", localNodes_.size());

  // Link data for the kernels: one record per link, read whole.
  const int numLocalLinks = static_cast<int>(localLinks_.size());
  linkNodes_ = Kokkos::View<LinkEnds*, DeviceType>("link nodes", numLocalLinks);
  Kokkos::View<LinkGeometry*, DeviceType> geometry("link geometry", numLocalLinks);
  linkState_ = Kokkos::View<unsigned char*, DeviceType>("link state", numLocalLinks);
  linkThreshold_ = Kokkos::View<LinkThresholds*, DeviceType>("link thresholds", numLocalLinks);
  // No failure until thresholds are set (1e100: its square and cube stay finite).
  Kokkos::deep_copy(linkThreshold_, LinkThresholds{1.0e100, 1.0e100});
  failureList_ = Kokkos::View<Failure*, DeviceType>("failing links", 64);
  failureCount_ = Kokkos::View<int, DeviceType>("failing link count");
  auto nodesHost = Kokkos::create_mirror_view(linkNodes_);
  auto geometryHost = Kokkos::create_mirror_view(geometry);
  auto stateHost = Kokkos::create_mirror_view(linkState_);
  const double E = material.youngsModulus, G = material.shearModulus;
  for (int i = 0; i < numLocalLinks; ++i) {
    const int k = localLinks_[i];
    nodesHost(i) = {localIndex[lattice.linkNode1[k]], localIndex[lattice.linkNode2[k]]};
    const double angle = lattice.linkOrientation(k);
    geometryHost(i) = {lattice.linkLength(k), std::cos(angle), std::sin(angle),
                       lattice.facetLength[k]};
    stateHost(i) = kIntact | (owner[lattice.linkNode1[k]] == rank ? kCountsEnergy : 0);
  }
  Kokkos::deep_copy(linkNodes_, nodesHost);
  Kokkos::deep_copy(geometry, geometryHost);
  // (G kappa) A, as the section has always been computed.
  linkSection_ = {geometry, E, G * material.shearCorrection, lattice.thickness};
  Kokkos::deep_copy(linkState_, stateHost);
  dofConstrained_ = Kokkos::View<char*, DeviceType>("dof constrained", 3 * localNodes_.size());
  ownedConstrainedDofs_ = Kokkos::View<int*, DeviceType>("owned constrained dofs", 0);

  double stiffness = 0.0;
  for (int k = 0; k < lattice.numLinks(); ++k)
    stiffness += E * lattice.linkArea(k) / lattice.linkLength(k);
  typicalStiffness_ =
      lattice.numLinks() > 0 ? stiffness / lattice.numLinks() : E * lattice.thickness;
}

LinkSystem::~LinkSystem() = default;

void LinkSystem::enableContact(const ContactParameters& parameters, bool linksCanBreak) {
  auto contact = std::make_unique<ContactSystem>(lattice_, parameters, owner_, ownedMap_,
                                                 linksCanBreak, typicalStiffness_);
  if (!contact->active()) {
    contact_.reset();
    return;
  }
  contact_ = std::move(contact);
}

void LinkSystem::commitContact() {
  if (contact_)
    contact_->commit();
}

double LinkSystem::contactEnergy() const {
  return contact_ ? contact_->energy() : 0.0;
}

double LinkSystem::contactPotential() const {
  return contact_ ? contact_->potential() : 0.0;
}

void LinkSystem::contactForce(const Vector& d, Vector& force) const {
  TimedScope timed(runTimes_, RunTimes::Contact);
  force.putScalar(0.0);
  if (contact_)
    contact_->addForce(d, force);
}

void LinkSystem::addContact(const Vector& d, Vector& force, CrsMatrix* tangent) const {
  if (!contact_)
    return;
  TimedScope timed(runTimes_, RunTimes::Contact);
  contact_->addForce(d, force);
  if (tangent)
    contact_->addTangent(*tangent);
}

void LinkSystem::buildGraph() const {
  // Each owned dof row couples to the dofs of its node, of its linked nodes and of the nodes it
  // touched by contact.
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(numOwnedNodes_));
  for (int i = 0; i < numOwnedNodes_; ++i)
    neighbours[i].push_back(i);
  const auto nodesHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linkNodes_);
  const int numLocalLinks = static_cast<int>(nodesHost.extent(0));
  std::vector<std::array<int, 2>> pairs;
  for (int i = 0; i < numLocalLinks; ++i)
    pairs.push_back({nodesHost(i).first, nodesHost(i).second});
  for (const auto& coupling : contactCouplings_)
    pairs.push_back({localIndex_[coupling[0]], localIndex_[coupling[1]]});
  for (const auto& pair : pairs) {
    const int a = pair[0], b = pair[1];
    if (a < numOwnedNodes_)
      neighbours[a].push_back(b);
    if (b < numOwnedNodes_)
      neighbours[b].push_back(a);
  }
  using LocalGraph = CrsGraph::local_graph_device_type;
  typename LocalGraph::row_map_type::non_const_type rowPointers("row pointers",
                                                                3 * numOwnedNodes_ + 1);
  auto rowPointersHost = Kokkos::create_mirror_view(rowPointers);
  std::size_t entries = 0;
  rowPointersHost(0) = 0;
  for (int i = 0; i < numOwnedNodes_; ++i) {
    auto& list = neighbours[i];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int d = 0; d < 3; ++d) {
      entries += 3 * list.size();
      rowPointersHost(3 * i + d + 1) = entries;
    }
  }
  typename LocalGraph::entries_type::non_const_type columns("columns", entries);
  auto columnsHost = Kokkos::create_mirror_view(columns);
  std::size_t next = 0;
  for (int i = 0; i < numOwnedNodes_; ++i)
    for (int d = 0; d < 3; ++d)
      for (int j : neighbours[i])
        for (int e = 0; e < 3; ++e)
          columnsHost(next++) = 3 * j + e;
  Kokkos::deep_copy(rowPointers, rowPointersHost);
  Kokkos::deep_copy(columns, columnsHost);
  auto graph = Teuchos::rcp(new CrsGraph(ownedMap_, overlapMap_, rowPointers, columns));
  graph->fillComplete(ownedMap_, ownedMap_);
  graph_ = graph;
}

bool LinkSystem::addContactCouplings() {
  if (!contact_)
    return false;
  const auto pairs = contact_->uncoupledPairs();
  int local = static_cast<int>(pairs.size()), global = 0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, 1, &local, &global);
  if (global == 0)
    return false;
  for (const auto& pair : pairs) {
    contactCouplings_.push_back(pair);
    contact_->markCoupled(pair[0], pair[1]);
    for (int node : pair)
      if (localIndex_[node] < 0) {
        localIndex_[node] = static_cast<int>(localNodes_.size());
        localNodes_.push_back(node); // appended: the links' local indices stay valid
      }
  }
  buildOverlap();
  halfAngles_ = Kokkos::View<HalfAngle*, DeviceType>("node half angles", localNodes_.size());
  dofConstrained_ = Kokkos::View<char*, DeviceType>("dof constrained", 3 * localNodes_.size());
  if (!constrainedFlags_.empty())
    setConstrainedDofs(constrainedFlags_, constrainedDiagonal_);
  graph_ = Teuchos::null; // built again, with the new couplings, when next needed
  tangentOffsetsValid_ = false;
  return true;
}

void LinkSystem::scatterOwned(const std::vector<double>& global, Vector& owned) const {
  const auto view = owned.getLocalViewHost(Tpetra::Access::OverwriteAll);
  for (std::size_t i = 0; i < ownedNodes_.size(); ++i)
    for (int k = 0; k < 3; ++k)
      view(3 * i + k, 0) = global[3 * static_cast<std::size_t>(ownedNodes_[i]) + k];
}

std::vector<double> LinkSystem::gatherGlobal(const Vector& owned) const {
  std::vector<double> global(3 * static_cast<std::size_t>(lattice_.numNodes()), 0.0);
  const auto view = owned.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t i = 0; i < ownedNodes_.size(); ++i)
    for (int k = 0; k < 3; ++k)
      global[3 * static_cast<std::size_t>(ownedNodes_[i]) + k] = view(3 * i + k, 0);
  // Every entry has one owner: the sum over ranks is the gather.
  MPI_Allreduce(MPI_IN_PLACE, global.data(), static_cast<int>(global.size()), MPI_DOUBLE, MPI_SUM,
                mpiComm());
  return global;
}

std::vector<double> LinkSystem::scatterOwnedRows(const std::vector<double>& global,
                                                 const std::vector<int>& rows) const {
  std::vector<double> values(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    values[i] = global[globalDofOfRow(ownedNodes_, rows[i])];
  return values;
}

std::vector<double> LinkSystem::gatherGlobalRows(const std::vector<int>& rows,
                                                 const std::vector<double>& values) const {
  std::vector<double> global(3 * static_cast<std::size_t>(lattice_.numNodes()), 0.0);
  for (std::size_t i = 0; i < rows.size(); ++i)
    global[globalDofOfRow(ownedNodes_, rows[i])] = values[i];
  MPI_Allreduce(MPI_IN_PLACE, global.data(), static_cast<int>(global.size()), MPI_DOUBLE, MPI_SUM,
                mpiComm());
  return global;
}

const CrsGraph* LinkSystem::jacobianGraph() const {
  if (graph_ == Teuchos::null)
    buildGraph();
  return graph_.get();
}

double LinkSystem::initialStiffnessGershgorinBound() const {
  // Per owned node: the sum of its links' diagonal 3x3 blocks, and per dof the sum of
  // |K_rc| / sqrt(m_r m_c) over the free dofs of the nodes linked to it (one link per pair, so
  // each off-diagonal entry of K0 is one link's). Each node sums its own links, in link order
  // (the order an accumulation over the links adds them in), from a list of its links: no
  // accumulator per node, which made this the peak of an explicit run (120 bytes per node).
  const int numOwned = numOwnedNodes_;
  const auto nodesHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linkNodes_);
  const int numLocalLinks = static_cast<int>(nodesHost.extent(0));
  // Row i of the incidence: 2 k + a for each link k whose end a is owned node i, in link order.
  const CompressedRows incidenceRows = compressedRows(numOwned, [&](const auto& add) {
    for (int k = 0; k < numLocalLinks; ++k)
      for (int a = 0; a < 2; ++a)
        if (nodesHost(k)[a] < numOwned)
          add(nodesHost(k)[a], 2 * k + a);
  });
  // On the device (the host arrays themselves where the device is the host: no second copy).
  using HostInts =
      Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
  const auto incidenceStart = Kokkos::create_mirror_view_and_copy(
      DeviceType::memory_space(), HostInts(incidenceRows.start.data(), incidenceRows.start.size()));
  const auto incidence = Kokkos::create_mirror_view_and_copy(
      DeviceType::memory_space(), HostInts(incidenceRows.value.data(), incidenceRows.value.size()));
  // The lumped mass (m, J) per local node.
  const std::size_t numLocal = localNodes_.size();
  Kokkos::View<double* [2], DeviceType> cellMass("lumped mass", numLocal);
  {
    auto massHost = Kokkos::create_mirror_view(cellMass);
    for (std::size_t i = 0; i < numLocal; ++i) {
      massHost(i, 0) = lattice_.mass[localNodes_[i]];
      massHost(i, 1) = lattice_.rotaryInertia[localNodes_[i]];
    }
    Kokkos::deep_copy(cellMass, massHost);
  }
  const auto nodes = linkNodes_;
  const auto sections = linkSection_;
  const auto constrained = dofConstrained_;
  double bound = 0.0;
  Kokkos::parallel_reduce(
      "initial stiffness Gershgorin bound", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned),
      KOKKOS_LAMBDA(const int node, double& largest) {
        auto mass = [&](int n, int dof) { return cellMass(n, dof == 2 ? 1 : 0); };
        double block[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        double coupling[3] = {0.0, 0.0, 0.0};
        for (int e = incidenceStart(node); e < incidenceStart(node + 1); ++e) {
          const int k = incidence(e) / 2, a = incidence(e) % 2;
          const int other = nodes(k)[1 - a];
          const double undeformed[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
          double force[6], stiffness[36];
          linkForceAndTangent(sections(k), undeformed, force, stiffness);
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c)
              block[3 * r + c] += stiffness[6 * (3 * a + r) + 3 * a + c];
            double sum = 0.0;
            for (int c = 0; c < 3; ++c)
              if (!constrained(3 * other + c))
                sum += Kokkos::Experimental::fabs(stiffness[6 * (3 * a + r) + 3 * (1 - a) + c]) /
                       Kokkos::Experimental::sqrt(mass(node, r) * mass(other, c));
            coupling[r] += sum;
          }
        }
        for (int r = 0; r < 3; ++r) {
          if (constrained(3 * node + r))
            continue;
          double sum = coupling[r];
          for (int c = 0; c < 3; ++c)
            if (!constrained(3 * node + c))
              sum += Kokkos::Experimental::fabs(block[3 * r + c]) /
                     Kokkos::Experimental::sqrt(mass(node, r) * mass(node, c));
          if (sum > largest)
            largest = sum;
        }
      },
      Kokkos::Max<double>(bound));
  double global = 0.0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_MAX, 1, &bound, &global);
  return global;
}

Teuchos::RCP<CrsMatrix> LinkSystem::createMatrix() const {
  if (graph_ == Teuchos::null)
    buildGraph();
  auto matrix = Teuchos::rcp(new CrsMatrix(graph_));
  matrix->fillComplete();
  return matrix;
}

void LinkSystem::setConstrainedDofs(const std::vector<char>& constrained, double diagonal) {
  constrainedFlags_ = constrained;
  constrainedDiagonal_ = diagonal;
  tangentOffsetsValid_ = false;
  auto host = Kokkos::create_mirror_view(dofConstrained_);
  for (std::size_t i = 0; i < localNodes_.size(); ++i)
    for (int d = 0; d < 3; ++d)
      host(3 * i + d) = constrained[globalDof(localNodes_[i], d)] ? 1 : 0;
  const std::vector<int> ownedRows = ownedConstrainedRows(constrained, ownedNodes_);
  Kokkos::deep_copy(dofConstrained_, host);
  if (contact_)
    contact_->setConstrainedDofs(constrained);
  ownedConstrainedDofs_ =
      Kokkos::View<int*, DeviceType>("owned constrained dofs", ownedRows.size());
  auto rowsHost = Kokkos::create_mirror_view(ownedConstrainedDofs_);
  for (std::size_t r = 0; r < ownedRows.size(); ++r)
    rowsHost(r) = ownedRows[r];
  Kokkos::deep_copy(ownedConstrainedDofs_, rowsHost);
}

void LinkSystem::setBrokenLinks(const std::vector<char>& broken) {
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linkState_);
  for (std::size_t i = 0; i < localLinks_.size(); ++i)
    host(i) = broken[localLinks_[i]] ? host(i) & ~kIntact : host(i) | kIntact;
  Kokkos::deep_copy(linkState_, host);
  if (contact_)
    contact_->setBrokenLinks(broken);
}

void LinkSystem::setThresholds(const std::vector<double>& criticalStrain,
                               const std::vector<double>& criticalRotation) {
  auto host = Kokkos::create_mirror_view(linkThreshold_);
  for (std::size_t i = 0; i < localLinks_.size(); ++i) {
    host(i) = {criticalStrain[localLinks_[i]], criticalRotation[localLinks_[i]]};
  }
  Kokkos::deep_copy(linkThreshold_, host);
}

void LinkSystem::buildOverlap() {
  long long ghosts = static_cast<long long>(localNodes_.size() - ownedNodes_.size());
  MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_LONG_LONG, MPI_SUM, mpiComm());
  if (ghosts == 0) {
    overlapMap_ = ownedMap_;
    importer_ = Teuchos::null;
  } else {
    overlapMap_ = dofMap(localNodes_, comm_);
    importer_ = Teuchos::rcp(new Import(ownedMap_, overlapMap_));
  }
  overlapDisplacement_ = Teuchos::null; // made again on first use
  overlapPrevious_ = Teuchos::null;
  ghostDisplacement_ = Teuchos::null;
  ghostImporter_ = Teuchos::null;
  overlapOther_ = Teuchos::null;
}

Vector LinkSystem::stateDisplacement() {
  if (importer_ == Teuchos::null)
    return Vector(ownedMap_);
  overlapDisplacement_ = Teuchos::rcp(new Vector(overlapMap_));
  const std::vector<int> ghosts(localNodes_.begin() + numOwnedNodes_, localNodes_.end());
  const auto ghostMap = dofMap(ghosts, comm_);
  ghostDisplacement_ =
      Teuchos::rcp(new Vector(*overlapDisplacement_, ghostMap, 3 * numOwnedNodes_));
  ghostImporter_ = Teuchos::rcp(new Import(ownedMap_, ghostMap));
  return Vector(*overlapDisplacement_, ownedMap_, 0);
}

namespace {

/// The dofs of a vector as one contiguous array.
auto dofValues(const Vector& v) {
  return Kokkos::subview(v.getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
}

} // namespace

LinkSystem::Gathered LinkSystem::gather(const Vector& d, Teuchos::RCP<Vector>& overlap) const {
  if (importer_ == Teuchos::null)
    return dofValues(d);
  Teuchos::RCP<Vector>* target = &overlap;
  if (ghostDisplacement_ != Teuchos::null && &overlap == &overlapDisplacement_) {
    // The state's displacement is the owned part of overlapDisplacement_: it needs its ghosts
    // only, and any other vector must not be imported over it.
    if (dofValues(d).data() == dofValues(*overlapDisplacement_).data()) {
      ghostDisplacement_->doImport(d, *ghostImporter_, Tpetra::INSERT);
      return dofValues(*overlapDisplacement_);
    }
    target = &overlapOther_;
  }
  if (*target == Teuchos::null)
    *target = Teuchos::rcp(new Vector(overlapMap_));
  (*target)->doImport(d, *importer_, Tpetra::INSERT);
  return dofValues(**target);
}

namespace {

/// The owned dofs of a force vector as one contiguous array, for the kernels to add to.
auto dofValuesToAdd(Vector& force) {
  return Kokkos::subview(force.getLocalViewDevice(Tpetra::Access::ReadWrite), Kokkos::ALL(), 0);
}

/// Reads a link's six dofs from the gathered dofs x.
template <class Dofs>
KOKKOS_INLINE_FUNCTION void gatherDofs(const LinkEnds& ends, const Dofs& x, double d[6]) {
  const int first = 3 * ends.first, second = 3 * ends.second;
  d[0] = x(first);
  d[1] = x(first + 1);
  d[2] = x(first + 2);
  d[3] = x(second);
  d[4] = x(second + 1);
  d[5] = x(second + 2);
}

/// Adds a link's six force components to the rows of its owned nodes.
template <class Force>
KOKKOS_INLINE_FUNCTION void scatterForce(const LinkEnds& ends, int numOwned, const double local[6],
                                         const Force& f) {
  for (int a = 0; a < 2; ++a) {
    const int node = ends[a];
    if (node >= numOwned)
      continue;
    for (int i = 0; i < 3; ++i)
      Kokkos::atomic_add(&f(3 * node + i), local[3 * a + i]);
  }
}

} // namespace

Kokkos::View<const HalfAngle*, DeviceType> LinkSystem::nodeHalfAngles(const Gathered& x) const {
  const auto halves = halfAngles_;
  Kokkos::parallel_for(
      "node half angles", Kokkos::RangePolicy<ExecutionSpace>(0, halves.extent(0)),
      KOKKOS_LAMBDA(const int i) { halves(i) = halfAngle(x(3 * i + 2)); });
  return halves;
}

MPI_Comm LinkSystem::mpiComm() const {
  return rawMpiComm(*comm_);
}

double LinkSystem::explicitLinkForces(const Vector& d, Vector& force, int* failing) const {
  const auto x = gather(d, overlapDisplacement_);
  force.putScalar(0.0);
  const auto nodes = linkNodes_;
  const auto sections = linkSection_;
  const auto states = linkState_;
  const auto thresholds = linkThreshold_;
  const int numOwned = numOwnedNodes_;
  const auto halves = nodeHalfAngles(x);
  const auto f = dofValuesToAdd(force);
  // Links that reach P >= 1 take a slot of failureList_; when there are more of them than
  // slots, the pass runs again with room for all (rare: a step breaks few links).
  const bool check = failing != nullptr;
  for (;;) {
    const auto list = failureList_;
    const auto count = failureCount_;
    const int capacity = static_cast<int>(list.extent(0));
    if (check)
      Kokkos::deep_copy(count, 0);
    double energy = 0.0;
    Kokkos::parallel_reduce(
        check ? "link forces and fracture criterion" : "link forces",
        Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
        KOKKOS_LAMBDA(const int k, double& sum) {
          const unsigned char state = states(k);
          if (!(state & kIntact))
            return;
          const LinkEnds ends = nodes(k);
          double dofs[6], local[6];
          gatherDofs(ends, x, dofs);
          LinkStrains strains;
          const double w = linkForce(sections(k), dofs, halves(ends.first), halves(ends.second),
                                     local, check ? &strains : nullptr);
          if (state & kCountsEnergy) {
            sum += w;
            if (check) {
              const LinkThresholds threshold = thresholds(k);
              if (fractureIndexMayReachOne(strains, dofs[2], dofs[5], threshold.strain,
                                           threshold.rotation)) {
                const double index =
                    fractureIndex(strains, dofs[2], dofs[5], threshold.strain, threshold.rotation);
                if (index >= 1.0) {
                  const int slot = Kokkos::atomic_fetch_add(&count(), 1);
                  if (slot < capacity)
                    list(slot) = {k, index, w};
                }
              }
            }
          }
          scatterForce(ends, numOwned, local, f);
        },
        energy);
    if (!check)
      return energy;
    Kokkos::deep_copy(*failing, count);
    if (*failing <= capacity)
      return energy;
    failureList_ = Kokkos::View<Failure*, DeviceType>("failing links", 2 * *failing);
    force.putScalar(0.0);
  }
}

double LinkSystem::internalForce(const Vector& d, Vector& force) const {
  TimedScope timed(runTimes_, RunTimes::Forces);
  const double energy = explicitLinkForces(d, force, nullptr);
  addContact(d, force, nullptr);
  double total = 0.0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 1, &energy, &total);
  return total;
}

double LinkSystem::internalForceCheckingFracture(const Vector& d, Vector& force,
                                                 int& failures) const {
  TimedScope timed(runTimes_, RunTimes::Forces);
  const double energy = linkForceCheckingFracture(d, force, failures);
  addContact(d, force, nullptr);
  return energy;
}

double LinkSystem::linkForceCheckingFracture(const Vector& d, Vector& force, int& failures) const {
  int found = 0;
  const double energy = explicitLinkForces(d, force, &found);
  const double sums[2] = {energy, static_cast<double>(found)}; // stored energy, failing links
  double total[2] = {0.0, 0.0};
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 2, sums, total);
  failures = static_cast<int>(total[1]);
  return total[0];
}

void LinkSystem::computeTangentOffsets(const CrsMatrix& tangent) const {
  // On the host, once: the graph is fixed, so are the positions of the link blocks.
  const auto K = tangent.getLocalMatrixHost();
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linkNodes_);
  const auto constrained =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dofConstrained_);
  auto offsets = Kokkos::View<int* [36], DeviceType>("tangent offsets", nodes.extent(0));
  auto offsetsHost = Kokkos::create_mirror_view(offsets);
  auto find = [&](int row, int column) {
    for (auto e = K.graph.row_map(row); e < K.graph.row_map(row + 1); ++e)
      if (K.graph.entries(e) == column)
        return static_cast<int>(e);
    throw std::logic_error("LinkSystem: a link entry is missing from the Jacobian graph");
  };
  for (std::size_t k = 0; k < nodes.extent(0); ++k)
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 3; ++i) {
        const int row = 3 * nodes(k)[a] + i;
        for (int b = 0; b < 2; ++b)
          for (int j = 0; j < 3; ++j) {
            const int column = 3 * nodes(k)[b] + j;
            const bool skip =
                nodes(k)[a] >= numOwnedNodes_ || constrained(row) || constrained(column);
            offsetsHost(k, 6 * (3 * a + i) + 3 * b + j) = skip ? -1 : find(row, column);
          }
      }
  Kokkos::deep_copy(offsets, offsetsHost);
  const auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ownedConstrainedDofs_);
  auto diagonal = Kokkos::View<int*, DeviceType>("diagonal offsets", rows.extent(0));
  auto diagonalHost = Kokkos::create_mirror_view(diagonal);
  for (std::size_t r = 0; r < rows.extent(0); ++r)
    diagonalHost(r) = find(rows(r), rows(r));
  Kokkos::deep_copy(diagonal, diagonalHost);
  auto ownedDiagonal = Kokkos::View<int*, DeviceType>("owned diagonal offsets", 3 * numOwnedNodes_);
  auto ownedDiagonalHost = Kokkos::create_mirror_view(ownedDiagonal);
  for (int row = 0; row < 3 * numOwnedNodes_; ++row)
    ownedDiagonalHost(row) = constrained(row) ? -1 : find(row, row);
  Kokkos::deep_copy(ownedDiagonal, ownedDiagonalHost);
  tangentOffset_ = offsets;
  diagonalOffset_ = diagonal;
  ownedDiagonalOffset_ = ownedDiagonal;
  tangentOffsetsValid_ = true;
}

double LinkSystem::internalForceAndTangent(const Vector& d, Vector& force,
                                           CrsMatrix& tangent) const {
  TimedScope timed(runTimes_, RunTimes::Forces);
  if (!tangentOffsetsValid_)
    computeTangentOffsets(tangent);
  const auto x = gather(d, overlapDisplacement_);
  force.putScalar(0.0);
  tangent.resumeFill();
  tangent.setAllToScalar(0.0);
  const auto nodes = linkNodes_;
  const auto sections = linkSection_;
  const auto states = linkState_;
  const auto offsets = tangentOffset_;
  const int numOwned = numOwnedNodes_;
  double energy = 0.0;
  {
    const auto f = dofValuesToAdd(force);
    const auto values = tangent.getLocalMatrixDevice().values;
    Kokkos::parallel_reduce(
        "link forces and tangents", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
        KOKKOS_LAMBDA(const int k, double& sum) {
          const unsigned char state = states(k);
          if (!(state & kIntact))
            return;
          double dofs[6], local[6], stiffness[36];
          gatherDofs(nodes(k), x, dofs);
          const double w = linkForceAndTangent(sections(k), dofs, local, stiffness);
          if (state & kCountsEnergy)
            sum += w;
          scatterForce(nodes(k), numOwned, local, f);
          for (int e = 0; e < 36; ++e)
            if (offsets(k, e) >= 0)
              Kokkos::atomic_add(&values(offsets(k, e)), stiffness[e]);
        },
        energy);
    const auto diagonalOffsets = diagonalOffset_;
    const double diagonal = constrainedDiagonal_;
    Kokkos::parallel_for(
        "constrained diagonal", Kokkos::RangePolicy<ExecutionSpace>(0, diagonalOffsets.extent(0)),
        KOKKOS_LAMBDA(const int r) { Kokkos::atomic_add(&values(diagonalOffsets(r)), diagonal); });
  }
  tangent.fillComplete();
  addContact(d, force, &tangent);
  double total = 0.0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 1, &energy, &total);
  return total;
}

void LinkSystem::stressAveragedForce(const Vector& dOld, const Vector& dNew, double alpha1,
                                     Vector& force, CrsMatrix* tangent) const {
  TimedScope timed(runTimes_, RunTimes::Forces);
  if (tangent && !tangentOffsetsValid_)
    computeTangentOffsets(*tangent);
  const auto x = gather(dNew, overlapDisplacement_);
  const auto xOld = gather(dOld, overlapPrevious_);
  force.putScalar(0.0);
  if (tangent) {
    tangent->resumeFill();
    tangent->setAllToScalar(0.0);
  }
  const auto nodes = linkNodes_;
  const auto sections = linkSection_;
  const auto states = linkState_;
  const auto offsets = tangentOffset_;
  const int numOwned = numOwnedNodes_;
  const bool withTangent = tangent != nullptr;
  {
    const auto f = dofValuesToAdd(force);
    decltype(tangent->getLocalMatrixDevice().values) values;
    if (withTangent)
      values = tangent->getLocalMatrixDevice().values;
    using Fad = Sacado::Fad::SFad<double, 6>;
    Kokkos::parallel_for(
        "stress-averaged link forces", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
        KOKKOS_LAMBDA(const int k) {
          if (!(states(k) & kIntact))
            return;
          double dofs[6], old[6];
          gatherDofs(nodes(k), x, dofs);
          gatherDofs(nodes(k), xOld, old);
          Fad dNewFad[6], local[6];
          for (int i = 0; i < 6; ++i)
            dNewFad[i] = Fad(6, i, dofs[i]);
          fracsim::stressAveragedForce(sections(k), old, dNewFad, alpha1, local);
          double forces[6];
          for (int i = 0; i < 6; ++i)
            forces[i] = local[i].val();
          scatterForce(nodes(k), numOwned, forces, f);
          if (!withTangent)
            return;
          for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
              if (offsets(k, 6 * i + j) >= 0)
                Kokkos::atomic_add(&values(offsets(k, 6 * i + j)), local[i].dx(j));
        });
    if (withTangent) {
      const auto diagonalOffsets = diagonalOffset_;
      const double diagonal = constrainedDiagonal_;
      Kokkos::parallel_for(
          "constrained diagonal", Kokkos::RangePolicy<ExecutionSpace>(0, diagonalOffsets.extent(0)),
          KOKKOS_LAMBDA(const int r) {
            Kokkos::atomic_add(&values(diagonalOffsets(r)), diagonal);
          });
    }
  }
  if (tangent)
    tangent->fillComplete();
  // Contact enters the energy-decaying step at the end point: for a convex penalty that
  // dissipates, never creates energy (the schemes book it as numerical dissipation).
  addContact(dNew, force, tangent);
}

std::vector<LinkSystem::Failure> LinkSystem::findFailures(const Vector& d) const {
  // The criterion lives in one kernel, the force pass; the implicit schemes that call this once
  // per converged step do not mind the forces it also computes.
  int failures = 0;
  if (scratchForce_ == Teuchos::null)
    scratchForce_ = Teuchos::rcp(new Vector(ownedMap_));
  linkForceCheckingFracture(d, *scratchForce_, failures);
  if (failures == 0)
    return {};
  return collectFailures();
}

std::vector<LinkSystem::Failure> LinkSystem::collectFailures() const {
  int found = 0;
  Kokkos::deep_copy(found, failureCount_);
  const auto list = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), failureList_);
  std::vector<double> local; // (link, index, energy) triples of this rank's failures
  for (int i = 0; i < found; ++i)
    local.insert(local.end(),
                 {static_cast<double>(localLinks_[list(i).link]), list(i).index, list(i).energy});
  const auto all = allGatherConcatenated(local, mpiComm());
  std::vector<Failure> failures;
  for (std::size_t i = 0; i + 2 < all.size(); i += 3)
    failures.push_back({static_cast<int>(all[i]), all[i + 1], all[i + 2]});
  std::sort(failures.begin(), failures.end(), [](const Failure& a, const Failure& b) {
    return a.index > b.index || (a.index == b.index && a.link < b.link);
  });
  return failures;
}

void LinkSystem::addToTangent(CrsMatrix& tangent, const Vector& diagonal, double factor,
                              const CrsMatrix* matrix) const {
  if (!tangentOffsetsValid_)
    computeTangentOffsets(tangent);
  tangent.resumeFill();
  {
    const auto values = tangent.getLocalMatrixDevice().values;
    const auto offsets = ownedDiagonalOffset_;
    const auto add = diagonal.getLocalViewDevice(Tpetra::Access::ReadOnly);
    Kokkos::parallel_for(
        "add diagonal", Kokkos::RangePolicy<ExecutionSpace>(0, offsets.extent(0)),
        KOKKOS_LAMBDA(const int row) {
          if (offsets(row) >= 0)
            values(offsets(row)) += add(row, 0);
        });
    if (matrix != nullptr && factor != 0.0 &&
        matrix->getCrsGraph().get() != tangent.getCrsGraph().get()) {
      // A matrix built before contact grew the graph: add it row by row.
      const auto& rows = *ownedMap_;
      Teuchos::Array<GlobalOrdinal> columns(matrix->getNodeMaxNumRowEntries());
      Teuchos::Array<double> rowValues(columns.size());
      for (LocalOrdinal row = 0; row < static_cast<LocalOrdinal>(rows.getNodeNumElements());
           ++row) {
        std::size_t count = 0;
        const GlobalOrdinal global = rows.getGlobalElement(row);
        matrix->getGlobalRowCopy(global, columns(), rowValues(), count);
        for (std::size_t e = 0; e < count; ++e)
          rowValues[e] *= factor;
        tangent.sumIntoGlobalValues(global, columns(0, count), rowValues(0, count));
      }
    } else if (matrix != nullptr && factor != 0.0) {
      const auto source = matrix->getLocalMatrixDevice().values;
      Kokkos::parallel_for(
          "add matrix", Kokkos::RangePolicy<ExecutionSpace>(0, values.extent(0)),
          KOKKOS_LAMBDA(const int e) { values(e) += factor * source(e); });
    }
  }
  tangent.fillComplete();
}

double LinkSystem::stressAveragedDissipation(const Vector& dOld, const Vector& dNew,
                                             double alpha1) const {
  const auto x = gather(dNew, overlapDisplacement_);
  const auto xOld = gather(dOld, overlapPrevious_);
  const auto nodes = linkNodes_;
  const auto sections = linkSection_;
  const auto states = linkState_;
  double dissipation = 0.0;
  {
    Kokkos::parallel_reduce(
        "stress-averaged dissipation", Kokkos::RangePolicy<ExecutionSpace>(0, nodes.extent(0)),
        KOKKOS_LAMBDA(const int k, double& sum) {
          if (states(k) != (kIntact | kCountsEnergy))
            return;
          double dofs[6], old[6];
          gatherDofs(nodes(k), x, dofs);
          gatherDofs(nodes(k), xOld, old);
          sum += fracsim::stressAveragedDissipation(sections(k), old, dofs, alpha1);
        },
        dissipation);
  }
  double total = 0.0;
  Teuchos::reduceAll(*comm_, Teuchos::REDUCE_SUM, 1, &dissipation, &total);
  return total;
}

} // namespace fracsim
