// dmp-fit: a demonstration (trajectory table) -> one dmp row (paper eqs. (1)-(4)).
#include "common/cli.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/dmp/fit.hpp"
#include "dmptk/dmp/pose.hpp"

#include <getopt.h>

#include <cstdio>
#include <numbers>
#include <optional>

namespace {

const char* help_text = R"(Usage: dmp-fit [OPTIONS] [FILE]
Fit a dynamic movement primitive to each demonstration (trajectory table) of
FILE or standard input, and write one dmp table (one row) per demonstration.

  -m, --method M           traj (default: least squares in trajectory space), lwr,
                           ls or ceres (robust, trajectory space)
      --rest-weight W      traj: weight of each rest-tail sample (default 0.3)
%MODEL%      --loss L             ceres loss: huber (default), cauchy or none
      --loss-scale S       ceres loss scale in position units (default: from the data)
      --max-iterations N   ceres iterations at most (default 100)
      --report             print the reproduction error per DOF on stderr
      --report-against REF measure that error against trajectory REF (e.g. the
                           noise-free truth of a noisy demonstration); implies --report
  -o, --output FILE        write to FILE (atomically) instead of standard output
      --binary             write binary tables
  -q, --quiet              no report, even with --report
  -h, --help               show this help and exit
  -V, --version            show the version and exit

tau is the demonstration's duration, y0 and g its first and last samples; a
demonstration that starts moving gives yd0 (its initial velocity).
Velocity (yd.<dof>) and acceleration (ydd.<dof>) columns are used when present.
Quaternion columns q.<name>.w,x,y,z are fitted by an orientation DMP (Ude et
al. 2014, least squares whatever the method); its row holds q0.<name>.*,
qg.<name>.*, qd0.<name>.* and qw<k>.<name>.x,y,z.
See dmp-fit(1) and dmptk-table(5).
)";

void report(const dmptk::PoseDmp& pose, const dmptk::PoseTrajectory& demo,
            const std::string& origin, const char* against) {
  const dmptk::Dmp& dmp = pose.positions;
  std::fprintf(stderr, "dmp-fit: %s: reproduction error%s%s (%s, %d basis)\n", origin.c_str(),
               *against ? " against " : "", against, dmp.extra_metadata.front().second.c_str(),
               dmp.basis_size());
  std::fprintf(stderr, "  %-12s %12s %12s %12s %10s\n", "dof", "range", "rms", "max", "rms/range");
  if (dmp.dof_count() > 0) {
    const dmptk::FitReport r = dmptk::reproduction_error(dmp, demo.positions);
    for (int d = 0; d < dmp.dof_count(); ++d)
      std::fprintf(stderr, "  %-12s %12.6g %12.6g %12.6g %9.4f%%\n",
                   dmp.dofs[static_cast<std::size_t>(d)].c_str(), r.range[d], r.rms[d],
                   r.max_abs[d], r.range[d] > 0 ? 100 * r.rms[d] / r.range[d] : 0.0);
  }
  // Orientations: angles in degrees (range: the largest angle from the first sample).
  const double degrees = 180 / std::numbers::pi;
  for (const auto& r : dmptk::orientation_reproduction(pose, demo))
    std::fprintf(stderr, "  %-12s %11.6gd %11.6gd %11.6gd %9.4f%%\n", ("q." + r.name).c_str(),
                 r.range * degrees, r.rms * degrees, r.max * degrees,
                 r.range > 0 ? 100 * r.rms / r.range : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  return dmptk::cli::run("dmp-fit", [&] {
    using namespace dmptk;
    cli::ModelOptions model;
    FitOptions& fit = model.fit;
    bool want_report = false, quiet = false;
    std::string output = "-", reference_file;
    TableFormat format = TableFormat::text;
    enum { loss = 256, loss_scale, max_it, rep, against, binary, rest_weight };
    const std::vector<option> longs =
        cli::with_model_options({{"method", required_argument, nullptr, 'm'},
                                 {"rest-weight", required_argument, nullptr, rest_weight},
                                 {"loss", required_argument, nullptr, loss},
                                 {"loss-scale", required_argument, nullptr, loss_scale},
                                 {"max-iterations", required_argument, nullptr, max_it},
                                 {"report", no_argument, nullptr, rep},
                                 {"report-against", required_argument, nullptr, against},
                                 {"output", required_argument, nullptr, 'o'},
                                 {"binary", no_argument, nullptr, binary},
                                 {"quiet", no_argument, nullptr, 'q'},
                                 {"help", no_argument, nullptr, 'h'},
                                 {"version", no_argument, nullptr, 'V'}});
    opterr = 0;
    for (int c; (c = getopt_long(argc, argv, ":n:m:o:qhV", longs.data(), nullptr)) != -1;) {
      if (model.handle(c, optarg)) continue;
      switch (c) {
        case 'm':
          fit.method = static_cast<FitMethod>(
              cli::parse_choice("--method", optarg, {"lwr", "ls", "ceres", "traj"}));
          break;
        case loss:
          fit.loss = static_cast<RobustLoss>(
              cli::parse_choice("--loss", optarg, {"none", "huber", "cauchy"}));
          break;
        case rest_weight:
          fit.rest_weight = cli::parse_double("--rest-weight", optarg);
          if (!(fit.rest_weight >= 0 && fit.rest_weight <= 1e6))
            throw_usage("--rest-weight must be from 0 to 1e6");
          break;
        case loss_scale: fit.loss_scale = cli::parse_positive("--loss-scale", optarg); break;
        case max_it:
          fit.max_iterations = cli::parse_int("--max-iterations", optarg, 1, 100000);
          break;
        case rep: want_report = true; break;
        case against:
          reference_file = optarg;
          want_report = true;
          break;
        case 'o': output = cli::output_path(optarg); break;
        case binary: format = TableFormat::binary; break;
        case 'q': quiet = true; break;
        case 'h':
          std::fputs(cli::expand_help(help_text, ForcingScale::none).c_str(), stdout);
          return 0;
        case 'V': cli::print_version(); return 0;
        default: cli::bad_option(c, argv, longs.data());
      }
    }
    model.finish();
    Input in = Input::open(cli::single_input(argc, argv, optind));
    const std::vector<Table> tables = read_tables(in);
    std::optional<PoseTrajectory> reference;
    if (!reference_file.empty()) {
      Input ref = Input::open(reference_file);
      reference = pose_trajectory_from_table(read_one_table(ref));
    }
    const auto names = [](const PoseTrajectory& p) {
      std::vector<std::string> out = p.positions.dofs;
      for (const auto& o : p.orientations) out.push_back("q." + o.name);
      return out;
    };
    Output out = Output::open(output);
    for (const Table& table : tables) {
      const PoseTrajectory demo = pose_trajectory_from_table(table);
      if (reference && names(*reference) != names(demo))
        throw_data(reference_file, "the reference trajectory has other DOFs than " + table.origin);
      cli::at(table.origin, [&] {
        const PoseDmp dmp = fit_pose_dmp(demo, fit);
        if (want_report && !quiet)
          report(dmp, reference ? *reference : demo, table.origin, reference_file.c_str());
        write_table(out, pose_dmps_to_table({dmp}), format);
      });
    }
    out.commit();
    return 0;
  });
}
