// Models and jobs: upload (202 + job), list, get, delete, and each stored artifact.
#include <spdlog/spdlog.h>
#include <tbb/task_group.h>

#include <charconv>
#include <memory>

#include "http/ascii.h"
#include "jobs/geometry_ply.h"
#include "mesh/load_mesh.h"
#include "mesh/write_mesh.h"
#include "pipeline/ingest.h"
#include "render/up_axis.h"
#include "routes/handlers.h"
#include "routes/model_json.h"
#include "routes/model_pages.h"
#include "routes/multipart.h"
#include "routes/responses.h"
#include "sphere/viewpoint_sphere.h"
#include "store/content_hash.h"

namespace vp::server {
namespace {

constexpr std::size_t kMaxNameBytes = 200;

/// The extension of a file name if it names a mesh format we read, else "".
std::string format_from_name(const std::string& name) {
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return "";
  const std::string extension = ascii_lowercase(name.substr(dot + 1));
  static const char* formats[] = {"obj", "off", "ply", "stl", "gltf", "glb"};
  for (const char* format : formats) {
    if (extension == format) return extension;
  }
  return "";
}

/// Valid UTF-8 without control characters: names end up in JSON, logs and file names.
bool is_clean_text(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = c < 0x80           ? 1
                         : (c >> 5) == 0x6  ? 2
                         : (c >> 4) == 0xe  ? 3
                         : (c >> 3) == 0x1e ? 4
                                            : 0;
    if (length == 0 || i + length > text.size()) return false;
    if (length == 1 && (c < 0x20 || c == 0x7f)) return false;
    for (std::size_t k = 1; k < length; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return false;
    }
    if (length == 2 && c < 0xc2) return false;  // overlong
    i += length;
  }
  return true;
}

std::string checked_name(const std::string& name) {
  if (name.size() > kMaxNameBytes) {
    throw Error(ErrorCode::invalid_argument, "name longer than 200 bytes");
  }
  if (!is_clean_text(name)) {
    throw Error(ErrorCode::invalid_argument, "name must be UTF-8 text without control characters");
  }
  return name;
}

/// An up axis sent by a client; a "+" decoded as a space (an unencoded "?up=+Y") counts as "+".
UpAxis checked_up_axis(std::string text) {
  if (text.size() == 2 && text[0] == ' ') text[0] = '+';
  const auto axis = parse_up_axis(text);
  if (!axis) {
    throw Error(ErrorCode::invalid_argument,
                "up must be " + std::string(up_axis_choices) + ", got '" + text + "'");
  }
  return *axis;
}

/// The model id of a path parameter; anything that cannot be an id is simply not found.
std::string model_id(const RouteCall& call) {
  const std::string& id = call.parameters.at(0);
  if (!is_model_id(id)) throw Error(ErrorCode::not_found, "no model " + id);
  return id;
}

ModelRecord existing_model(const RouteCall& call, Services& services) {
  const std::string id = model_id(call);
  auto model = services.store.find_model(id);
  if (!model) throw Error(ErrorCode::not_found, "no model " + id);
  return *model;
}

std::string as_string(const std::vector<std::byte>& bytes) {
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

Response vertex_values_response(const RouteCall& call, Services& services, const char* kind) {
  const ModelRecord model = existing_model(call, services);
  const auto values = services.store.vertex_values(model.id, kind);
  if (!values) throw Error(ErrorCode::not_found, std::string("no ") + kind + " for " + model.id);
  nlohmann::json answer = {
      {"id", model.id}, {"kind", kind}, {"vertices", values->size()}, {"values", *values}};
  // The AO answer also carries PMI I(o,V) at the vertices, when the model was stored with it.
  if (std::string_view(kind) == "ao") {
    if (const auto pmi = services.store.vertex_values(model.id, "pmi")) answer["pmi"] = *pmi;
  }
  return json_response(200, answer);
}

}  // namespace

Response upload_model(const RouteCall& call, Services& services) {
  const Request& request = call.request;
  std::string body;
  std::string name;
  if (const auto boundary = multipart_boundary(request.header("content-type").value_or(""))) {
    UploadedFile file = extract_multipart_file(request.body, *boundary);
    body = std::move(file.content);
    name = file.filename;
  } else {
    // Any other Content-Type is the raw file (curl --data-binary sends form-urlencoded, glTF is
    // JSON): the format comes from the name, ?format= or the bytes themselves.
    body = request.body;
  }
  if (const auto it = call.target.query.find("name"); it != call.target.query.end()) {
    name = it->second;
  }
  name = checked_name(name);
  // The up axis of its pictures: ?up= (a bad one is refused before any work), else the server's
  // --up-axis, else the format's convention (known below).
  std::optional<UpAxis> up = services.settings.ingest.up_axis;
  if (const auto it = call.target.query.find("up"); it != call.target.query.end()) {
    up = checked_up_axis(it->second);
  }
  if (body.empty()) throw Error(ErrorCode::bad_input, "empty mesh file");
  const auto bytes = std::as_bytes(std::span(body.data(), body.size()));
  std::string format = ascii_lowercase(
      call.target.query.count("format") ? call.target.query.at("format") : format_from_name(name));
  if (format.empty()) format = sniff_mesh_format(bytes);
  if (format.empty() || format_from_name("x." + format).empty()) {
    throw Error(ErrorCode::unsupported_format,
                "not a mesh format we read (obj, off, ply, stl, gltf, glb)");
  }
  // Hostile or broken files are refused now, with the loader's reason (400/413/415), rather than
  // accepted and failed later in a job; nothing is stored for them. The loader throws vp::Error,
  // which the router maps to the status. (Uploads run on the heavy pool: this parse never delays
  // /healthz or cheap reads.)
  // The hash beside the parse, on another core (each ~0.3 s and ~1.3 s at ~1M triangles).
  std::string hash;
  tbb::task_group hashing;
  hashing.run([&] { hash = content_hash(bytes); });
  auto loaded = std::make_shared<LoadedMesh>();
  try {
    *loaded = load_mesh_memory(bytes, format, services.settings.ingest.load);
  } catch (...) {
    hashing.wait();
    throw;
  }
  hashing.wait();
  const std::string id = model_id_for_hash(hash);
  if (name.empty()) name = "model-" + id;

  // The same content twice: the stored model, or the job already working on it.
  if (services.store.find_model(id)) {
    const auto job = services.store.last_done_job_for_model(id);
    nlohmann::json answer = {{"id", id}, {"existing", true}};
    answer["job"] = job ? nlohmann::json(job->id) : nlohmann::json(nullptr);
    return json_response(200, answer);
  }
  if (const auto job = services.store.active_job_for_hash(hash)) {
    return json_response(202, {{"id", id}, {"job", job->id}, {"existing", true}});
  }
  // A shared store is the queue itself: workers of any node claim the job from it.
  const bool local_queue = !services.store.shared();
  if (local_queue && !services.workers) {
    throw Error(ErrorCode::unavailable, "ingestion is not running");
  }
  if (local_queue && services.workers->queued() >= services.workers->capacity()) {
    throw Error(ErrorCode::unavailable, "ingestion queue is full; retry later");
  }
  // The geometry the viewer will ask for, from this parse: stored with the model at ingestion.
  const JobRecord job = services.store.create_job(id, name, hash, format, bytes,
                                                  up_axis_name(up.value_or(format_up_axis(format))),
                                                  geometry_ply(loaded->mesh));
  // This process's worker takes the mesh parsed here rather than parsing the upload again; held
  // before the job is queued, so the worker finds it.
  if (local_queue && services.parsed_uploads) services.parsed_uploads->put(job.id, loaded);
  if (local_queue && !services.workers->submit(job.id)) {
    if (services.parsed_uploads) services.parsed_uploads->take(job.id);
    services.store.fail_job(job.id, "ingestion queue is full");
    throw Error(ErrorCode::unavailable, "ingestion queue is full; retry later");
  }
  Response response = json_response(202, {{"id", id}, {"job", job.id}});
  response.headers.emplace_back("Location", "/api/jobs/" + std::to_string(job.id));
  return response;
}

Response list_models(const RouteCall& call, Services& services) {
  const ModelListing listing = model_listing(call.target);
  std::vector<ModelRecord> page = services.store.list_models(listing);
  const std::optional<std::string> next = next_page_link(listing, page);
  // The array written one model at a time: a JSON value per model of the whole list (no limit)
  // held ~24 KiB each, 2.4 GiB at 100 000 models; the text is ~0.8 KiB each.
  Response response;
  response.status = 200;
  response.body = "[";
  for (std::size_t i = 0; i < page.size(); ++i) {
    if (i > 0) response.body += ',';
    response.body += json_text(model_json(page[i]));
  }
  response.body += ']';
  if (next) response.headers.emplace_back("Link", *next);
  return response;
}

Response get_model(const RouteCall& call, Services& services) {
  return json_response(200, model_json(existing_model(call, services)));
}

Response update_model(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  nlohmann::json body;
  try {
    body = nlohmann::json::parse(call.request.body);
  } catch (const nlohmann::json::exception&) {
    throw Error(ErrorCode::invalid_argument,
                "the body must be a JSON object such as {\"up\":\"+Y\"}");
  }
  if (!body.is_object() || body.empty()) {
    throw Error(ErrorCode::invalid_argument,
                "the body must be a JSON object with \"up\" or \"name\"");
  }
  for (const auto& [key, value] : body.items()) {
    if (key != "up" && key != "name") {
      throw Error(ErrorCode::invalid_argument, "unknown field '" + key + "' (up, name)");
    }
    if (!value.is_string()) throw Error(ErrorCode::invalid_argument, key + " must be a string");
  }
  // Everything is checked before anything is written.
  const std::optional<UpAxis> up =
      body.contains("up") ? std::optional(checked_up_axis(body["up"].get<std::string>()))
                          : std::nullopt;
  std::optional<std::string> name;
  if (body.contains("name")) {
    name = checked_name(body["name"].get<std::string>());
    if (name->empty()) throw Error(ErrorCode::invalid_argument, "name must not be empty");
  }
  if (name) services.store.rename_model(model.id, *name);
  nlohmann::json thumbnail_job = nullptr;
  if (up && up_axis_name(*up) != model.up_axis) {
    services.store.set_up_axis(model.id, up_axis_name(*up));
    // The thumbnail follows in the worker pool; one pending job per model bounds the queue.
    if (services.workers || services.store.shared()) {
      const JobRecord job = services.store.thumbnail_job(model);
      if (!services.store.shared()) services.workers->submit_unbounded(job.id);
      thumbnail_job = job.id;
    }
  }
  nlohmann::json answer = model_json(existing_model(call, services));
  answer["thumbnail_job"] = thumbnail_job;
  return json_response(200, answer);
}

Response delete_model(const RouteCall& call, Services& services) {
  const std::string id = model_id(call);
  if (!services.store.delete_model(id)) throw Error(ErrorCode::not_found, "no model " + id);
  services.index.remove(id);
  return json_response(200, {{"id", id}, {"deleted", true}});
}

Response get_descriptor(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  const auto stored = services.store.descriptor(model.id);
  if (!stored) {
    throw Error(ErrorCode::not_found, "no descriptor for " + model.id + " (being reanalysed)");
  }
  const Descriptor& d = stored->descriptor;
  const ViewpointSphere sphere = make_viewpoint_sphere(d.sphere_level());
  nlohmann::json positions = nlohmann::json::array();
  for (const Vec3& p : sphere.positions) positions.push_back({p.x, p.y, p.z});
  nlohmann::json spheres = nlohmann::json::object();
  for (const NamedSphere& s : d.spheres) spheres[sphere_name(s.kind)] = s.values;
  // "vmi", "saliency" and "unstability" at the top level as before; every sphere under "spheres".
  nlohmann::json answer = {
      {"id", model.id},
      {"viewpoints", d.viewpoint_count()},
      {"positions", positions},
      {"spheres", spheres},
      {"vmi", spheres["vmi"]},
      {"saliency", spheres["saliency"]},
      {"unstability", spheres["unstability"]},
      {"features", services.search.comparer().features(services.search.comparer().signature(d))}};
  return json_response(200, answer);
}

Response get_views(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  nlohmann::json views = nlohmann::json::array();
  const std::vector<BestView> stored_views = services.store.best_views(model.id);
  for (const BestView& view : stored_views) {
    views.push_back({{"viewpoint", view.viewpoint},
                     {"position", {view.position.x, view.position.y, view.position.z}},
                     {"vmi_merged", view.vmi_merged},
                     {"ratio", view.ratio}});
  }
  nlohmann::json answer = {{"id", model.id}, {"I_VO", model.totals.I_VO}, {"views", views}};
  // The view its pictures are taken from (thumbnail, the web viewer's first view).
  if (const auto up = parse_up_axis(model.up_axis)) {
    if (const auto view = picture_view(stored_views, *up)) answer["picture_view"] = view->viewpoint;
  }
  // Models stored before tours were computed (or that no viewpoint sees) answer without them.
  const auto guided = services.store.tour(model.id, "guided");
  const auto exploratory = services.store.tour(model.id, "exploratory");
  if (guided && exploratory) answer["tours"] = {{"guided", *guided}, {"exploratory", *exploratory}};
  return json_response(200, answer);
}

Response get_thumbnail(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  const auto png = services.store.thumbnail(model.id);
  if (!png) throw Error(ErrorCode::not_found, "no thumbnail for " + model.id);
  // Revalidated on every use: a change of up axis draws it again under the same URL.
  const std::string etag = "\"" + content_hash(*png).substr(0, 16) + "\"";
  const bool unchanged = call.request.header("if-none-match") == etag;
  Response response = binary_response("image/png", unchanged ? "" : as_string(*png));
  if (unchanged) response.status = 304;
  response.headers.emplace_back("Cache-Control", "no-cache");
  response.headers.emplace_back("ETag", etag);
  return response;
}

Response get_saliency(const RouteCall& call, Services& services) {
  return vertex_values_response(call, services, "saliency");
}

Response get_ao(const RouteCall& call, Services& services) {
  return vertex_values_response(call, services, "ao");
}

Response get_mesh(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  const auto file = services.store.original_file(model.id);
  if (!file) throw Error(ErrorCode::not_found, "no file for " + model.id);
  static const std::pair<const char*, const char*> types[] = {{"obj", "model/obj"},
                                                              {"stl", "model/stl"},
                                                              {"gltf", "model/gltf+json"},
                                                              {"glb", "model/gltf-binary"},
                                                              {"ply", "application/octet-stream"},
                                                              {"off", "application/octet-stream"}};
  std::string type = "application/octet-stream";
  for (const auto& [format, mime] : types) {
    if (model.format == format) type = mime;
  }
  Response response = binary_response(type, as_string(*file));
  response.headers.emplace_back("Content-Disposition",
                                "attachment; filename=\"" + model.id + "." + model.format + "\"");
  return response;
}

Response get_geometry(const RouteCall& call, Services& services) {
  const ModelRecord model = existing_model(call, services);
  const auto ply = services.store.geometry(model.id, [&] {
    const auto file = services.store.original_file(model.id);
    if (!file) throw Error(ErrorCode::not_found, "no file for " + model.id);
    return geometry_ply_of_file(*file, model.format, services.settings.ingest.load);
  });
  if (!ply) throw Error(ErrorCode::not_found, "no model " + model.id);
  Response response = binary_response("application/octet-stream", as_string(*ply));
  response.headers.emplace_back("Cache-Control", "max-age=86400");
  return response;
}

Response get_job(const RouteCall& call, Services& services) {
  const std::string& text = call.parameters.at(0);
  std::int64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id <= 0) {
    throw Error(ErrorCode::not_found, "no job " + text);
  }
  const auto job = services.store.find_job(id);
  if (!job) throw Error(ErrorCode::not_found, "no job " + text);
  return json_response(200, job_json(*job));
}

Response list_jobs(const RouteCall& call, Services& services) {
  const auto limit = static_cast<std::size_t>(query_integer(call.target, "limit", 100, 1, 10000));
  nlohmann::json jobs = nlohmann::json::array();
  for (const JobRecord& job : services.store.recent_jobs(limit)) jobs.push_back(job_json(job));
  return json_response(200, jobs);
}

}  // namespace vp::server
