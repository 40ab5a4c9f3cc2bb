// Spherical registration (thesis 7.2) per pair, in one run: the thesis grid (nearest, shared
// rotation, barycentric) beside the default SO(3) search of the whole default descriptor, on the
// procedural families at the thesis's settings (642 viewpoints, 640x480); the SO(3) search against
// its brute-force reference; a naive grid search against the planned one; real meshes turned by
// random rotations and rendered again (rotation error, and the copy's distance against another
// shape of the same kind, per sphere); and `viewpoint map` of 16 models end to end.
// `bench_registration real` runs the real meshes alone.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <tuple>

#include "bench_support.h"
#include "mesh/bounding_sphere.h"
#include "mesh/load_mesh.h"
#include "mesh/write_mesh.h"
#include "similarity/compute_descriptor.h"
#include "similarity/dissimilarity.h"
#include "similarity/shape_families.h"
#include "similarity/sphere_weights.h"

namespace {

using namespace vp;

// The naive search: every pair recomputes each rotation and each nearest viewpoint by brute force.
double naive_distance(const ViewpointSphere& sphere, const std::vector<GridRotation>& grid,
                      std::span<const float> fixed, std::span<const float> floating) {
  double best = 1e300;
  for (const auto& g : grid) {
    double sum = 0;
    for (std::size_t i = 0; i < sphere.size(); ++i) {
      const Vec3 source = transpose(g.matrix) * sphere.positions[i];
      const double d = fixed[i] - floating[nearest_viewpoint(sphere, source)];
      sum += d * d;
    }
    best = std::min(best, sum);
  }
  return std::sqrt(best);
}

// CPU time of this thread, seconds: per-pair figures stay meaningful on a shared machine.
double thread_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Milliseconds of CPU per pair over every ordered pair of the collection (signatures made once,
// as the server and `eval` do, for the SO(3) search).
double ms_per_pair(const Comparer& comparer, const std::vector<Descriptor>& d) {
  const bool harmonic = comparer.settings().registration.search == RotationSearch::so3;
  std::vector<HarmonicSignature> signatures;
  if (harmonic) {
    for (const auto& x : d) signatures.push_back(comparer.signature(x));
  }
  const double start = thread_seconds();
  std::size_t pairs = 0;
  double sink = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (i == j) continue;
      sink += harmonic ? comparer.compare(signatures[i], signatures[j]).d
                       : comparer.compare(d[i], d[j]).d;
      ++pairs;
    }
  }
  const double ms = (thread_seconds() - start) * 1000 / static_cast<double>(pairs);
  if (sink < 0) std::printf("impossible\n");
  return ms;
}

std::filesystem::path viewpoint_binary() {
  char buffer[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return {};
  buffer[n] = 0;
  return std::filesystem::path(buffer).parent_path() / "viewpoint";
}

Matrix3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  return rotation_from_quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
}

Mesh rotated(Mesh mesh, const Matrix3& r) {
  for (auto& v : mesh.vertices) v = r * v;
  return mesh;
}

// The fast SO(3) search against brute force on every pair: the fraction of pairs whose minimum it
// finds (D within 1e-6 relative, or lower).
void check_exactness(const Comparer& comparer, const std::vector<Descriptor>& d, const char* what) {
  std::vector<HarmonicSignature> s;
  for (const auto& x : d) s.push_back(comparer.signature(x));
  std::size_t exact = 0, pairs = 0;
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double fast = comparer.compare(s[i], s[j]).d;
      const double reference = comparer.compare(s[i], s[j], true).d;
      ++pairs;
      if (fast <= reference * (1 + 1e-6)) ++exact;
      worst = std::max(worst, fast / reference - 1);
    }
  }
  std::printf(
      "SO(3) search vs brute force (all bands on a %d x %d x %d grid + Newton from its 32 best "
      "maxima), %s: exact minimum (D within 1e-6) in %zu of %zu pairs (%.1f %%), worst excess "
      "%.2e\n",
      comparer.bands() * 4 + 4, comparer.bands() * 2 + 2, comparer.bands() * 4 + 4, what, exact,
      pairs, 100.0 * static_cast<double>(exact) / static_cast<double>(pairs), worst);
}

