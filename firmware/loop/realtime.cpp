#include "loop/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace stiffis::firmware {

void lock_process_memory(RealtimeReport& report) {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    report.memory_locked = true;
    return;
  }
  const int error = errno;
  rlimit limit{};
  getrlimit(RLIMIT_MEMLOCK, &limit);
  std::string why = std::string("mlockall failed (") + std::strerror(error) + ")";
  if (error == ENOMEM || error == EPERM) {
    why += "; RLIMIT_MEMLOCK is " +
           (limit.rlim_cur == RLIM_INFINITY ? std::string("unlimited")
                                            : std::to_string(limit.rlim_cur / 1024) + " KiB") +
           ": raise it (ulimit -l unlimited, or memlock in limits.conf) or grant CAP_IPC_LOCK";
  }
  report.warnings.push_back(why + "; pages may fault during the cycle");
}

void prefault_stack(std::size_t bytes) {
  // A volatile buffer the compiler cannot elide; one write per page is enough.
  constexpr std::size_t kMaxPrefault = 512 * 1024;
  if (bytes == 0) return;
  if (bytes > kMaxPrefault) bytes = kMaxPrefault;
  volatile unsigned char buffer[kMaxPrefault];
  const long page_size_raw = sysconf(_SC_PAGESIZE);
  const std::size_t page = page_size_raw > 0 ? static_cast<std::size_t>(page_size_raw) : 4096;
  for (std::size_t i = 0; i < bytes; i += page) buffer[i] = 0;
  buffer[bytes - 1] = 0;
  (void)buffer[0];  // a volatile read: the writes above are observable, not dead
}

void configure_current_thread(const char* thread_name, int priority, int cpu,
                              RealtimeReport& report) {
  pthread_setname_np(pthread_self(), thread_name);
  if (cpu >= 0) {
    const long online = sysconf(_SC_NPROCESSORS_ONLN);
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<std::size_t>(cpu), &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (rc == 0) {
      report.pinned = true;
    } else {
      report.warnings.push_back(std::string(thread_name) + ": cannot pin to CPU " +
                                std::to_string(cpu) + " (" + std::strerror(rc) + "; " +
                                std::to_string(online) + " CPUs online); running unpinned");
    }
  }
  if (priority > 0) {
    sched_param param{};
    param.sched_priority = priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (rc == 0) {
      report.fifo = true;
    } else {
      std::string why = std::string(thread_name) + ": cannot set SCHED_FIFO priority " +
                        std::to_string(priority) + " (" + std::strerror(rc) + ")";
      if (rc == EPERM) {
        why +=
            ": run as root, grant CAP_SYS_NICE (setcap cap_sys_nice+ep), or raise "
            "RLIMIT_RTPRIO (rtprio in limits.conf)";
      }
      report.warnings.push_back(why + "; running with normal scheduling");
    }
  }
}

}  // namespace stiffis::firmware
