#include "fracsim/geometry/lattice_file.hpp"

#include "fracsim/base/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace fracsim {

namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ','))
    fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();
  return fields;
}

/// A CSV table read row by row, with the file and line for messages.
class CsvTable {
public:
  CsvTable(const std::string& path, const std::vector<std::string>& required,
           const std::vector<std::string>& optional)
      : path_(path), in_(path) {
    if (!in_)
      throw InputError("cannot open geometry file '" + path + "'");
    std::vector<std::string> header;
    if (!nextRow(header))
      fail("the file is empty; expected a header row");
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (header[k].empty())
        fail("empty column name in the header");
      if (!column_.emplace(header[k], k).second)
        fail("column '" + header[k] + "' appears twice");
    }
    for (const auto& name : required)
      if (!column_.count(name))
        fail("missing column '" + name + "' in the header");
    for (const auto& [name, index] : column_) {
      const bool known = std::count(required.begin(), required.end(), name) +
                         std::count(optional.begin(), optional.end(), name);
      if (!known)
        fail("unknown column '" + name + "'");
    }
    width_ = header.size();
  }

  /// Reads the next data row; false at the end of the file.
  bool next() {
    if (!nextRow(row_))
      return false;
    if (row_.size() != width_)
      fail("expected " + std::to_string(width_) + " fields, found " + std::to_string(row_.size()));
    return true;
  }

  bool has(const std::string& name) const { return column_.count(name) > 0; }

  double number(const std::string& name) const {
    const std::string& text = row_[column_.at(name)];
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (text.empty() || used != text.size() || !std::isfinite(value))
      fail("column '" + name + "': '" + text + "' is not a finite number");
    return value;
  }

  long integer(const std::string& name) const {
    const double value = number(name);
    if (value != std::floor(value) || std::abs(value) > 2.0e9)
      fail("column '" + name + "': '" + row_[column_.at(name)] + "' is not an integer id");
    return static_cast<long>(value);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("geometry file '" + path_ + "', line " + std::to_string(line_) + ": " + what);
  }

private:
  bool nextRow(std::vector<std::string>& fields) {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_;
      // A UTF-8 byte-order mark (spreadsheets write one) is not part of the first field.
      if (line_ == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
        line.erase(0, 3);
      const std::string text = trim(line);
      if (text.empty() || text[0] == '#')
        continue;
      fields = splitFields(text);
      return true;
    }
    return false;
  }

  std::string path_;
  std::ifstream in_;
  std::map<std::string, std::size_t> column_;
  std::size_t width_ = 0;
  std::vector<std::string> row_;
  long line_ = 0;
};

} // namespace

