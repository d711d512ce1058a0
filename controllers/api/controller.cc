#include "controllers/api/controller.h"

namespace mixsim {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kNoSolver: return "none";
    case SolveStatus::kOptimal: return "optimal";
    case SolveStatus::kAcceptable: return "acceptable";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kFailed: return "failed";
    case SolveStatus::kSolvedWithSlack: return "solved_with_slack";
    case SolveStatus::kSolvedRelaxed: return "solved_relaxed";
  }
  return "unknown";
}

}  // namespace mixsim
