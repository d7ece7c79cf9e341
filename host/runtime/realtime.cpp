#include "host/runtime/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace leash::runtime {

RealtimeOutcome enter_realtime(int priority, bool lock_memory) {
  RealtimeOutcome outcome;
  std::string fifo_text = "SCHED_FIFO not asked (control.realtime_priority 0)";
  if (priority > 0) {
    sched_param parameter{};
    parameter.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &parameter) == 0) {
      outcome.fifo = true;
      fifo_text = "SCHED_FIFO priority " + std::to_string(priority);
    } else {
      fifo_text = "no SCHED_FIFO (" + std::string(std::strerror(errno)) +
                  "; needs root, CAP_SYS_NICE or LimitRTPRIO): running at normal priority";
    }
  }
  std::string lock_text = "memory not locked (control.lock_memory false)";
  if (lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
      outcome.locked = true;
      lock_text = "memory locked";
    } else {
      lock_text = "memory not locked (" + std::string(std::strerror(errno)) +
                  "; needs root, CAP_IPC_LOCK or LimitMEMLOCK): page faults may delay steps";
    }
  }
  outcome.message = "realtime: " + fifo_text + "; " + lock_text;
  return outcome;
}

}  // namespace leash::runtime
