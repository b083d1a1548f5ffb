#include "reference/ipopt_status.hpp"

namespace loong::reference {

IpoptStatus fromIpoptStatus(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return IpoptStatus::kSolveSucceeded;
    case Ipopt::Solved_To_Acceptable_Level:
      return IpoptStatus::kSolvedToAcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected:
      return IpoptStatus::kInfeasibleProblemDetected;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return IpoptStatus::kSearchDirectionBecomesTooSmall;
    case Ipopt::Diverging_Iterates:
      return IpoptStatus::kDivergingIterates;
    case Ipopt::User_Requested_Stop:
      return IpoptStatus::kUserRequestedStop;
    case Ipopt::Feasible_Point_Found:
      return IpoptStatus::kFeasiblePointFound;
    case Ipopt::Maximum_Iterations_Exceeded:
      return IpoptStatus::kMaximumIterationsExceeded;
    case Ipopt::Restoration_Failed:
      return IpoptStatus::kRestorationFailed;
    case Ipopt::Error_In_Step_Computation:
      return IpoptStatus::kErrorInStepComputation;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return IpoptStatus::kMaximumCpuTimeExceeded;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return IpoptStatus::kNotEnoughDegreesOfFreedom;
    case Ipopt::Invalid_Problem_Definition:
      return IpoptStatus::kInvalidProblemDefinition;
    case Ipopt::Invalid_Option:
      return IpoptStatus::kInvalidOption;
    case Ipopt::Invalid_Number_Detected:
      return IpoptStatus::kInvalidNumberDetected;
    case Ipopt::Unrecoverable_Exception:
      return IpoptStatus::kUnrecoverableException;
    case Ipopt::NonIpopt_Exception_Thrown:
      return IpoptStatus::kNonIpoptExceptionThrown;
    case Ipopt::Insufficient_Memory:
      return IpoptStatus::kInsufficientMemory;
    case Ipopt::Internal_Error:
      return IpoptStatus::kInternalError;
  }
  return IpoptStatus::kUnknown;
}

// Wording follows the "EXIT:" messages Ipopt prints for each outcome.
std::string ipoptStatusText(IpoptStatus status) {
  switch (status) {
    case IpoptStatus::kSolveSucceeded:
      return "Optimal Solution Found.";
    case IpoptStatus::kSolvedToAcceptableLevel:
      return "Solved To Acceptable Level.";
    case IpoptStatus::kInfeasibleProblemDetected:
      return "Converged to a point of local infeasibility. Problem may be infeasible.";
    case IpoptStatus::kSearchDirectionBecomesTooSmall:
      return "Search Direction is becoming Too Small.";
    case IpoptStatus::kDivergingIterates:
      return "Iterates diverging; problem might be unbounded.";
    case IpoptStatus::kUserRequestedStop:
      return "Stopping optimization at current point as requested by user.";
    case IpoptStatus::kFeasiblePointFound:
      return "Feasible point for square problem found.";
    case IpoptStatus::kMaximumIterationsExceeded:
      return "Maximum Number of Iterations Exceeded.";
    case IpoptStatus::kRestorationFailed:
      return "Restoration Failed!";
    case IpoptStatus::kErrorInStepComputation:
      return "Error in step computation (regularization becomes too large?)!";
    case IpoptStatus::kMaximumCpuTimeExceeded:
      return "Maximum CPU time exceeded.";
    case IpoptStatus::kNotEnoughDegreesOfFreedom:
      return "Problem has too few degrees of freedom.";
    case IpoptStatus::kInvalidProblemDefinition:
      return "Problem has an invalid definition.";
    case IpoptStatus::kInvalidOption:
      return "Invalid option encountered.";
    case IpoptStatus::kInvalidNumberDetected:
      return "Invalid number in NLP function or derivative detected.";
    case IpoptStatus::kUnrecoverableException:
      return "Some uncaught Ipopt exception encountered.";
    case IpoptStatus::kNonIpoptExceptionThrown:
      return "Unknown Exception caught in Ipopt.";
    case IpoptStatus::kInsufficientMemory:
      return "Not enough memory.";
    case IpoptStatus::kInternalError:
      return "Internal error in Ipopt.";
    case IpoptStatus::kCallbackFailed:
      return "A user callback failed; Ipopt was stopped.";
    case IpoptStatus::kUnknown:
      break;
  }
  return "Unknown Ipopt status.";
}

}  // namespace loong::reference
