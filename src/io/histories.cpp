#include "fracsim/io/histories.hpp"

#include "fracsim/base/errors.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace fracsim {

CsvFile::CsvFile(const std::string& path, const std::string& header, bool active)
    : active_(active) {
  if (!active_)
    return;
  out_.open(path);
  if (!out_)
    throw InputError("cannot write '" + path + "'");
  out_ << header << '\n' << std::flush;
}

void CsvFile::row(const std::vector<double>& values) {
  if (!active_)
    return;
  char buffer[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(buffer, sizeof buffer, "%.17g", values[k]);
    out_ << (k ? "," : "") << buffer;
  }
  out_ << '\n' << std::flush;
}

bool isContinuedOutput(double t, double until, double period) {
  if (t > until + 1e-9 * std::abs(until))
    return false;
  return period <= 0.0 || std::abs(t / period - std::round(t / period)) <= 1e-6;
}

std::vector<double> CsvFile::copyRows(const std::string& previous, double until, double period) {
  std::vector<double> first;
  if (!active_)
    return first;
  std::ifstream in(previous);
  if (!in)
    throw InputError("cannot read '" + previous + "', the history the restart continues");
  std::string line;
  std::getline(in, line); // the header, written already
  // Rows are in time order; the last kept is the checkpoint's own step.
  while (std::getline(in, line)) {
    const double t = std::strtod(line.c_str(), nullptr);
    if (!isContinuedOutput(t, until, period))
      continue;
    if (first.empty()) {
      std::stringstream fields(line);
      for (std::string field; std::getline(fields, field, ',');)
        first.push_back(std::strtod(field.c_str(), nullptr));
    }
    out_ << line << '\n';
  }
  out_ << std::flush;
  return first;
}

EnergyHistory::EnergyHistory(const std::string& path, bool active)
    : file_(path,
            "time,kinetic,stored,contact,external_work,damping,fracture,numerical,balance_error",
            active) {}

void EnergyHistory::write(double time, const EnergyTerms& terms) {
  if (first_) {
    initialEnergy_ = terms.held();
    first_ = false;
  }
  file_.row({time, terms.kinetic, terms.stored, terms.contact, terms.externalWork, terms.damping,
             terms.fracture, terms.numerical, terms.balanceError(initialEnergy_)});
}

void EnergyHistory::continueFrom(const std::string& previous, double until, double period) {
  const auto first = file_.copyRows(previous, until, period);
  if (first.size() >= 4) {
    EnergyTerms row; // time,kinetic,stored,contact,...
    row.kinetic = first[1];
    row.stored = first[2];
    row.contact = first[3];
    initialEnergy_ = row.held();
    first_ = false;
  }
}

TrackedHistory::TrackedHistory(const std::string& path, bool active)
    : file_(path, "time,node,u,v,psi", active) {}

void TrackedHistory::write(double time, int node, double u, double v, double psi) {
  file_.row({time, static_cast<double>(node), u, v, psi});
}

void writeLinkStates(const std::string& path, const Lattice& lattice,
                     const std::vector<int>& broken, const std::vector<double>& breakTime) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (out == nullptr)
    throw InputError("cannot write '" + path + "'");
  std::fprintf(out, "i,j,broken,break_time\n");
  for (int k = 0; k < lattice.numLinks(); ++k) {
    if (broken[k])
      std::fprintf(out, "%d,%d,1,%.17g\n", lattice.linkNode1[k], lattice.linkNode2[k],
                   breakTime[k]);
    else
      std::fprintf(out, "%d,%d,0,nan\n", lattice.linkNode1[k], lattice.linkNode2[k]);
  }
  if (std::fclose(out) != 0)
    throw InputError("cannot write '" + path + "'");
}

} // namespace fracsim
