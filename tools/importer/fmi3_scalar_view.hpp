#pragma once
// The master's view of an FMI 3.0 FMU: its description turned into the FMI 2.0-shaped data model
// the master works on (one ScalarVariable per scalar), so that connections, bindings, --set, the
// port graph and the CSV treat an FMI 3.0 FMU as they treat an FMI 2.0 one.
//
//   - Every element of an array variable (FMI 3.0 section 2.4.7.4.1) becomes one scalar, named
//     with its 1-based indices in row-major order: u[1], u[2]; A[1,1], A[1,2], ... The extents are
//     the Dimension starts, or the start values of the structural parameters they name.
//   - Float32 and Float64 become Real, Int8 to UInt64 Integer (carried as 32-bit: a value outside
//     that range is refused when read or written), Boolean, String and Enumeration stay. Binary
//     variables and aliases are left out (the master moves no Binary value); clocks and clocked
//     variables are refused by the package (fmu_package.hpp).
//   - structuralParameter becomes Parameter, but is marked: its value sizes the arrays, so the
//     master keeps its start (setting it is refused).
//   - Each scalar's valueReference in the view is its handle: its position in `elements`, which
//     Fmi3CoSimulation maps back to the FMU's (valueReference, element).
//   - ModelStructure dependencies on a variable become dependencies on all its elements.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "modelDescription/fmi3_model_description.hpp"
#include "modelDescription/model_description.hpp"

namespace flexarm::importer {

struct Fmi3ScalarElement {
  std::size_t variable = 0;  // index into the FMI 3.0 description's modelVariables
  std::size_t element = 0;   // 0-based position in the variable's serialisation
};

struct Fmi3ScalarView {
  md::ModelDescription description;       // the view; fmiVersion "3.0", guid = instantiationToken
  std::vector<Fmi3ScalarElement> elements;  // by handle (the view's valueReference)
  std::vector<std::size_t> elementCounts;   // per FMI 3.0 variable (1 for a scalar, 0 if left out)
  std::vector<bool> structural;             // per FMI 3.0 variable: a structural parameter
};

// Throws flexarm::Error(Unsupported) for an extent that names no structural parameter with a
// start value, and Parse for an array whose start values do not match its size.
Fmi3ScalarView makeScalarView(const md::Fmi3ModelDescription& description);

// The master's VariableType of an FMI 3.0 type (Real for Float32 and Float64, ...).
md::VariableType viewTypeOf(md::Fmi3Type type);

}  // namespace flexarm::importer
