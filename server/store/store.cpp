#include "store/store.h"

#include "common/error.h"

namespace vp::server {

const char* to_string(JobKind kind) {
  switch (kind) {
    case JobKind::ingest:
      return "ingest";
    case JobKind::reanalyze:
      return "reanalyze";
    case JobKind::thumbnail:
      return "thumbnail";
  }
  return "ingest";
}

const char* to_string(JobState state) {
  switch (state) {
    case JobState::pending:
      return "pending";
    case JobState::running:
      return "running";
    case JobState::done:
      return "done";
    case JobState::failed:
      return "failed";
  }
  return "failed";
}

JobState parse_job_state(const std::string& text) {
  if (text == "pending") return JobState::pending;
  if (text == "running") return JobState::running;
  if (text == "done") return JobState::done;
  if (text == "failed") return JobState::failed;
  throw Error(ErrorCode::internal, "unknown job state in database: " + text);
}

JobKind parse_job_kind(const std::string& text) {
  return text == "reanalyze"   ? JobKind::reanalyze
         : text == "thumbnail" ? JobKind::thumbnail
                               : JobKind::ingest;
}

ModelRecord model_record(const std::string& id, const std::string& name, const std::string& hash,
                         std::int64_t file_size, const ModelAnalysis& a) {
  ModelRecord m;
  m.id = id;
  m.name = name;
  m.content_hash = hash;
  m.format = a.mesh.format;
  m.file_size = file_size;
  m.triangles = static_cast<std::int64_t>(a.mesh.triangles);
  m.vertices = static_cast<std::int64_t>(a.mesh.vertices);
  m.area = a.mesh.area;
  m.input_triangles = static_cast<std::int64_t>(a.mesh.input_triangles);
  m.degenerate_dropped = static_cast<std::int64_t>(a.mesh.degenerate_dropped);
  m.center = a.mesh.original_sphere.center;
  m.radius = a.mesh.original_sphere.radius;
  m.viewpoints = a.viewpoints;
  m.width = a.width;
  m.height = a.height;
  m.totals = a.totals;
  m.up_axis = up_axis_name(a.up_axis);
  return m;
}

}  // namespace vp::server
