#include "routes/model_json.h"

namespace vp::server {

nlohmann::json model_json(const ModelRecord& m) {
  const std::string base = "/api/models/" + m.id;
  return {
      {"id", m.id},
      {"name", m.name},
      {"format", m.format},
      {"up", m.up_axis},
      {"created_at", m.created_at},
      {"file_size", m.file_size},
      {"content_hash", m.content_hash},
      {"mesh",
       {{"triangles", m.triangles},
        {"vertices", m.vertices},
        {"area", m.area},
        {"input_triangles", m.input_triangles},
        {"degenerate_dropped", m.degenerate_dropped}}},
      {"bounding_sphere", {{"center", {m.center.x, m.center.y, m.center.z}}, {"radius", m.radius}}},
      {"settings", {{"viewpoints", m.viewpoints}, {"width", m.width}, {"height", m.height}}},
      {"channel",
       {{"H_O", m.totals.H_O}, {"H_O_given_V", m.totals.H_O_given_V}, {"I_VO", m.totals.I_VO}}},
      {"links",
       {{"descriptor", base + "/descriptor"},
        {"views", base + "/views"},
        {"thumbnail", base + "/thumbnail.png"},
        {"saliency", base + "/saliency"},
        {"ao", base + "/ao"},
        {"mesh", base + "/mesh"},
        {"similar", base + "/similar"}}},
  };
}

nlohmann::json job_json(const JobRecord& job) {
  nlohmann::json out = {{"id", job.id},
                        {"model", job.model_id},
                        {"name", job.name},
                        {"kind", to_string(job.kind)},
                        {"state", to_string(job.state)},
                        {"progress", job.progress}};
  out["error"] = job.error ? nlohmann::json(*job.error) : nlohmann::json(nullptr);
  return out;
}

}  // namespace vp::server
