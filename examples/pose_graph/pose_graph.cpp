// pose_graph — g2o pose graphs solved to SE-Sync's certified optimum through wolfpack's tree and its
// Ceres back-end (issue 12, item 1). With no file, the five benchmark sets of ../shared/data/posegraphs.
//
// Usage: pose_graph [options] [FILE.g2o ...]
//   --init chordal|odometry|file   the initial poses (default chordal; file: the VERTEX lines)
//   --objective isotropic|information   SE-Sync's cost (default) or g2o's χ² with the full information
//   --repair                       repair information matrices that are not positive definite (counted)
//   --out FILE                     write the solved graph (one input file only)
//   --data DIR                     the datasets folder (default WOLFPACK_DATA_DIR, ../shared/data)
//   --online                       replay each graph as a stream instead (odometry edges as motion,
//                                  the others as loop closures at their time), then compare its g2o χ²
//                                  with the batch optimum's; default files intel and parking-garage
//   --solve-every N                online: keyframes between two solves (default 10)
// Prints per file: vertices, edges, the initial and final SE-Sync cost, SE-Sync's f* where published
// (and the relative gap), g2o's χ², iterations and times. Exit 1 if a file cannot be read or a solve fails.
#include "pose_graph_run.hpp"

#include "../common/data_dir.hpp"

#include <wolfpack/io/error.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace pg = wolfpack::examples::pose_graph;

namespace {

int runOnline(const std::vector<std::string>& files, const pg::OnlineOptions& o) {
  std::printf("%-20s %2s %6s %6s %6s %8s %6s %12s %12s %9s %8s %8s %8s\n", "file", "d", "poses", "edges", "loops",
              "closures", "solves", "chi2 online", "chi2 batch", "gap", "online s", "last s", "batch s");
  int status = 0;
  for (const std::string& f : files) {
    const std::string name = f.substr(f.find_last_of('/') + 1);
    try {
      const pg::OnlineResult r = pg::runOnline(f, o);
      std::printf("%-20s %2d %6zu %6zu %6zu %8zu %6zu %12.6g %12.6g %+9.1e %8.3f %8.3f %8.3f\n", name.c_str(), r.dim,
                  r.vertices, r.edges, r.loop_data, r.closures, r.solves, r.final_chi2, r.batch_chi2,
                  (r.final_chi2 - r.batch_chi2) / r.batch_chi2, r.stream_seconds, r.last_solve_seconds, r.batch_seconds);
      if (r.closures != r.loop_data) std::printf("%s", r.health.c_str());  // where the missing closures went
      if (!r.solved) {
        std::printf("  the last solve failed\n");
        status = 1;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pose_graph: %s\n", e.what());
      status = 1;
    }
  }
  return status;
}

int usage(const std::string& why) {
  std::fprintf(stderr, "pose_graph: %s\nusage: pose_graph [--init chordal|odometry|file] [--objective isotropic|information] "
                       "[--repair] [--out FILE] [--data DIR] [--online [--solve-every N]] [FILE.g2o ...]\n", why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  pg::RunOptions o;
  std::vector<std::string> files;
  std::string data;
  bool online = false;
  pg::OnlineOptions online_options;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string { return k + 1 < argc ? argv[++k] : std::string(); };
    if (a == "--init") {
      const std::string v = value();
      if (v == "chordal") o.init = pg::Init::kChordal;
      else if (v == "odometry") o.init = pg::Init::kOdometry;
      else if (v == "file") o.init = pg::Init::kFile;
      else return usage("--init takes chordal, odometry or file, got \"" + v + "\"");
    } else if (a == "--objective") {
      const std::string v = value();
      if (v == "isotropic") o.isotropic = true;
      else if (v == "information") o.isotropic = false;
      else return usage("--objective takes isotropic or information, got \"" + v + "\"");
    } else if (a == "--repair") {
      o.repair_information = true;
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--online") {
      online = true;
    } else if (a == "--solve-every") {
      const std::string v = value();
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 1) return usage("--solve-every takes a whole number >= 1, got \"" + v + "\"");
      online_options.solve_every = static_cast<std::size_t>(n);
    } else if (a == "--data") {
      data = value();
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else {
      files.push_back(a);
    }
  }
  const std::string dir = (data.empty() ? wolfpack::examples::dataDir() : data) + "/posegraphs/";
  if (online) {
    if (files.empty())
      for (const char* f : {"intel.g2o", "parking-garage.g2o"}) files.push_back(dir + f);
    return runOnline(files, online_options);
  }
  if (files.empty())
    for (const char* f : {"intel.g2o", "MIT.g2o", "manhattan.g2o", "parking-garage.g2o", "sphere2500.g2o"})
      files.push_back(dir + f);
  if (!o.out.empty() && files.size() != 1) return usage("--out needs exactly one input file");

  std::printf("%-20s %2s %6s %6s %12s %12s %10s %9s %12s %5s %8s %8s\n", "file", "d", "poses", "edges", "f(init)",
              "f(final)", "f* SE-Sync", "gap", "g2o chi2", "iter", "init s", "solve s");
  int status = 0;
  for (const std::string& f : files) {
    const std::string name = f.substr(f.find_last_of('/') + 1);
    try {
      const pg::RunResult r = pg::run(f, o);
      const auto fstar = pg::publishedOptimum(f);
      char star[32] = "-", gap[32] = "-";
      if (fstar) {
        std::snprintf(star, sizeof star, "%.4g", *fstar);
        std::snprintf(gap, sizeof gap, "%+.1e", (r.final_isotropic - *fstar) / *fstar);
      }
      std::printf("%-20s %2d %6zu %6zu %12.6g %12.6g %10s %9s %12.6g %5d %8.3f %8.3f\n", name.c_str(), r.dim, r.vertices,
                  r.edges, r.initial_isotropic, r.final_isotropic, star, gap, r.final_chi2, r.iterations, r.init_seconds,
                  r.total_seconds);
      if (r.repaired) std::printf("  %zu information matrices were not positive definite and were repaired (--repair)\n", r.repaired);
      if (!r.solved) {
        std::printf("  the solve failed: %s\n", r.brief.c_str());
        status = 1;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pose_graph: %s\n", e.what());
      status = 1;
    }
  }
  return status;
}
