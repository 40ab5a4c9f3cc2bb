#pragma once
// Drawing a stored model's thumbnail again after its up axis changed: from the stored original
// file and best views, off the request threads (a job of the ingestion pool). Descriptors and
// distances are left alone: they do not depend on the axis.
#include "services.h"

namespace vp::server {

/// Runs a job of kind "thumbnail"; the outcome is recorded in the job row.
void run_thumbnail_job(const JobRecord& job, Services& services);

}  // namespace vp::server
