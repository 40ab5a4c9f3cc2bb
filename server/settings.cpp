#include "settings.h"

#include <charconv>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string_view>

#include "common/error.h"
#include "pipeline/settings_vocabulary.h"
#include "store/open_store.h"

#ifndef VP_DEFAULT_WEB_ROOT
#define VP_DEFAULT_WEB_ROOT "client/web"
#endif

namespace vp::server {
namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& value, const std::string& why) {
  throw Error(ErrorCode::invalid_argument, flag + " '" + value + "': " + why);
}

long long integer(const std::string& flag, const std::string& value, long long min, long long max) {
  long long result = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (ec != std::errc() || end != value.data() + value.size()) bad(flag, value, "not an integer");
  if (result < min || result > max) {
    bad(flag, value, "out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return result;
}

struct Option {
  const char* flag;
  const char* env;  // nullptr: flag only
  bool takes_value;
  const char* help;
  std::function<void(ServerSettings&, const std::string&)> apply;
};

std::vector<Option> options() {
  using S = ServerSettings;
  using V = const std::string&;
  return {
      {"--listen", "VIEWPOINT_LISTEN", true,
       "HOST:PORT to listen on (default 127.0.0.1:8080; port 0: any)",
       [](S& s, V v) {
         const auto colon = v.rfind(':');
         if (colon == std::string::npos || colon == 0) bad("--listen", v, "expected HOST:PORT");
         s.http.host = v.substr(0, colon);
         s.http.port =
             static_cast<unsigned short>(integer("--listen", v.substr(colon + 1), 0, 65535));
       }},
      {"--db", "VIEWPOINT_DB", true,
       "SQLite database file (default ./var/viewpoint.db), or a shared PostgreSQL database as "
       "postgresql://USER@HOST:PORT/DBNAME",
       [](S& s, V v) {
         if (v.empty()) bad("--db", v, "empty path");
         if (is_postgres_url(v) && v.find("://") + 3 >= v.size()) {
           bad("--db", v, "expected postgresql://USER@HOST:PORT/DBNAME");
         }
         s.service.database = v;
       }},
      {"--role", "VIEWPOINT_ROLE", true,
       "api (HTTP and the index), worker (ingestion; /healthz and /metrics only) or all "
       "(default); api and worker need a PostgreSQL --db",
       [](S& s, V v) {
         if (v == "all") {
           s.role = ServerRole::all;
         } else if (v == "api") {
           s.role = ServerRole::api;
         } else if (v == "worker") {
           s.role = ServerRole::worker;
         } else {
           bad("--role", v, "not api, worker or all");
         }
       }},
      {"--lease-seconds", nullptr, true,
       "PostgreSQL: seconds a worker holds a job without renewing it (default 30)",
       [](S& s, V v) { s.lease = std::chrono::seconds(integer("--lease-seconds", v, 2, 3600)); }},
      {"--web-root", "VIEWPOINT_WEB_ROOT", true, "folder of the web client",
       [](S& s, V v) { s.service.web_root = v; }},
      {"--api-key", "VIEWPOINT_API_KEY", true,
       "key that writes need as 'Authorization: Bearer KEY' (visible ASCII, no spaces)",
       [](S& s, V v) {
         // An empty key would silently leave every route open.
         if (v.empty()) bad("--api-key", v, "empty (leave the option out to run without a key)");
         for (const char c : v) {
           if (c <= ' ' || c > '~') bad("--api-key", "...", "only visible ASCII, no spaces");
         }
         s.service.api_key = v;
       }},
      {"--protect-reads", nullptr, false, "with an API key, reads need it too",
       [](S& s, V) { s.service.protect_reads = true; }},
      {"--io-threads", "VIEWPOINT_IO_THREADS", true, "I/O threads (default 2)",
       [](S& s, V v) {
         s.http.io_threads = static_cast<std::size_t>(integer("--io-threads", v, 1, 64));
       }},
      {"--handler-threads", nullptr, true, "request handler threads (default 4)",
       [](S& s, V v) {
         s.http.handler_threads = static_cast<std::size_t>(integer("--handler-threads", v, 1, 256));
       }},
      {"--heavy-threads", nullptr, true,
       "threads for expensive requests: uploads, queries, reports, geometry (default 2)",
       [](S& s, V v) {
         s.http.heavy_threads = static_cast<std::size_t>(integer("--heavy-threads", v, 1, 256));
       }},
      {"--max-heavy-requests", nullptr, true,
       "expensive requests admitted at once, running or waiting; more: 503 (default 16)",
       [](S& s, V v) {
         s.http.max_heavy_requests =
             static_cast<std::size_t>(integer("--max-heavy-requests", v, 1, 100000));
       }},
      {"--workers", "VIEWPOINT_WORKERS", true, "ingestion workers (default 1)",
       [](S& s, V v) {
         s.service.workers = static_cast<std::size_t>(integer("--workers", v, 1, 64));
       }},
      {"--queue-capacity", nullptr, true, "uploads that may wait for a worker (default 64)",
       [](S& s, V v) {
         s.service.queue_capacity =
             static_cast<std::size_t>(integer("--queue-capacity", v, 0, 100000));
       }},
      {"--max-body-bytes", "VIEWPOINT_MAX_BODY_BYTES", true,
       "largest request body (default 268435456)",
       [](S& s, V v) {
         s.http.max_body_bytes =
             static_cast<std::uint64_t>(integer("--max-body-bytes", v, 1, 1ll << 40));
       }},
      {"--max-header-bytes", nullptr, true, "largest request header (default 16384)",
       [](S& s, V v) {
         s.http.max_header_bytes =
             static_cast<std::uint32_t>(integer("--max-header-bytes", v, 1024, 1 << 24));
       }},
      {"--max-connections", nullptr, true, "open connections (default 512)",
       [](S& s, V v) {
         s.http.max_connections =
             static_cast<std::size_t>(integer("--max-connections", v, 1, 1 << 20));
       }},
      {"--request-timeout", nullptr, true, "seconds to receive or send one request (default 60)",
       [](S& s, V v) {
         s.http.request_timeout = std::chrono::seconds(integer("--request-timeout", v, 1, 86400));
       }},
      {"--idle-timeout", nullptr, true,
       "seconds an idle keep-alive connection stays open (default 30)",
       [](S& s, V v) {
         s.http.idle_timeout = std::chrono::seconds(integer("--idle-timeout", v, 1, 86400));
       }},
      {"--up-axis", "VIEWPOINT_UP_AXIS", true,
       "up in the pictures of models uploaded without ?up=: +X, -X, +Y, -Y, +Z or -Z (default: "
       "the format's convention, STL +Z, the others +Y)",
       [](S& s, V v) {
         const auto axis = parse_up_axis(v);
         if (!axis) bad("--up-axis", v, std::string("must be ") + up_axis_choices);
         s.service.ingest.up_axis = axis;
       }},
      {"--thumbnail-size", nullptr, true, "thumbnail side in pixels (default 256)",
       [](S& s, V v) {
         s.service.ingest.thumbnail_size =
             static_cast<int>(integer("--thumbnail-size", v, 16, 2048));
       }},
      {"--prefilter", nullptr, true,
       "models registered on all bands per query, at most (default 80)",
       [](S& s, V v) {
         s.service.search.candidates =
             static_cast<std::size_t>(integer("--prefilter", v, 1, 100000));
       }},
      {"--prefilter-bounds", nullptr, true,
       "models given the low-band bound per query, at most (default 1024)",
       [](S& s, V v) {
         s.service.search.bounds =
             static_cast<std::size_t>(integer("--prefilter-bounds", v, 1, 10000000));
       }},
      {"--prefilter-screen", nullptr, true,
       "feature neighbours screened by the coarse grid of their low bands for those bounds, at "
       "most (default 16384; at most --prefilter-bounds: none)",
       [](S& s, V v) {
         s.service.search.screened =
             static_cast<std::size_t>(integer("--prefilter-screen", v, 0, 10000000));
       }},
      {"--prefilter-refine", nullptr, true,
       "bounded models registered by Newton's method from their low bands' rotations, to choose "
       "the --prefilter registered whole, at most (default 1024; at most --prefilter: none)",
       [](S& s, V v) {
         s.service.search.refined =
             static_cast<std::size_t>(integer("--prefilter-refine", v, 0, 10000000));
       }},
      {"--index-precision", nullptr, true,
       "how the in-memory index holds signatures: half (default) or float32",
       [](S& s, V v) {
         if (v == "half") {
           s.service.index_precision = CoefficientPrecision::half;
         } else if (v == "float32") {
           s.service.index_precision = CoefficientPrecision::float32;
         } else {
           bad("--index-precision", v, "not half or float32");
         }
       }},
      {"--log-level", "VIEWPOINT_LOG_LEVEL", true, "trace, debug, info (default), warn, error, off",
       [](S& s, V v) {
         static const char* levels[] = {"trace", "debug", "info", "warn", "error", "off"};
         for (const char* level : levels) {
           if (v == level) {
             s.log_level = v;
             return;
           }
         }
         bad("--log-level", v, "unknown level");
       }},
  };
}

// The settings shared with the command line (pipeline/settings_vocabulary.h) that the server
// takes, and the environment variables of two of them.
const SettingSpec* shared_setting(const std::string& flag) {
  if (!flag.starts_with("--")) return nullptr;
  const SettingSpec* spec = find_setting(std::string_view(flag).substr(2));
  return spec && spec->server ? spec : nullptr;
}

const char* shared_environment(const SettingSpec& spec) {
  const std::string_view name = spec.name;
  if (name == "max-triangles") return "VIEWPOINT_MAX_TRIANGLES";
  if (name == "weights") return "VIEWPOINT_WEIGHTS";
  return nullptr;
}

}  // namespace

const char* to_string(ServerRole role) {
  switch (role) {
    case ServerRole::api:
      return "api";
    case ServerRole::worker:
      return "worker";
    case ServerRole::all:
      return "all";
  }
  return "all";
}

ServerSettings parse_settings(const std::vector<std::string>& args) {
  ServerSettings settings;
  settings.service.web_root = VP_DEFAULT_WEB_ROOT;
  AnalysisSettings shared;
  shared.load = settings.service.ingest.load;
  shared.channel = settings.service.ingest.channel;
  shared.similarity = settings.service.similarity;
  const auto table = options();
  for (const Option& option : table) {
    if (!option.env) continue;
    const char* value = std::getenv(option.env);
    // Unset or empty means "not given", except for the key: VIEWPOINT_API_KEY='' is refused.
    if (value && (*value || std::string_view(option.env) == "VIEWPOINT_API_KEY")) {
      option.apply(settings, value);
    }
  }
  for (const SettingSpec& spec : shared_settings()) {
    const char* env = spec.server ? shared_environment(spec) : nullptr;
    if (const char* value = env ? std::getenv(env) : nullptr; value && *value) {
      apply_setting(shared, spec.name, value);
    }
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string flag = args[i];
    std::optional<std::string> inline_value;
    if (const auto eq = flag.find('='); eq != std::string::npos && flag.starts_with("--")) {
      inline_value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    }
    const Option* match = nullptr;
    for (const Option& option : table) {
      if (flag == option.flag) match = &option;
    }
    if (const SettingSpec* spec = match ? nullptr : shared_setting(flag)) {
      if (!spec->value) {
        if (inline_value) throw Error(ErrorCode::invalid_argument, flag + " takes no value");
        apply_setting(shared, spec->name, "");
        continue;
      }
      if (!inline_value && i + 1 >= args.size()) {
        throw Error(ErrorCode::invalid_argument, flag + " needs a value");
      }
      apply_setting(shared, spec->name, inline_value ? *inline_value : args[++i]);
      continue;
    }
    if (!match) throw Error(ErrorCode::invalid_argument, "unknown option '" + args[i] + "'");
    if (!match->takes_value) {
      if (inline_value) throw Error(ErrorCode::invalid_argument, flag + " takes no value");
      match->apply(settings, "");
      continue;
    }
    if (!inline_value) {
      if (i + 1 >= args.size()) throw Error(ErrorCode::invalid_argument, flag + " needs a value");
      inline_value = args[++i];
    }
    match->apply(settings, *inline_value);
  }
  finish_settings(shared);
  settings.service.ingest.load = shared.load;
  settings.service.ingest.channel = shared.channel;
  settings.service.similarity = shared.similarity;
  if (settings.role != ServerRole::all && !is_postgres_url(settings.service.database)) {
    throw Error(ErrorCode::invalid_argument,
                std::string("--role ") + to_string(settings.role) +
                    " needs a shared store: --db postgresql://USER@HOST:PORT/DBNAME");
  }
  return settings;
}

std::string settings_usage() {
  std::ostringstream out;
  out << "usage: viewpoint-server [options]\n\noptions (environment variable in brackets):\n"
      << "  --help\n      this text\n  --version\n      the server's version\n";
  for (const Option& option : options()) {
    out << "  " << option.flag << (option.takes_value ? " VALUE" : "");
    if (option.env) out << " [" << option.env << "]";
    out << "\n      " << option.help << "\n";
  }
  // The analysis settings, with the ranges the command line prints too.
  out << "\nanalysis settings (shared with the viewpoint command):\n";
  for (const SettingSpec& spec : shared_settings()) {
    if (!spec.server) continue;
    const std::string help = setting_help(spec);
    const auto colon = help.find(": ");
    out << "  " << help.substr(0, colon);
    if (const char* env = shared_environment(spec)) out << " [" << env << "]";
    out << "\n      " << help.substr(colon + 2) << "\n";
  }
  return out.str();
}

}  // namespace vp::server
