#include "fracsim/io/field_writer.hpp"

#include "fracsim/input_error.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

namespace fracsim {

namespace {

template <class T> hid_t hdf5Type();
template <> hid_t hdf5Type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <> hid_t hdf5Type<long long>() {
  return H5T_NATIVE_LLONG;
}
template <> hid_t hdf5Type<int>() {
  return H5T_NATIVE_INT;
}

/// Checks an HDF5 return value.
hid_t checked(hid_t id, const char* what) {
  if (id < 0)
    throw std::runtime_error(std::string("HDF5 failed to ") + what);
  return id;
}

/// The offset of this rank's block and the global count, from the local counts.
std::pair<long long, long long> blockOf(MPI_Comm comm, long long local) {
  long long offset = 0, total = 0;
  MPI_Exscan(&local, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0)
    offset = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return {offset, total};
}

/// A rank's rows [offset, offset + rows) of a dataset of `total` rows and `columns` columns.
struct Block {
  long long offset = 0;
  long long rows = 0;
  long long total = 0;
};

/// Writes a rank's rows of a new dataset, collectively.
template <class T>
void writeRows(hid_t group, const std::string& name, const std::vector<T>& data, int columns,
               const Block& block) {
  const hsize_t fileDims[2] = {static_cast<hsize_t>(block.total), static_cast<hsize_t>(columns)};
  const int rank = columns > 1 ? 2 : 1;
  const hid_t fileSpace = checked(H5Screate_simple(rank, fileDims, nullptr), "create a dataspace");
  const hid_t dataset = checked(H5Dcreate2(group, name.c_str(), hdf5Type<T>(), fileSpace,
                                           H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                "create a dataset");
  const hsize_t start[2] = {static_cast<hsize_t>(block.offset), 0};
  const hsize_t count[2] = {static_cast<hsize_t>(block.rows), static_cast<hsize_t>(columns)};
  const hsize_t memoryDims[2] = {std::max<hsize_t>(1, count[0]), count[1]};
  const hid_t memorySpace =
      checked(H5Screate_simple(rank, memoryDims, nullptr), "create a dataspace");
  if (block.rows > 0) {
    H5Sselect_hyperslab(fileSpace, H5S_SELECT_SET, start, nullptr, count, nullptr);
  } else {
    H5Sselect_none(fileSpace);
    H5Sselect_none(memorySpace);
  }
  const hid_t transfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(transfer, H5FD_MPIO_COLLECTIVE);
  const T dummy{};
  // An empty dataset (a lattice without links) has no storage to write to.
  const herr_t status = block.total == 0 ? 0
                                         : H5Dwrite(dataset, hdf5Type<T>(), memorySpace, fileSpace,
                                                    transfer, data.empty() ? &dummy : data.data());
  H5Pclose(transfer);
  H5Sclose(memorySpace);
  H5Dclose(dataset);
  H5Sclose(fileSpace);
  if (status < 0)
    throw std::runtime_error("HDF5 failed to write dataset " + name);
}

std::string dataItem(const std::string& file, const std::string& dataset, long long rows,
                     int columns, const char* numberType, int precision = 8) {
  std::ostringstream out;
  out << "<DataItem Dimensions=\"" << rows;
  if (columns > 1)
    out << " " << columns;
  out << "\" NumberType=\"" << numberType << "\" Precision=\"" << precision << "\" Format=\"HDF\">"
      << file << ":" << dataset << "</DataItem>";
  return out.str();
}

} // namespace

struct FieldWriter::Impl {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  hid_t file = -1;
  std::string h5Name;
  std::string xdmfPath;
  bool polygons = false;
  Block nodes, links, vertices, topology;
  std::vector<int> ownedNodes;
  /// Per owned vertex: its owner's local index and its position relative to the nucleus.
  std::vector<int> vertexOwner;
  std::vector<Point2> vertexArm;
  std::vector<double> times;
  std::streamoff xdmfBodyEnd = 0; ///< where the closing tags start in fields.xdmf
  std::string earlierGrids;       ///< the steps of the run a restart continues

  /// Appends the newest step's grids to fields.xdmf and closes the file again: O(1) per step.
  void appendXdmfStep();
  /// Appends `grids` to fields.xdmf (started with its header and earlierGrids when new).
  void writeXdmf(const std::string& grids);
};

FieldWriter::FieldWriter(MPI_Comm comm, const std::string& h5Path, const std::string& xdmfPath,
                         const Lattice& lattice, const std::vector<int>& ownedNodes,
                         const std::vector<int>& ownedLinks)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.comm = comm;
  MPI_Comm_rank(comm, &s.rank);
  s.h5Name = std::filesystem::path(h5Path).filename().string();
  s.xdmfPath = xdmfPath;
  s.polygons = lattice.hasPolygons();
  s.ownedNodes = ownedNodes;

