// The value program of a model: the same program with the computations that only feed its
// attributes s[] made inert, so that a domain error there (s[1] = sqrt(-x[1])) leaves f its
// value, as on the float paths where such a NaN reaches only the colour. The strict
// evaluators run it for f and its gradient; the attributes come from the full program.
#pragma once

#include "hfc/ir/ir.h"

namespace hfc {

// Every instruction whose value flows only into stores to attribute slots (directly or
// through other such instructions; a store to s[] by index included) becomes the constant 0,
// so it can raise no error (a store of a value to an attribute slot stays, storing 0). Where an
// attribute slot is read by the model (s[] used in f's own computation), the program is returned
// unchanged: an attribute's error is then f's.
Program valueProgram(const Program& p);

}  // namespace hfc
