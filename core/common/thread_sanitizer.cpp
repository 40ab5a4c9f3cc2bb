#include "common/thread_sanitizer.h"

#ifdef VP_THREAD_SANITIZER
#include <tbb/global_control.h>
#endif

namespace vp {

void serialize_tbb_under_thread_sanitizer() {
#ifdef VP_THREAD_SANITIZER
  // Lives until exit: the limit holds while any global_control object does.
  static tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
#endif
}

}  // namespace vp