Lattice readLatticeFiles(const std::string& nodesPath, const std::string& linksPath) {
  Lattice lattice;
  std::vector<long> lineOfNode;
  {
    CsvTable nodes(nodesPath, {"id", "x", "y", "mass", "inertia"}, {});
    std::vector<bool> seen;
    std::vector<std::pair<long, Point2>> rows;
    std::vector<std::pair<double, double>> masses;
    while (nodes.next()) {
      const long id = nodes.integer("id");
      if (id < 0)
        nodes.fail("node id " + std::to_string(id) + " is negative");
      const double mass = nodes.number("mass"), inertia = nodes.number("inertia");
      if (mass <= 0.0)
        nodes.fail("mass must be positive");
      if (inertia <= 0.0)
        nodes.fail("inertia must be positive");
      rows.emplace_back(id, Point2{nodes.number("x"), nodes.number("y")});
      masses.emplace_back(mass, inertia);
      if (static_cast<std::size_t>(id) >= seen.size())
        seen.resize(id + 1, false);
      if (seen[id])
        nodes.fail("node id " + std::to_string(id) + " appears twice");
      seen[id] = true;
    }
    if (rows.empty())
      throw InputError("geometry file '" + nodesPath + "': no nodes");
    if (seen.size() != rows.size()) {
      const auto missing = std::find(seen.begin(), seen.end(), false) - seen.begin();
      throw InputError("geometry file '" + nodesPath + "': node ids must run 0.." +
                       std::to_string(rows.size() - 1) + "; id " + std::to_string(missing) +
                       " is missing");
    }
    const std::size_t n = rows.size();
    lattice.nucleus.resize(n);
    lattice.mass.resize(n);
    lattice.rotaryInertia.resize(n);
    lattice.cellArea.assign(n, 0.0);
    lattice.polarMoment.assign(n, 0.0);
    for (std::size_t r = 0; r < n; ++r) {
      lattice.nucleus[rows[r].first] = rows[r].second;
      lattice.mass[rows[r].first] = masses[r].first;
      lattice.rotaryInertia[rows[r].first] = masses[r].second;
    }
  }

  CsvTable links(linksPath, {"i", "j", "width"}, {"eps_cr", "psi_cr"});
  if (links.has("eps_cr") != links.has("psi_cr"))
    links.fail("give both threshold columns 'eps_cr' and 'psi_cr', or neither");
  const bool thresholds = links.has("eps_cr");
  const long numNodes = lattice.numNodes();
  std::set<std::pair<int, int>> pairs;
  while (links.next()) {
    const long i = links.integer("i"), j = links.integer("j");
    for (long id : {i, j})
      if (id < 0 || id >= numNodes)
        links.fail("node id " + std::to_string(id) + " does not exist (ids run 0.." +
                   std::to_string(numNodes - 1) + ")");
    const Point2& a = lattice.nucleus[i];
    const Point2& b = lattice.nucleus[j];
    if (i == j || std::hypot(b.x - a.x, b.y - a.y) == 0.0)
      links.fail("zero-length link between nodes " + std::to_string(i) + " and " +
                 std::to_string(j));
    if (!pairs.emplace(std::min(i, j), std::max(i, j)).second)
      links.fail("duplicate link between nodes " + std::to_string(i) + " and " + std::to_string(j));
    const double width = links.number("width");
    if (width <= 0.0)
      links.fail("width must be positive");
    lattice.linkNode1.push_back(static_cast<int>(i));
    lattice.linkNode2.push_back(static_cast<int>(j));
    lattice.facetLength.push_back(width);
    if (thresholds) {
      const double epsCr = links.number("eps_cr"), psiCr = links.number("psi_cr");
      if (epsCr <= 0.0 || psiCr <= 0.0)
        links.fail("thresholds eps_cr and psi_cr must be positive");
      lattice.criticalStrain.push_back(epsCr);
      lattice.criticalRotation.push_back(psiCr);
    }
  }
  return lattice;
}

void writeLatticeFiles(const Lattice& lattice, const std::string& nodesPath,
                       const std::string& linksPath) {
  std::ofstream nodes(nodesPath);
  nodes << std::setprecision(17) << "id,x,y,mass,inertia\n";
  for (int c = 0; c < lattice.numNodes(); ++c)
    nodes << c << ',' << lattice.nucleus[c].x << ',' << lattice.nucleus[c].y << ','
          << lattice.mass[c] << ',' << lattice.rotaryInertia[c] << '\n';
  std::ofstream links(linksPath);
  const bool thresholds = !lattice.criticalStrain.empty();
  links << std::setprecision(17) << "i,j,width" << (thresholds ? ",eps_cr,psi_cr\n" : "\n");
  for (int k = 0; k < lattice.numLinks(); ++k) {
    links << lattice.linkNode1[k] << ',' << lattice.linkNode2[k] << ',' << lattice.facetLength[k];
    if (thresholds)
      links << ',' << lattice.criticalStrain[k] << ',' << lattice.criticalRotation[k];
    links << '\n';
  }
  if (!nodes || !links)
    throw InputError("cannot write geometry files '" + nodesPath + "', '" + linksPath + "'");
}

} // namespace fracsim
