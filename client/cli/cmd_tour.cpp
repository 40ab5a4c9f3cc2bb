// viewpoint tour: guided or exploratory camera paths over the viewpoint sphere (4.2).
#include <cstdio>

#include "command.h"
#include "common/error.h"
#include "json_output.h"
#include "selection/tours.h"
#include "view_options.h"

namespace vp::cli {

namespace {

int run(const std::vector<std::string>& raw) {
  const Arguments args(raw, with_channel_options({"count", "ratio", "max-steps"}),
                       {"json", "guided", "exploratory"});
  args.expect_positional(1, 1);
  if (args.has("guided") == args.has("exploratory")) {
    throw UsageError("give exactly one of --guided and --exploratory");
  }
  const PreparedMesh mesh = prepare_mesh(args.positional()[0], args);
  const ChannelSettings settings = channel_settings_from(args);
  const BestViewSettings selection_settings = best_view_settings(args, settings.viewpoints);
  ExploratoryTourSettings exploratory;
  exploratory.ratio_threshold = args.number_or("ratio", 0.1, 0.0, 1.0);
  exploratory.max_steps = static_cast<std::size_t>(
      args.integer_or("max-steps", 0, 0, static_cast<long>(settings.viewpoints)));
  const ChannelAnalysis analysis = analyze_from_options(mesh, args);

  Tour tour;
  std::vector<std::uint32_t> best;
  if (args.has("guided")) {
    best = selected_ids(select_best_views(analysis.channel, selection_settings));
    if (best.empty()) throw Error(ErrorCode::bad_input, "no viewpoint sees the mesh");
    tour = guided_tour(analysis.channel, analysis.sphere, best);
  } else {
    tour = exploratory_tour(analysis.channel, analysis.sphere, exploratory);
  }

  if (args.has("json")) {
    nlohmann::json document{{"path", tour.path}, {"ratio", tour.ratio}};
    if (args.has("guided")) document["best_views"] = best;
    print_json(document);
    return 0;
  }
  std::printf("%s: %s tour of %zu viewpoints, final VMI-ratio %.4f\n", mesh.path.c_str(),
              args.has("guided") ? "guided" : "exploratory", tour.path.size(), tour.ratio.back());
  for (std::size_t k = 0; k < tour.path.size(); ++k) {
    std::printf("%s%u", k == 0 ? "  " : " -> ", tour.path[k]);
  }
  std::printf("\n");
  return 0;
}

}  // namespace

extern const Command tour_command{
    "tour",
    "tour MESH --guided|--exploratory [--count 6] [--ratio 0.1] [--max-steps N] [channel options] "
    "[--json]",
    "a guided tour through the best views or an exploratory tour by maximum novelty", run};

}  // namespace vp::cli