  int size = 1;
  MPI_Comm_size(comm, &size);
  // Row of each global node in the file: ranks' owned nodes in rank order.
  const int localCount = static_cast<int>(ownedNodes.size());
  std::vector<int> counts(static_cast<std::size_t>(size)),
      displacements(static_cast<std::size_t>(size));
  MPI_Allgather(&localCount, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::partial_sum(counts.begin(), counts.end() - 1, displacements.begin() + 1);
  std::vector<int> allOwned(static_cast<std::size_t>(lattice.numNodes()));
  MPI_Allgatherv(ownedNodes.data(), localCount, MPI_INT, allOwned.data(), counts.data(),
                 displacements.data(), MPI_INT, comm);
  std::vector<long long> rowOfNode(static_cast<std::size_t>(lattice.numNodes()));
  for (std::size_t row = 0; row < allOwned.size(); ++row)
    rowOfNode[allOwned[row]] = static_cast<long long>(row);

  auto [nodeOffset, nodeTotal] = blockOf(comm, localCount);
  s.nodes = {nodeOffset, localCount, nodeTotal};
  auto [linkOffset, linkTotal] = blockOf(comm, static_cast<long long>(ownedLinks.size()));
  s.links = {linkOffset, static_cast<long long>(ownedLinks.size()), linkTotal};

  // Static lattice data.
  std::vector<long long> nodeId, linkId, linkRows, linkNodeIds;
  std::vector<double> nucleus, area, mass, inertia;
  for (int c : ownedNodes) {
    nodeId.push_back(c);
    nucleus.insert(nucleus.end(), {lattice.nucleus[c].x, lattice.nucleus[c].y, 0.0});
    area.push_back(lattice.cellArea[c]);
    mass.push_back(lattice.mass[c]);
    inertia.push_back(lattice.rotaryInertia[c]);
  }
  std::vector<double> length, facet, orientation, linkArea, secondMoment;
  for (int k : ownedLinks) {
    linkId.push_back(k);
    linkRows.insert(linkRows.end(),
                    {rowOfNode[lattice.linkNode1[k]], rowOfNode[lattice.linkNode2[k]]});
    linkNodeIds.insert(linkNodeIds.end(), {lattice.linkNode1[k], lattice.linkNode2[k]});
    length.push_back(lattice.linkLength[k]);
    facet.push_back(lattice.facetLength[k]);
    orientation.push_back(lattice.linkOrientation[k]);
    linkArea.push_back(lattice.linkArea[k]);
    secondMoment.push_back(lattice.linkSecondMoment[k]);
  }

  // Cell polygons (or single points for File geometry) with their own vertex copies, so that
  // each cell moves rigidly and cracks open in the picture.
  std::vector<double> vertex;
  long long localTopology = 0;
  for (int local = 0; local < localCount; ++local) {
    const int c = ownedNodes[local];
    const Point2& centre = lattice.nucleus[c];
    if (s.polygons) {
      for (auto v = lattice.polygonOffset[c]; v < lattice.polygonOffset[c + 1]; ++v) {
        const Point2& p = lattice.polygonVertex[v];
        vertex.insert(vertex.end(), {p.x, p.y, 0.0});
        s.vertexOwner.push_back(local);
        s.vertexArm.push_back({p.x - centre.x, p.y - centre.y});
      }
      localTopology += 2 + lattice.numCellVertices(c);
    } else {
      vertex.insert(vertex.end(), {centre.x, centre.y, 0.0});
      s.vertexOwner.push_back(local);
      s.vertexArm.push_back({0.0, 0.0});
      localTopology += 1;
    }
  }
  auto [vertexOffset, vertexTotal] = blockOf(comm, static_cast<long long>(s.vertexOwner.size()));
  s.vertices = {vertexOffset, static_cast<long long>(s.vertexOwner.size()), vertexTotal};
  auto [topologyOffset, topologyTotal] = blockOf(comm, localTopology);
  s.topology = {topologyOffset, localTopology, topologyTotal};
  std::vector<long long> cellTopology;
  cellTopology.reserve(static_cast<std::size_t>(localTopology));
  long long nextVertex = vertexOffset;
  for (int local = 0; local < localCount; ++local) {
    const int c = ownedNodes[local];
    if (s.polygons) {
      const int count = lattice.numCellVertices(c);
      cellTopology.push_back(3); // XDMF mixed-topology code of a polygon, then its vertex count
      cellTopology.push_back(count);
      for (int v = 0; v < count; ++v)
        cellTopology.push_back(nextVertex++);
    } else {
      cellTopology.push_back(nextVertex++);
    }
  }

  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(access, comm, MPI_INFO_NULL);
  s.file = H5Fcreate(h5Path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  if (s.file < 0)
    throw InputError("cannot create '" + h5Path + "'");
  const hid_t group = checked(H5Gcreate2(s.file, "lattice", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              "create group /lattice");
  writeRows(group, "node_id", nodeId, 1, s.nodes);
  writeRows(group, "nucleus", nucleus, 3, s.nodes);
  writeRows(group, "cell_area", area, 1, s.nodes);
  writeRows(group, "mass", mass, 1, s.nodes);
  writeRows(group, "rotary_inertia", inertia, 1, s.nodes);
  writeRows(group, "vertex", vertex, 3, s.vertices);
  writeRows(group, "cell_topology", cellTopology, 1, s.topology);
  writeRows(group, "link_id", linkId, 1, s.links);
  writeRows(group, "link_rows", linkRows, 2, s.links);
  writeRows(group, "link_nodes", linkNodeIds, 2, s.links);
  writeRows(group, "link_length", length, 1, s.links);
  writeRows(group, "facet_length", facet, 1, s.links);
  writeRows(group, "link_orientation", orientation, 1, s.links);
  writeRows(group, "link_area", linkArea, 1, s.links);
  writeRows(group, "link_second_moment", secondMoment, 1, s.links);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attribute =
      H5Acreate2(group, "thickness", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &lattice.thickness);
  H5Aclose(attribute);
  H5Sclose(scalar);
  H5Gclose(group);
  H5Fflush(s.file, H5F_SCOPE_GLOBAL);
}

FieldWriter::~FieldWriter() {
  if (impl_ && impl_->file >= 0)
    H5Fclose(impl_->file);
}

void FieldWriter::write(const FieldStep& step) {
  Impl& s = *impl_;
  const std::size_t n = s.ownedNodes.size();
  if (step.displacement.size() != 3 * n || step.velocity.size() != 3 * n ||
      step.damage.size() != n || step.linkBroken.size() != static_cast<std::size_t>(s.links.rows))
    throw std::invalid_argument("FieldWriter::write: field sizes do not match the owned rows");

  char name[32];
  std::snprintf(name, sizeof name, "step_%06zu", s.times.size());
  const hid_t group = checked(H5Gcreate2(s.file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              "create a step group");
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attribute =
      H5Acreate2(group, "time", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attribute, H5T_NATIVE_DOUBLE, &step.time);
  H5Aclose(attribute);
  H5Sclose(scalar);

  std::vector<double> displacement(3 * n), rotation(n), velocity(3 * n), angular(n);
  for (std::size_t c = 0; c < n; ++c) {
    displacement[3 * c] = step.displacement[3 * c];
    displacement[3 * c + 1] = step.displacement[3 * c + 1];
    rotation[c] = step.displacement[3 * c + 2];
    velocity[3 * c] = step.velocity[3 * c];
    velocity[3 * c + 1] = step.velocity[3 * c + 1];
    angular[c] = step.velocity[3 * c + 2];
  }
  // Vertices follow their cell rigidly: d = u + (R(psi) - I) r.
  std::vector<double> vertexDisplacement(3 * s.vertexOwner.size());
  for (std::size_t v = 0; v < s.vertexOwner.size(); ++v) {
    const std::size_t c = static_cast<std::size_t>(s.vertexOwner[v]);
    const double psi = rotation[c], co = std::cos(psi), si = std::sin(psi);
    const Point2& r = s.vertexArm[v];
    vertexDisplacement[3 * v] = displacement[3 * c] + (co - 1.0) * r.x - si * r.y;
    vertexDisplacement[3 * v + 1] = displacement[3 * c + 1] + si * r.x + (co - 1.0) * r.y;
  }
  writeRows(group, "displacement", displacement, 3, s.nodes);
  writeRows(group, "rotation", rotation, 1, s.nodes);
  writeRows(group, "velocity", velocity, 3, s.nodes);
  writeRows(group, "angular_velocity", angular, 1, s.nodes);
  writeRows(group, "damage", step.damage, 1, s.nodes);
  writeRows(group, "vertex_displacement", vertexDisplacement, 3, s.vertices);
  writeRows(group, "link_broken", step.linkBroken, 1, s.links);
  H5Gclose(group);
  H5Fflush(s.file, H5F_SCOPE_GLOBAL);
  s.times.push_back(step.time);
  if (s.rank == 0)
    s.appendXdmfStep();
}

void FieldWriter::continueSeries(const std::string& grids) {
  // Written at once: a restart that fails before its first step still leaves the series whole.
  impl_->earlierGrids = grids;
  if (impl_->rank == 0)
    impl_->writeXdmf("");
}

void FieldWriter::Impl::appendXdmfStep() {
  std::ostringstream x;
  x.precision(17);
  const std::size_t k = times.size() - 1;
  const std::string& f = h5Name;
  {
    char step[32];
    std::snprintf(step, sizeof step, "/step_%06zu/", k);
    const std::string g = step;
    x << "   <Grid Name=\"step " << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "    <Time Value=\"" << times[k] << "\"/>\n"
      << "    <Grid Name=\"cells\" GridType=\"Uniform\">\n";
    if (polygons)
      x << "     <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << nodes.total << "\">"
        << dataItem(f, "/lattice/cell_topology", topology.total, 1, "Int") << "</Topology>\n";
    else
      x << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << nodes.total
        << "\" NodesPerElement=\"1\">"
        << dataItem(f, "/lattice/cell_topology", topology.total, 1, "Int") << "</Topology>\n";
    x << "     <Geometry GeometryType=\"XYZ\">"
      << dataItem(f, "/lattice/vertex", vertices.total, 3, "Float") << "</Geometry>\n";
    auto attribute = [&](const char* name, const char* type, const char* centre,
                         const std::string& dataset, long long rows, int columns,
                         const char* number, int precision = 8) {
      x << "     <Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\""
        << centre << "\">" << dataItem(f, dataset, rows, columns, number, precision)
        << "</Attribute>\n";
    };
    attribute("displacement", "Vector", "Node", g + "vertex_displacement", vertices.total, 3,
              "Float");
    attribute("damage", "Scalar", "Cell", g + "damage", nodes.total, 1, "Float");
    attribute("rotation", "Scalar", "Cell", g + "rotation", nodes.total, 1, "Float");
    attribute("velocity", "Vector", "Cell", g + "velocity", nodes.total, 3, "Float");
    attribute("angular_velocity", "Scalar", "Cell", g + "angular_velocity", nodes.total, 1,
              "Float");
    attribute("node_id", "Scalar", "Cell", "/lattice/node_id", nodes.total, 1, "Int");
    x << "    </Grid>\n";
    if (links.total > 0) {
      x << "    <Grid Name=\"links\" GridType=\"Uniform\">\n"
        << "     <Topology TopologyType=\"Polyline\" NumberOfElements=\"" << links.total
        << "\" NodesPerElement=\"2\">" << dataItem(f, "/lattice/link_rows", links.total, 2, "Int")
        << "</Topology>\n"
        << "     <Geometry GeometryType=\"XYZ\">"
        << dataItem(f, "/lattice/nucleus", nodes.total, 3, "Float") << "</Geometry>\n";
      attribute("displacement", "Vector", "Node", g + "displacement", nodes.total, 3, "Float");
      attribute("broken", "Scalar", "Cell", g + "link_broken", links.total, 1, "Int", 4);
      attribute("link_id", "Scalar", "Cell", "/lattice/link_id", links.total, 1, "Int");
      x << "    </Grid>\n";
    }
    x << "   </Grid>\n";
  }
  writeXdmf(x.str());
}

void FieldWriter::Impl::writeXdmf(const std::string& grids) {
  static const std::string tail = "  </Grid>\n </Domain>\n</Xdmf>\n";
  std::ostringstream x;
  if (xdmfBodyEnd == 0)
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf "
         "Version=\"2.0\">\n"
      << " <Domain>\n  <Grid Name=\"fracsim\" GridType=\"Collection\" "
         "CollectionType=\"Temporal\">\n"
      << earlierGrids;
  x << grids;
  std::fstream out;
  if (xdmfBodyEnd == 0) {
    out.open(xdmfPath, std::ios::out | std::ios::trunc);
  } else {
    out.open(xdmfPath, std::ios::in | std::ios::out);
    out.seekp(xdmfBodyEnd);
  }
  out << x.str();
  xdmfBodyEnd = out.tellp();
  out << tail << std::flush;
  if (!out)
    throw InputError("cannot write '" + xdmfPath + "'");
}

} // namespace fracsim