// Real meshes turned by random rotations and analysed again: the rotation the search finds, and
// the copy's distance against another shape of the same kind, for every sphere and combined.
void real_rotations(const Comparer& comparer, const ChannelSettings& channel) {
  struct Kind {
    const char* mesh;
    const char* same_kind;
  } kinds[] = {{"classic/cow.obj", "classic/horse_from_zip.ply"},
               {"classic/pig.stl", "classic/cow.obj"},
               {"classic/horse_from_zip.ply", "classic/pig.stl"},
               {"classic/igea.ply", "classic/nefertiti.obj"},
               {"classic/Laurana50k.ply", "classic/igea.ply"},
               {"classic/armadillo.off", "classic/buddha.obj"}};
  auto load = [](const std::filesystem::path& p) { return load_mesh_file(p, LoadOptions{}).mesh; };
  std::mt19937 rng(11);
  std::vector<double> errors;
  std::vector<double> worst_ratio(comparer.compared_kinds().size() + 1, 0.0);
  std::vector<Descriptor> all;  // every original, other and copy: real pairs for exactness
  std::size_t tried = 0;
  for (const auto& k : kinds) {
    const auto path = bench::shared_data(k.mesh), other_path = bench::shared_data(k.same_kind);
    if (!path || !other_path) continue;
    const Mesh mesh = load(*path);
    const Descriptor original = compute_descriptor(normalize_to_unit_sphere(mesh), channel);
    const Descriptor other =
        compute_descriptor(normalize_to_unit_sphere(load(*other_path)), channel);
    const Dissimilarity apart = comparer.compare(original, other);
    all.push_back(original);
    all.push_back(other);
    double copy_d = 0;
    std::vector<double> ratio(apart.spheres.size(), 0.0);
    for (int t = 0; t < 3; ++t) {
      const Matrix3 r = random_rotation(rng);
      const Descriptor copy =
          compute_descriptor(normalize_to_unit_sphere(rotated(mesh, r)), channel);
      const Dissimilarity same = comparer.compare(original, copy);
      all.push_back(copy);
      errors.push_back(rotation_angle_between(same.rotation, transpose(r)));
      for (std::size_t s = 0; s < same.spheres.size(); ++s) {
        ratio[s] = std::max(ratio[s], same.spheres[s].distance / apart.spheres[s].distance);
        worst_ratio[s] = std::max(worst_ratio[s], ratio[s]);
      }
      worst_ratio.back() = std::max(worst_ratio.back(), same.d / apart.d);
      copy_d = std::max(copy_d, same.d);
      ++tried;
    }
    std::printf("  %-26s vs %-26s D %.3f; its rotated copies D <= %.3f; per sphere", k.mesh,
                k.same_kind, apart.d, copy_d);
    for (std::size_t s = 0; s < ratio.size(); ++s) {
      std::printf(" %s %.3f", sphere_name(apart.spheres[s].kind), ratio[s]);
    }
    std::printf("\n");
  }
  if (errors.empty()) {
    std::printf("real meshes: ../shared/data absent, skipped\n");
    return;
  }
  std::sort(errors.begin(), errors.end());
  std::printf(
      "real meshes turned by %zu random rotations and analysed again: rotation error median %.2f "
      "deg, max %.2f deg\n",
      tried, errors[errors.size() / 2], errors.back());
  std::printf("  worst D(copy) / D(same kind):");
  for (std::size_t s = 0; s < comparer.compared_kinds().size(); ++s) {
    std::printf(" %s %.3f", sphere_name(comparer.compared_kinds()[s]), worst_ratio[s]);
  }
  std::printf(" combined %.3f\n", worst_ratio.back());
  check_exactness(comparer, all, "real meshes and their rotated copies");
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);          // figures appear as they are measured
  if (argc > 1 && std::string(argv[1]) == "real") {  // the real meshes' rotations alone
    real_rotations(Comparer(3, SimilaritySettings{}), ChannelSettings{});
    return 0;
  }
  // Descriptors of the 16 family models at the thesis's settings.
  const ChannelSettings channel;  // 642 viewpoints, 640x480
  const auto models = make_shape_families(4, 1);
  std::vector<Descriptor> descriptors;
  double start = bench::now_seconds();
  for (const auto& m : models) {
    descriptors.push_back(compute_descriptor(normalize_to_unit_sphere(m.mesh), channel));
  }
  std::printf("descriptors: 16 family models, 642 viewpoints, 640x480: %.2f s per model\n",
              (bench::now_seconds() - start) / 16);

  // Per-pair registration, every search in one run on the same descriptors.
  struct Case {
    std::string name;
    SimilaritySettings settings;
  };
  std::vector<Case> cases;
  for (auto [name, interpolation, shared] :
       {std::tuple{"thesis grid 5 deg, nearest", Interpolation::nearest, false},
        std::tuple{"thesis grid 5 deg, nearest, shared rotation", Interpolation::nearest, true},
        std::tuple{"thesis grid 5 deg, barycentric", Interpolation::barycentric, false}}) {
    SimilaritySettings s = thesis_similarity_settings(0.5);
    s.registration.interpolation = interpolation;
    s.shared_rotation = shared;
    cases.push_back({name, s});
  }
  const SimilaritySettings defaults;
  cases.push_back({"SO(3) default (" + sphere_weights_text(defaults.weights) + ")", defaults});
  SimilaritySettings mirrored = defaults;
  mirrored.registration.mirror = true;
  cases.push_back({"SO(3) default with --mirror", mirrored});
  SimilaritySettings shared = defaults;
  shared.shared_rotation = true;
  cases.push_back({"SO(3) default spheres, one shared rotation", shared});
  for (const auto& c : cases) {
    start = bench::now_seconds();
    const Comparer comparer(3, c.settings);
    const double plan_ms = (bench::now_seconds() - start) * 1000;
    std::printf("%-58s plan %7.1f ms, %7.3f ms CPU per pair\n", c.name.c_str(), plan_ms,
                ms_per_pair(comparer, descriptors));
  }
  const Comparer comparer(3, defaults);
  check_exactness(comparer, descriptors, "16 family models");

  // Naive search against the plan on a small grid (20 degrees: 18 x 10 rotations), same pairs.
  {
    const ViewpointSphere sphere = make_viewpoint_sphere(3);
    const auto grid = thesis_rotation_grid(20, false);
    RegistrationSettings small;
    small.step_degrees = 20;
    const auto plan = make_registration_plan(3, small);
    const std::size_t pairs = 8;
    start = thread_seconds();
    double naive_sum = 0, planned_sum = 0;
    for (std::size_t k = 0; k < pairs; ++k) {
      for (SphereKind kind : {SphereKind::vmi, SphereKind::saliency}) {
        naive_sum += naive_distance(sphere, grid, descriptors[k].sphere(kind),
                                    descriptors[k + 8].sphere(kind));
      }
    }
    const double naive_ms = (thread_seconds() - start) * 1000 / pairs;
    const std::size_t repeats = 200;
    start = thread_seconds();
    for (std::size_t r = 0; r < repeats; ++r) {
      for (std::size_t k = 0; k < pairs; ++k) {
        for (SphereKind kind : {SphereKind::vmi, SphereKind::saliency}) {
          planned_sum +=
              register_spheres(*plan, descriptors[k].sphere(kind), descriptors[k + 8].sphere(kind))
                  .distance;
        }
      }
    }
    const double planned_ms = (thread_seconds() - start) * 1000 / (pairs * repeats);
    std::printf(
        "naive search, 20 deg grid (%zu rotations): %.2f ms per pair; planned %.4f ms per pair; "
        "ratio %.0fx (same minimum: %s)\n",
        grid.size(), naive_ms, planned_ms, naive_ms / planned_ms,
        std::abs(naive_sum - planned_sum / repeats) < 1e-3 * naive_sum ? "yes" : "NO");
  }

  real_rotations(comparer, channel);

  // viewpoint map for the 16 models end to end (OBJ files -> descriptors -> registration -> HTML).
  const auto binary = viewpoint_binary();
  if (std::filesystem::exists(binary)) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("bench_registration_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::string files;
    for (const auto& m : models) {
      const auto path = dir / (m.name + ".obj");
      write_obj(m.mesh, path);
      files.push_back(' ');
      files.append(path.string());
    }
    const std::string command = binary.string() + " map" + files + " --out " +
                                (dir / "report.html").string() + " --out " +
                                (dir / "report.png").string() + " > /dev/null";
    start = bench::now_seconds();
    const int status = std::system(command.c_str());
    std::printf(
        "viewpoint map, 16 models end to end (642 viewpoints, 640x480, HTML + PNG): %.1f s%s\n",
        bench::now_seconds() - start, status == 0 ? "" : " (FAILED)");
    std::filesystem::remove_all(dir);
  }
  return 0;
}
