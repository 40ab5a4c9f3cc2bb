// Spherical registration (thesis 7.2) per pair on the descriptors of the procedural families at the
// thesis's settings (642 viewpoints, 640x480): the thesis grid and SO(3), nearest and barycentric,
// against a naive search that recomputes rotations and nearest viewpoints for every pair; SO(3)
// accuracy on rotated descriptors; and `viewpoint map` for the 16 models end to end.
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numeric>
#include <random>
#include <string>

#include "bench_support.h"
#include "mesh/bounding_sphere.h"
#include "mesh/write_mesh.h"
#include "similarity/compute_descriptor.h"
#include "similarity/dissimilarity.h"
#include "similarity/shape_families.h"

namespace {

using namespace vp;

// The naive search: every pair recomputes each rotation and each nearest viewpoint by brute force.
double naive_distance(const ViewpointSphere& sphere, const std::vector<GridRotation>& grid,
                      const std::vector<float>& fixed, const std::vector<float>& floating) {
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

// Milliseconds of CPU per pair (both descriptors) over every ordered pair of the collection.
double ms_per_pair(const Comparer& comparer, const std::vector<Descriptor>& d) {
  const double start = thread_seconds();
  std::size_t pairs = 0;
  double sink = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    for (std::size_t j = 0; j < d.size(); ++j) {
      if (i == j) continue;
      sink += comparer.compare(d[i], d[j]).d;
      ++pairs;
    }
  }
  const double ms = (thread_seconds() - start) * 1000 / static_cast<double>(pairs);
  if (sink < 0) std::printf("impossible\n");
  return ms;
}

// The descriptor's spheres sampled as if the model were rotated by `rotation` (barycentric).
Descriptor rotated_descriptor(const Descriptor& d, const SphereInterpolator& interpolator,
                              const Matrix3& rotation) {
  Descriptor out = d;
  for (std::size_t i = 0; i < d.vmi.size(); ++i) {
    const BarycentricSample s =
        interpolator.barycentric(transpose(rotation) * interpolator.directions()[i]);
    out.vmi[i] = out.saliency[i] = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      out.vmi[i] += s.weights[k] * d.vmi[s.viewpoints[k]];
      out.saliency[i] += s.weights[k] * d.saliency[s.viewpoints[k]];
    }
  }
  return out;
}

std::filesystem::path viewpoint_binary() {
  char buffer[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  if (n <= 0) return {};
  buffer[n] = 0;
  return std::filesystem::path(buffer).parent_path() / "viewpoint";
}

}  // namespace

int main() {
  // Descriptors of the 16 family models at the thesis's settings.
  ChannelSettings channel;  // 642 viewpoints, 640x480
  const auto models = make_shape_families(4, 1);
  std::vector<Descriptor> descriptors;
  double start = bench::now_seconds();
  for (const auto& m : models) {
    descriptors.push_back(compute_descriptor(normalize_to_unit_sphere(m.mesh), channel));
  }
  std::printf("descriptors: 16 family models, 642 viewpoints, 640x480: %.2f s per model\n",
              (bench::now_seconds() - start) / 16);

  // Plans and per-pair registration.
  struct Case {
    const char* name;
    RotationSearch search;
    Interpolation interpolation;
    bool shared;
  } cases[] = {
      {"thesis grid 5 deg, nearest", RotationSearch::thesis_grid, Interpolation::nearest, false},
      {"thesis grid 5 deg, nearest, shared rotation", RotationSearch::thesis_grid,
       Interpolation::nearest, true},
      {"thesis grid 5 deg, barycentric", RotationSearch::thesis_grid, Interpolation::barycentric,
       false},
      {"SO(3) coarse-to-fine, nearest", RotationSearch::so3, Interpolation::nearest, false},
      {"SO(3) coarse-to-fine, barycentric", RotationSearch::so3, Interpolation::barycentric,
       false}};
  for (const auto& c : cases) {
    SimilaritySettings s;
    s.registration.search = c.search;
    s.registration.interpolation = c.interpolation;
    s.shared_rotation = c.shared;
    start = bench::now_seconds();
    const Comparer comparer(3, s);
    const double plan_ms = (bench::now_seconds() - start) * 1000;
    std::printf("%-45s plan %7.1f ms (%zu rotations), %7.3f ms CPU per pair (both descriptors)\n",
                c.name, plan_ms, comparer.plan().rotation_count(),
                ms_per_pair(comparer, descriptors));
  }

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
      naive_sum += naive_distance(sphere, grid, descriptors[k].vmi, descriptors[k + 8].vmi);
      naive_sum +=
          naive_distance(sphere, grid, descriptors[k].saliency, descriptors[k + 8].saliency);
    }
    const double naive_ms = (thread_seconds() - start) * 1000 / pairs;
    const std::size_t repeats = 200;
    start = thread_seconds();
    for (std::size_t r = 0; r < repeats; ++r) {
      for (std::size_t k = 0; k < pairs; ++k) {
        planned_sum +=
            register_spheres(*plan, descriptors[k].vmi, descriptors[k + 8].vmi, false).distance;
        planned_sum +=
            register_spheres(*plan, descriptors[k].saliency, descriptors[k + 8].saliency, false)
                .distance;
      }
    }
    const double planned_ms = (thread_seconds() - start) * 1000 / (pairs * repeats);
    std::printf(
        "naive search, 20 deg grid (%zu rotations): %.2f ms per pair; planned %.4f ms per pair; "
        "ratio %.0fx (same minimum: %s)\n",
        grid.size(), naive_ms, planned_ms, naive_ms / planned_ms,
        std::abs(naive_sum - planned_sum / repeats) < 1e-3 * naive_sum ? "yes" : "NO");
    std::printf("naive search extrapolated to the thesis grid (2664 rotations): %.0f ms per pair\n",
                naive_ms * 2664.0 / static_cast<double>(grid.size()));
  }

  // SO(3) accuracy: descriptors rotated by random rotations, recovered by the SO(3) search.
  {
    SimilaritySettings s;
    s.registration.search = RotationSearch::so3;
    s.registration.interpolation = Interpolation::barycentric;
    const Comparer comparer(3, s);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal;
    std::vector<double> errors;
    for (std::size_t k = 0; k < descriptors.size(); ++k) {
      const Matrix3 r =
          rotation_from_quaternion(normal(rng), normal(rng), normal(rng), normal(rng));
      const Descriptor rotated =
          rotated_descriptor(descriptors[k], comparer.plan().interpolator(), r);
      const Dissimilarity d = comparer.compare(descriptors[k], rotated);
      errors.push_back(rotation_angle_between(d.vmi.rotation, transpose(r)));
    }
    std::sort(errors.begin(), errors.end());
    std::printf(
        "SO(3) barycentric on 16 randomly rotated descriptors: rotation error median %.2f deg, "
        "max %.2f deg\n",
        errors[errors.size() / 2], errors.back());
  }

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
