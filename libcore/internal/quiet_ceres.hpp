// Private to libdmptk: Ceres logs through glog, which would print multi-line
// noise on stderr; the tools report errors themselves. Call before any Solve.
#pragma once

#include <glog/logging.h>

#include <mutex>

namespace dmptk::detail {

inline void quiet_ceres() {
  static std::once_flag once;
  std::call_once(once, [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    FLAGS_logtostderr = true;
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("dmptk");
  });
}

}  // namespace dmptk::detail
