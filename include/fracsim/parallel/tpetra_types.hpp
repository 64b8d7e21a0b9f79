#pragma once
// The Tpetra types fracsim uses: Trilinos 13.2 instantiates double / int / long long / the
// default (Serial) node only, so every alias takes Tpetra's defaults.

#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

namespace fracsim {

using Map = Tpetra::Map<>;
using Vector = Tpetra::Vector<>;
using CrsGraph = Tpetra::CrsGraph<>;
using CrsMatrix = Tpetra::CrsMatrix<>;
using Import = Tpetra::Import<>;
using LocalOrdinal = Map::local_ordinal_type;
using GlobalOrdinal = Map::global_ordinal_type;
/// The device of Tpetra's default node; kernels run on its execution space.
using DeviceType = Map::device_type;
using ExecutionSpace = DeviceType::execution_space;
using Comm = Teuchos::Comm<int>;

} // namespace fracsim
