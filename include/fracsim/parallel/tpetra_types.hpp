#pragma once
// The Tpetra types fracsim uses: Trilinos 13.2 instantiates double / int / long long / the
// default (Serial) node only, so every alias takes Tpetra's defaults.

#include "fracsim/parallel/kokkos_device.hpp"

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include <type_traits>

namespace fracsim {

using Map = Tpetra::Map<>;
using Vector = Tpetra::Vector<>;
using CrsGraph = Tpetra::CrsGraph<>;
using CrsMatrix = Tpetra::CrsMatrix<>;
using Import = Tpetra::Import<>;
using LocalOrdinal = Map::local_ordinal_type;
using GlobalOrdinal = Map::global_ordinal_type;
using Comm = Teuchos::Comm<int>;
// The kernels' views must live where Tpetra's vectors and matrices do.
static_assert(std::is_same_v<DeviceType, Map::device_type>,
              "fracsim::DeviceType is not the device of Tpetra's default node");

} // namespace fracsim
