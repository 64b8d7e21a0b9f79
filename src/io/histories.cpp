#include "fracsim/io/histories.hpp"

#include "fracsim/input_error.hpp"

#include <cstdio>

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

EnergyHistory::EnergyHistory(const std::string& path, bool active)
    : file_(path,
            "time,kinetic,stored,contact,external_work,damping,fracture,numerical,balance_error",
            active) {}

void EnergyHistory::write(double time, const EnergyTerms& e) {
  if (first_) {
    initialEnergy_ = e.kinetic + e.stored + e.contact;
    first_ = false;
  }
  const double balance = e.kinetic + e.stored + e.contact + e.damping + e.fracture + e.numerical -
                         e.externalWork - initialEnergy_;
  file_.row({time, e.kinetic, e.stored, e.contact, e.externalWork, e.damping, e.fracture,
             e.numerical, balance});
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
