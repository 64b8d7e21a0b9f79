#pragma once
// The Material, Fracture and Contact lists of the input deck: what each accepts (types, defaults,
// validators and doc strings) and the settings read from a validated one. Kept apart from the
// physics headers so that the kernels which include those do not compile Teuchos.

#include "fracsim/physics/contact.hpp"
#include "fracsim/physics/fracture.hpp"
#include "fracsim/physics/material.hpp"

#include <Teuchos_ParameterList.hpp>

namespace fracsim {

/// The valid Material list.
Teuchos::ParameterList materialValidParameters();

/// The material of a validated Material list.
Material readMaterial(const Teuchos::ParameterList& list);

/// The valid Fracture list.
Teuchos::ParameterList fractureValidParameters();

/// The fracture parameters of a validated Fracture list.
FractureParameters readFractureParameters(const Teuchos::ParameterList& list);

/// The valid Contact list.
Teuchos::ParameterList contactValidParameters();

/// The contact settings of a validated Contact list.
ContactParameters readContactParameters(const Teuchos::ParameterList& list);

} // namespace fracsim
