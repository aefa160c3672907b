// Internal: IPOPT's ApplicationReturnStatus → SolveStatus, and the codes' names.
#pragma once

#include <IpReturnCodes.hpp>

#include "hump/solve/solver.hpp"

namespace hump::detail {

/// The enumerator's name, e.g. "Solve_Succeeded".
const char* return_code_name(Ipopt::ApplicationReturnStatus code);

/// The one mapping of IPOPT's codes to ours. `stopped_by_time`: our intermediate_callback
/// stopped the solve at the wall-clock limit (IPOPT then says User_Requested_Stop).
SolveStatus map_return_code(Ipopt::ApplicationReturnStatus code, bool stopped_by_time);

}  // namespace hump::detail
