#pragma once
// The serial N_Vector's arithmetic, compiled with the project. Debian's static SUNDIALS libraries
// (the ones the FMUs link) are built without optimisation: an axpy of the serial vector costs 21
// instructions an element there (callgrind, Vaxpy_Serial), and CVODE spends most of a step of a
// small system in those loops. These replace the operations of one vector's table; CVODE clones its
// internal vectors from the one it is given, and a clone copies the table, so every vector of the
// integrator uses them. Results equal SUNDIALS' up to the order of the sums.
#include <nvector/nvector_serial.h>

namespace flexarm::model::sundials {

// Sets the compiled operations on `v` (a serial vector); call before the integrator clones it.
void useCompiledVectorOperations(N_Vector v);

}  // namespace flexarm::model::sundials
